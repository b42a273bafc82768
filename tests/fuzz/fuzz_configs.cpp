// The run configs: the first byte chooses the parser (dataset preset, decision evaluation,
// bench, gripper, planner, training), the rest is the YAML.
#include "fuzz_file.h"
#include "pilepick/config/bench_config.h"
#include "pilepick/config/dataset_config.h"
#include "pilepick/config/decision_eval_config.h"
#include "pilepick/config/gripper_config.h"
#include "pilepick/config/planner_config.h"
#include "pilepick/config/train_config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const std::vector<std::string> classes{"soda_can", "bowl", "cup"};
  const int which = data[0] % 6;
  return pilepick::fuzz::readAsFile(data + 1, size - 1, ".yaml", [&](const std::string& p) {
    switch (which) {
      case 0: pilepick::loadDatasetConfig(p, classes); break;
      case 1: pilepick::loadDecisionEvalConfig(p, classes, {"oracle", "net"}); break;
      case 2: pilepick::loadBenchConfig(p, classes, {"pilepick", "random"}, {"oracle", "net"}); break;
      case 3: pilepick::loadGripperConfig(p); break;
      case 4: pilepick::loadPlannerConfig(p, {"RRTConnect", "PRM"}); break;
      default: pilepick::loadTrainConfig(p); break;
    }
  });
}
