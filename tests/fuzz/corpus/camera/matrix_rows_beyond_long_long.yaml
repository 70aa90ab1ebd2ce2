%YAML:1.0
---
image_width: 64
image_height: 48
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 50., 0., 32., 0., 50., 24., 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 444444444444444444444444
   cols: 1
   dt: d
   data: [ -1.1, 0.01, 0.001, 0.0 ]
