# Drivers: the MotorDriver interface and encoder-limit calibration. No simulator, no LCM.
add_library(nico_drivers STATIC
  motor_driver.cpp joint_table.cpp calibrated_joints.cpp calibration_plan.cpp joint_calibrator.cpp calibration.cpp)
add_library(nico::drivers ALIAS nico_drivers)
target_include_directories(nico_drivers PUBLIC ${PROJECT_SOURCE_DIR}/cpp)
target_link_libraries(nico_drivers PUBLIC Eigen3::Eigen nico::body)
