#include "nico/sim/camera_renderer.hpp"

#include <GL/osmesa.h>
#include <dlfcn.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <thread>
#include <tuple>

#include "nico/sim/world.hpp"

namespace nico::sim {

namespace {
constexpr int kWindowSize = 16;  ///< OSMesa's own (unused) window buffer; images go to MuJoCo's offscreen FBO
constexpr int kMaxGeoms = 2000;
constexpr int kIdealMargin = 2;  ///< ideal pixels kept between the lens's footprint and the ideal image's edge

std::string to_string(Resolution r) { return std::to_string(r.width) + "x" + std::to_string(r.height); }

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// MuJoCo's GL loader looks for *GetProcAddress in the global symbol scope first; in a Python process
/// libOSMesa arrives as a dependency of an RTLD_LOCAL extension, so promote it to the global scope.
void make_osmesa_symbols_global() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&OSMesaGetProcAddress), &info) && info.dli_fname)
    dlopen(info.dli_fname, RTLD_NOW | RTLD_GLOBAL | RTLD_NOLOAD);
}
}  // namespace

const std::vector<Resolution>& supported_resolutions() {
  static const std::vector<Resolution> resolutions{{80, 60}, {160, 120}, {320, 240}, {640, 480}};
  return resolutions;
}

RadialDistortion default_distortion(const std::string& camera_name) {
  if (ends_with(camera_name, "_peripheral")) return {-0.25, 0.08};
  if (ends_with(camera_name, "_foveal")) return {-0.10, 0.02};
  return {};
}

/// How one (camera, resolution, distorted?) image is made; built on first use.
struct RenderPlan {
  int supersample = 1;
  PinholeIntrinsics canvas;  ///< the output image at `supersample` × its resolution
  PinholeIntrinsics ideal;   ///< MuJoCo's pinhole render
  std::optional<DistortionRemap> remap;
};

struct CameraRenderer::Impl {
  const World& world;
  const mjModel* m;
  mjData* d;
  RendererOptions options;
  std::thread::id owner;
  OSMesaContext context = nullptr;
  std::vector<unsigned char> window;
  mjvScene scene;
  mjrContext gl;
  mjvOption option;
  std::vector<RadialDistortion> lenses;                    ///< per camera id
  std::map<std::tuple<int, int, bool>, RenderPlan> plans;  ///< (camera, resolution index, distorted)
  std::vector<unsigned char> ideal_pixels;                 ///< bottom-up RGB as OpenGL reads it
  cv::Mat canvas_scratch;                                  ///< supersampled output before area-averaging

  explicit Impl(World& w, RendererOptions o) : world(w), m(w.mj_model()), d(w.mj_data()), options(o) {
    if (options.supersample < 0 || options.supersample > 2)
      throw std::invalid_argument("supersample must be 0 (automatic), 1 or 2, got " +
                                  std::to_string(options.supersample));
    for (int c = 0; c < m->ncam; ++c) lenses.push_back(default_distortion(mj_id2name(m, mjOBJ_CAMERA, c)));
    mjv_defaultScene(&scene);
    mjr_defaultContext(&gl);
    make_osmesa_symbols_global();
    context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    if (!context) throw std::runtime_error("OSMesa could not create an OpenGL context");
    window.resize(kWindowSize * kWindowSize * 4);
    if (!OSMesaMakeCurrent(context, window.data(), GL_UNSIGNED_BYTE, kWindowSize, kWindowSize)) {
      OSMesaDestroyContext(context);
      throw std::runtime_error("OSMesaMakeCurrent failed for a new context");
    }
    owner = std::this_thread::get_id();
    mjv_makeScene(m, &scene, kMaxGeoms);
    mjr_makeContext(m, &gl, mjFONTSCALE_50);
    mjr_setBuffer(mjFB_OFFSCREEN, &gl);
    if (gl.currentBuffer != mjFB_OFFSCREEN || gl.offWidth <= 0 || gl.offHeight <= 0) {
      release();
      throw std::runtime_error("MuJoCo could not create its offscreen framebuffer under OSMesa");
    }
    mjv_defaultOption(&option);
    scene.flags[mjRND_SHADOW] = options.shadows;
    scene.flags[mjRND_REFLECTION] = options.reflections;
    ideal_pixels.resize(static_cast<size_t>(gl.offWidth) * gl.offHeight * 3);
  }

  ~Impl() { release(); }

  /// Frees the GL objects, the scene and the context; never throws (it runs in the destructor).
  void release() noexcept {
    if (!context) return;
    if (OSMesaGetCurrentContext() == context ||
        OSMesaMakeCurrent(context, window.data(), GL_UNSIGNED_BYTE, kWindowSize, kWindowSize))
      mjr_freeContext(&gl);
    mjv_freeScene(&scene);
    OSMesaDestroyContext(context);
    context = nullptr;
  }

