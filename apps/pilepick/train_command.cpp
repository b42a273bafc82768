// pilepick train --config configs/train/NAME.yaml [--resume]
#include <iostream>
#include <memory>

#include "commands.h"
#include "pilepick/pipeline/train_job.h"

namespace pilepick::cli {

void addTrain(CLI::App& app) {
  struct Args {
    std::string config;
    bool resume = false;
    int threads = 0;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("train", "Train the full-shape segmenter on a COCO-amodal dataset");
  cmd->add_option("--config", args->config, "Training config (configs/train/*.yaml)")->required();
  cmd->add_flag("--resume", args->resume, "Continue from the config's checkpoint");
  cmd->add_option("--threads", args->threads, "Threads (0: all cores)");
  cmd->callback([args] {
    const double loss = trainFromConfig(args->config, args->resume, args->threads);
    std::cout << "trained; last epoch mean loss " << loss << "\n";
  });
}

}  // namespace pilepick::cli
