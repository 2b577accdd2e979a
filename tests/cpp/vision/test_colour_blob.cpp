/// Colour segmentation: presets, centroids of drawn balls through the lens, not-visible cases.

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>

#include "nico/vision/colour.hpp"
#include "nico/vision/colour_blob.hpp"
#include "nico/vision/error.hpp"
#include "nico/vision/synthetic.hpp"
#include "nico/vision/undistort_lut.hpp"

using namespace nico::vision;

namespace {

cv::Mat background(int w, int h, unsigned seed = 3) {
  // Unsaturated, textured: greys and the table's brown, like the scene.
  cv::Mat img(h, w, CV_8UC3);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> n(-12, 12);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const bool table = y > h / 2;
      const int g = n(rng);
      img.at<cv::Vec3b>(y, x) = table ? cv::Vec3b(158 + g, 140 + g, 122 + g) : cv::Vec3b(200 + g, 202 + g, 205 + g);
    }
  return img;
}

cv::Scalar rgb_of(const std::string& preset) {
  const auto& c = colour_preset(preset).rgb;
  return cv::Scalar(c[0] * 255, c[1] * 255, c[2] * 255);
}

/// Draws a filled anti-aliased circle with a sub-pixel centre (8 fractional bits).
void draw_ball(cv::Mat& img, const Eigen::Vector2d& c, double r, const cv::Scalar& colour) {
  const int shift = 8, s = 1 << shift;
  cv::circle(img, cv::Point(static_cast<int>(std::lround(c.x() * s)), static_cast<int>(std::lround(c.y() * s))),
             static_cast<int>(std::lround(r * s)), colour, cv::FILLED, cv::LINE_AA, shift);
}

}  // namespace

TEST(vision_colour, PresetsAreDistinctAndMatchTheModels) {
  const auto& presets = colour_presets();
  ASSERT_EQ(presets.size(), 8u);
  for (const auto& a : presets) {
    for (const auto& b : presets) {
      const auto hsv = rgb_to_hsv(static_cast<uint8_t>(b.rgb[0] * 255), static_cast<uint8_t>(b.rgb[1] * 255),
                                  static_cast<uint8_t>(b.rgb[2] * 255));
      EXPECT_EQ(a.range.contains(hsv[0], hsv[1], hsv[2]), a.name == b.name) << a.name << " vs " << b.name;
    }
  }
  // models/nico/nico.xml hand_ball rgba 0 0.9 0; scene_reach.xml target rgba 1 0.25 0.
  EXPECT_EQ(colour_preset("green").rgb[1], 0.9);
  EXPECT_EQ(colour_preset("red_orange").rgb[1], 0.25);
  EXPECT_THROW(colour_preset("teal"), VisionError);
  const auto objects = default_object_colours();
  EXPECT_EQ(objects.size(), 8u);
  EXPECT_EQ(objects[0].object, "hand_ball");
  EXPECT_EQ(objects[1].object, "target_ball");
}

TEST(vision_colour, RangesWrapThroughRedAndRejectGrey) {
  const HsvRange red = HsvRange::around_rgb(1.0, 0.0, 0.05);  // hue ~ 359 deg
  EXPECT_GT(red.h_lo, red.h_hi);
  EXPECT_TRUE(red.contains(2, 200, 200));
  EXPECT_TRUE(red.contains(177, 200, 200));
  EXPECT_FALSE(red.contains(20, 200, 200));
  EXPECT_THROW(HsvRange::around_rgb(0.5, 0.5, 0.5), VisionError);
  EXPECT_THROW(HsvRange::around_rgb(2.0, 0.0, 0.0), VisionError);
  HsvRange bad;
  bad.h_hi = 200;
  EXPECT_THROW(bad.validate(), VisionError);
}

