// COCO files: the first byte chooses COCO-amodal ground truth or COCO results (RLE masks
// included), the rest is the JSON.
#include "fuzz_file.h"
#include "pilepick/dataset/coco_amodal_reader.h"
#include "pilepick/dataset/coco_results.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const bool results = data[0] % 2;
  return pilepick::fuzz::readAsFile(data + 1, size - 1, ".json", [&](const std::string& p) {
    if (results) pilepick::readCocoResults(p);
    else pilepick::readCocoAmodal(p);
  });
}
