#pragma once
// Each subcommand registers itself on the top-level app; its callback may throw
// InputError (exit 2) or anything else (exit 1).
#include <string>
#include <utility>

#include <CLI/CLI.hpp>

#include "pilepick/loop/episode.h"

namespace pilepick::cli {

/// The built-in catalog, configs/catalog.yaml of the data folder (dataFolder).
std::string defaultCatalog();

/// The model perception runs, kPerceptionModel of the data folder.
std::string defaultModel();

/// The learned blocking judge of a segmenter, datasets/models/blocking-SEGMENTER.json.
std::string defaultBlockingModel(const std::string& segmenter);

/// Episodes' files as the program ships them: the catalog, the model, the gripper, the
/// planner and the blocking judges of the data folder.
EpisodeSettings defaultEpisodeSettings();

/// `--shard K/N` as (K, N); throws InputError when it is not two whole numbers with a slash.
std::pair<int, int> shardArgument(const std::string& text);

void addRender(CLI::App& app);
void addPile(CLI::App& app);
void addDataset(CLI::App& app);
void addTrain(CLI::App& app);
void addTrainBlocking(CLI::App& app);
void addTrainPicks(CLI::App& app);
void addSegment(CLI::App& app);
void addEval(CLI::App& app);
void addPerceive(CLI::App& app);
void addEvalOcclusion(CLI::App& app);
void addDecide(CLI::App& app);
void addEvalDecisions(CLI::App& app);
void addPlan(CLI::App& app);
void addView(CLI::App& app);
void addEpisode(CLI::App& app);
void addBench(CLI::App& app);
void addPaste(CLI::App& app);

}  // namespace pilepick::cli
