%YAML:1.0
image_width: 64
image_height: 48
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: f
   data: [ 40., 0., 32., 0., 40., 24., 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 5
   cols: 1
   dt: f
   data: [ 0.1, -0.05, 0.001, 0.002, 0.01 ]