TEST(vision_colour_blob, CentroidOfADrawnBallThroughTheLens) {
  // Draw balls in the ideal (pinhole) image, distort them into a raw frame with the model's inverse map,
  // correct with the lookup table, segment: the centroid is the drawn centre within half a pixel.
  for (int w : {320, 640}) {
    const CameraModel cam = CameraModel::nico_peripheral(w, w * 3 / 4);
    const UndistortLut lut(cam);
    const BlobDetector det(default_object_colours());
    std::mt19937 rng(w);
    std::uniform_real_distribution<double> ux(0.15 * w, 0.85 * w), uy(0.15 * w * 0.75, 0.85 * w * 0.75);
    std::uniform_real_distribution<double> ur(3.0, 0.04 * w);
    for (int trial = 0; trial < 20; ++trial) {
      cv::Mat ideal = background(w, w * 3 / 4, trial);
      const Eigen::Vector2d c(ux(rng), uy(rng));
      const double r = ur(rng);
      draw_ball(ideal, c, r, rgb_of("green"));
      const cv::Mat raw = distort_image(cam, ideal);
      const Blob b = det.detect(raw, lut, {det.index_of("hand_ball")}).front();
      ASSERT_TRUE(b.visible()) << to_string(b.status);
      EXPECT_LT((b.centroid_px - c).norm(), 0.5) << "w=" << w << " r=" << r;
      // cv::circle's anti-aliased rim and the two resamplings add about a pixel to the radius.
      EXPECT_GT(b.area_px, M_PI * (r - 1.0) * (r - 1.0));
      EXPECT_LT(b.area_px, M_PI * (r + 1.5) * (r + 1.5));
    }
  }
}

TEST(vision_colour_blob, RoiSearchEqualsFullSearchAndWholeFrameCorrection) {
  const CameraModel cam = CameraModel::nico_peripheral(640, 480);
  const UndistortLut lut(cam);
  BlobParams full_params;
  full_params.coarse_step = 1;
  const BlobDetector roi(default_object_colours()), full(default_object_colours(), full_params);
  cv::Mat ideal = background(640, 480);
  draw_ball(ideal, {100.3, 300.7}, 11.0, rgb_of("green"));
  draw_ball(ideal, {400.0, 200.0}, 7.5, rgb_of("red_orange"));
  draw_ball(ideal, {410.0, 100.0}, 25.0, rgb_of("green"));  // the larger green blob wins
  draw_ball(ideal, {520.0, 380.0}, 14.0, rgb_of("violet"));
  const cv::Mat raw = distort_image(cam, ideal);
  const cv::Mat corrected = lut.apply(raw);
  const auto a = roi.detect(raw, lut);
  const auto b = full.detect(corrected, lut.edge_mask());
  const auto c = roi.detect(corrected, lut.edge_mask());
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].status, b[i].status) << i;
    EXPECT_EQ(a[i].area_px, b[i].area_px) << i;
    EXPECT_EQ(c[i].area_px, b[i].area_px) << i;
    if (a[i].visible()) EXPECT_LT((a[i].centroid_px - b[i].centroid_px).norm(), 1e-9);
  }
  EXPECT_TRUE(a[0].visible());
  EXPECT_LT((a[0].centroid_px - Eigen::Vector2d(410, 100)).norm(), 0.5);
  EXPECT_TRUE(a[1].visible());
  EXPECT_TRUE(a[5].visible());  // obj_L is violet
  EXPECT_EQ(a[2].status, BlobStatus::kAbsent);
}

