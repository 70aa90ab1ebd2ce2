# The `paper-literal` preset: Algorithm 1 as printed, on the paper's vehicle, reward and
# simulation scenario. One actor and one critic, no policy delay, Table II's learning
# rates, the observation s(k) of Section III, theta* fixed in (3) as Section IV-A gives it,
# and the reward (20) alone: no added collision or bounds penalty, no reward scaling.
# What the paper leaves out (network sizes, delta, the hull, the thrusters, SNR_th, the
# exploration noise's constants) is as in configs/paper.yaml and marked "ours".
# The `ours` preset that learns reliably is configs/paper.yaml (docs/MODEL.md).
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
  observation: paper     # s(k) of Section III as printed
  max_steps: 800         # k_m (Table II)

predictor:
  trend: fixed           # theta* = [K_dB, k#] of Section IV-A in (3), not estimated
  theta_fixed: [-50, 3.95]

reward:                  # eq. (20) alone; Fig. 12 case 2 weights
  k1: 0.7
  k2: 0.01
  k3: 10
  snr_threshold_db: 25   # ours: the paper does not print SNR_th (docs/MODEL.md)
  collision_penalty: 0   # the paper adds none
  bounds_penalty: 0

ddpg:                    # Algorithm 1 with Table II
  actor_hidden: [128, 128]   # ours: the paper prints no sizes
  critic_hidden: [128, 128]
  batch_size: 128        # N
  gamma: 0.99            # gamma
  tau: 0.005             # rho
  actor_lr: 1.0e-3       # gamma_2
  critic_lr: 1.0e-3      # gamma_1
  reward_scale: 1        # the reward as it is
  twin_critics: false    # one critic
  policy_delay: 1        # the actor updates with every critic step
  target_noise: 0
  normalize_observations: false
  replay_capacity: 1000000
  warmup_episodes: 10    # T_e (ours: not printed)
  update_every: 50       # N_p
  gradient_steps: 50     # ours: one gradient step per env step, run in blocks of N_p
  noise:                 # eq. (23): OU in actor units, decaying over episodes
    kind: ornstein_uhlenbeck
    theta: 0.15
    sigma: 0.2
    dt: 1.0              # ours: the paper prints no OU constants
    schedule: exponential
    decay: 0.998
    sigma_min: 0.05

train:
  max_episodes: 1500     # T_m
  checkpoint_every_episodes: 50
  eval_every_episodes: 25  # measured only: the literal method reports its final policy
  eval_episodes: 10
