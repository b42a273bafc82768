#pragma once
/// \file
/// \brief Where pilepick's own files are read from: the catalog, the gripper, the eval
/// configs' models and judges. One place, so that every command honours the override.
#include <string>

namespace pilepick {

/// \brief The environment's PILEPICK_DATA_DIR when set and not empty, else the source tree
/// pilepick was built from.
std::string dataFolder();

/// \brief `path` inside dataFolder() (configs/catalog.yaml, datasets/models/...); an
/// absolute path is returned as it is.
std::string dataFile(const std::string& path);

}  // namespace pilepick
