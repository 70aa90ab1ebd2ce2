# Tabular Q-learning on the paper's scenario: the paper's Fig. 13 baseline. As
# configs/paper_dqn.yaml (same vehicle, observation, reward, 81 discrete wrenches), with
# a table over a regular grid of the `general` observation instead of a network.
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
  action_levels: 3
  alpha: 0.1
  gamma: 0.99
  reward_scale: 0.01
  #      tx   ty   tz    u    v    w    r   θHl  θHr  θVu  θVd sonar snr
  bins: [8,   7,   3,   3,   1,   1,   3,   2,   2,   1,   1,   2,   2]
  low:  [-2, -7, -1.5, -0.5, -1, -1, -0.6, 0,   0,   0,   0,   0,  -1]
  high: [14,  7,  1.5, 1.5,  1,  1,  0.6, 1,   1,   1,   1,   1,   1]
  epsilon: {start: 1.0, end: 0.05, decay_steps: 100000}

train:
  max_episodes: 1500
  max_episode_steps: 800
  checkpoint_every_episodes: 50
