/// Colour-blob detection with a coarse search and a full-resolution region of interest.

#include "nico/vision/colour_blob.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "nico/vision/error.hpp"
#include "nico/vision/undistort_lut.hpp"

namespace nico::vision {
namespace {

/// Where the detector gets (corrected) pixels from.
struct Source {
  virtual ~Source() = default;
  virtual void sampled(int step, cv::Mat& out) const = 0;
  virtual void region(const cv::Rect& r, cv::Mat& out) const = 0;
  int width = 0, height = 0;
  const cv::Mat* edge = nullptr;  // non-zero = cut; nullptr = the frame border only
};

struct ImageSource final : Source {
  explicit ImageSource(const cv::Mat& image) : image(image) {
    width = image.cols;
    height = image.rows;
  }
  void sampled(int step, cv::Mat& out) const override {
    if (step == 1) {
      out = image;
      return;
    }
    const int w = (width + step - 1) / step, h = (height + step - 1) / step;
    out.create(h, w, CV_8UC3);
    for (int j = 0; j < h; ++j) {
      const auto* src = image.ptr<cv::Vec3b>(j * step);
      auto* dst = out.ptr<cv::Vec3b>(j);
      for (int i = 0; i < w; ++i) dst[i] = src[i * step];
    }
  }
  void region(const cv::Rect& r, cv::Mat& out) const override { out = image(r); }
  const cv::Mat& image;
};

struct LutSource final : Source {
  LutSource(const cv::Mat& raw, const UndistortLut& lut) : raw(raw), lut(lut) {
    width = raw.cols;
    height = raw.rows;
    edge = &lut.edge_mask();
  }
  void sampled(int step, cv::Mat& out) const override { lut.apply_sampled(raw, step, out); }
  void region(const cv::Rect& r, cv::Mat& out) const override { lut.apply_region(raw, r, out); }
  const cv::Mat& raw;
  const UndistortLut& lut;
};

/// mask = 255 where HsvRange::contains (cv::inRange; two ranges when the hue wraps through red).
void in_range(const cv::Mat& hsv, const HsvRange& r, cv::Mat& mask, cv::Mat& scratch) {
  if (r.h_lo <= r.h_hi) {
    cv::inRange(hsv, cv::Scalar(r.h_lo, r.s_lo, r.v_lo), cv::Scalar(r.h_hi, r.s_hi, r.v_hi), mask);
    return;
  }
  cv::inRange(hsv, cv::Scalar(r.h_lo, r.s_lo, r.v_lo), cv::Scalar(179, r.s_hi, r.v_hi), mask);
  cv::inRange(hsv, cv::Scalar(0, r.s_lo, r.v_lo), cv::Scalar(r.h_hi, r.s_hi, r.v_hi), scratch);
  cv::bitwise_or(mask, scratch, mask);
}

/// Label of the largest component (>= 1) or 0 when there is none.
int largest_label(const cv::Mat& stats) {
  int best = 0, best_area = 0;
  for (int i = 1; i < stats.rows; ++i) {
    const int a = stats.at<int>(i, cv::CC_STAT_AREA);
    if (a > best_area) {
      best_area = a;
      best = i;
    }
  }
  return best;
}

cv::Rect clip(const cv::Rect& r, int W, int H) { return r & cv::Rect(0, 0, W, H); }

}  // namespace

namespace {

/// Sums of a CV_8UC3 image's pixels and their count over the pixels of a mask, as integral images.
struct MaskedSums {
  MaskedSums(const cv::Mat& colour, const cv::Mat& mask) {
    cv::Mat masked(colour.size(), CV_8UC3, cv::Scalar::all(0)), ones;
    colour.copyTo(masked, mask);
    cv::integral(masked, sum, CV_32S);
    cv::threshold(mask, ones, 0, 1, cv::THRESH_BINARY);
    cv::integral(ones, count, CV_32S);
  }
  /// Mean colour over the window [x0, x1) x [y0, y1); the count in n.
  Eigen::Vector3d mean(int x0, int y0, int x1, int y1, int& n) const {
    n = count.at<int>(y1, x1) - count.at<int>(y0, x1) - count.at<int>(y1, x0) + count.at<int>(y0, x0);
    if (n == 0) return Eigen::Vector3d::Zero();
    const auto at = [&](int y, int x) {
      const cv::Vec3i v = sum.at<cv::Vec3i>(y, x);
      return Eigen::Vector3d(v[0], v[1], v[2]);
    };
    return (at(y1, x1) - at(y0, x1) - at(y1, x0) + at(y0, x0)) / n;
  }
  cv::Mat sum, count;
};

}  // namespace

void append_blob_edge(const cv::Mat& mask, const cv::Mat& colour, const Eigen::Vector2f& offset,
                      std::vector<Eigen::Vector2f>& out) {
  const int W = mask.cols, H = mask.rows;
  const auto inside = [&](int x, int y) { return x >= 0 && y >= 0 && x < W && y < H && mask.at<uchar>(y, x) != 0; };
  const bool subpixel = !colour.empty() && colour.type() == CV_8UC3 && colour.size() == mask.size();
  // Interior (blob eroded by 2) and surroundings (outside the blob dilated by 2): pure colours.
  constexpr int kBand = 2, kWindow = 4;  // half-widths [px]
  cv::Mat inner, outer;
  std::optional<MaskedSums> fg, bg;
  if (subpixel) {
    const cv::Mat k = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * kBand + 1, 2 * kBand + 1));
    cv::erode(mask, inner, k);
    cv::dilate(mask, outer, k);
    cv::bitwise_not(outer, outer);
    fg.emplace(colour, inner);
    bg.emplace(colour, outer);
  }
  // Coverage of pixel (x, y) by the blob's colour, or nullopt where the local colours do not tell.
  const auto coverage = [&](int x, int y) -> std::optional<double> {
    if (x < 0 || y < 0 || x >= W || y >= H) return std::nullopt;
    const int x0 = std::max(0, x - kWindow), y0 = std::max(0, y - kWindow);
    const int x1 = std::min(W, x + kWindow + 1), y1 = std::min(H, y + kWindow + 1);
    int nf = 0, nb = 0;
    const Eigen::Vector3d F = fg->mean(x0, y0, x1, y1, nf), B = bg->mean(x0, y0, x1, y1, nb);
    const Eigen::Vector3d d = F - B;
    if (nf == 0 || nb == 0 || d.squaredNorm() < 400.0) return std::nullopt;
    const cv::Vec3b c = colour.at<cv::Vec3b>(y, x);
    const double a = (Eigen::Vector3d(c[0], c[1], c[2]) - B).dot(d) / d.squaredNorm();
    return std::clamp(a, 0.0, 1.0);
  };
  // Edge across the side between blob pixel p and outside pixel p + s: the coverage summed over
  // p - s .. p + 2s is the edge's distance from the start of that run (an edge blurred over <= 2 px).
  const auto shift = [&](int x, int y, int dx, int dy) -> float {
    if (!subpixel) return 0.0f;
    const auto a = coverage(x, y), b = coverage(x + dx, y + dy);
    if (!a || !b) return 0.0f;
    const double before = coverage(x - dx, y - dy).value_or(inside(x - dx, y - dy) ? 1.0 : 0.0);
    const double after = coverage(x + 2 * dx, y + 2 * dy).value_or(inside(x + 2 * dx, y + 2 * dy) ? 1.0 : 0.0);
    return static_cast<float>(std::clamp(before + *a + *b + after - 2.0, -1.0, 1.0));
  };
  for (int y = 0; y < H; ++y) {
    const uchar* m = mask.ptr<uchar>(y);
    for (int x = 0; x < W; ++x) {
      if (m[x] == 0) continue;
      const float u = offset.x() + x, v = offset.y() + y;
      if (!inside(x - 1, y)) out.emplace_back(u - 0.5f - shift(x, y, -1, 0), v);
      if (!inside(x + 1, y)) out.emplace_back(u + 0.5f + shift(x, y, 1, 0), v);
      if (!inside(x, y - 1)) out.emplace_back(u, v - 0.5f - shift(x, y, 0, -1));
      if (!inside(x, y + 1)) out.emplace_back(u, v + 0.5f + shift(x, y, 0, 1));
    }
  }
}

