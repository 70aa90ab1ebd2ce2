# The `ours` preset: the paper's vehicle and reward (Table II, Section IV-A) on its
# simulation scenario, trained by DDPG with the changes that make it learn (TD3-style
# critics, terminal penalties, the general observation, best-on-validation snapshot);
# each change is marked "ours" below and listed in docs/MODEL.md. Algorithm 1 exactly as
# printed is configs/paper_literal.yaml.
# Every key is optional except where noted; absent keys take the documented defaults
# (auvplan check-config configs/paper.yaml prints them all). SI units, radians.
scenario: scenarios/paper_sim.yaml   # relative to this file
seed: 1

vehicle:                 # Table II (paper)
  m_u: 11.5
  m_v: 19.6
  m_w: 19.6
  i_r: 35.3
  k_u: 16.0
  k_v: 17.8
  k_w: 25.6
  k_r: 25.4
  k_uu: 29.4
  k_vv: 28.3
  k_ww: 26.8
  k_rr: 21.6
  net_buoyancy: 0        # ours: neutrally buoyant
  dt: 0.1                # ours: the paper does not print delta (docs/MODEL.md)
  integrator: euler      # eq. (6)
  hull:
    size: [0.46, 0.34, 0.25]   # ours: BlueROV2-sized box, length x width x height

thrusters:               # ours: BlueROV2-style vectored frame, T200 thrusters at 16 V
  alpha: [0.785398163, 0.785398163, 0.785398163, 0.785398163]   # pi/4
  f_min: [-40, -40, -40, -40, -40, -40]
  f_max: [50, 50, 50, 50, 50, 50]
  weights: [1, 1, 1, 1]
  effort_penalty: 1.0e-4
  solver: active_set

env:
  observation: general   # body-frame target and sectored parallax (docs/MODEL.md); `paper` is s(k) as printed

reward:                  # eq. (20); Fig. 12 case 2 weights
  k1: 0.7
  k2: 0.01
  k3: 10
  snr_threshold_db: 25   # ours: the paper does not print SNR_th (docs/MODEL.md)
  # ours: a crash must cost more than any continuation can (|r| <= ~12 per step,
  # 1 / (1 - gamma) = 100 steps), or ending the episode on an obstacle is the
  # cheapest way out of the tracking cost (docs/MODEL.md, "Terminal penalties").
  collision_penalty: 1000
  bounds_penalty: 1000

ddpg:                    # Algorithm 1 with Table II's preset where it prints one
  actor_hidden: [128, 128]   # ours: the paper prints no sizes; 128-128 learns the task
  critic_hidden: [128, 128]
  batch_size: 128        # N
  gamma: 0.99            # gamma
  tau: 0.005             # rho
  actor_lr: 1.0e-4       # gamma_2 (ours: Table II's 1e-3 makes the actor outrun its critic)
  critic_lr: 1.0e-3      # gamma_1
  reward_scale: 0.01     # ours: Q in a range Adam's step sizes suit (docs/MODEL.md)
  twin_critics: true     # ours: plain DDPG's Q diverges on this task (docs/MODEL.md)
  policy_delay: 2
  normalize_observations: false
  replay_capacity: 1000000
  warmup_episodes: 10    # T_e (ours: not printed)
  update_every: 50       # N_p: every 50 env steps ...
  gradient_steps: 50     # ... run 50 gradient steps (docs/MODEL.md)
  shaping:               # ours: potential-based shaping of what is learned from (Ng et al. 1999):
    scale: 70            # K1 / (1 - gamma), so the learned-from reward is 70 x progress to the target
    entries: [0, 1, 2]   # Phi = -70 ||target in the body frame|| (the general observation's first 3)
  noise:                 # eq. (23): OU in actor units, decaying over episodes
    kind: ornstein_uhlenbeck
    theta: 0.15
    sigma: 0.2
    dt: 1.0              # Lillicrap's per-step process: it explores within a short episode
    schedule: exponential
    decay: 0.998
    sigma_min: 0.05

train:
  max_episodes: 1500     # T_m
  checkpoint_every_episodes: 50
  eval_every_episodes: 25  # ours: validate the deterministic policy and keep the best
  eval_episodes: 10        # validation episodes (held-out channel seeds, never a test seed)
