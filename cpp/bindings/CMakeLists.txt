# nico._core: the pybind11 module, one small file per concern.
find_package(pybind11 CONFIG REQUIRED)
pybind11_add_module(_core module.cpp body.cpp learning.cpp sim.cpp sim_camera.cpp runtime.cpp)
target_link_libraries(_core PRIVATE nico::learning nico::vision nico::sim nico::runtime)
target_compile_definitions(_core PRIVATE
  NICO_VERSION="${PROJECT_VERSION}"
  NICO_LCM_VERSION="${LCM_VERSION}"
  NICO_OPENCV_VERSION="${OpenCV_VERSION}")
# The vision bindings, one file per concern.
target_sources(_core PRIVATE vision.cpp vision_common.cpp vision_camera.cpp vision_undistort.cpp vision_blobs.cpp
  vision_stereo.cpp vision_timing.cpp vision_synthetic.cpp vision_head_pose.cpp)
# The drivers bindings (MotorDriver, calibration).
target_sources(_core PRIVATE drivers.cpp)
target_link_libraries(_core PRIVATE nico::drivers)
target_sources(_core PRIVATE control.cpp control_options.cpp presets.cpp gyro_integrator.cpp)
target_link_libraries(_core PRIVATE nico::control)
target_sources(_core PRIVATE nodes.cpp)
target_link_libraries(_core PRIVATE nico::sim_nodes nico::reach_node)
install(TARGETS _core DESTINATION nico)
