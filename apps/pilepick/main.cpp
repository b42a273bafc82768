// pilepick: one program, one subcommand per stage of the picking stack.
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <utility>

#include "commands.h"
#include "pilepick/core/error.h"
#include "pilepick/pipeline/data_folder.h"
#include "pilepick/pipeline/perception_defaults.h"

namespace pilepick::cli {

std::string defaultCatalog() { return dataFile("configs/catalog.yaml"); }

std::string defaultModel() { return dataFile(kPerceptionModel); }

std::pair<int, int> shardArgument(const std::string& text) {
  const std::size_t slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument(text);
    std::size_t used_k = 0, used_n = 0;
    const int k = std::stoi(text.substr(0, slash), &used_k), n = std::stoi(text.substr(slash + 1), &used_n);
    if (used_k != slash || used_n != text.size() - slash - 1) throw std::invalid_argument(text);
    return {k, n};
  } catch (const std::exception&) {
    throw InputError("--shard", "", "expected K/N, got '" + text + "'");
  }
}

std::string defaultBlockingModel(const std::string& segmenter) {
  return dataFile("datasets/models/blocking-" + segmenter + ".json");
}

EpisodeSettings defaultEpisodeSettings() {
  EpisodeSettings s;
  s.catalog = defaultCatalog();
  s.model = defaultModel();
  s.gripper = dataFile("configs/gripper.yaml");
  s.planner = dataFile("configs/planner.yaml");
  for (const char* name : {"oracle", "net"}) s.blocking_models[name] = defaultBlockingModel(name);
  return s;
}

}  // namespace pilepick::cli

int main(int argc, char** argv) {
  CLI::App app{"pilepick: occlusion-aware picking from a pile seen by a depth camera"};
  app.require_subcommand(1);
  pilepick::cli::addRender(app);
  pilepick::cli::addPile(app);
  pilepick::cli::addDataset(app);
  pilepick::cli::addTrain(app);
  pilepick::cli::addTrainBlocking(app);
  pilepick::cli::addTrainPicks(app);
  pilepick::cli::addSegment(app);
  pilepick::cli::addEval(app);
  pilepick::cli::addPerceive(app);
  pilepick::cli::addEvalOcclusion(app);
  pilepick::cli::addDecide(app);
  pilepick::cli::addEvalDecisions(app);
  pilepick::cli::addPlan(app);
  pilepick::cli::addView(app);
  pilepick::cli::addEpisode(app);
  pilepick::cli::addBench(app);
  pilepick::cli::addPaste(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  } catch (const pilepick::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    // A folder that cannot be made or read (a full disk, a read-only mount): the user's to fix.
    std::cerr << (e.path1().empty() ? std::string("pilepick") : e.path1().string()) << ": " << e.code().message() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
