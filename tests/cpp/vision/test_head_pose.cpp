/// Head pose: exact recovery from projected feature points, detection in a drawn image, bad input.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "nico/vision/error.hpp"
#include "nico/vision/head_pose.hpp"

using namespace nico::vision;

namespace {

constexpr double kPi = 3.14159265358979323846;

/// The caregiver's features in its head frame (x forward, y to its left, z up) [mm], as in the scene.
HeadPoseConfig face() {
  const HsvRange blue = HsvRange::around_rgb(0.08, 0.2, 0.95, 2, 180);
  const HsvRange orange = HsvRange::around_rgb(1.0, 0.62, 0.0, 2, 180);
  const HsvRange red = HsvRange::around_rgb(1.0, 0.0, 0.067, 2, 180);
  HeadPoseConfig c;
  c.features = {{"right_eye", {95.5, -32, 20}, blue},
                {"left_eye", {95.5, 32, 20}, blue},
                {"nose_tip", {114.2, 0, -12}, orange},
                {"mouth", {92.2, 0, -52}, red}};
  return c;
}

/// Head frame -> camera frame of a head 1100 mm ahead turned by yaw (about up) and pitch (down positive);
/// at yaw = pitch = 0 it faces the camera (head x = camera -z, head y = camera x, head z = camera -y).
Eigen::Isometry3d head_in_camera(double yaw_deg, double pitch_deg) {
  Eigen::Matrix3d facing_camera;
  facing_camera << 0, 1, 0, 0, 0, -1, -1, 0, 0;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = facing_camera * Eigen::AngleAxisd(yaw_deg * kPi / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
               Eigen::AngleAxisd(pitch_deg * kPi / 180, Eigen::Vector3d::UnitY()).toRotationMatrix();
  t.translation() = Eigen::Vector3d(22.5, 14, 1100);
  return t;
}

double angle_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180 / kPi;
}

const CameraModel kFoveal = CameraModel::from_fovy(640, 480, 18.0, -0.10, 0.02);

}  // namespace

TEST(HeadPose, RecoversAKnownRotationFromProjectedPoints) {
  const HeadPoseEstimator est(kFoveal, face());
  for (const auto& [yaw, pitch] : std::vector<std::pair<double, double>>{{0, 0}, {30, 20}, {-35, 38}, {10, -15}}) {
    const Eigen::Isometry3d pose = head_in_camera(yaw, pitch);
    std::vector<Eigen::Vector2d> px;
    for (const auto& f : est.config().features) px.push_back(*kFoveal.project_ideal(pose * f.position_mm));
    const HeadPose hp = est.solve(px);
    ASSERT_TRUE(hp.found) << hp.reason;
    EXPECT_LT((hp.rotation - pose.linear()).norm(), 1e-6) << yaw << " " << pitch;
    EXPECT_LT((hp.position_mm - pose.translation()).norm(), 1e-3);
    EXPECT_LT(angle_deg(hp.direction, pose.linear() * Eigen::Vector3d::UnitX()), 1e-5);
    EXPECT_LT(hp.rms_px, 1e-6);
  }
}

TEST(HeadPose, ReferencePoseIsMinusZInTheEyeFrame) {
  HeadPoseConfig c = face();
  c.camera_to_eye.topRightCorner<3, 1>() = Eigen::Vector3d(0, -6, -2);  // the foveal camera's offset
  const HeadPoseEstimator est(kFoveal, c);
  const Eigen::Isometry3d pose = head_in_camera(0, 0);
  std::vector<Eigen::Vector2d> px;
  for (const auto& f : c.features) px.push_back(*kFoveal.project_ideal(pose * f.position_mm));
  const HeadPose hp = est.solve(px);
  ASSERT_TRUE(hp.found);
  EXPECT_LT((hp.direction - Eigen::Vector3d(0, 0, -1)).norm(), 1e-9);
  EXPECT_LT((hp.position_mm - Eigen::Vector3d(22.5, 8, 1098)).norm(), 1e-3);
}

