#pragma once
/// Where the standalone binaries find the models: $NICO_MODELS_DIR, else the source tree's models/.

#include <string>

#include "nico/body/robot_description.hpp"

namespace nico::apps {

/// The models folder.
std::string models_dir();
/// Nico's description, models/nico/robot.toml: the robot the binaries run by default.
std::string default_robot_path();
/// A scene by the robot's role for it ("reach" -> its scenes.reach) or by path (anything with '/' or ".xml").
std::string scene_path(const std::string& name_or_path, const body::RobotDescription& robot);

}  // namespace nico::apps
