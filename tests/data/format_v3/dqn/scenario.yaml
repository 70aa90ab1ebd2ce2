name: paper_sim
description: "Section IV-A of the paper: start [0, 0, -3], three surface buoys, target [10, 9.5, -1], spheres S1-S2 and columns C1-C5. Columns stand on the floor.\n"
start:
  position: [0, 0, -3]
  yaw: 0
  velocity: [0, 0, 0, 0]
target:
  position: [10, 9.5, -1]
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
obstacles:
  - {name: S1, type: sphere, center: [3, 7, -1.3], radius: 1}
  - {name: S2, type: sphere, center: [8, 3, -0.3], radius: 1.2}
  - {name: C1, type: column, position: [1, 3], height: 2, radius: 1}
  - {name: C2, type: column, position: [3, 0.5], height: 2.7, radius: 0.7}
  - {name: C3, type: column, position: [5, 5], height: 1.7, radius: 1}
  - {name: C4, type: column, position: [8, 3], height: 1.5, radius: 1.2}
  - {name: C5, type: column, position: [8.5, 6], height: 2.5, radius: 1}
channel:
  acoustic:
    source_level_db: -50
    spreading_exponent: 3.95
    frequency_khz: 25
    noise_mode: constant
    noise_db: -100
    shipping_activity: 0.5
    wind_speed: 0
    noise_bandwidth_hz: 1
    min_range: 0.1
  shadowing:
    sigma_db: 3.3419
    correlation_length: 2
    num_features: 256
  multipath_sigma_db: 1
