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
   data: [ 3.7646617214316359e+02, 0., 3.2009820942279606e+02, 0.,
       3.7647412498785462e+02, 2.3939430642455221e+02, 0., 0., 1. ]
left_distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -2.4970988459639193e-01, 7.9107132100183539e-02, 0., 0., 0. ]
right_camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 3.7676695435582423e+02, 0., 3.1927398378393241e+02, 0.,
       3.7672983592906093e+02, 2.3909480347396544e+02, 0., 0., 1. ]
right_distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -2.5044070390286888e-01, 8.0280646923503576e-02, 0., 0., 0. ]
R: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 9.9999810871625028e-01, 5.4133706191000295e-05,
       1.9441279444234192e-03, -5.5560870094441297e-05,
       9.9999972904690237e-01, 7.3404299025778188e-04,
       -1.9440876811883646e-03, -7.3414961941436975e-04,
       9.9999784077138099e-01 ]
T: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ -4.4927068708001521e+01, 3.1545099504146086e-02,
       2.1742411373842108e-01 ]
baseline_mm: 4.4927605890276716e+01
