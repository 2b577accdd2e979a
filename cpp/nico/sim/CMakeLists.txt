# Sim: the MuJoCo 2.2 world. The only library that includes MuJoCo.
add_library(nico_sim STATIC world.cpp camera_renderer.cpp lens_distortion.cpp)
add_library(nico::sim ALIAS nico_sim)
target_include_directories(nico_sim PUBLIC ${PROJECT_SOURCE_DIR}/cpp)
target_link_libraries(nico_sim PUBLIC mujoco::mujoco nico::drivers nico::body Eigen3::Eigen)
# Cameras: OSMesa offscreen rendering, OpenCV remap for the lens distortion.
target_link_libraries(nico_sim PUBLIC opencv_core PRIVATE PkgConfig::OSMESA opencv_imgproc ${CMAKE_DL_LIBS})
# The simulated robot: motors with encoders behind drivers::MotorDriver, gyro, scene, truth.
target_sources(nico_sim PRIVATE
  mujoco_errors.cpp robot_check.cpp head_frames.cpp motor_spec.cpp motor_model.cpp gyro.cpp scene.cpp sim_truth.cpp simulator.cpp sim_motor_driver.cpp)
