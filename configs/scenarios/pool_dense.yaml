# A pool trial modelled on the paper's Fig. 17-19 (obstacle-dense: three obstacles C1-C3).
# The paper prints only results (path lengths 8.03 m with parallax, 8.47 m with
# distance sensing; 8.61 m for DDPG with SNR); every coordinate below is ours.
# Frame: inertial, z up, water surface at z = 0; metres.
name: pool_dense
description: >
  Obstacle-dense pool (after Fig. 17): three columns staggered across the way in a
  10 m x 6 m x 2.5 m pool, two buoys.

start:
  position: [0.5, 1.0, -1.2]    # ours
  yaw: 0.2                      # ours
  velocity: [0, 0, 0, 0]
target:
  position: [8.0, 2.5, -1.2]    # ours: straight line 7.65 m
  tolerance: 0.3                # ours

floor_z: -2.5                   # ours
surface_z: 0
bounds:
  min: [0, 0, -2.5]
  max: [10, 6, 0]
sensing_range: 4                # ours

buoys:                          # ours
  - {name: B1, position: [1, 5.5, 0]}
  - {name: B2, position: [9, 5.5, 0]}

obstacles:                      # ours: C1, C2, C3 as in Fig. 17(d)
  - {name: C1, type: column, position: [2.8, 1.4], radius: 0.3, height: 2.5}
  - {name: C2, type: column, position: [4.6, 2.3], radius: 0.3, height: 2.5}
  - {name: C3, type: column, position: [6.3, 1.7], radius: 0.3, height: 2.5}
