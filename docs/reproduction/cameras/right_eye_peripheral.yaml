%YAML:1.0
---
# Radial distortion on normalised coordinates, thesis Eq. 4.1: x' = x (1 + K1 r^2 + K2 r^4); OpenCV order [k1 k2 p1 p2 k3] with p1 = p2 = k3 = 0. Pixel centres at integer coordinates.
nico_camera_format: 1
image_width: 640
image_height: 480
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 3.7676695435579967e+02, 0., 3.1927398378394736e+02, 0.,
       3.7672983592903893e+02, 2.3909480347397178e+02, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -2.5044070390287226e-01, 8.0280646923458154e-02, 0., 0., 0. ]
