/// Stereo pipeline on ray-traced stereo pairs: positions within the quantisation bound, not-visible
/// cases, agreement with the straightforward OpenCV pipeline, bad input.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "nico/vision/analytic_perception.hpp"
#include "nico/vision/error.hpp"
#include "nico/vision/sphere_projection.hpp"
#include "nico/vision/stereo_pipeline.hpp"
#include "nico/vision/synthetic.hpp"

using namespace nico::vision;

namespace {

constexpr double kBallRadius = 9.525;

cv::Mat background(int w, int h) {
  cv::Mat img(h, w, CV_8UC3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int g = ((x / 7 + y / 5) % 3) * 6;
      img.at<cv::Vec3b>(y, x) = y > h / 2 ? cv::Vec3b(158 + g, 140 + g, 122 + g) : cv::Vec3b(200 + g, 202 + g, 205 + g);
    }
  return img;
}

std::array<std::uint8_t, 3> rgb8(const std::string& preset) {
  const auto& c = colour_preset(preset).rgb;
  return {static_cast<std::uint8_t>(c[0] * 255), static_cast<std::uint8_t>(c[1] * 255),
          static_cast<std::uint8_t>(c[2] * 255)};
}

struct Pair {
  cv::Mat left, right;
};

Pair render(const StereoRig& rig, const std::vector<SphereSpec>& balls) {
  Pair p{background(rig.left().width(), rig.left().height()), background(rig.right().width(), rig.right().height())};
  RenderOptions opt;
  opt.ambient = 0.45;  // Lambertian shading: the blob is not flat
  render_spheres(rig, false, balls, p.left, opt);
  render_spheres(rig, true, balls, p.right, opt);
  return p;
}

/// Random ball centres wholly inside both corrected frames of `rig`, with a few pixels to spare.
std::vector<Eigen::Vector3d> ball_positions(const StereoRig& rig, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> z(180.0, 450.0), t(-0.45, 0.45);
  std::vector<Eigen::Vector3d> out;
  while (static_cast<int>(out.size()) < n) {
    const double Z = z(rng);
    const Eigen::Vector3d p(22.5 + t(rng) * Z, t(rng) * 0.7 * Z, Z);
    AnalyticOptions margin;
    margin.border_margin_px = 1.6 * rig.left().fx() * kBallRadius / Z + 3.0;
    if (perceive_point(rig, p, margin).visible) out.push_back(p);
  }
  return out;
}

StereoPipelineConfig ball_config() {
  StereoPipelineConfig c;
  c.sphere_radius_mm = kBallRadius;
  return c;
}

StereoRig general_rig(int w, int h) {
  const CameraModel l = CameraModel::nico_peripheral(w, h);
  const CameraModel r = CameraModel::from_fovy(w, h, 64.0, -0.22, 0.06);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(-0.05, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return StereoRig(l, r, R, -R * Eigen::Vector3d(45.0, 0.8, -1.0));
}

}  // namespace

TEST(vision_stereo_pipeline, RenderedBallWithinTheQuantisationBoundAndTighterAtHigherResolution) {
  double mean_err[2] = {0, 0}, mean_bound[2] = {0, 0};
  int k = 0;
  const auto points = ball_positions(StereoRig::nico_default(320, 240), 100, 11);
  for (int w : {320, 640}) {
    const StereoRig rig = StereoRig::nico_default(w, w * 3 / 4);
    StereoPipeline pipe(rig, default_object_colours(), ball_config());
    double worst_ratio = 0.0;
    for (const auto& p : points) {
      const Pair pair = render(rig, {{p, kBallRadius, rgb8("green")}});
      const StereoObservation o = pipe.locate(pair.left, pair.right, "hand_ball");
      ASSERT_TRUE(o.visible) << o.reason << " at " << p.transpose();
      const double err = (o.estimate.position_mm - p).norm();
      EXPECT_LE(err, o.estimate.bound_mm) << "w=" << w << " p=" << p.transpose();
      worst_ratio = std::max(worst_ratio, err / o.estimate.bound_mm);
      mean_err[k] += err / points.size();
      mean_bound[k] += o.estimate.bound_mm / points.size();
    }
    std::cout << "[ info ] " << w << "x" << w * 3 / 4 << ": mean error " << mean_err[k] << " mm, mean bound "
              << mean_bound[k] << " mm, worst error/bound " << worst_ratio << "\n";
    ++k;
  }
  EXPECT_LT(mean_bound[1], 0.55 * mean_bound[0]);
  EXPECT_LT(mean_err[1], mean_err[0]);
}

TEST(vision_stereo_pipeline, BallBlobsAreTheSpheresImageEllipses) {
  // Area and centroid of the rendered blob in the corrected frame match the projected sphere, whose centre
  // lies outward of the projected ball centre; correcting for it is what keeps wide-angle views in bound.
  const StereoRig rig = StereoRig::nico_default(640, 480);
  // The integer-part table moves blob edges by up to half a raw pixel, magnified by the correction at the
  // periphery; bilinear correction keeps the blob closer to the ellipse.
  StereoPipeline pipe(rig, default_object_colours(), ball_config());
  StereoPipelineConfig bilinear_config = ball_config();
  bilinear_config.interpolation = Interpolation::kBilinear;
  StereoPipeline bilinear(rig, default_object_colours(), bilinear_config);
  StereoPipelineConfig plain = ball_config();
  plain.sphere_radius_mm = 0.0;
  StereoPipeline uncorrected(rig, default_object_colours(), plain);
  double worst_plain = 0.0, worst_corrected = 0.0, mean_nearest = 0.0, mean_bilinear = 0.0;
  const auto points = ball_positions(rig, 30, 8);
  for (const auto& p : points) {
    const Pair pair = render(rig, {{p, kBallRadius, rgb8("green")}});
    const StereoObservation o = pipe.locate(pair.left, pair.right, "hand_ball");
    const StereoObservation ob = bilinear.locate(pair.left, pair.right, "hand_ball");
    ASSERT_TRUE(o.visible && ob.visible);
    const auto centre = sphere_image_centre(rig.left(), p, kBallRadius);
    const auto area = sphere_image_area(rig.left(), p, kBallRadius);
    const auto projected = rig.left().project_ideal(p);
    ASSERT_TRUE(centre && area && projected);
    EXPECT_LT((o.left.centroid_px - *centre).norm(), 0.5);
    EXPECT_LT((ob.left.centroid_px - *centre).norm(), 0.3);
    mean_nearest += (o.left.centroid_px - *centre).norm() / points.size();
    mean_bilinear += (ob.left.centroid_px - *centre).norm() / points.size();
    EXPECT_NEAR(o.left.area_px, *area, 0.06 * *area + 10.0);
    const Eigen::Vector2d principal(rig.left().cx(), rig.left().cy());
    EXPECT_GE((*centre - principal).norm(), (*projected - principal).norm() - 1e-9);
    const StereoObservation u = uncorrected.locate(pair.left, pair.right, "hand_ball");
    worst_plain = std::max(worst_plain, (u.estimate.position_mm - p).norm() / u.estimate.bound_mm);
    worst_corrected = std::max(worst_corrected, (o.estimate.position_mm - p).norm() / o.estimate.bound_mm);
  }
  EXPECT_LT(worst_corrected, worst_plain);
  EXPECT_LT(mean_bilinear, mean_nearest);
  std::cout << "[ info ] centroid - ellipse centre at 640x480: integer part " << mean_nearest << " px, bilinear "
            << mean_bilinear << " px (mean)\n";
}

TEST(vision_stereo_pipeline, PartlyHiddenBallIsLocatedFromItsOutline) {
  // A grey ball just in front of the green one hides the bottom of its image (like the hand in the simulator):
  // the blob centroid moves up, away from the hidden part, and the triangulated point falls outside the
  // quantisation bound; the outline fitted to the visible edge keeps it inside.
  for (int w : {320, 640}) {
    const StereoRig rig = StereoRig::nico_default(w, w * 3 / 4);
    StereoPipeline fitted(rig, default_object_colours(), ball_config());
    StereoPipelineConfig centroid_config = ball_config();
    centroid_config.fit_outline = false;
    StereoPipeline centroid(rig, default_object_colours(), centroid_config);
    double worst_fitted = 0.0, worst_centroid = 0.0, mean_fitted = 0.0, mean_centroid = 0.0;
    const auto points = ball_positions(rig, 30, 17);
    for (const auto& p : points) {
      const Eigen::Vector3d occluder = 0.9 * p + Eigen::Vector3d(0.0, 12.0, 0.0);
      const Pair pair = render(rig, {{p, kBallRadius, rgb8("green")}, {occluder, 10.0, {224, 224, 217}}});
      const StereoObservation a = fitted.locate(pair.left, pair.right, "hand_ball");
      const StereoObservation b = centroid.locate(pair.left, pair.right, "hand_ball");
      ASSERT_TRUE(a.visible && b.visible) << a.reason << " | " << b.reason;
      const auto whole = sphere_image_area(rig.left(), p, kBallRadius);
      ASSERT_TRUE(whole);
      EXPECT_LT(a.left.area_px, 0.9 * *whole);  // partly hidden indeed
      const double ra = (a.estimate.position_mm - p).norm() / a.estimate.bound_mm;
      const double rb = (b.estimate.position_mm - p).norm() / b.estimate.bound_mm;
      EXPECT_LE(ra, 1.0) << "w=" << w << " p=" << p.transpose();
      worst_fitted = std::max(worst_fitted, ra), worst_centroid = std::max(worst_centroid, rb);
      mean_fitted += ra / points.size(), mean_centroid += rb / points.size();
    }
    std::cout << "[ info ] partly hidden ball at " << w << "x" << w * 3 / 4 << ": error/bound mean " << mean_fitted
              << " worst " << worst_fitted << " (centroid: mean " << mean_centroid << " worst " << worst_centroid
              << ")\n";
    EXPECT_GT(worst_centroid, 1.0);
    EXPECT_LT(mean_fitted, 0.6 * mean_centroid);
  }
}

TEST(vision_stereo_pipeline, GeneralRigUsesTheLinearMethod) {
  const StereoRig rig = general_rig(320, 240);
  ASSERT_FALSE(rig.is_parallel());
  StereoPipeline pipe(rig, default_object_colours(), ball_config());
  for (const auto& p : ball_positions(rig, 20, 5)) {
    const Pair pair = render(rig, {{p, kBallRadius, rgb8("red_orange")}});
    const StereoObservation o = pipe.locate(pair.left, pair.right, "target_ball");
    ASSERT_TRUE(o.visible) << o.reason;
    EXPECT_LE((o.estimate.position_mm - p).norm(), o.estimate.bound_mm);
  }
}

TEST(vision_stereo_pipeline, SeveralObjectsInOnePair) {
  const StereoRig rig = StereoRig::nico_default(640, 480);
  StereoPipeline pipe(rig, default_object_colours(), ball_config());
  const Eigen::Vector3d hand(-20, 30, 260), target(60, -20, 330), obj(10, 60, 400);
  const Pair pair = render(rig, {{hand, kBallRadius, rgb8("green")},
                                 {target, kBallRadius, rgb8("red_orange")},
                                 {obj, kBallRadius, rgb8("magenta")}});
  const auto all = pipe.process(pair.left, pair.right);
  ASSERT_EQ(all.size(), 8u);
  EXPECT_TRUE(all[0].visible);
  EXPECT_TRUE(all[1].visible);
  EXPECT_TRUE(all[6].visible);  // obj_R: magenta
  EXPECT_LT((all[0].estimate.position_mm - hand).norm(), all[0].estimate.bound_mm);
  EXPECT_LT((all[1].estimate.position_mm - target).norm(), all[1].estimate.bound_mm);
  EXPECT_LT((all[6].estimate.position_mm - obj).norm(), all[6].estimate.bound_mm);
  for (int i : {2, 3, 4, 5, 7}) {
    EXPECT_FALSE(all[i].visible);
    EXPECT_EQ(all[i].reason, "left: absent; right: absent");
  }
}

TEST(vision_stereo_pipeline, OutOfViewAndCutBallsAreNotVisible) {
  const StereoRig rig = StereoRig::nico_default(320, 240);
  StereoPipeline pipe(rig, default_object_colours(), ball_config());
  // Behind the eyes, far to the side, and straddling the left image's left border.
  const double f = rig.left().fx();
  const double Z = 250.0;
  const double x_edge = (-0.5 - rig.left().cx()) / f * Z;  // ideal ray through the corrected frame's left edge
  struct Case {
    Eigen::Vector3d p;
    std::string reason;
  };
  for (const Case& c :
       {Case{{0, 0, -200}, "left: absent; right: absent"}, Case{{600, 0, 200}, "left: absent; right: absent"},
        Case{{x_edge, 0, Z}, "left: cut by the image border"}}) {
    const Pair pair = render(rig, {{c.p, kBallRadius, rgb8("green")}});
    const StereoObservation o = pipe.locate(pair.left, pair.right, "hand_ball");
    EXPECT_FALSE(o.visible) << c.p.transpose();
    EXPECT_EQ(o.reason.substr(0, c.reason.size()), c.reason) << o.reason;
  }
}

TEST(vision_stereo_pipeline, LazyWholeFrameAndReferenceAgree) {
  for (int w : {80, 320, 640}) {
    const StereoRig rig = StereoRig::nico_default(w, w * 3 / 4);
    StereoPipelineConfig whole = ball_config();
    whole.correct_whole_frame = true;
    StereoPipeline lazy(rig, default_object_colours(), ball_config()), full(rig, default_object_colours(), whole);
    for (const auto& p : ball_positions(rig, 10, 21)) {
      const Pair pair = render(
          rig, {{p, kBallRadius, rgb8("green")}, {p + Eigen::Vector3d(30, 20, 40), kBallRadius, rgb8("red_orange")}});
      const auto a = lazy.process(pair.left, pair.right);
      const auto b = full.process(pair.left, pair.right);
      const auto c = reference_process(lazy, pair.left, pair.right);
      for (std::size_t i = 0; i < a.size(); ++i) {
        ASSERT_EQ(a[i].visible, b[i].visible);
        ASSERT_EQ(a[i].visible, c[i].visible) << a[i].reason << " | " << c[i].reason;
        if (!a[i].visible) continue;
        EXPECT_LT((a[i].estimate.position_mm - b[i].estimate.position_mm).norm(), 1e-9);
        EXPECT_LT((a[i].left.centroid_px - c[i].left.centroid_px).norm(), 0.05);
        EXPECT_LT((a[i].right.centroid_px - c[i].right.centroid_px).norm(), 0.05);
      }
    }
  }
}

TEST(vision_stereo_pipeline, BadInputIsAClearError) {
  const StereoRig rig = StereoRig::nico_default(160, 120);
  StereoPipeline pipe(rig);
  const cv::Mat good(120, 160, CV_8UC3, cv::Scalar::all(128));
  EXPECT_THROW(pipe.process(cv::Mat(), good), VisionError);
  EXPECT_THROW(pipe.process(good, cv::Mat(120, 160, CV_8UC1)), VisionError);
  EXPECT_THROW(pipe.process(good, cv::Mat(240, 320, CV_8UC3)), VisionError);
  EXPECT_THROW(pipe.process(cv::Mat(120, 160, CV_16UC3), good), VisionError);
  EXPECT_THROW(pipe.locate(good, good, "unicorn"), VisionError);
  const auto none = pipe.process(good, good);  // a blank scene: nothing visible, no error
  for (const auto& o : none) EXPECT_FALSE(o.visible);
  StereoPipelineConfig bad;
  bad.sphere_radius_mm = -1;
  EXPECT_THROW(StereoPipeline(rig, default_object_colours(), bad), VisionError);
}
