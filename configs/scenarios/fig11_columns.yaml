# Fig. 11 of the paper: three columns blocking the way. The paper prints no
# coordinates for this case ("three column obstacles block the way of AUV"), so the
# layout is ours: a wall of three floor-standing columns across the straight line from
# start to target, 0.12 m apart (too narrow for the 0.34 m wide hull), their tops
# 1.8 m below the surface. A vehicle that sees only horizontal parallax must go
# around the wall's ends; with the vertical pair it can pass over the tops.
# Start, target, buoys and channel are those of paper_sim.yaml.
name: fig11_columns
description: >
  Three columns C1-C3 (radius 1 m, 2.2 m tall) in a row across the start-target line.

start:
  position: [0, 0, -3]          # paper (Section IV-A)
  yaw: 0.785398163              # ours: facing the target, so the wall is straight ahead
  velocity: [0, 0, 0, 0]
target:
  position: [10, 9.5, -1]       # paper (Section IV-A)
  tolerance: 0.5

floor_z: -4
surface_z: 0
bounds:
  min: [-3, -3, -4]
  max: [13, 13, 0]
sensing_range: 5

buoys:
  - {name: B1, position: [5, 2, 0]}
  - {name: B2, position: [4, 7.5, 0]}
  - {name: B3, position: [10, 9.5, 0]}

obstacles:                      # ours: the paper gives no coordinates for Fig. 11
  - {name: C1, type: column, position: [3.5, 6.5], radius: 1, height: 2.2}
  - {name: C2, type: column, position: [5, 5], radius: 1, height: 2.2}
  - {name: C3, type: column, position: [6.5, 3.5], radius: 1, height: 2.2}

channel:
  acoustic: {source_level_db: -50, spreading_exponent: 3.95, frequency_khz: 25, noise_mode: constant, noise_db: -100}
  shadowing: {sigma_db: 3.3419, correlation_length: 2}
  multipath_sigma_db: 1
