%YAML:1.0
---
# Radial distortion on normalised coordinates, thesis Eq. 4.1: x' = x (1 + K1 r^2 + K2 r^4); OpenCV order [k1 k2 p1 p2 k3] with p1 = p2 = k3 = 0. Pixel centres at integer coordinates.
# Eye frame: origin at the left camera focal point, X toward the right camera, Y down, Z forward; mm. X_right = R X_eye + T.
nico_camera_format: 1
image_width: 640
image_height: 480
left_camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 3.7646617214311482e+02, 0., 3.2009820942269289e+02, 0.,
       3.7647412498779880e+02, 2.3939430642442250e+02, 0., 0., 1. ]
left_distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -2.4970988459651536e-01, 7.9107132100320221e-02, 0., 0., 0. ]
right_camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 3.7676695435582411e+02, 0., 3.1927398378393235e+02, 0.,
       3.7672983592906076e+02, 2.3909480347396538e+02, 0., 0., 1. ]
right_distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -2.5044070390286866e-01, 8.0280646923503493e-02, 0., 0., 0. ]
R: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 9.9999810871625072e-01, 5.4133706184299851e-05,
       1.9441279442076907e-03, -5.5560870086934505e-05,
       9.9999972904690260e-01, 7.3404298992524829e-04,
       -1.9440876809726595e-03, -7.3414961908181036e-04,
       9.9999784077138165e-01 ]
T: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ -4.4927068708021601e+01, 3.1545099499424779e-02,
       2.1742411379596377e-01 ]
baseline_mm: 4.4927605890297073e+01
