#pragma once
/// The caregiver's head pose from one camera image (thesis §6.2, Fig. 6.5): facial features found by
/// colour, their centroids undistorted with the camera model, and the head's rotation by cv::solvePnP
/// against the features' known layout on the head.
///
/// The result is the head's facing direction, a unit vector in the eye frame of Fig. 6.5 (X right, Y
/// down, Z toward the caregiver). The head model's `facing` axis is defined so that the reference pose —
/// the caregiver looking straight at the robot — is [0, 0, -1]; directions are thus relative to it.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "nico/vision/camera_model.hpp"
#include "nico/vision/facial_features.hpp"

namespace nico::vision {

struct HeadPoseConfig {
  /// At least four features, not all on one line (their points in the head frame [mm]).
  std::vector<FacialFeature> features;
  /// The facing direction in the head frame (unit length after normalisation).
  Eigen::Vector3d facing = Eigen::Vector3d::UnitX();
  /// Rigid transform camera frame -> eye frame [mm] (identity: the camera is the eye frame).
  Eigen::Matrix4d camera_to_eye = Eigen::Matrix4d::Identity();
  /// A fit whose RMS reprojection error exceeds this is rejected (the features do not form the face).
  double max_rms_px = 1.5;
  BlobParams blobs;
};

/// One estimate; when `found` is false, `reason` says why and the pose fields are NaN.
struct HeadPose {
  bool found = false;
  std::string reason;
  /// Facing direction, unit, in the eye frame.
  Eigen::Vector3d direction = Eigen::Vector3d::Constant(std::nan(""));
  /// Rotation head frame -> eye frame.
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Constant(std::nan(""));
  /// The head frame's origin in the eye frame [mm].
  Eigen::Vector3d position_mm = Eigen::Vector3d::Constant(std::nan(""));
  /// RMS reprojection error of the features [corrected pixels].
  double rms_px = std::nan("");
  /// The features' blobs (config order), raw image pixels; empty when solved from given pixels.
  std::vector<Blob> features;
};

class HeadPoseEstimator {
 public:
  /// Throws VisionError for fewer than four features, a zero facing axis or a camera_to_eye that is not rigid.
  HeadPoseEstimator(CameraModel camera, HeadPoseConfig config);

  const CameraModel& camera() const { return camera_; }
  const HeadPoseConfig& config() const { return config_; }

  /// The head pose in an 8-bit 3-channel raw (distorted) frame of the camera's size; throws VisionError
  /// for an empty image, another type or another size.
  HeadPose estimate(const cv::Mat& image) const;
  /// The head pose from the features' corrected (ideal, undistorted) pixels, one per feature in config
  /// order; throws VisionError for another count or non-finite pixels.
  HeadPose solve(const std::vector<Eigen::Vector2d>& ideal_px) const;

 private:
  CameraModel camera_;
  HeadPoseConfig config_;
  FacialFeatureDetector detector_;
};

}  // namespace nico::vision
