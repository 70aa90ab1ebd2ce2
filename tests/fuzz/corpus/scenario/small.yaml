name: small
start: {position: [0, 0, -1], yaw: 0, velocity: [0, 0, 0, 0]}
target: {position: [4, 4, -1], tolerance: 0.5}
floor_z: -2
surface_z: 0
bounds: {min: [-1, -1, -2], max: [5, 5, 0]}
sensing_range: 5
buoys:
  - {name: B1, position: [2, 2, 0]}
obstacles:
  - {name: S1, type: sphere, center: [2, 1, -1], radius: 0.3}
  - {name: C1, type: column, position: [1, 3], radius: 0.2, height: 1}
