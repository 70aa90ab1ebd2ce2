# A policy for water it has never seen: every training episode draws a new scenario
# from the generator below (7-12 spheres and floor-standing columns in a 14 m x 14 m
# field, start and target in opposite corners, three buoys). The vehicle, thrusters
# and cameras are the defaults, which are Table II's values (see configs/paper.yaml),
# with three changes to what the vehicle senses and does (docs/MODEL.md, "Held
# parallax" and "Proximity ring"; the measurements are in data/README.md): a ring of
# 8 range sensors, a 2 s memory of the camera parallax, and a sway wrench of at most
# 20 N so the vehicle mostly moves where its cameras look.
# data/general_policy.auvpol is the snapshot after 3600 episodes of this config.
# Evaluate on unseen scenarios with
#   auvplan evaluate --policy runs/general/policy.auvpol --generator configs/general.yaml --episodes 200 --seed 778
seed: 11

env:
  observation: general   # body-frame quantities: the only preset that transfers between scenarios
  parallax_hold_s: 2      # s: an obstacle that leaves the cameras' window is remembered, fading
  proximity_sectors: 8    # eight 45-degree range cones around the vehicle (ahead, port, astern, ...)
  proximity_range: 3      # m
  tau_max: [80, 20, 80, 40]   # N, N, N, N m: sway limited (the default is 80 N)

reward:                  # eq. (20); Fig. 12 case 2 weights, terminal penalties as configs/paper.yaml
  k1: 0.7
  k2: 0.01
  k3: 10
  snr_threshold_db: 25
  collision_penalty: 1000
  bounds_penalty: 1000

ddpg:                    # as configs/paper.yaml
  actor_hidden: [128, 128]
  critic_hidden: [128, 128]
  batch_size: 128
  gamma: 0.99
  tau: 0.005
  actor_lr: 1.0e-4
  critic_lr: 1.0e-3
  reward_scale: 0.01
  twin_critics: true
  policy_delay: 2
  normalize_observations: false
  warmup_episodes: 10
  update_every: 50
  gradient_steps: 50
  noise: {kind: ornstein_uhlenbeck, theta: 0.15, sigma: 0.2, dt: 1.0, schedule: exponential, decay: 0.998, sigma_min: 0.05}

train:
  max_episodes: 5000
  checkpoint_every_episodes: 50

generator:               # include/auvplan/world/scenario_generator.hpp documents every key
  region_min: [-2, -2]    # the workspace: 2 m of margin around the start and target corners
  region_max: [12, 12]
  floor_z: -4
  surface_z: 0
  min_obstacles: 7        # about the paper field's density (7 in 10 m x 10 m) over 14 m x 14 m
  max_obstacles: 12
  start_min: [0, 0, -3.5]
  start_max: [1.5, 1.5, -2.5]
  target_min: [8.5, 8.5, -2.0]
  target_max: [10, 10, -0.5]
  buoy_count: 3
