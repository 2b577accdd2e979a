# Body: the robot described by data (robot.toml beside its MJCF). No MuJoCo, no LCM.
add_library(nico_body STATIC robot_description.cpp)
add_library(nico::body ALIAS nico_body)
target_include_directories(nico_body PUBLIC ${PROJECT_SOURCE_DIR}/cpp)
target_link_libraries(nico_body PRIVATE tomlplusplus::tomlplusplus)
