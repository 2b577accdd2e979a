#pragma once
/// The caregiver's facial features found by colour: each feature is a small, distinctly coloured part of
/// the head model (an iris, a marker on the nose tip) whose image centroid is the projection of a known
/// point of the head.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "nico/vision/colour.hpp"
#include "nico/vision/colour_blob.hpp"

namespace nico::vision {

/// One facial feature: its point in the head's frame and its colour.
struct FacialFeature {
  std::string name;
  Eigen::Vector3d position_mm = Eigen::Vector3d::Zero();  ///< in the head's frame [mm]
  HsvRange colour;
};

/// Finds each feature as a colour blob. Features of one colour (the two irises) are that colour's largest
/// blobs, matched to the features in their listed order from left to right in the image (increasing u):
/// list them as they appear when the face looks at the camera.
class FacialFeatureDetector {
 public:
  /// Throws VisionError for no features, duplicate names, or a shared colour without a saturation floor
  /// (s_lo = 0: grey could not mask the blobs already found).
  explicit FacialFeatureDetector(std::vector<FacialFeature> features, BlobParams params = {});

  const std::vector<FacialFeature>& features() const { return features_; }

  /// One blob per feature (features() order), centroids in raw image pixels, in an 8-bit 3-channel frame.
  std::vector<Blob> detect(const cv::Mat& image) const;

 private:
  std::vector<FacialFeature> features_;
  std::vector<std::vector<std::size_t>> groups_;  // per distinct colour: its features, in listed order
  BlobDetector detector_;                         // one object per distinct colour (built from groups_)
};

}  // namespace nico::vision