TEST(vision_colour_blob, SubPixelEdgeOfABlob) {
  // keep_edge: one point per blob-pixel side facing a non-blob 4-neighbour, moved along its row or column by
  // the coverage across the edge, so it lies where the ball's rim is whatever the background; the thresholded
  // blob's crack edge (append_blob_edge without colours) moves out on a dark background. The lazy
  // (lookup-table) and whole-frame searches give the same points; none by default.
  const CameraModel cam = CameraModel::nico_peripheral(640, 480);
  const UndistortLut lut(cam);
  BlobParams params;
  params.keep_edge = true;
  const BlobDetector plain(default_object_colours()), det(default_object_colours(), params);
  const std::size_t ball = det.index_of("hand_ball");
  const HsvRange range = det.objects()[ball].range;
  const Eigen::Vector2d c(300.4, 200.6);
  const double r = 20.0;
  const auto radius = [&](const std::vector<Eigen::Vector2f>& points, double& rms, Eigen::Vector2d& mean) {
    double sum = 0.0, sum2 = 0.0;
    mean.setZero();
    for (const auto& p : points) {
      const double rho = (p.cast<double>() - c).norm();
      sum += rho, sum2 += rho * rho;
      mean += p.cast<double>() / points.size();
    }
    const double m = sum / points.size();
    rms = std::sqrt(std::max(0.0, sum2 / points.size() - m * m));
    return m;
  };
  double subpixel_radius[2], crack_radius[2];
  for (const bool dark : {false, true}) {
    cv::Mat ideal = background(640, 480);
    if (dark) ideal /= 4;
    draw_ball(ideal, c, r, rgb_of("green"));
    const cv::Mat raw = distort_image(cam, ideal), corrected = lut.apply(raw);
    const Blob a = det.detect(raw, lut, {ball}).front();
    const Blob b = det.detect(corrected, lut.edge_mask(), {ball}).front();
    ASSERT_TRUE(a.visible());
    EXPECT_TRUE(plain.detect(raw, lut, {ball}).front().edge_px.empty());
    ASSERT_EQ(a.edge_px.size(), b.edge_px.size());
    for (std::size_t i = 0; i < a.edge_px.size(); ++i) EXPECT_EQ(a.edge_px[i], b.edge_px[i]);
    // A digitised disc's crack edge is about 4/pi times its perimeter long.
    EXPECT_NEAR(static_cast<double>(a.edge_px.size()), 8.0 * r, 0.1 * 8.0 * r);
    for (const auto& p : a.edge_px) {
      // On a row or a column through pixel centres, at most 1.5 px from a pixel centre across the edge.
      const bool on_row = p.y() == std::round(p.y()), on_column = p.x() == std::round(p.x());
      EXPECT_TRUE(on_row || on_column) << p.transpose();
      EXPECT_LE(std::abs(on_row ? p.x() - std::round(p.x()) : p.y() - std::round(p.y())), 1.5f);
    }
    // The thresholded blob's plain crack edge, for comparison.
    cv::Mat hsv, mask;
    cv::cvtColor(corrected, hsv, cv::COLOR_RGB2HSV);
    cv::inRange(hsv, cv::Scalar(range.h_lo, range.s_lo, range.v_lo), cv::Scalar(range.h_hi, range.s_hi, range.v_hi),
                mask);
    std::vector<Eigen::Vector2f> crack;
    append_blob_edge(mask, cv::Mat(), Eigen::Vector2f::Zero(), crack);
    ASSERT_EQ(crack.size(), a.edge_px.size());
    double rms_subpixel = 0.0, rms_crack = 0.0;
    Eigen::Vector2d mean_subpixel, mean_crack;
    subpixel_radius[dark] = radius(a.edge_px, rms_subpixel, mean_subpixel);
    crack_radius[dark] = radius(crack, rms_crack, mean_crack);
    std::cout << "[ info ] edge of a drawn r = 20 px ball on a " << (dark ? "dark" : "bright")
              << " background: sub-pixel radius " << subpixel_radius[dark] << " rms " << rms_subpixel
              << " centre offset " << (mean_subpixel - c).norm() << " px; crack edge radius " << crack_radius[dark]
              << " rms " << rms_crack << " centre offset " << (mean_crack - c).norm() << " px\n";
    EXPECT_LT((mean_subpixel - c).norm(), 0.4);
    EXPECT_LT(rms_subpixel, rms_crack);
  }
  EXPECT_LT(std::abs(subpixel_radius[1] - subpixel_radius[0]), 0.5 * std::abs(crack_radius[1] - crack_radius[0]));
}

