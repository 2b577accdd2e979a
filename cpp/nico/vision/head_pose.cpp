/// Head pose by SQPnP (global) refined by Levenberg-Marquardt on the corrected feature pixels.

#include "nico/vision/head_pose.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <opencv2/calib3d.hpp>

#include "nico/vision/error.hpp"

namespace nico::vision {
namespace {

HeadPoseConfig validated(HeadPoseConfig c) {
  if (c.features.size() < 4)
    throw VisionError("head pose: need at least four facial features, got " + std::to_string(c.features.size()));
  if (!(c.facing.allFinite() && c.facing.norm() > 1e-9)) throw VisionError("head pose: facing axis must be non-zero");
  c.facing.normalize();
  const Eigen::Matrix3d r = c.camera_to_eye.topLeftCorner<3, 3>();
  const bool rigid = c.camera_to_eye.allFinite() && (r.transpose() * r - Eigen::Matrix3d::Identity()).norm() < 1e-6 &&
                     r.determinant() > 0 && c.camera_to_eye.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1));
  if (!rigid) throw VisionError("head pose: camera_to_eye must be a rigid transform (rotation and translation)");
  if (!(c.max_rms_px > 0)) throw VisionError("head pose: max_rms_px must be positive");
  return c;
}

HeadPose not_found(std::string reason) {
  HeadPose pose;
  pose.reason = std::move(reason);
  return pose;
}

}  // namespace

HeadPoseEstimator::HeadPoseEstimator(CameraModel camera, HeadPoseConfig config)
    : camera_(std::move(camera)), config_(validated(std::move(config))), detector_(config_.features, config_.blobs) {
  if (camera_.width() <= 0) throw VisionError("head pose: the camera model is a placeholder");
}

HeadPose HeadPoseEstimator::estimate(const cv::Mat& image) const {
  if (!image.empty() && (image.cols != camera_.width() || image.rows != camera_.height()))
    throw VisionError("head pose: image is " + std::to_string(image.cols) + "x" + std::to_string(image.rows) +
                      ", the camera " + std::to_string(camera_.width()) + "x" + std::to_string(camera_.height()));
  std::vector<Blob> blobs = detector_.detect(image);
  std::string missing;
  std::vector<Eigen::Vector2d> ideal;
  for (std::size_t i = 0; i < blobs.size(); ++i) {
    const std::string& name = config_.features[i].name;
    const auto px = blobs[i].visible() ? camera_.undistort_pixel(blobs[i].centroid_px) : std::nullopt;
    if (!blobs[i].visible())
      missing += (missing.empty() ? "" : ", ") + name + " " + to_string(blobs[i].status);
    else if (!px)
      missing += (missing.empty() ? "" : ", ") + name + " beyond the lens's range";
    else
      ideal.push_back(*px);
  }
  HeadPose pose = missing.empty() ? solve(ideal) : not_found("facial features not found: " + missing);
  pose.features = std::move(blobs);
  return pose;
}

HeadPose HeadPoseEstimator::solve(const std::vector<Eigen::Vector2d>& ideal_px) const {
  const auto& features = config_.features;
  if (ideal_px.size() != features.size())
    throw VisionError("head pose: " + std::to_string(ideal_px.size()) + " pixels for " +
                      std::to_string(features.size()) + " features");
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> image;
  for (std::size_t i = 0; i < features.size(); ++i) {
    if (!ideal_px[i].allFinite()) throw VisionError("head pose: pixel of '" + features[i].name + "' is not finite");
    const Eigen::Vector3d& p = features[i].position_mm;
    object.emplace_back(p.x(), p.y(), p.z());
    image.emplace_back(ideal_px[i].x(), ideal_px[i].y());
  }
  const cv::Mat K(camera_.camera_matrix());
  cv::Mat rvec, tvec;
  if (!cv::solvePnP(object, image, K, cv::noArray(), rvec, tvec, false, cv::SOLVEPNP_SQPNP))
    return not_found("no head pose fits the features");
  cv::solvePnPRefineLM(object, image, K, cv::noArray(), rvec, tvec);

  std::vector<cv::Point2d> reprojected;
  cv::projectPoints(object, rvec, tvec, K, cv::noArray(), reprojected);
  double sq = 0;
  for (std::size_t i = 0; i < image.size(); ++i) {
    const cv::Point2d d = reprojected[i] - image[i];
    sq += d.dot(d);
  }
  cv::Mat r_cv;
  cv::Rodrigues(rvec, r_cv);
  Eigen::Matrix3d r_cam;  // head frame -> camera frame
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r_cam(i, j) = r_cv.at<double>(i, j);
  const Eigen::Vector3d t_cam(tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2));

  HeadPose pose;
  pose.rms_px = std::sqrt(sq / static_cast<double>(image.size()));
  if (t_cam.z() <= 0) {
    pose.reason = "the fitted head is behind the camera";
  } else if ((r_cam * config_.facing).dot(-t_cam) <= 0) {
    pose.reason = "the fitted face looks away from the camera";  // a mirror solution of a bad fit
  } else if (pose.rms_px > config_.max_rms_px) {
    char rms[96];
    std::snprintf(rms, sizeof rms, "the features do not fit the face (RMS reprojection error %.2f px > %.2f px)",
                  pose.rms_px, config_.max_rms_px);
    pose.reason = rms;
  } else {
    const Eigen::Matrix3d r_eye = config_.camera_to_eye.topLeftCorner<3, 3>();
    pose.found = true;
    pose.rotation = r_eye * r_cam;
    pose.direction = (pose.rotation * config_.facing).normalized();
    pose.position_mm = r_eye * t_cam + config_.camera_to_eye.topRightCorner<3, 1>();
  }
  return pose;
}

}  // namespace nico::vision
