#pragma once
/// Where a ball's blob centroid lies: the image of a sphere is an ellipse whose centre is displaced
/// outward from the projection of the sphere's centre (perspective). Used to correct ball centroids.
///
/// The rays x = (u, v, 1) tangent to a sphere (centre C, radius R, camera frame) satisfy
/// x^T Q x = 0 with Q = C C^T - (|C|^2 - R^2) I; the ellipse centre solves Q[0:2,0:2] c = -Q[0:2,2].
///
/// A blob's centroid is the ellipse centre only when the whole ball is seen: where something in front hides
/// part of it (the hand holding the ball) the centroid moves away from the hidden part. fit_sphere_outline
/// instead slides the predicted outline over the blob's edge points, ignoring the points that lie inside
/// it (the edge of the occluder, holes), so the hidden part does not move the estimate.

#include <Eigen/Core>
#include <cmath>
#include <optional>
#include <vector>

#include "nico/vision/camera_model.hpp"

namespace nico::vision {

/// Centre of the sphere's image ellipse in corrected (ideal) pixels; nullopt unless the sphere lies
/// wholly in front of the camera (C_z > R).
std::optional<Eigen::Vector2d> sphere_image_centre(const CameraModel& camera, const Eigen::Vector3d& centre_cam_mm,
                                                   double radius_mm);

/// Area of the sphere's image ellipse in corrected (ideal) pixels^2; nullopt as above.
std::optional<double> sphere_image_area(const CameraModel& camera, const Eigen::Vector3d& centre_cam_mm,
                                        double radius_mm);

/// Settings of fit_sphere_outline.
struct OutlineFitOptions {
  /// Edge points more than this far inside the shifted outline are taken as the edge of something in
  /// front of the ball (or of a hole) and left out [px].
  double occluded_px = 1.0;
  /// Edge points more than this far outside it are left out too (something of the ball's colour touching it).
  double outside_px = 3.0;
  /// The fit fails with fewer inliers than this, or than min_inlier_fraction of the points.
  int min_inliers = 16;
  double min_inlier_fraction = 0.5;
  /// The fit fails when the shift exceeds this fraction of the outline's mean radius.
  double max_shift_fraction = 0.3;
  int iterations = 12;
};

/// Result of fit_sphere_outline.
struct OutlineFit {
  bool ok = false;
  /// Image translation of the predicted outline that best fits the edge points [corrected px]: the sphere's
  /// image centre (and the image of its centre) lies shift_px from the prediction.
  Eigen::Vector2d shift_px = Eigen::Vector2d::Zero();
  int inliers = 0;
  /// RMS distance of the inliers to the shifted outline [px].
  double rms_px = std::nan("");
};

/// Fits the image outline of the sphere (centre C in the camera frame, radius R), shifted by a translation
/// t, to edge points in corrected (ideal) pixels: Gauss-Newton on the first-order (Sampson) distances of the
/// points to the outline, re-selecting the inliers (OutlineFitOptions) each iteration, from t = 0.
OutlineFit fit_sphere_outline(const CameraModel& camera, const Eigen::Vector3d& centre_cam_mm, double radius_mm,
                              const std::vector<Eigen::Vector2f>& edge_px, const OutlineFitOptions& options = {});

}  // namespace nico::vision
