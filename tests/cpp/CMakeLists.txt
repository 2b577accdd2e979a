# GoogleTest suites, one executable per concern, registered with ctest.
find_package(GTest REQUIRED)
include(GoogleTest)

function(nico_add_gtest name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE NICO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # nico_models.hpp
  # PRE_TEST: discover at ctest time, so building never runs the tests
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST)
endfunction()

nico_add_gtest(test_runtime runtime/test_message_codec.cpp runtime/test_lcm_bus.cpp runtime/test_freshness.cpp
  runtime/test_fixed_rate_executor.cpp)
target_link_libraries(test_runtime PRIVATE nico::runtime)

nico_add_gtest(test_sim_node runtime/test_sim_node.cpp)
target_link_libraries(test_sim_node PRIVATE nico::sim_nodes)
nico_add_gtest(test_lockstep_driver nodes/test_lockstep_driver.cpp)
target_link_libraries(test_lockstep_driver PRIVATE nico::sim_nodes)
nico_add_gtest(test_images_on_request nodes/test_images_on_request.cpp)
target_link_libraries(test_images_on_request PRIVATE nico::sim_nodes)

nico_add_gtest(test_body body/test_robot_description.cpp)
target_link_libraries(test_body PRIVATE nico::sim)

nico_add_gtest(test_drivers drivers/test_calibration.cpp drivers/test_joint_table.cpp)
target_link_libraries(test_drivers PRIVATE nico::drivers)

nico_add_gtest(test_sim sim/test_world.cpp sim/test_simulator.cpp sim/test_gyro.cpp)
target_link_libraries(test_sim PRIVATE nico::sim nico::control)

nico_add_gtest(test_camera sim/test_camera.cpp)
target_link_libraries(test_camera PRIVATE nico::sim)

nico_add_gtest(test_learning learning/test_rbfn.cpp learning/test_ols.cpp learning/test_random_rls.cpp
  learning/test_knee.cpp learning/test_model_io.cpp)
target_link_libraries(test_learning PRIVATE nico::learning)

nico_add_gtest(test_vision vision/test_camera_model.cpp vision/test_camera_io.cpp vision/test_undistort_lut.cpp
  vision/test_colour_blob.cpp vision/test_triangulation.cpp vision/test_analytic_perception.cpp
  vision/test_stereo_pipeline.cpp)
target_link_libraries(test_vision PRIVATE nico::vision)

nico_add_gtest(test_head_pose vision/test_head_pose.cpp)
target_link_libraries(test_head_pose PRIVATE nico::vision)

nico_add_gtest(test_control control/test_itga.cpp control/test_pointing.cpp control/test_reach_controller.cpp
  control/test_gyro_integrator.cpp control/test_head_compensation.cpp control/test_shoulder_estimate.cpp
  control/test_presets.cpp)
target_link_libraries(test_control PRIVATE nico::control)

nico_add_gtest(test_reach_node control/test_reach_node.cpp)
target_link_libraries(test_reach_node PRIVATE nico::reach_node nico::sim)
