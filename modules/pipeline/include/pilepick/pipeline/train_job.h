#pragma once
/// \file
/// \brief `pilepick train`: a COCO-amodal dataset into training samples, then training.
#include <string>

namespace pilepick {

/// \brief Trains the model a config describes; writes the weights and a log beside them.
/// Returns the last epoch's mean loss. Throws InputError on bad config or data.
double trainFromConfig(const std::string& config_path, bool resume, int threads);

}  // namespace pilepick
