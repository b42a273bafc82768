// Learned blocking judges: each input edits the committed oracle judge (see Edit), so that
// a mutation lands inside its fields and arrays rather than only in JSON syntax.
#include "fuzz_file.h"
#include "pilepick/pipeline/blocking_model_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string judge = pilepick::fuzz::readBytes(PILEPICK_SOURCE_DIR "/datasets/models/blocking-oracle.json");
  const pilepick::fuzz::Edit e = pilepick::fuzz::edited(judge, data, size);
  if (e.remove) return 0;
  return pilepick::fuzz::readAsFile(reinterpret_cast<const std::uint8_t*>(e.bytes.data()), e.bytes.size(), ".json",
                                    [](const std::string& p) { pilepick::loadBlockingModel(p); });
}
