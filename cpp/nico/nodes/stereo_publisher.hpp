#pragma once
/// nico-sim's stereo camera stream: renders the two peripheral cameras (with their lens distortion)
/// every few ticks, or when asked, and publishes the pair as stereo_image_t on NICO_STEREO.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "nico/runtime/lcm_bus.hpp"
#include "nico/sim/camera_renderer.hpp"
#include "nico/sim/simulator.hpp"

namespace nico::nodes {

/// Parses "WxH" (e.g. "320x240"); throws std::invalid_argument unless it is a supported resolution.
sim::Resolution parse_resolution(const std::string& text);

class StereoPublisher {
 public:
  /// Renders on the calling thread (OSMesa contexts are thread-affine) at up to `rate_hz`, which
  /// must lie in (0, tick rate]; throws std::invalid_argument otherwise.
  StereoPublisher(sim::Simulator& sim, double rate_hz, sim::Resolution resolution);
  /// Called after every simulator tick; publishes on every n-th tick.
  void operator()(sim::Simulator& sim, runtime::LcmBus& bus, int64_t utime);
  int64_t published() const { return published_; }

 private:
  std::shared_ptr<sim::CameraRenderer> renderer_;  // shared: SimNode copies its tick hooks
  sim::Resolution resolution_;
  int every_ticks_;
  int64_t ticks_ = 0;
  int64_t published_ = 0;
};

/// nico-sim's images on request, of the simulator's newest state at the size asked for: each stereo_request_t on
/// NICO_STEREO_REQUEST is answered at once with the peripheral pair on NICO_STEREO, stamped `state_utime()`; each
/// camera_request_t on NICO_CAMERA_REQUEST with that camera's image_t on NICO_CAMERA, stamped with the request's
/// utime. A request of an unsupported size or an unknown camera, or a malformed one, is rejected and counted.
class ImagesOnRequest {
 public:
  /// Subscribes on `bus` until destroyed; `sim` and `bus` must outlive it. Renders on the thread that handles
  /// `bus`.
  ImagesOnRequest(sim::Simulator& sim, runtime::LcmBus& bus, std::function<int64_t()> state_utime);
  ~ImagesOnRequest();
  ImagesOnRequest(const ImagesOnRequest&) = delete;
  ImagesOnRequest& operator=(const ImagesOnRequest&) = delete;

  int64_t published() const { return published_; }
  int64_t rejected() const { return rejected_; }
  const std::string& last_error() const { return last_error_; }
  /// Wall-clock time spent rendering so far [s] (nico-sim holds its clock for it).
  double render_seconds() const { return render_seconds_; }

 private:
  void on_stereo_request(const std::vector<uint8_t>& bytes);
  void on_camera_request(const std::vector<uint8_t>& bytes);
  /// Runs `render`, timing it; a throw is a rejected request.
  void serve(const std::function<void()>& render);

  sim::Simulator& sim_;
  runtime::LcmBus& bus_;
  std::function<int64_t()> state_utime_;
  sim::CameraRenderer renderer_;
  std::vector<int> subscriptions_;
  int64_t published_ = 0, rejected_ = 0;
  double render_seconds_ = 0.0;
  std::string last_error_;
};

}  // namespace nico::nodes
