scenario: scenario.yaml
seed: 3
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
  observation: general
  tau_max: [80, 80, 80, 40]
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
  sphere_n_lat: 4
  sphere_n_lon: 6
  column_n_theta: 6
  column_n_z: 2
  column_cap_rings: 0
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
  disk_range: 4.3
  sonar_scale: 0.3
  collision_penalty: 1000
  bounds_penalty: 1000
  goal_bonus: 0
method: qlearning
qlearning:
  action_levels: [3, 1, 3, 3]
  alpha: 0.1
  gamma: 0.99
  reward_scale: 1
  initial_q: 0
  bins: [4, 3, 3, 2, 1, 3, 3, 2, 2, 1, 1, 1, 1]
  low: [0, -3, -1, 0, -1, -0.3, -0.3, 0, 0, 0, 0, 0, -1]
  high: [12, 3, 1, 1, 1, 0.3, 0.3, 1, 1, 1, 1, 1, 1]
  max_states: 2000000
  epsilon:
    start: 1
    end: 0.05
    decay_steps: 100
train:
  max_episodes: 4
  max_episode_steps: 40
  max_env_steps: 100
  checkpoint_every_steps: 0
  checkpoint_every_episodes: 0
