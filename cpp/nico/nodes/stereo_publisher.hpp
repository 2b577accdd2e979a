#pragma once
/// nico-sim's stereo camera stream: renders the two peripheral cameras (with their lens distortion)
/// every few ticks and publishes the pair as stereo_image_t on NICO_STEREO.

#include <memory>
#include <string>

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

}  // namespace nico::nodes
