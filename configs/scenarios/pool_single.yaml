# A pool trial modelled on the paper's Fig. 14-16 (obstacle-sparse: one obstacle).
# The paper prints only results (path lengths 9.09 m with parallax and 10.29 m with
# distance sensing; closest approach 0.23 m); every coordinate below is ours, sized so
# that the straight start-target line (8.7 m) passes through the obstacle.
# Frame: inertial, z up, water surface at z = 0; metres.
name: pool_single
description: >
  Obstacle-sparse pool (after Fig. 14): one column between start and target in a
  10 m x 6 m x 2.5 m pool, two buoys at the edges.

start:
  position: [0.5, 1.0, -1.2]    # ours
  yaw: 0.23                     # ours: facing the target
  velocity: [0, 0, 0, 0]
target:
  position: [9.0, 3.0, -1.2]    # ours
  tolerance: 0.3                # ours: a pool needs a tighter tolerance

floor_z: -2.5                   # ours: a 2.5 m deep pool
surface_z: 0
bounds:
  min: [0, 0, -2.5]
  max: [10, 6, 0]
sensing_range: 4                # ours

buoys:                          # ours: Fig. 15 shows buoys at the pool's edge
  - {name: B1, position: [1, 5.5, 0]}
  - {name: B2, position: [9, 5.5, 0]}

obstacles:
  - {name: C1, type: column, position: [4.8, 2.0], radius: 0.3, height: 2.5}   # ours: a pipe-like column
