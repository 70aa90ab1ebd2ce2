# DQN (Mnih et al. 2015, with the double-DQN target) on the paper's scenario: the
# discrete-action baseline of the paper's Fig. 13. Vehicle, thrusters, sensors,
# observation and reward are those of configs/paper.yaml (the vehicle's defaults are
# Table II's values); only the learner differs. Its actions are Q-learning's 27 wrenches
# (configs/paper_qlearning.yaml): surge, heave and yaw each at -tau_max, 0 or +tau_max.
scenario: scenarios/paper_sim.yaml
seed: 1
method: dqn

env:
  observation: general

reward:                  # as configs/paper.yaml
  k1: 0.7
  k2: 0.01
  k3: 10
  snr_threshold_db: 25
  collision_penalty: 1000
  bounds_penalty: 1000

dqn:
  action_levels: [3, 1, 3, 3]   # tau_u, tau_v (held at 0), tau_w, tau_r: 27 actions
  hidden: [128, 128]
  batch_size: 64
  gamma: 0.99
  lr: 1.0e-4             # with 5e-4 and tau 0.005 Q diverged (docs/MODEL.md)
  tau: 0.001             # soft target update per gradient step
  double_q: true
  huber_delta: 1.0
  reward_scale: 0.01     # as configs/paper.yaml's DDPG
  max_grad_norm: 10
  replay_capacity: 200000
  warmup_steps: 2000     # uniform random actions first
  update_every: 1
  gradient_steps: 1
  epsilon: {start: 1.0, end: 0.05, decay_steps: 30000}
  shaping: {scale: 70, entries: [0, 1, 2]}   # ours: as configs/paper.yaml's DDPG

train:                   # Table II's budget, as for DDPG
  max_episodes: 1500
  checkpoint_every_episodes: 50
  eval_every_episodes: 25  # ours: validate the greedy policy and keep the best, as for DDPG
  eval_episodes: 10
