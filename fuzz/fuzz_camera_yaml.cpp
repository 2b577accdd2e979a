/// The camera and stereo-rig file readers (vision/camera_io, OpenCV FileStorage) on arbitrary file contents.
/// Properties: a defective file throws VisionError (nothing else, no sanitizer report); a file that loads saves to
/// a file that loads again.

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <string>

#include "fuzz_util.hpp"
#include "nico/vision/camera_io.hpp"
#include "nico/vision/error.hpp"

namespace {

std::string temp_path(const char* name) {
  return "/tmp/nico-fuzz-" + std::to_string(::getpid()) + "-" + name + ".yaml";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  using namespace nico::vision;
  static const std::string input = temp_path("in"), saved = temp_path("saved");
  static const int cleanup = std::atexit([] { std::remove(input.c_str()), std::remove(saved.c_str()); });
  (void)cleanup;
  std::ofstream(input, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), size);
  std::optional<CameraModel> camera;
  std::optional<StereoRig> rig;
  try {
    camera = load_camera_yaml(input);
  } catch (const VisionError&) {
  }
  try {
    rig = load_stereo_yaml(input);
  } catch (const VisionError&) {
  }
  try {
    if (camera) save_camera_yaml(saved, *camera), load_camera_yaml(saved);
    if (rig) save_stereo_yaml(saved, *rig), load_stereo_yaml(saved);
  } catch (const VisionError& e) {
    nico::fuzz::fail(std::string("a loaded camera or rig saves to a file that does not load: ") + e.what());
  }
  return 0;
}
