%YAML:1.0
---
# The default rig of auvplan (vision/camera_intrinsics.hpp) in OpenCV's calibration layout:
# f = 505 px, centre (320, 240), no distortion; baselines 0.3 m (A-B) and 0.2 m (C-D).
image_width: 640
image_height: 480
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 505., 0., 320., 0., 505., 240., 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   : data: [ 0., 0., 0., 0., 0. ]
baseline_h: 0.3
baseline_v: 0.2
