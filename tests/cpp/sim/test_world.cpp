#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <fstream>

#include "nico/sim/world.hpp"

using nico::sim::World;

namespace {
const std::string kScene = std::string(NICO_SOURCE_DIR) + "/models/nico/scene_reach.xml";
}

TEST(World, LoadsTheReachSceneWithTwentyOneJoints) {
  World world(kScene);
  EXPECT_EQ(world.joints().size(), 21u);
  EXPECT_EQ(world.actuator_names().size(), 21u);
  EXPECT_NO_THROW(world.joint_index("right_elbow_pitch"));
}

TEST(World, HomeKeyframeStepsWithoutWarnings) {
  World world(kScene);
  world.reset_to_keyframe("home");
  world.step(1.0);
  EXPECT_NEAR(world.time(), 1.0, world.timestep());
  EXPECT_EQ(world.warning_count(), 0);
}

TEST(World, MissingFileIsAClearError) {
  try {
    World world("/nonexistent/robot.xml");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/robot.xml"), std::string::npos);
  }
}

TEST(World, CorruptFileIsAClearError) {
  const std::string path = ::testing::TempDir() + "corrupt.xml";
  std::ofstream(path) << "<mujoco><worldbody><body><geom type='sphere'";
  EXPECT_THROW(World{path}, std::runtime_error);
}

TEST(World, RejectsBadInput) {
  World world(kScene);
  EXPECT_THROW(world.site_position("no_such_site"), std::out_of_range);
  EXPECT_THROW(world.set_joint_positions(Eigen::VectorXd::Zero(3)), std::invalid_argument);
  Eigen::VectorXd q = world.joint_positions();
  q[0] = std::nan("");
  EXPECT_THROW(world.set_joint_positions(q), std::invalid_argument);
}

TEST(World, AGeomsPoseFollowsItsJointsOnly) {
  World world(kScene);
  world.reset_to_keyframe("babble");
  const Eigen::Isometry3d forearm = world.geom_pose("right_forearm"), upper = world.geom_pose("right_upper_arm");
  Eigen::VectorXd q = world.joint_positions();
  q[world.joint_index("right_elbow_pitch")] += 0.5;
  world.set_joint_positions(q);
  world.forward_kinematics();
  // the elbow turns the forearm's axis (its z) by the joint's angle and leaves the upper arm where it was
  const double turned = std::acos(forearm.linear().col(2).dot(world.geom_pose("right_forearm").linear().col(2)));
  EXPECT_NEAR(turned, 0.5, 1e-9);
  EXPECT_TRUE(world.geom_pose("right_upper_arm").isApprox(upper, 1e-12));
  EXPECT_THROW(world.geom_pose("no_such_geom"), std::out_of_range);
}

TEST(World, APaintedGeomDropsItsMaterialForTheColour) {
  World world(kScene);
  world.set_geom_colour("right_forearm", Eigen::Vector4d(1.0, 0.45, 0.75, 1.0));
  const mjModel* m = world.mj_model();
  const int id = mj_name2id(m, mjOBJ_GEOM, "right_forearm");
  EXPECT_EQ(m->geom_matid[id], -1);
  EXPECT_FLOAT_EQ(m->geom_rgba[4 * id + 1], 0.45f);
  EXPECT_THROW(world.set_geom_colour("no_such_geom", Eigen::Vector4d::Ones()), std::out_of_range);
}
