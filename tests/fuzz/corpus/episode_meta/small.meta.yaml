# Written by auvplan simulate: what `auvplan replay` needs to re-run the episode
# in the CSV beside this file. config and scenario are the resolved files, verbatim.
format: auvplan-episode/1
source: simulate
seed: 1
max_steps: 800
through_contact: false
policy: ""
config: |
  scenario: ""
  seed: 1
  vehicle:
    m_u: 11.5
    m_v: 19.6
    m_w: 19.6
    i_r: 35.3
    k_u: 16
    k_v: 17.8
    k_w: 25.6
    k_r: 25.4
    k_uu: 29.4
    k_vv: 28.3
    k_ww: 26.8
    k_rr: 21.6
    net_buoyancy: 0
    dt: 0.1
    integrator: euler
    hull:
      size: [0.46, 0.34, 0.25]
  thrusters:
    alpha: [0.7853981633974483, 0.7853981633974483, 0.7853981633974483, 0.7853981633974483]
    f_min: [-40, -40, -40, -40, -40, -40]
    f_max: [50, 50, 50, 50, 50, 50]
    weights: [1, 1, 1, 1]
    effort_penalty: 1e-04
    solver: active_set
  env:
    max_steps: 800
    observation: paper
    tau_max: [80, 80, 80, 40]
    sensors:
      cameras_h: true
      cameras_v: true
      sonar: false
    terminate_on_collision: true
    terminate_out_of_bounds: true
    parallax_hold_s: 0
    proximity_sectors: 0
    proximity_range: 3
  cameras:
    intrinsics:
      f_px: 505
      cx: 320
      cy: 240
      width: 640
      height: 480
      k1: 0
      k2: 0
      p1: 0
      p2: 0
    baseline_h: 0.3
    baseline_v: 0.2
    max_visible_distance: 5
    mount_x: 0.23
    visible_distance: range
    window: exact
  sonar:
    half_angle: 0.2617993877991494
    max_range: 10
    mount_x: 0
  surface_grid:
    sphere_n_lat: 12
    sphere_n_lon: 24
    column_n_theta: 24
    column_n_z: 8
    column_cap_rings: 3
  predictor:
    epsilon_db: -100
    trend: gls
    theta_fixed: [-50, 3.95]
    hyper:
      sigma_sh_db: 3.3419
      correlation_length: 2
      sigma_mp_db: 1
    min_range: 0.1
    share_theta: true
    jitter_floor_rel: 1e-10
    pivot_tol_rel: 1e-09
    jitter_max_rel: 0.01
  survey:
    points_per_buoy: 20
    radius: 2
    sample_every: 10
    fit_hyperparameters: false
  reward:
    k1: 0.7
    k2: 0.01
    k3: 10
    snr_threshold_db: 25
    tracking: state
    avoidance: parallax_hv
    comm: predictor
    angle_unit: radians
    disk_range: 4.3
    sonar_scale: 0.3
    collision_penalty: 50
    bounds_penalty: 50
    goal_bonus: 0
  method: ddpg
  ddpg:
    actor_hidden: [256, 256]
    critic_hidden: [256, 256]
    hidden_activation: relu
    final_layer_init: 0.003
    twin_critics: false
    policy_delay: 1
    target_noise: 0
    target_noise_clip: 0.5
    batch_size: 128
    gamma: 0.99
    tau: 0.005
    actor_lr: 0.001
    critic_lr: 0.001
    reward_scale: 1
    max_grad_norm: 0
    replay_capacity: 1000000
    warmup_episodes: 10
    warmup_steps: 0
    warmup_action: policy
    update_every: 50
    gradient_steps: 50
    noise:
      kind: ornstein_uhlenbeck
      theta: 0.15
      sigma: 0.2
      mu: 0
      dt: 0.01
      schedule: constant
      sigma_min: 0
      decay: 0.995
      decay_episodes: 500
    normalize_observations: true
    obs_clip: 10
    obs_eps: 1e-08
    shaping:
      scale: 0
      entries: []
  train:
    max_episodes: 1500
    max_env_steps: 0
    checkpoint_every_steps: 0
    checkpoint_every_episodes: 0
    eval_every_episodes: 0
    eval_episodes: 10
scenario: |
  name: small
  description: ""
  start:
    position: [0, 0, -1]
    yaw: 0
    velocity: [0, 0, 0, 0]
  target:
    position: [4, 4, -1]
    tolerance: 0.5
  floor_z: -2
  surface_z: 0
  bounds:
    min: [-1, -1, -2]
    max: [5, 5, 0]
  sensing_range: 5
  buoys:
    - {name: B1, position: [2, 2, 0]}
  obstacles:
    - {name: S1, type: sphere, center: [2, 1, -1], radius: 0.3}
    - {name: C1, type: column, position: [1, 3], height: 1, radius: 0.2}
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
