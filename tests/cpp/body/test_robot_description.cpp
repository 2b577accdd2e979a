#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <functional>

#include "nico/body/robot_description.hpp"
#include "nico/sim/head_frames.hpp"
#include "nico/sim/simulator.hpp"
#include "nico/sim/world.hpp"

using namespace nico;
using body::DescriptionError;
using body::RobotDescription;

namespace {

const std::string kNico = std::string(NICO_SOURCE_DIR) + "/models/nico";

/// A copy of Nico's model folder whose robot.toml has `from` replaced by `to`.
class EditedNico {
 public:
  EditedNico(const std::string& from, const std::string& to)
      : folder_(std::filesystem::temp_directory_path() /
                ("nico-robot-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
                 std::to_string(counter_++))) {
    std::filesystem::create_directories(folder_);
    for (const auto& entry : std::filesystem::directory_iterator(kNico))
      std::filesystem::copy(entry.path(), folder_ / entry.path().filename());
    std::ifstream in(folder_ / "robot.toml");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto at = text.find(from);
    if (at == std::string::npos) throw std::logic_error("'" + from + "' is not in robot.toml");
    text.replace(at, from.size(), to);
    std::ofstream(folder_ / "robot.toml") << text;
  }
  ~EditedNico() { std::filesystem::remove_all(folder_); }
  std::string path(const std::string& file) const { return (folder_ / file).string(); }

 private:
  static inline int counter_ = 0;
  std::filesystem::path folder_;
};

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const DescriptionError& e) {
    return e.what();
  }
  return "";
}

TEST(RobotDescription, NicosNamesItsRolesAndMotors) {
  const auto nico = RobotDescription::load(kNico + "/robot.toml");
  EXPECT_EQ(nico.name, "Nico");
  EXPECT_EQ(nico.arm_joints.size(), 6u);
  EXPECT_EQ(nico.neck_joints.size(), 4u);
  EXPECT_EQ(nico.upper_arm_geom, "right_upper_arm");
  EXPECT_EQ(nico.lower_arm_geom, "right_forearm");
  EXPECT_EQ(nico.scene("reach"), kNico + "/scene_reach.xml");
  EXPECT_NE(error_of([&] { nico.scene("kitchen"); }).find("reach"), std::string::npos);  // lists the roles
  EXPECT_DOUBLE_EQ(nico.motor("left_eye_pan").gear_ratio, 76.0);
  EXPECT_DOUBLE_EQ(nico.motor("neck_pan").gear_ratio, 141.0);  // the default group
  EXPECT_EQ(nico.motor("neck_pan").counts_per_rev, 64);
  EXPECT_NEAR(nico.motor("shoulder_shrug").travel_per_rev, 2 * M_PI * 0.025, 1e-12);
  EXPECT_EQ(RobotDescription::beside(kNico + "/scene_reach.xml").path, nico.path);
}

TEST(RobotDescription, BadFilesGiveErrorsNamingTheFileAndKey) {
  EXPECT_NE(error_of([] { RobotDescription::load("/nonexistent/robot.toml"); }).find("no such file"),
            std::string::npos);
  EXPECT_NE(error_of([] { RobotDescription::beside("/nonexistent/scene.xml"); }).find("no robot.toml"),
            std::string::npos);
  {
    EditedNico bad("name = \"Nico\"", "name = ");
    EXPECT_NE(error_of([&] { RobotDescription::load(bad.path("robot.toml")); }).find("not TOML"), std::string::npos);
  }
  {
    EditedNico bad("hand_site = \"right_hand_ball\"", "");
    EXPECT_NE(error_of([&] { RobotDescription::load(bad.path("robot.toml")); }).find("'arm.hand_site' is missing"),
              std::string::npos);
  }
  {
    EditedNico bad("model = \"nico.xml\"", "model = \"nico2.xml\"");
    EXPECT_NE(error_of([&] { RobotDescription::load(bad.path("robot.toml")); }).find("does not exist"),
              std::string::npos);
  }
  {
    EditedNico bad("gear_ratio = 76.0", "gear_ratio = -76.0");
    EXPECT_NE(error_of([&] { RobotDescription::load(bad.path("robot.toml")); }).find("motors.eyes"), std::string::npos);
  }
  {
    EditedNico bad("[-1.0, 0.0, 0.0],", "[-1.0, 0.0],");
    EXPECT_NE(error_of([&] { RobotDescription::load(bad.path("robot.toml")); }).find("head.eye_in_gyro"),
              std::string::npos);
  }
}

TEST(RobotDescription, TheSimulatorRefusesADescriptionItsModelContradicts) {
  EditedNico bad("\"right_wrist_twist\",\n]", "\"right_wrist_turn\",\n]");
  const std::string what = error_of([&] { sim::Simulator s(bad.path("scene_reach.xml")); });
  EXPECT_NE(what.find("joint 'right_wrist_turn'"), std::string::npos) << what;
  EditedNico camera("left = \"left_eye_peripheral\"", "left = \"left_eye\"");
  EXPECT_NE(error_of([&] { sim::Simulator s(camera.path("scene_reach.xml")); }).find("camera 'left_eye'"),
            std::string::npos);
}

TEST(RobotDescription, TheEyeInTheGyroIsTheModelsAtTheBabblePosture) {
  const auto nico = RobotDescription::load(kNico + "/robot.toml");
  sim::World world(nico.scene("reach"));
  world.reset_to_keyframe(nico.babble_keyframe);
  world.forward_kinematics();
  const int site = mj_name2id(world.mj_model(), mjOBJ_SITE, "head_imu");
  ASSERT_GE(site, 0);
  const Eigen::Matrix3d world_from_imu =
      Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(world.mj_data()->site_xmat + 9 * site);
  const Eigen::Matrix3d expected = world_from_imu.transpose() * world.camera_pose(nico.left_camera).rotation();
  EXPECT_TRUE(sim::eye_in_imu(world, nico).isApprox(expected, 1e-12));
  Eigen::Matrix3d described;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) described(i, j) = nico.eye_in_gyro[i][j];
  EXPECT_TRUE(described.isApprox(expected, 1e-9)) << described << "\n\n" << expected;
}

}  // namespace
