cmake_minimum_required(VERSION 3.18)
# The version comes from pyproject.toml when scikit-build-core drives the build.
if(NOT DEFINED SKBUILD_PROJECT_VERSION)
  set(SKBUILD_PROJECT_VERSION 0.0.0)
endif()
project(nico VERSION ${SKBUILD_PROJECT_VERSION} LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

option(NICO_BUILD_TESTS "Build the GoogleTest suites in tests/cpp" ON)
option(NICO_BUILD_BENCH "Build the C++ benchmarks in bench/" ON)
if(SKBUILD)
  set(NICO_BUILD_PYTHON ON)  # scikit-build-core drives the build: the extension is the point
else()
  option(NICO_BUILD_PYTHON "Build the nico._core pybind11 module" OFF)
endif()

# Debian packages, found the standard way (README lists them; scripts/setup.sh installs them).
find_package(Eigen3 REQUIRED NO_MODULE)  # no version: Eigen 5 configs refuse a 3.x request
find_package(mujoco 2.2 REQUIRED)         # libmujoco-dev; its config needs libqhull-dev
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc calib3d)
find_package(Threads REQUIRED)
find_package(tomlplusplus 3 CONFIG REQUIRED)  # libtomlplusplus-dev: robot.toml, the robot described by data
find_package(CLI11 CONFIG REQUIRED)  # libcli11-dev, header-only: the binaries' command lines
find_package(PkgConfig REQUIRED)
pkg_check_modules(LCM REQUIRED IMPORTED_TARGET lcm)        # Debian's LCM ships pkg-config only
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)  # headless OpenGL for the cameras
if(NICO_BUILD_PYTHON)
  find_package(Python COMPONENTS Interpreter Development.Module REQUIRED)
else()
  find_package(Python COMPONENTS Interpreter REQUIRED)
endif()
include(NicoLcm)

add_subdirectory(lcmtypes)
add_subdirectory(cpp)

if(NICO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests/cpp)
endif()
if(NICO_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# Data files travel in the wheel; an editable install reads them from the source tree instead.
if(SKBUILD)
  install(DIRECTORY models/ DESTINATION nico/models)
  install(DIRECTORY lcmtypes/ DESTINATION nico/lcmtypes FILES_MATCHING PATTERN "*.lcm")
endif()