const char* to_string(BlobStatus status) {
  switch (status) {
    case BlobStatus::kVisible:
      return "visible";
    case BlobStatus::kAbsent:
      return "absent";
    case BlobStatus::kTooSmall:
      return "too small";
    case BlobStatus::kCut:
      return "cut by the image border";
  }
  return "unknown";
}

BlobDetector::BlobDetector(std::vector<ObjectColour> objects, BlobParams params)
    : objects_(std::move(objects)), params_(params) {
  if (objects_.empty()) throw VisionError("BlobDetector needs at least one object colour");
  for (const auto& o : objects_) {
    try {
      o.range.validate();
    } catch (const VisionError& e) {
      throw VisionError("object '" + o.object + "': " + e.what());
    }
  }
  if (params_.min_area_px < 1) throw VisionError("min_area_px must be >= 1");
  if (params_.coarse_step < 0) throw VisionError("coarse_step must be >= 0 (0 = auto)");
}

std::size_t BlobDetector::index_of(const std::string& object) const {
  std::string known;
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    if (objects_[i].object == object) return i;
    known += (known.empty() ? "" : ", ") + objects_[i].object;
  }
  throw VisionError("unknown object '" + object + "' (known: " + known + ")");
}

int BlobDetector::step_for(int width) const {
  return params_.coarse_step > 0 ? params_.coarse_step : std::max(1, width / 160);
}

