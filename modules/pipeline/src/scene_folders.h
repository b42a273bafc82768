#pragma once
// A dataset made of numbered scene folders (SPLIT/NNNNNN/), the way `dataset generate` and
// `paste generate` write theirs: scene i draws all its randomness from (seed, i), each is
// complete once its marker is written (last), and the split's COCO file is merged once
// every scene of every shard is there. So the bytes do not depend on threads, shards or
// interruptions.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace pilepick {

struct SceneFolderRun {
  int made = 0, kept = 0, missing = 0;
  bool merged = false;
};

struct SceneFolderJob {
  std::filesystem::path root;
  std::string split;
  std::string info;  ///< dataset_info.json: everything that decides the bytes
  int scenes = 0;
  int shard_index = 0, shard_count = 1;
  bool resume = false;
  int threads = 0;
  bool quiet = false;
  const char* unit = "scenes";  ///< for the progress line
};

/// \brief Checks the folder (empty, or this dataset with --resume or shards), writes the
/// info, makes every scene of this shard not yet complete with `make` (which writes the
/// scene's files into `folder` and returns its COCO fragment; the marker with the fragment
/// is written after it), then, when none is missing, calls `merge` with every fragment in
/// scene order. Throws InputError on a folder holding something else.
SceneFolderRun runSceneFolders(const SceneFolderJob& job,
                               const std::function<std::string(int index, const std::filesystem::path& folder, const std::string& relative)>& make,
                               const std::function<void(const std::vector<std::string>& fragments)>& merge);

}  // namespace pilepick
