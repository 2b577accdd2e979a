# Standalone binaries (installed into the venv's bin/ by the Python build too).

# Their command lines: CLI11 in one style, with the options they share.
add_library(nico_command_line STATIC command_line.cpp)
target_include_directories(nico_command_line PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(nico_command_line PUBLIC CLI11::CLI11)

add_executable(nico-lcm-echo nico_lcm_echo.cpp)
target_link_libraries(nico-lcm-echo PRIVATE nico::runtime nico_command_line)

# Where the binaries find models/ (no MuJoCo: shared by the sim and the reach nodes).
add_library(nico_app_paths STATIC app_paths.cpp)
target_include_directories(nico_app_paths PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(nico_app_paths PUBLIC nico::body)
target_compile_definitions(nico_app_paths PRIVATE NICO_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")

add_executable(nico-reach nico_reach.cpp)
target_link_libraries(nico-reach PRIVATE nico::reach_node nico_app_paths nico_command_line)

add_executable(nico-sim nico_sim.cpp)
target_link_libraries(nico-sim PRIVATE nico::sim_nodes nico_app_paths nico_command_line)
add_executable(nico-calibrate nico_calibrate.cpp)
target_link_libraries(nico-calibrate PRIVATE nico::sim nico::runtime nico_app_paths nico_command_line)

if(SKBUILD)
  install(TARGETS nico-lcm-echo nico-sim nico-calibrate nico-reach DESTINATION ${SKBUILD_SCRIPTS_DIR})
endif()