  void make_current() {
    if (OSMesaGetCurrentContext() == context) return;
    if (!OSMesaMakeCurrent(context, window.data(), GL_UNSIGNED_BYTE, kWindowSize, kWindowSize))
      throw std::runtime_error("OSMesaMakeCurrent failed");
  }

  void check_thread() const {
    if (std::this_thread::get_id() != owner)
      throw std::logic_error(
          "CameraRenderer was called from a thread other than the one that created it; its OSMesa context is "
          "bound to that thread: create one renderer per thread");
  }

  int camera_id(const std::string& name) const {
    const int id = mj_name2id(m, mjOBJ_CAMERA, name.c_str());
    if (id >= 0) return id;
    std::string names;
    for (int c = 0; c < m->ncam; ++c) names += std::string(c ? ", " : "") + mj_id2name(m, mjOBJ_CAMERA, c);
    throw std::invalid_argument("unknown camera '" + name + "'; the model's cameras are: " + names);
  }

  int resolution_index(Resolution r) const {
    const auto& all = supported_resolutions();
    const auto it = std::find(all.begin(), all.end(), r);
    if (it == all.end()) {
      std::string names;
      for (const auto& s : all) names += (names.empty() ? "" : ", ") + to_string(s);
      throw std::invalid_argument("unsupported camera resolution " + to_string(r) + "; supported: " + names);
    }
    if (r.width > gl.offWidth || r.height > gl.offHeight)
      throw std::invalid_argument("camera resolution " + to_string(r) + " exceeds the model's offscreen buffer " +
                                  std::to_string(gl.offWidth) + "x" + std::to_string(gl.offHeight) +
                                  " (<visual><global offwidth offheight>)");
    return static_cast<int>(it - all.begin());
  }

  PinholeIntrinsics output_intrinsics(int camera, Resolution r) const {
    return PinholeIntrinsics::from_fovy(r.width, r.height, m->cam_fovy[camera]);
  }

  int supersample_for(Resolution r) const {
    const int wanted = options.supersample ? options.supersample : (r.width < 160 ? 2 : 1);
    return std::max(1, std::min({wanted, gl.offWidth / r.width, gl.offHeight / r.height}));
  }

  RenderPlan make_plan(int camera, Resolution r, bool distorted) const {
    RenderPlan plan;
    plan.supersample = supersample_for(r);
    const double fovy = m->cam_fovy[camera];
    plan.canvas = PinholeIntrinsics::from_fovy(plan.supersample * r.width, plan.supersample * r.height, fovy);
    const RadialDistortion& lens = lenses[camera];
    if (!distorted || lens.is_identity()) {
      plan.ideal = plan.canvas;
      return plan;
    }
    // The ideal render covers the lens's footprint at the canvas's central pixel density, or as much of
    // that density as the offscreen buffer allows.
    const Eigen::Vector2d footprint = ideal_footprint(plan.canvas, lens);
    double width = 2.0 * (footprint.x() * plan.canvas.fx + kIdealMargin);
    double height = 2.0 * (footprint.y() * plan.canvas.fy + kIdealMargin);
    const double shrink = std::min({1.0, gl.offWidth / width, gl.offHeight / height});
    const int wi = std::min(gl.offWidth, static_cast<int>(std::ceil(width * shrink)));
    const int hi = std::min(gl.offHeight, static_cast<int>(std::ceil(height * shrink)));
    const double f = std::min((0.5 * wi - kIdealMargin) / footprint.x(), (0.5 * hi - kIdealMargin) / footprint.y());
    plan.ideal = {wi, hi, f, f, 0.5 * wi - 0.5, 0.5 * hi - 0.5};
    plan.remap.emplace(plan.canvas, plan.ideal, lens, /*ideal_bottom_up=*/true);
    return plan;
  }

  const RenderPlan& plan(int camera, Resolution r, bool distorted) {
    const auto key = std::make_tuple(camera, resolution_index(r), distorted && !lenses[camera].is_identity());
    auto it = plans.find(key);
    if (it == plans.end()) it = plans.emplace(key, make_plan(camera, r, std::get<2>(key))).first;
    return it->second;
  }

  /// Renders the ideal pinhole image of `plan` into ideal_pixels (bottom row first).
  void render_ideal(int camera, const RenderPlan& plan) {
    make_current();
    mjr_setBuffer(mjFB_OFFSCREEN, &gl);
    mj_camlight(m, d);  // World::forward_kinematics() runs mj_kinematics only, which leaves cameras stale
    mjvCamera view;
    mjv_defaultCamera(&view);
    view.type = mjCAMERA_FIXED;
    view.fixedcamid = camera;
    mjv_updateScene(m, d, &option, nullptr, &view, mjCAT_ALL, &scene);
    // mjr_render: vertical extent from the frustum, horizontal from the viewport's aspect ratio (square
    // pixels); so fy = fx = (h/2) near / top.
    for (auto& eye : scene.camera) {
      eye.frustum_center = 0.0f;
      eye.frustum_top = static_cast<float>(eye.frustum_near * 0.5 * plan.ideal.height / plan.ideal.fy);
      eye.frustum_bottom = -eye.frustum_top;
    }
    const mjrRect viewport{0, 0, plan.ideal.width, plan.ideal.height};
    mjr_render(viewport, &scene, &gl);
    mjr_readPixels(ideal_pixels.data(), nullptr, viewport, &gl);
  }

