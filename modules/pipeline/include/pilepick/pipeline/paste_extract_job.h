#pragma once
/// \file
/// \brief `pilepick paste extract`: the object of every photo in a folder of class folders
/// cut out (extractObject), for a person to review and `paste generate` to paste.
///
/// Writes into `out`: CLASS/NAME.png (the cut-out, cropped to its mask) and
/// CLASS/NAME.mask.png for every photo whose mask is not empty; objects.json (every photo:
/// class, cut-out, box, area, why it looks doubtful); review.png (the contact sheet) and
/// review.html; and, unless it is there already (a person's edits are kept),
/// rejected.txt, listing the doubtful ones, which `paste generate` leaves out.
#include <string>

namespace pilepick {

class Catalog;

struct PasteExtractJob {
  std::string photos;  ///< PHOTOS/CLASS/*.png|jpg, CLASS a class of the catalog
  std::string out;
  std::string config;  ///< configs/paste/extract.yaml or the user's
};

struct PasteExtractReport {
  int classes = 0, photos = 0, doubtful = 0;
};

/// \brief Throws InputError (nothing written) on a missing or empty folder, a folder that
/// names no class of `catalog`, an empty class folder, or an unreadable photo.
PasteExtractReport runPasteExtract(const PasteExtractJob& job, const Catalog& catalog);

}  // namespace pilepick
