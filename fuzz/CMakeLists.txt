# libFuzzer harnesses: the project's own libraries built again with clang, coverage and sanitizers.
# Configured and built by scripts/fuzz.sh into build/fuzz (never part of the main build).
cmake_minimum_required(VERSION 3.18)
project(nico_fuzz LANGUAGES C CXX)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz build needs clang (libFuzzer): configure with CC=clang CXX=clang++")
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

# Everything below, the project's libraries included, gets coverage and the sanitizers; only the
# harness executables link libFuzzer's main.
set(NICO_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
add_compile_options(${NICO_FUZZ_SANITIZERS} -fsanitize=fuzzer-no-link -g)
add_link_options(-fsanitize=address,undefined)

# The whole project as a subdirectory: its own CMake files, targets built only when a harness needs them.
get_filename_component(NICO_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)
set(NICO_BUILD_TESTS OFF CACHE BOOL "" FORCE)
add_subdirectory(${NICO_ROOT} nico EXCLUDE_FROM_ALL)

function(nico_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

nico_fuzzer(fuzz_lcm_decode nico::runtime)
nico_fuzzer(fuzz_reach_node nico::reach_node nico_app_paths)
nico_fuzzer(fuzz_sim_node nico::sim_nodes nico_app_paths)
nico_fuzzer(fuzz_model_io nico::learning)
nico_fuzzer(fuzz_camera_yaml nico::vision)
