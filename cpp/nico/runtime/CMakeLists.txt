# Runtime: LCM transport and message codecs, the fixed-rate loop, freshness checks, and the
# LCM motor driver.
add_library(nico_runtime STATIC lcm_bus.cpp message_codec.cpp message_echo.cpp)
add_library(nico::runtime ALIAS nico_runtime)
target_include_directories(nico_runtime PUBLIC ${PROJECT_SOURCE_DIR}/cpp)
target_link_libraries(nico_runtime PUBLIC nico::lcmtypes PkgConfig::LCM Threads::Threads)
target_sources(nico_runtime PRIVATE
  clock.cpp fixed_rate_executor.cpp freshness.cpp paced_driver.cpp
  calibration_message.cpp loop_stats_message.cpp lcm_motor_driver.cpp event_log.cpp)
target_link_libraries(nico_runtime PUBLIC nico::drivers)
