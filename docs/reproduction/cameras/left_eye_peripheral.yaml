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
   data: [ 3.7646617214316393e+02, 0., 3.2009820942279680e+02, 0.,
       3.7647412498785502e+02, 2.3939430642455412e+02, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -2.4970988459639046e-01, 7.9107132100181596e-02, 0., 0., 0. ]
