#pragma once
/// One stereo pair in, eye-frame positions out: undistort (Eq. 4.1 lookup table) -> colour segmentation
/// -> blob centroid (balls: outline fitted to the blob's edge) -> triangulation, per object, or "not
/// visible" and why.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "nico/vision/colour_blob.hpp"
#include "nico/vision/stereo_rig.hpp"
#include "nico/vision/triangulation.hpp"
#include "nico/vision/undistort_lut.hpp"

namespace nico::vision {

/// Pipeline settings.
struct StereoPipelineConfig {
  Interpolation interpolation = Interpolation::kIntegerPart;
  /// Correct every pixel of both frames (cv::remap) before segmenting. false (default): correct only the
  /// coarse search grid and the regions of interest — the same blobs for kIntegerPart, much faster.
  bool correct_whole_frame = false;
  BlobParams blob;
  TriangulationMethod method = TriangulationMethod::kAuto;
  /// Half-width of the centroid uncertainty box [px] (0.5: integer-pixel quantisation).
  double half_px = 0.5;
  /// > 0: the objects are balls of this radius [mm]; each centroid is corrected for the perspective offset
  /// of the sphere's image ellipse (sphere_projection.hpp) and the point re-triangulated. 0: off.
  double sphere_radius_mm = 0.0;
  /// With sphere_radius_mm > 0: a ball whose blob covers less than this fraction of the area a whole ball
  /// at the triangulated position would is reported partly hidden (occluded), not visible. 0: off.
  double min_area_fraction = 0.0;
  /// With sphere_radius_mm > 0: locate each ball's image by fitting its predicted outline to the blob's edge
  /// (fit_sphere_outline), so a part hidden behind something in front (the hand) does not pull the estimate
  /// away as it does the centroid; the centroid remains the fallback where the fit fails.
  bool fit_outline = true;
};

/// One object's stereo observation.
struct StereoObservation {
  std::string object;
  bool visible = false;
  /// Why not visible, e.g. "left: absent; right: cut by the image border"; empty when visible.
  std::string reason;
  Blob left, right;
  StereoEstimate estimate;
};

/// Lookup tables, blob detector and rig for one resolution; process() is cheap and allocation-light.
/// Not thread-safe (it keeps per-frame buffers): use one pipeline per thread.
class StereoPipeline {
 public:
  /// rig must be at the resolution of the frames (StereoRig::scaled_to).
  explicit StereoPipeline(const StereoRig& rig, std::vector<ObjectColour> objects = default_object_colours(),
                          StereoPipelineConfig config = {});

  /// All objects, in objects() order. Frames: raw CV_8UC3 of the rig's size, config.blob.order channels.
  std::vector<StereoObservation> process(const cv::Mat& left_raw, const cv::Mat& right_raw);
  /// One object by name.
  StereoObservation locate(const cv::Mat& left_raw, const cv::Mat& right_raw, const std::string& object);
  /// A subset of objects (indices into objects()).
  std::vector<StereoObservation> process(const cv::Mat& left_raw, const cv::Mat& right_raw,
                                         const std::vector<std::size_t>& which);

  const StereoRig& rig() const { return rig_; }
  const StereoPipelineConfig& config() const { return config_; }
  const std::vector<ObjectColour>& objects() const { return detector_.objects(); }
  const UndistortLut& lut(bool right) const { return right ? right_lut_ : left_lut_; }
  const BlobDetector& detector() const { return detector_; }
  /// Last corrected frames (only with correct_whole_frame).
  const cv::Mat& corrected(bool right) const { return right ? right_corrected_ : left_corrected_; }

  /// Combines two blobs into an observation (triangulation, optional sphere correction).
  StereoObservation combine(const std::string& object, const Blob& left, const Blob& right) const;

 private:
  /// Why the ball at position_mm is partly hidden in either view ("" when neither blob is too small).
  std::string hidden_part(const Eigen::Vector3d& position_mm, const Blob& left, const Blob& right) const;
  /// Re-triangulates a ball from the outlines fitted to both blobs' edges (obs.estimate is the start).
  void fit_outlines(StereoObservation& obs, const Blob& left, const Blob& right) const;

  StereoRig rig_;
  StereoPipelineConfig config_;
  UndistortLut left_lut_, right_lut_;
  BlobDetector detector_;
  cv::Mat left_corrected_, right_corrected_;
};

/// The straightforward OpenCV pipeline, for baselines and cross-checks: per frame
/// initUndistortRectifyMap + remap of every pixel (what cv::undistort does each call), full-frame
/// cvtColor + range test, connectedComponentsWithStats, largest component; then combine().
std::vector<StereoObservation> reference_process(const StereoPipeline& pipeline, const cv::Mat& left_raw,
                                                 const cv::Mat& right_raw);

}  // namespace nico::vision
