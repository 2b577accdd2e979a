#pragma once
/// Whether a robot's description matches its model: every joint, site, geom, camera, sensor and
/// keyframe it names exists in the loaded MJCF.

#include "nico/body/robot_description.hpp"

namespace nico::sim {

class World;

/// Throws body::DescriptionError listing every name of `robot` that `world` lacks.
void check_description(const World& world, const body::RobotDescription& robot);

}  // namespace nico::sim
