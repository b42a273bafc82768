#pragma once
// The options of a boosted-trees fit, shared by the commands that train forests.
#include <string>

#include <CLI/CLI.hpp>

#include "pilepick/decision/blocking_model.h"
#include "pilepick/decision/boosted_trees.h"

namespace pilepick::cli {

/// Adds --trees (0: no trees), --depth, --rate, --min-leaf and --row-share, filling `boosting`.
void addBoostingOptions(CLI::App& cmd, BoostingFit& boosting, const std::string& rows);

/// After parsing: with --trees > 0, `fit` grows those trees, drawing their rows with its seed.
void useBoosting(BlockingFit& fit, BoostingFit boosting);

}  // namespace pilepick::cli