  void render(int camera, Resolution r, bool distorted, unsigned char* rgb) {
    check_thread();
    const RenderPlan& p = plan(camera, r, distorted);
    render_ideal(camera, p);
    const cv::Mat ideal(p.ideal.height, p.ideal.width, CV_8UC3, ideal_pixels.data());
    cv::Mat out(r.height, r.width, CV_8UC3, rgb);
    cv::Mat& canvas = p.supersample == 1 ? out : canvas_scratch;
    if (p.supersample != 1) canvas_scratch.create(p.canvas.height, p.canvas.width, CV_8UC3);
    if (p.remap)
      p.remap->apply(ideal, canvas);
    else
      cv::flip(ideal, canvas, 0);
    if (p.supersample != 1) cv::resize(canvas_scratch, out, out.size(), 0.0, 0.0, cv::INTER_AREA);
  }

  /// Camera pose in the vision convention; refreshes MuJoCo's derived camera poses first.
  Eigen::Isometry3d camera_to_world(int camera) const { return world.camera_pose(camera); }
};

CameraRenderer::CameraRenderer(World& world, RendererOptions options) : impl_(std::make_unique<Impl>(world, options)) {}

CameraRenderer::~CameraRenderer() = default;

std::vector<std::string> CameraRenderer::camera_names() const {
  std::vector<std::string> names;
  for (int c = 0; c < impl_->m->ncam; ++c) names.emplace_back(mj_id2name(impl_->m, mjOBJ_CAMERA, c));
  return names;
}

Resolution CameraRenderer::offscreen_size() const { return {impl_->gl.offWidth, impl_->gl.offHeight}; }

const RendererOptions& CameraRenderer::options() const { return impl_->options; }

const RadialDistortion& CameraRenderer::distortion(const std::string& camera) const {
  return impl_->lenses[impl_->camera_id(camera)];
}

void CameraRenderer::set_distortion(const std::string& camera, const RadialDistortion& lens) {
  const int id = impl_->camera_id(camera);
  if (!std::isfinite(lens.k1) || !std::isfinite(lens.k2))
    throw std::invalid_argument("lens distortion coefficients must be finite");
  try {  // the corners of the largest supported image are where the lens is most strained
    (void)ideal_footprint(impl_->output_intrinsics(id, supported_resolutions().back()), lens);
  } catch (const std::domain_error& e) {
    throw std::invalid_argument("camera '" + camera + "': " + e.what());
  }
  impl_->lenses[id] = lens;
  for (auto it = impl_->plans.begin(); it != impl_->plans.end();)
    it = std::get<0>(it->first) == id ? impl_->plans.erase(it) : std::next(it);
}

PinholeIntrinsics CameraRenderer::intrinsics(const std::string& camera, Resolution resolution) const {
  const int id = impl_->camera_id(camera);
  impl_->resolution_index(resolution);
  return impl_->output_intrinsics(id, resolution);
}

PinholeIntrinsics CameraRenderer::ideal_intrinsics(const std::string& camera, Resolution resolution) {
  return impl_->plan(impl_->camera_id(camera), resolution, true).ideal;
}

Eigen::Isometry3d CameraRenderer::camera_to_world(const std::string& camera) const {
  return impl_->camera_to_world(impl_->camera_id(camera));
}

void CameraRenderer::render(const std::string& camera, Resolution resolution, unsigned char* rgb, bool distorted) {
  impl_->render(impl_->camera_id(camera), resolution, distorted, rgb);
}

std::vector<unsigned char> CameraRenderer::render(const std::string& camera, Resolution resolution, bool distorted) {
  const int id = impl_->camera_id(camera);
  impl_->resolution_index(resolution);
  std::vector<unsigned char> rgb(static_cast<size_t>(resolution.width) * resolution.height * 3);
  impl_->render(id, resolution, distorted, rgb.data());
  return rgb;
}

std::optional<Eigen::Vector2d> CameraRenderer::project(const std::string& camera, const Eigen::Vector3d& world_point,
                                                       Resolution resolution, bool distorted) const {
  const PinholeIntrinsics k = intrinsics(camera, resolution);
  const int id = impl_->camera_id(camera);
  const Eigen::Vector3d p = impl_->camera_to_world(id).inverse() * world_point;
  if (p.z() <= 0.0) return std::nullopt;
  Eigen::Vector2d normalised = p.head<2>() / p.z();
  if (distorted) {
    const RadialDistortion& lens = impl_->lenses[id];
    if (normalised.norm() >= lens.max_monotonic_radius()) return std::nullopt;
    normalised = distort(lens, normalised);
  }
  return k.to_pixel(normalised);
}

}  // namespace nico::sim