TEST(vision_colour_blob, NotVisibleCases) {
  const CameraModel cam = CameraModel::nico_peripheral(320, 240);
  const UndistortLut lut(cam);
  BlobParams params;
  params.min_area_px = 10;
  const BlobDetector det({{"ball", colour_preset("green").range}}, params);
  // Absent.
  const cv::Mat empty_scene = background(320, 240);
  EXPECT_EQ(det.detect(empty_scene, lut).front().status, BlobStatus::kAbsent);
  // Too small.
  cv::Mat small = background(320, 240);
  cv::rectangle(small, cv::Rect(100, 100, 3, 2), rgb_of("green"), cv::FILLED);
  const Blob s = det.detect(small, cv::Mat()).front();
  EXPECT_EQ(s.status, BlobStatus::kTooSmall);
  EXPECT_EQ(s.area_px, 6);
  // Cut by the border of the corrected frame.
  cv::Mat cut = background(320, 240);
  draw_ball(cut, {3.0, 120.0}, 9.0, rgb_of("green"));
  EXPECT_EQ(det.detect(distort_image(cam, cut), lut).front().status, BlobStatus::kCut);
  EXPECT_EQ(det.detect(cut, cv::Mat()).front().status, BlobStatus::kCut);
  // In the raw frame's corner, which barrel distortion squeezes in from beyond the corrected frame.
  cv::Mat outside = background(320, 240);
  cv::rectangle(outside, cv::Rect(1, 1, 8, 8), rgb_of("green"), cv::FILLED);
  EXPECT_EQ(det.detect(outside, cv::Mat()).front().status, BlobStatus::kVisible);
  EXPECT_EQ(det.detect(outside, lut).front().status, BlobStatus::kAbsent);
  // Cut allowed when asked.
  BlobParams keep = params;
  keep.reject_cut = false;
  EXPECT_EQ(BlobDetector({{"ball", colour_preset("green").range}}, keep).detect(cut, cv::Mat()).front().status,
            BlobStatus::kVisible);
}

TEST(vision_colour_blob, CutByInvalidCorrectedPixels) {
  // Pincushion lens: corrected corners have no source; a ball against that region is cut.
  const CameraModel cam(320, 240, 200, 200, 159.5, 119.5, 0.2, 0.05);
  const UndistortLut lut(cam);
  int x = 0;
  while (x < 160 && !lut.valid_mask().at<uchar>(30, x)) ++x;  // first valid pixel of row 30
  ASSERT_GT(x, 10);
  ASSERT_LT(x, 160);
  cv::Mat corrected = background(320, 240);
  corrected.setTo(0, ~lut.valid_mask());
  draw_ball(corrected, {x + 5.0, 30.0}, 6.0, rgb_of("green"));
  const BlobDetector det({{"ball", colour_preset("green").range}});
  const Blob b = det.detect(corrected, lut.edge_mask()).front();
  EXPECT_EQ(b.status, BlobStatus::kCut);
}

TEST(vision_colour_blob, ChannelOrderAndBadInput) {
  cv::Mat rgb = background(160, 120);
  draw_ball(rgb, {80, 60}, 8, rgb_of("red_orange"));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  BlobParams p;
  p.order = ChannelOrder::kBgr;
  const BlobDetector as_bgr({{"t", colour_preset("red_orange").range}}, p);
  const BlobDetector as_rgb({{"t", colour_preset("red_orange").range}});
  EXPECT_TRUE(as_bgr.detect(bgr).front().visible());
  EXPECT_TRUE(as_rgb.detect(rgb).front().visible());
  EXPECT_FALSE(as_rgb.detect(bgr).front().visible());  // blue-ish in the wrong order
  EXPECT_THROW(as_rgb.detect(cv::Mat()), VisionError);
  EXPECT_THROW(as_rgb.detect(cv::Mat(120, 160, CV_8UC1)), VisionError);
  EXPECT_THROW(as_rgb.detect(rgb, cv::Mat(10, 10, CV_8UC1)), VisionError);
  const UndistortLut lut(CameraModel::nico_peripheral(320, 240));
  EXPECT_THROW(as_rgb.detect(rgb, lut), VisionError);  // 160x120 frame, 320x240 table
  EXPECT_THROW(BlobDetector({}), VisionError);
  EXPECT_THROW(as_rgb.index_of("nothing"), VisionError);
}