namespace {

std::vector<Blob> detect_impl(const Source& src, const std::vector<ObjectColour>& objects, const BlobParams& params,
                              int step, const std::vector<std::size_t>& which) {
  const int W = src.width, H = src.height;
  const int cvt = params.order == ChannelOrder::kRgb ? cv::COLOR_RGB2HSV : cv::COLOR_BGR2HSV;
  std::vector<Blob> out(which.size());
  cv::Mat coarse, coarse_hsv, mask, scratch, labels, stats, centroids, roi_img, roi_hsv, edge_img;
  src.sampled(step, coarse);
  cv::cvtColor(coarse, coarse_hsv, cvt);
  for (std::size_t k = 0; k < which.size(); ++k) {
    if (which[k] >= objects.size()) throw VisionError("object index out of range");
    const HsvRange& range = objects[which[k]].range;
    Blob& blob = out[k];
    in_range(coarse_hsv, range, mask, scratch);
    const cv::Rect hits = cv::boundingRect(mask);
    if (hits.area() == 0) continue;  // absent
    cv::connectedComponentsWithStats(mask(hits), labels, stats, centroids, 8, CV_32S);
    const int lc = largest_label(stats);
    if (lc == 0) continue;
    const int bx = hits.x + stats.at<int>(lc, cv::CC_STAT_LEFT), by = hits.y + stats.at<int>(lc, cv::CC_STAT_TOP);
    const int bw = stats.at<int>(lc, cv::CC_STAT_WIDTH), bh = stats.at<int>(lc, cv::CC_STAT_HEIGHT);
    cv::Rect roi =
        clip(cv::Rect(bx * step - 2 * step, by * step - 2 * step, (bw + 3) * step + 1, (bh + 3) * step + 1), W, H);
    // Full-resolution pass; grow the ROI while the blob touches one of its interior sides.
    int label = 0;
    for (int attempt = 0;; ++attempt) {
      src.region(roi, roi_img);
      cv::cvtColor(roi_img, roi_hsv, cvt);
      in_range(roi_hsv, range, mask, scratch);
      cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
      label = largest_label(stats);
      if (label == 0) break;
      const int x = stats.at<int>(label, cv::CC_STAT_LEFT), y = stats.at<int>(label, cv::CC_STAT_TOP);
      const int w = stats.at<int>(label, cv::CC_STAT_WIDTH), h = stats.at<int>(label, cv::CC_STAT_HEIGHT);
      const bool touches = (x == 0 && roi.x > 0) || (y == 0 && roi.y > 0) ||
                           (x + w == roi.width && roi.x + roi.width < W) ||
                           (y + h == roi.height && roi.y + roi.height < H);
      if (!touches || attempt >= 8) break;
      const int grow = std::max(roi.width, roi.height);
      roi = clip(cv::Rect(roi.x - grow, roi.y - grow, roi.width + 2 * grow, roi.height + 2 * grow), W, H);
    }
    if (label == 0) continue;
    blob.area_px = stats.at<int>(label, cv::CC_STAT_AREA);
    blob.bbox = cv::Rect(roi.x + stats.at<int>(label, cv::CC_STAT_LEFT), roi.y + stats.at<int>(label, cv::CC_STAT_TOP),
                         stats.at<int>(label, cv::CC_STAT_WIDTH), stats.at<int>(label, cv::CC_STAT_HEIGHT));
    blob.centroid_px = Eigen::Vector2d(roi.x + centroids.at<double>(label, 0), roi.y + centroids.at<double>(label, 1));
    if (params.keep_edge) {
      // The blob's mask and corrected colours over its bounding box and a margin (which may reach past the ROI).
      const int m = kEdgeMarginPx;
      const cv::Rect around =
          clip(cv::Rect(blob.bbox.x - m, blob.bbox.y - m, blob.bbox.width + 2 * m, blob.bbox.height + 2 * m), W, H);
      cv::Mat edge_mask(around.size(), CV_8UC1, cv::Scalar(0));
      const cv::Rect shared = around & roi;
      cv::Mat(labels(shared - roi.tl()) == label).copyTo(edge_mask(shared - around.tl()));
      src.region(around, edge_img);
      append_blob_edge(edge_mask, edge_img, Eigen::Vector2f(around.x, around.y), blob.edge_px);
    }
    bool cut = blob.bbox.x == 0 || blob.bbox.y == 0 || blob.bbox.x + blob.bbox.width == W ||
               blob.bbox.y + blob.bbox.height == H;
    if (!cut && src.edge != nullptr) {
      for (int y = blob.bbox.y; y < blob.bbox.y + blob.bbox.height && !cut; ++y) {
        const int* l = labels.ptr<int>(y - roi.y);
        const uchar* e = src.edge->ptr<uchar>(y);
        for (int x = blob.bbox.x; x < blob.bbox.x + blob.bbox.width; ++x) {
          if (l[x - roi.x] == label && e[x] != 0) {
            cut = true;
            break;
          }
        }
      }
    }
    if (cut && params.reject_cut) {
      blob.status = BlobStatus::kCut;
    } else if (blob.area_px < params.min_area_px) {
      blob.status = BlobStatus::kTooSmall;
    } else {
      blob.status = BlobStatus::kVisible;
    }
  }
  return out;
}

std::vector<std::size_t> all_indices(std::size_t n) {
  std::vector<std::size_t> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = i;
  return v;
}

}  // namespace

