# Vision: camera model, lookup-table undistortion, colour blobs, triangulation. OpenCV and Eigen only
# (no MuJoCo, no LCM).
add_library(nico_vision STATIC
  camera_model.cpp
  stereo_rig.cpp
  camera_io.cpp
  undistort_lut.cpp
  colour.cpp
  colour_blob.cpp
  triangulation.cpp
  sphere_projection.cpp
  analytic_perception.cpp
  stereo_pipeline.cpp
  synthetic.cpp
  facial_features.cpp
  head_pose.cpp)
add_library(nico::vision ALIAS nico_vision)
target_include_directories(nico_vision PUBLIC ${PROJECT_SOURCE_DIR}/cpp)
target_link_libraries(nico_vision PUBLIC Eigen3::Eigen opencv_core opencv_imgproc opencv_calib3d)