TEST(HeadPose, RejectsFeaturesThatDoNotFormTheFace) {
  const HeadPoseEstimator est(kFoveal, face());
  const Eigen::Isometry3d pose = head_in_camera(0, 0);
  std::vector<Eigen::Vector2d> px;
  for (const auto& f : est.config().features) px.push_back(*kFoveal.project_ideal(pose * f.position_mm));
  std::swap(px[2], px[3]);  // nose and mouth swapped
  const HeadPose hp = est.solve(px);
  EXPECT_FALSE(hp.found);
  EXPECT_FALSE(hp.reason.empty());
  EXPECT_TRUE(std::isnan(hp.direction.x()));
}

TEST(HeadPose, EstimatesFromDrawnFeaturesThroughTheLens) {
  const HeadPoseEstimator est(kFoveal, face());
  const std::vector<cv::Scalar> rgb = {{20, 51, 242}, {20, 51, 242}, {255, 158, 0}, {255, 0, 17}};
  for (const auto& [yaw, pitch] : std::vector<std::pair<double, double>>{{0, 0}, {25, 30}, {-30, 10}}) {
    const Eigen::Isometry3d pose = head_in_camera(yaw, pitch);
    cv::Mat img(480, 640, CV_8UC3, cv::Scalar(225, 190, 160));  // skin: unsaturated
    for (std::size_t i = 0; i < rgb.size(); ++i) {
      const Eigen::Vector2d c = *kFoveal.project(pose * est.config().features[i].position_mm);
      const int s = 1 << 8;  // sub-pixel centre, 8 fractional bits
      cv::circle(img, cv::Point(std::lround(c.x() * s), std::lround(c.y() * s)), 6 * s, rgb[i], cv::FILLED, cv::LINE_AA,
                 8);
    }
    const HeadPose hp = est.estimate(img);
    ASSERT_TRUE(hp.found) << hp.reason;
    EXPECT_LT(angle_deg(hp.direction, pose.linear() * Eigen::Vector3d::UnitX()), 1.0) << yaw << " " << pitch;
    ASSERT_EQ(hp.features.size(), 4u);
    EXPECT_LT(hp.features[0].centroid_px.x(), hp.features[1].centroid_px.x());  // right eye on the image left
  }
}

TEST(HeadPose, MissingFeatureIsNotFoundWithItsName) {
  const HeadPoseEstimator est(kFoveal, face());
  const cv::Mat skin(480, 640, CV_8UC3, cv::Scalar(225, 190, 160));
  const HeadPose hp = est.estimate(skin);
  EXPECT_FALSE(hp.found);
  EXPECT_NE(hp.reason.find("right_eye absent"), std::string::npos) << hp.reason;
  EXPECT_NE(hp.reason.find("nose_tip absent"), std::string::npos) << hp.reason;
}

TEST(HeadPose, BadInputThrows) {
  const HeadPoseEstimator est(kFoveal, face());
  EXPECT_THROW(est.estimate(cv::Mat()), VisionError);
  EXPECT_THROW(est.estimate(cv::Mat(480, 640, CV_8UC1, cv::Scalar(0))), VisionError);
  EXPECT_THROW(est.estimate(cv::Mat(480, 640, CV_8UC4, cv::Scalar(0))), VisionError);
  EXPECT_THROW(est.estimate(cv::Mat(240, 320, CV_8UC3, cv::Scalar(0))), VisionError);
  EXPECT_THROW(est.solve({Eigen::Vector2d(1, 2)}), VisionError);
  HeadPoseConfig three = face();
  three.features.pop_back();
  EXPECT_THROW(HeadPoseEstimator(kFoveal, three), VisionError);
  HeadPoseConfig skewed = face();
  skewed.camera_to_eye(0, 1) = 0.5;
  EXPECT_THROW(HeadPoseEstimator(kFoveal, skewed), VisionError);
  HeadPoseConfig duplicate = face();
  duplicate.features[3].name = "nose_tip";
  EXPECT_THROW(HeadPoseEstimator(kFoveal, duplicate), VisionError);
}
