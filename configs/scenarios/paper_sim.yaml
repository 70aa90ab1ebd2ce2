# The simulation scenario of the paper's Section IV-A (Fig. 9).
# Frame: inertial, x and y horizontal, z up, water surface at z = 0; metres.
# "paper" marks numbers printed in the paper; "ours" marks our choices where it is silent.
name: paper_sim
description: >
  Section IV-A of the paper: start [0, 0, -3], three surface buoys, target
  [10, 9.5, -1], spheres S1-S2 and columns C1-C5. Columns stand on the floor.

start:
  position: [0, 0, -3]          # paper: initial state [0, 0, -3, 0, 0, 0, 0, 0]
  yaw: 0                        # paper
  velocity: [0, 0, 0, 0]        # paper: [u, v, w, r]
target:
  position: [10, 9.5, -1]       # paper: X_target = [10, 9.5, -1, 0, ...]
  tolerance: 0.5                # ours: reached within 0.5 m

floor_z: -4                     # ours: the paper does not state the depth (docs/MODEL.md)
surface_z: 0                    # paper: buoys float at z = 0
bounds:                         # ours: the field of Fig. 9(b) with 3 m of margin
  min: [-3, -3, -4]
  max: [13, 13, 0]
sensing_range: 5                # ours: obstacles within 5 m form Omega_k (Definition 1)

buoys:                          # paper: P_B,1..3
  - {name: B1, position: [5, 2, 0]}
  - {name: B2, position: [4, 7.5, 0]}
  - {name: B3, position: [10, 9.5, 0]}

obstacles:
  # Spheres [x, y, z, rho] (paper).
  - {name: S1, type: sphere, center: [3, 7, -1.3], radius: 1}
  - {name: S2, type: sphere, center: [8, 3, -0.3], radius: 1.2}
  # Columns [x, y, rho, h] (paper), read as cylinders rising h from the floor (ours).
  - {name: C1, type: column, position: [1, 3], radius: 1, height: 2}
  - {name: C2, type: column, position: [3, 0.5], radius: 0.7, height: 2.7}
  - {name: C3, type: column, position: [5, 5], radius: 1, height: 1.7}
  - {name: C4, type: column, position: [8, 3], radius: 1.2, height: 1.5}
  - {name: C5, type: column, position: [8.5, 6], radius: 1, height: 2.5}

channel:                        # the true channel of eq. (2)
  acoustic:
    source_level_db: -50        # paper: theta* = [K_dB, k#] = [-50, 3.95]
    spreading_exponent: 3.95    # paper
    frequency_khz: 25           # ours: a common acoustic-modem carrier
    noise_mode: constant
    noise_db: -100              # paper: epsilon = -100 dBm (absorption over < 20 m is ~0.1 dB)
  shadowing:
    sigma_db: 3.3419            # paper: sigma_SH, read as a standard deviation in dB
    correlation_length: 2       # ours
  multipath_sigma_db: 1         # ours
