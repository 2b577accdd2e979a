#include "app_paths.hpp"

#include <cstdlib>

namespace nico::apps {

std::string models_dir() {
  const char* env = std::getenv("NICO_MODELS_DIR");
  return env && *env ? env : NICO_MODELS_DIR;
}

std::string default_robot_path() { return models_dir() + "/nico/robot.toml"; }

std::string scene_path(const std::string& name_or_path, const body::RobotDescription& robot) {
  const bool is_path = name_or_path.find('/') != std::string::npos ||
                       (name_or_path.size() > 4 && name_or_path.substr(name_or_path.size() - 4) == ".xml");
  return is_path ? name_or_path : robot.scene(name_or_path);
}

}  // namespace nico::apps
