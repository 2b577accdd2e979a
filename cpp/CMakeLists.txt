# One library per concern. learning/control/vision depend on Eigen (and OpenCV) only;
# sim is the only user of MuJoCo; runtime and apps own threads, clocks and LCM.
add_subdirectory(nico/learning)
add_subdirectory(nico/control)
add_subdirectory(nico/vision)
add_subdirectory(nico/body)
add_subdirectory(nico/drivers)
add_subdirectory(nico/sim)
add_subdirectory(nico/runtime)
add_subdirectory(nico/nodes)
add_subdirectory(apps)
if(NICO_BUILD_PYTHON)
  add_subdirectory(bindings)
endif()