std::vector<Blob> BlobDetector::detect(const cv::Mat& image, const cv::Mat& edge_mask,
                                       const std::vector<std::size_t>& which) const {
  if (image.empty()) throw VisionError("detect: image is empty");
  require_frame(image, image.cols, image.rows, "detect");
  ImageSource src(image);
  if (!edge_mask.empty()) {
    if (edge_mask.type() != CV_8UC1 || edge_mask.size() != image.size()) {
      throw VisionError("detect: edge_mask must be CV_8UC1 of the image size");
    }
    src.edge = &edge_mask;
  }
  return detect_impl(src, objects_, params_, step_for(image.cols), which);
}

std::vector<Blob> BlobDetector::detect(const cv::Mat& image, const cv::Mat& edge_mask) const {
  return detect(image, edge_mask, all_indices(objects_.size()));
}

std::vector<Blob> BlobDetector::detect(const cv::Mat& raw, const UndistortLut& lut,
                                       const std::vector<std::size_t>& which) const {
  require_frame(raw, lut.camera().width(), lut.camera().height(), "detect");
  LutSource src(raw, lut);
  return detect_impl(src, objects_, params_, step_for(raw.cols), which);
}

std::vector<Blob> BlobDetector::detect(const cv::Mat& raw, const UndistortLut& lut) const {
  return detect(raw, lut, all_indices(objects_.size()));
}

}  // namespace nico::vision
