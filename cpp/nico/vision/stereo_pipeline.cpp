/// The stereo pipeline and its straightforward OpenCV reference.

#include "nico/vision/stereo_pipeline.hpp"

#include <algorithm>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "nico/vision/error.hpp"
#include "nico/vision/sphere_projection.hpp"

namespace nico::vision {
namespace {

BlobParams checked(BlobParams p, const StereoPipelineConfig& c) {
  if (!(std::isfinite(c.half_px) && c.half_px >= 0.0)) throw VisionError("half_px must be finite and >= 0");
  if (!(std::isfinite(c.sphere_radius_mm) && c.sphere_radius_mm >= 0.0)) {
    throw VisionError("sphere_radius_mm must be finite and >= 0");
  }
  if (!(c.min_area_fraction >= 0.0 && c.min_area_fraction < 1.0))
    throw VisionError("min_area_fraction must be in [0, 1)");
  if (c.sphere_radius_mm > 0.0 && c.fit_outline) p.keep_edge = true;
  return p;
}

std::vector<std::size_t> all_indices(std::size_t n) {
  std::vector<std::size_t> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = i;
  return v;
}

}  // namespace

StereoPipeline::StereoPipeline(const StereoRig& rig, std::vector<ObjectColour> objects, StereoPipelineConfig config)
    : rig_(rig),
      config_(config),
      left_lut_(rig.left(), config.interpolation),
      right_lut_(rig.right(), config.interpolation),
      detector_(std::move(objects), checked(config.blob, config)) {}

std::string StereoPipeline::hidden_part(const Eigen::Vector3d& position_mm, const Blob& left, const Blob& right) const {
  std::string reason;
  const auto check = [&](const char* side, const CameraModel& camera, const Eigen::Vector3d& X, const Blob& blob) {
    const auto whole = sphere_image_area(camera, X, config_.sphere_radius_mm);
    if (!whole || blob.area_px >= config_.min_area_fraction * *whole) return;
    reason += (reason.empty() ? "" : "; ") + std::string(side) + ": partly hidden (" +
              std::to_string(static_cast<int>(100.0 * blob.area_px / *whole)) + "% of a whole ball's area)";
  };
  check("left", rig_.left(), position_mm, left);
  check("right", rig_.right(), rig_.to_right(position_mm), right);
  return reason;
}

void StereoPipeline::fit_outlines(StereoObservation& obs, const Blob& left, const Blob& right) const {
  const double R = config_.sphere_radius_mm;
  // Per view: the image of the ball's centre from the fitted outline, or from the centroid where the fit fails.
  const auto centre_px = [R](const CameraModel& camera, const Eigen::Vector3d& X, const Blob& blob,
                             const Eigen::Vector2d& from_centroid) -> Eigen::Vector2d {
    const auto projected = camera.project_ideal(X);
    if (!projected) return from_centroid;
    const OutlineFit fit = fit_sphere_outline(camera, X, R, blob.edge_px);
    return fit.ok ? Eigen::Vector2d(*projected + fit.shift_px) : from_centroid;
  };
  for (int it = 0; it < 3; ++it) {
    const Eigen::Vector3d X = obs.estimate.position_mm, Xr = rig_.to_right(X);
    const Eigen::Vector2d l = centre_px(rig_.left(), X, left, obs.estimate.left_corrected_px);
    const Eigen::Vector2d r = centre_px(rig_.right(), Xr, right, obs.estimate.right_corrected_px);
    const double moved =
        std::max((l - obs.estimate.left_corrected_px).norm(), (r - obs.estimate.right_corrected_px).norm());
    const StereoEstimate next =
        triangulate_pixels(rig_, l, r, PixelDomain::kCorrected, config_.method, config_.half_px);
    if (!next.valid) return;
    obs.estimate = next;
    if (moved < 1e-3) return;
  }
}

StereoObservation StereoPipeline::combine(const std::string& object, const Blob& left, const Blob& right) const {
  StereoObservation obs;
  obs.object = object;
  obs.left = left;
  obs.right = right;
  if (!left.visible() || !right.visible()) {
    if (!left.visible()) obs.reason = std::string("left: ") + to_string(left.status);
    if (!right.visible())
      obs.reason += (obs.reason.empty() ? "" : "; ") + std::string("right: ") + to_string(right.status);
    return obs;
  }
  Eigen::Vector2d l = left.centroid_px, r = right.centroid_px;
  obs.estimate = triangulate_pixels(rig_, l, r, PixelDomain::kCorrected, config_.method, config_.half_px);
  if (obs.estimate.valid && config_.sphere_radius_mm > 0.0) {
    // The blob centroid is the centre of the sphere's image ellipse, not the image of its centre.
    for (int it = 0; it < 3 && obs.estimate.valid; ++it) {
      const Eigen::Vector3d X = obs.estimate.position_mm;
      const auto el = sphere_image_centre(rig_.left(), X, config_.sphere_radius_mm);
      const auto er = sphere_image_centre(rig_.right(), rig_.to_right(X), config_.sphere_radius_mm);
      const auto pl = rig_.left().project_ideal(X);
      const auto pr = rig_.right().project_ideal(rig_.to_right(X));
      if (!el || !er || !pl || !pr) break;
      l = left.centroid_px - (*el - *pl);
      r = right.centroid_px - (*er - *pr);
      obs.estimate = triangulate_pixels(rig_, l, r, PixelDomain::kCorrected, config_.method, config_.half_px);
    }
    if (obs.estimate.valid && config_.fit_outline) fit_outlines(obs, left, right);
  }
  if (!obs.estimate.valid) {
    obs.reason = obs.estimate.reason;
    return obs;
  }
  if (config_.sphere_radius_mm > 0.0 && config_.min_area_fraction > 0.0) {
    obs.reason = hidden_part(obs.estimate.position_mm, left, right);
    if (!obs.reason.empty()) return obs;
  }
  obs.visible = true;
  return obs;
}

std::vector<StereoObservation> StereoPipeline::process(const cv::Mat& left_raw, const cv::Mat& right_raw,
                                                       const std::vector<std::size_t>& which) {
  require_frame(left_raw, rig_.left().width(), rig_.left().height(), "left frame");
  require_frame(right_raw, rig_.right().width(), rig_.right().height(), "right frame");
  std::vector<Blob> bl, br;
  if (config_.correct_whole_frame) {
    left_lut_.apply(left_raw, left_corrected_);
    right_lut_.apply(right_raw, right_corrected_);
    bl = detector_.detect(left_corrected_, left_lut_.edge_mask(), which);
    br = detector_.detect(right_corrected_, right_lut_.edge_mask(), which);
  } else {
    bl = detector_.detect(left_raw, left_lut_, which);
    br = detector_.detect(right_raw, right_lut_, which);
  }
  std::vector<StereoObservation> out;
  out.reserve(which.size());
  for (std::size_t k = 0; k < which.size(); ++k) out.push_back(combine(objects()[which[k]].object, bl[k], br[k]));
  return out;
}

std::vector<StereoObservation> StereoPipeline::process(const cv::Mat& left_raw, const cv::Mat& right_raw) {
  return process(left_raw, right_raw, all_indices(objects().size()));
}

StereoObservation StereoPipeline::locate(const cv::Mat& left_raw, const cv::Mat& right_raw, const std::string& object) {
  return process(left_raw, right_raw, {detector_.index_of(object)}).front();
}

namespace {

/// Full-frame blobs the direct way.
std::vector<Blob> reference_blobs(const CameraModel& cam, const std::vector<ObjectColour>& objects,
                                  const StereoPipelineConfig& config, const cv::Mat& raw) {
  cv::Mat mx, my, corrected, hsv, mask, labels, stats, centroids;
  cv::initUndistortRectifyMap(cam.camera_matrix(), cam.distortion_coefficients(), cv::noArray(), cam.camera_matrix(),
                              raw.size(), CV_32FC1, mx, my);
  const bool nearest = config.interpolation == Interpolation::kIntegerPart;
  cv::remap(raw, corrected, mx, my, nearest ? cv::INTER_NEAREST : cv::INTER_LINEAR, cv::BORDER_CONSTANT);
  // Invalid = source outside the raw frame; the edge is the border plus invalid pixels and their neighbours.
  cv::Mat invalid = (mx < -0.5) | (mx >= raw.cols - 0.5) | (my < -0.5) | (my >= raw.rows - 0.5), edge;
  cv::dilate(invalid, edge, cv::Mat::ones(3, 3, CV_8U));
  edge.row(0).setTo(255), edge.row(edge.rows - 1).setTo(255), edge.col(0).setTo(255),
      edge.col(edge.cols - 1).setTo(255);
  cv::cvtColor(corrected, hsv, config.blob.order == ChannelOrder::kRgb ? cv::COLOR_RGB2HSV : cv::COLOR_BGR2HSV);
  std::vector<Blob> out;
  for (const auto& o : objects) {
    const HsvRange& r = o.range;
    if (r.h_lo <= r.h_hi) {
      cv::inRange(hsv, cv::Scalar(r.h_lo, r.s_lo, r.v_lo), cv::Scalar(r.h_hi, r.s_hi, r.v_hi), mask);
    } else {
      cv::Mat a, b;
      cv::inRange(hsv, cv::Scalar(r.h_lo, r.s_lo, r.v_lo), cv::Scalar(179, r.s_hi, r.v_hi), a);
      cv::inRange(hsv, cv::Scalar(0, r.s_lo, r.v_lo), cv::Scalar(r.h_hi, r.s_hi, r.v_hi), b);
      mask = a | b;
    }
    cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
    Blob blob;
    int best = 0;
    for (int i = 1; i < stats.rows; ++i) {
      if (stats.at<int>(i, cv::CC_STAT_AREA) > (best ? stats.at<int>(best, cv::CC_STAT_AREA) : 0)) best = i;
    }
    if (best > 0) {
      blob.area_px = stats.at<int>(best, cv::CC_STAT_AREA);
      blob.bbox =
          cv::Rect(stats.at<int>(best, 0), stats.at<int>(best, 1), stats.at<int>(best, 2), stats.at<int>(best, 3));
      blob.centroid_px = Eigen::Vector2d(centroids.at<double>(best, 0), centroids.at<double>(best, 1));
      if (config.sphere_radius_mm > 0.0 && config.fit_outline) {
        const int m = kEdgeMarginPx;
        const cv::Rect around =
            cv::Rect(blob.bbox.x - m, blob.bbox.y - m, blob.bbox.width + 2 * m, blob.bbox.height + 2 * m) &
            cv::Rect(0, 0, raw.cols, raw.rows);
        append_blob_edge(labels(around) == best, corrected(around), Eigen::Vector2f(around.x, around.y), blob.edge_px);
      }
      const bool cut = cv::countNonZero((labels == best) & edge) > 0;
      blob.status = cut && config.blob.reject_cut            ? BlobStatus::kCut
                    : blob.area_px < config.blob.min_area_px ? BlobStatus::kTooSmall
                                                             : BlobStatus::kVisible;
    }
    out.push_back(blob);
  }
  return out;
}

}  // namespace

std::vector<StereoObservation> reference_process(const StereoPipeline& p, const cv::Mat& left_raw,
                                                 const cv::Mat& right_raw) {
  const StereoRig& rig = p.rig();
  require_frame(left_raw, rig.left().width(), rig.left().height(), "left frame");
  require_frame(right_raw, rig.right().width(), rig.right().height(), "right frame");
  const auto bl = reference_blobs(rig.left(), p.objects(), p.config(), left_raw);
  const auto br = reference_blobs(rig.right(), p.objects(), p.config(), right_raw);
  std::vector<StereoObservation> out;
  for (std::size_t k = 0; k < bl.size(); ++k) out.push_back(p.combine(p.objects()[k].object, bl[k], br[k]));
  return out;
}

}  // namespace nico::vision
