/// Facial features by colour: one BlobDetector object per distinct colour, repeated for shared colours.

#include "nico/vision/facial_features.hpp"

#include <algorithm>
#include <limits>
#include <set>

#include "nico/vision/error.hpp"

namespace nico::vision {
namespace {

bool same_colour(const HsvRange& a, const HsvRange& b) {
  return a.h_lo == b.h_lo && a.h_hi == b.h_hi && a.s_lo == b.s_lo && a.s_hi == b.s_hi && a.v_lo == b.v_lo &&
         a.v_hi == b.v_hi;
}

/// The features grouped by colour, in order of each colour's first feature.
std::vector<std::vector<std::size_t>> group_by_colour(const std::vector<FacialFeature>& features) {
  if (features.empty()) throw VisionError("facial features: need at least one feature");
  std::set<std::string> names;
  std::vector<std::vector<std::size_t>> groups;
  for (std::size_t i = 0; i < features.size(); ++i) {
    if (!names.insert(features[i].name).second)
      throw VisionError("facial features: duplicate '" + features[i].name + "'");
    if (!features[i].position_mm.allFinite()) throw VisionError("facial feature '" + features[i].name + "': position");
    auto g = std::find_if(groups.begin(), groups.end(), [&](const auto& group) {
      return same_colour(features[group[0]].colour, features[i].colour);
    });
    if (g == groups.end()) {
      groups.push_back({i});
    } else {
      if (features[i].colour.s_lo == 0)
        throw VisionError("facial features '" + features[(*g)[0]].name + "' and '" + features[i].name +
                          "' share a colour without a saturation floor (s_lo = 0)");
      g->push_back(i);
    }
  }
  return groups;
}

std::vector<ObjectColour> colours(const std::vector<FacialFeature>& features,
                                  const std::vector<std::vector<std::size_t>>& groups) {
  std::vector<ObjectColour> out;
  for (const auto& g : groups) out.push_back({features[g[0]].name, features[g[0]].colour});
  return out;
}

double column(const Blob& b) {
  return std::isfinite(b.centroid_px.x()) ? b.centroid_px.x() : std::numeric_limits<double>::infinity();
}

}  // namespace

FacialFeatureDetector::FacialFeatureDetector(std::vector<FacialFeature> features, BlobParams params)
    : features_(std::move(features)),
      groups_(group_by_colour(features_)),
      detector_(colours(features_, groups_), params) {}

std::vector<Blob> FacialFeatureDetector::detect(const cv::Mat& image) const {
  if (image.empty()) throw VisionError("facial features: the image is empty");
  if (image.type() != CV_8UC3)
    throw VisionError("facial features: the image must be 8-bit with 3 channels, got " +
                      std::to_string(image.channels()) + " channel(s) of depth " + std::to_string(image.depth()));
  const std::vector<Blob> largest = detector_.detect(image);
  std::vector<Blob> out(features_.size());
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    std::vector<Blob> blobs{largest[g]};
    cv::Mat masked;
    while (blobs.size() < groups_[g].size() && blobs.back().bbox.area() > 0) {
      if (masked.empty()) masked = image.clone();
      masked(blobs.back().bbox).setTo(cv::Scalar::all(128));  // grey: outside a colour with a saturation floor
      blobs.push_back(detector_.detect(masked, cv::Mat(), {g})[0]);
    }
    blobs.resize(groups_[g].size());
    std::stable_sort(blobs.begin(), blobs.end(), [](const Blob& a, const Blob& b) { return column(a) < column(b); });
    for (std::size_t k = 0; k < blobs.size(); ++k) out[groups_[g][k]] = blobs[k];
  }
  return out;
}

}  // namespace nico::vision
