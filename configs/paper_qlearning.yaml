# Tabular Q-learning on the paper's scenario: the paper's Fig. 13 baseline. As
# configs/paper_dqn.yaml (same vehicle, observation, reward), with a table over a coarse
# regular grid of the `general` observation instead of a network, and 27 wrenches (no
# sway: a table cannot afford 81 actions per cell, and the vehicle steers by yaw).
# Observation entries (src/env/auv_env.cpp): target in the body frame x, y, z (m); body
# velocities u, v, w (m/s), r (rad/s); parallax left, right, up, down (scaled); sonar
# range / max range; (SNR_max - SNR_th) / 10 dB.
scenario: scenarios/paper_sim.yaml
seed: 1
method: qlearning

env:
  observation: general

reward:                  # as configs/paper.yaml
  k1: 0.7
  k2: 0.01
  k3: 10
  snr_threshold_db: 25
  collision_penalty: 1000
  bounds_penalty: 1000

qlearning:
  action_levels: [3, 1, 3, 3]   # tau_u, tau_v (held at 0), tau_w, tau_r: 27 actions
  alpha: 0.1
  gamma: 0.99
  reward_scale: 0.01
  #      tx   ty   tz    u    v    w    r   θHl  θHr  θVu  θVd sonar snr
  bins: [4,   3,   3,   2,   1,   3,   3,   2,   2,   1,   1,   1,   1]
  low:  [0,  -3,  -1,   0,  -1, -0.3, -0.3, 0,   0,   0,   0,   0,  -1]
  high: [12,  3,   1,   1,   1,  0.3,  0.3, 1,   1,   1,   1,   1,   1]
  epsilon: {start: 1.0, end: 0.05, decay_steps: 30000}
  shaping: {scale: 70, entries: [0, 1, 2]}   # ours: as configs/paper.yaml's DDPG

train:
  max_episodes: 1500
  checkpoint_every_episodes: 50
  eval_every_episodes: 25  # ours: validate the greedy policy and keep the best, as for DDPG
  eval_episodes: 10
