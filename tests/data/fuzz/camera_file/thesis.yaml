%YAML:1.0
---
image_width: 640
image_height: 480
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 5.9503000000000000e+02, 0., 3.1120000000000000e+02, 0.,
       5.9944000000000005e+02, 2.3744000000000000e+02, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ 3.8659999999999997e-02, 2.1619999999999999e-01,
       -3.7799999999999999e-03, -4.4999999999999999e-04,
       -1.0301400000000001e+00 ]
