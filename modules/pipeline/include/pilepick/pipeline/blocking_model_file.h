#pragma once
/// \file
/// \brief A learned blocking judge on disk: JSON holding its feature names and the version of
/// their meaning (`feature_schema`), the input standardisation and the weights, so any tool
/// can read it.
#include <string>

#include "pilepick/decision/blocking_model.h"

namespace pilepick {

/// \brief Reads a model. Throws InputError ("file: field: problem") when the file is missing,
/// is not such a model, or was made for other features than blockingFeatureNames() and
/// pickFeatureNames() (a name this pilepick does not compute, or another feature schema than
/// kBlockingFeatureSchema / kPickFeatureSchema).
BlockingModel loadBlockingModel(const std::string& path);

/// \brief Writes a model (atomically).
void saveBlockingModel(const BlockingModel& model, const std::string& path);

}  // namespace pilepick
