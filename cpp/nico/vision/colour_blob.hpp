#pragma once
/// Colour-blob detection: per object, the largest 8-connected region of in-range pixels, its centroid
/// (binary moments) and area, or a clear "not visible" status (absent, too small, cut by the border).
///
/// Search: a coarse pass on every step-th pixel (auto: step = max(1, W / 160), so 1 at 80x60 and
/// 160x120, 2 at 320x240, 4 at 640x480) finds candidate regions; the full-resolution pass then runs in
/// a region of interest around the largest candidate, growing it until the blob no longer touches an
/// interior ROI side. The result is the same as a full-frame search for any blob that contains a
/// coarse sample — guaranteed for blobs at least step*sqrt(2) px across; smaller ones may be
/// reported kAbsent instead of kTooSmall.
///
/// Optionally (BlobParams::keep_edge) a blob also carries its edge: one point per side shared by a blob
/// pixel and a 4-neighbour outside the blob (its crack edge), moved along that row or column to where the
/// ball's coverage of the pixels across the edge puts it. Coverage: each pixel's colour as a mix of the mean
/// colour of the blob's interior and of its surroundings nearby (local alpha matting), so the edge does not
/// move with the colour behind the ball or with the shading of its rim, as the thresholded blob's does.
/// Fitting a known outline to these points (sphere_projection.hpp) is also robust to parts of the blob
/// being hidden, which bias the centroid.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "nico/vision/colour.hpp"

namespace nico::vision {

class UndistortLut;

/// Why a blob is or is not usable.
enum class BlobStatus { kVisible, kAbsent, kTooSmall, kCut };
/// "visible", "absent", "too small", "cut by the image border".
const char* to_string(BlobStatus status);

/// One object's blob in one image.
struct Blob {
  BlobStatus status = BlobStatus::kAbsent;
  /// Centroid in (corrected) image pixels; NaN when absent. Also filled when too small or cut.
  Eigen::Vector2d centroid_px{std::nan(""), std::nan("")};
  int area_px = 0;
  /// Bounding box of the blob in image pixels.
  cv::Rect bbox;
  /// Sub-pixel edge points of the blob (outline and holes; above), with BlobParams::keep_edge; otherwise empty.
  std::vector<Eigen::Vector2f> edge_px;
  bool visible() const { return status == BlobStatus::kVisible; }
};

/// Detection parameters.
struct BlobParams {
  /// Blobs with fewer pixels are kTooSmall.
  int min_area_px = 4;
  /// Coarse-search step; 0 = auto (max(1, W / 160)), 1 = full-resolution search.
  int coarse_step = 0;
  /// Report blobs touching the frame border (or invalid corrected pixels) as kCut.
  bool reject_cut = true;
  ChannelOrder order = ChannelOrder::kRgb;
  /// Fill Blob::edge_px (a pass over the blob's bounding box and a margin, and their corrected colours).
  bool keep_edge = false;
};

/// Appends the sub-pixel edge points (above) of the blob mask (CV_8UC1, non-zero = blob) to out, shifted by
/// `offset` (the mask's origin in image pixels). colour: the CV_8UC3 image under the mask; empty = the plain
/// crack edge (side midpoints). The mask should keep a margin of kEdgeMarginPx pixels around the blob.
void append_blob_edge(const cv::Mat& mask, const cv::Mat& colour, const Eigen::Vector2f& offset,
                      std::vector<Eigen::Vector2f>& out);
/// Margin around a blob's bounding box that append_blob_edge looks into [px].
inline constexpr int kEdgeMarginPx = 7;

/// Finds the blobs of a fixed list of object colours.
class BlobDetector {
 public:
  explicit BlobDetector(std::vector<ObjectColour> objects, BlobParams params = {});

  const std::vector<ObjectColour>& objects() const { return objects_; }
  const BlobParams& params() const { return params_; }
  /// Index of an object by name; throws VisionError listing the names.
  std::size_t index_of(const std::string& object) const;
  /// Coarse step used for an image width.
  int step_for(int width) const;

  /// Blobs (objects() order) in an already corrected or distortion-free CV_8UC3 frame.
  /// edge_mask (optional, CV_8UC1 of the frame size): blobs touching a non-zero pixel are cut.
  std::vector<Blob> detect(const cv::Mat& image, const cv::Mat& edge_mask = cv::Mat()) const;
  /// Blobs in a raw frame seen through a lookup table: only the coarse grid and the regions of interest
  /// are corrected (the coarse grid always with integer-part sources), so for kIntegerPart the result
  /// equals detect(lut.apply(raw), lut.edge_mask()) without correcting the whole frame.
  std::vector<Blob> detect(const cv::Mat& raw, const UndistortLut& lut) const;
  /// As above for a subset of objects (indices into objects()); the result has one Blob per index.
  std::vector<Blob> detect(const cv::Mat& raw, const UndistortLut& lut, const std::vector<std::size_t>& which) const;
  std::vector<Blob> detect(const cv::Mat& image, const cv::Mat& edge_mask, const std::vector<std::size_t>& which) const;

 private:
  std::vector<ObjectColour> objects_;
  BlobParams params_;
};

}  // namespace nico::vision
