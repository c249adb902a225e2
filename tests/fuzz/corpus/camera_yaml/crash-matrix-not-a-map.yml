%YAML:1.0
---
image_width: 320
image_height: 240
camera_matrix: !!opencv-matrix
   row., 119.5, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ 0., 0., 0., 0. ]
