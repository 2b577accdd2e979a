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
   data: [ 3.7646617214316393e+02, 0., 3.2009820942279680e+02, 0.,
       3.7647412498785502e+02, 2.3939430642455412e+02, 0., 0., 1. ]
left_distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -2.4970988459639046e-01, 7.9107132100181596e-02, 0., 0., 0. ]
right_camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 3.7676695435579967e+02, 0., 3.1927398378394736e+02, 0.,
       3.7672983592903893e+02, 2.3909480347397178e+02, 0., 0., 1. ]
right_distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -2.5044070390287226e-01, 8.0280646923458154e-02, 0., 0., 0. ]
R: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 9.9999810871625039e-01, 5.4133706188665330e-05,
       1.9441279443663006e-03, -5.5560870092054006e-05,
       9.9999972904690237e-01, 7.3404299025059839e-04,
       -1.9440876811312477e-03, -7.3414961940717867e-04,
       9.9999784077138110e-01 ]
T: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ -4.4927068707995467e+01, 3.1545099502379902e-02,
       2.1742411371212039e-01 ]
baseline_mm: 4.4927605890270534e+01
