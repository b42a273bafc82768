// plan.json, as `pilepick plan` writes it and `pilepick view` reads it back.
#include "fuzz_file.h"
#include "pilepick/pipeline/plan_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return pilepick::fuzz::readAsFile(data, size, ".json", [](const std::string& p) { pilepick::readPlanFile(p); });
}
