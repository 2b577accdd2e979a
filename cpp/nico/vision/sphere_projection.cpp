/// Image ellipse of a sphere under a pinhole camera.

#include "nico/vision/sphere_projection.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace nico::vision {
namespace {

/// Conic of the sphere's outline in normalised coordinates, or nullopt.
std::optional<Eigen::Matrix3d> outline_conic(const Eigen::Vector3d& C, double R) {
  if (!C.allFinite() || !(std::isfinite(R) && R > 0.0) || !(C.z() > R)) return std::nullopt;
  const double k = C.squaredNorm() - R * R;
  Eigen::Matrix3d Q = C * C.transpose();
  Q.diagonal().array() -= k;
  return Q;
}

}  // namespace

std::optional<Eigen::Vector2d> sphere_image_centre(const CameraModel& camera, const Eigen::Vector3d& C, double R) {
  const auto Q = outline_conic(C, R);
  if (!Q) return std::nullopt;
  const Eigen::Vector2d c = -Q->topLeftCorner<2, 2>().inverse() * Q->topRightCorner<2, 1>();
  return camera.normalised_to_pixel(c);
}

std::optional<double> sphere_image_area(const CameraModel& camera, const Eigen::Vector3d& C, double R) {
  const auto Q = outline_conic(C, R);
  if (!Q) return std::nullopt;
  // Area of the ellipse {x : x^T A x + 2 b^T x + f <= 0 } = pi * (-det(Q) / det(A)) / sqrt(det(A)) with sign care.
  const Eigen::Matrix2d A = -Q->topLeftCorner<2, 2>();  // positive definite inside
  const double detA = A.determinant();
  const double detQ = -Q->determinant();  // det of -Q
  const double area_norm = M_PI * std::abs(detQ) / std::pow(detA, 1.5);
  return area_norm * camera.fx() * camera.fy();
}

OutlineFit fit_sphere_outline(const CameraModel& camera, const Eigen::Vector3d& C, double R,
                              const std::vector<Eigen::Vector2f>& edge_px, const OutlineFitOptions& options) {
  OutlineFit fit;
  const auto Q = outline_conic(C, R);
  const auto area = sphere_image_area(camera, C, R);
  if (!Q || !area || edge_px.empty()) return fit;
  const double max_shift = options.max_shift_fraction * std::sqrt(*area / M_PI);
  const double fx = camera.fx(), fy = camera.fy(), cx = camera.cx(), cy = camera.cy();
  const int n = static_cast<int>(edge_px.size());
  const int needed = std::max(options.min_inliers, static_cast<int>(std::ceil(options.min_inlier_fraction * n)));
  Eigen::Vector2d t = Eigen::Vector2d::Zero();
  for (int it = 0; it < options.iterations; ++it) {
    // Residual r = g / |grad g| of g(p) = x^T Q x, x = K^-1 (p - t): the distance of p inside the outline.
    Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
    Eigen::Vector2d b = Eigen::Vector2d::Zero();
    double ss = 0.0;
    int inliers = 0;
    for (const auto& p : edge_px) {
      const Eigen::Vector3d x((p.x() - t.x() - cx) / fx, (p.y() - t.y() - cy) / fy, 1.0);
      const Eigen::Vector3d Qx = *Q * x;
      const Eigen::Vector2d grad(2.0 * Qx.x() / fx, 2.0 * Qx.y() / fy);
      const double norm = grad.norm();
      if (!(norm > 0.0)) continue;
      const double r = x.dot(Qx) / norm;
      if (r > options.occluded_px || r < -options.outside_px) continue;
      const Eigen::Vector2d nrm = grad / norm;  // inward normal: r(t + d) = r - nrm . d
      A += nrm * nrm.transpose();
      b += r * nrm;
      ss += r * r;
      ++inliers;
    }
    fit.inliers = inliers;
    fit.rms_px = inliers > 0 ? std::sqrt(ss / inliers) : std::nan("");
    if (inliers < 3 || !(A.determinant() > 1e-6 * inliers * inliers)) return OutlineFit{};
    const Eigen::Vector2d d = A.inverse() * b;
    t += d;
    if (!(t.norm() <= max_shift)) return OutlineFit{};
    // The inliers of the start (the centroid's outline, off by the occlusion) may be few: judge the last.
    if (d.norm() < 1e-4) break;
  }
  fit.ok = fit.inliers >= needed;
  fit.shift_px = fit.ok ? t : Eigen::Vector2d::Zero();
  return fit;
}

}  // namespace nico::vision
