# Fig. 18: the obstacle-dense pool trial with the SNR considered: DDPG against tabular
# Q-learning [19] and DQN [20], all with parallax H+V and the SNR predictor. The paper:
# DDPG has the shortest path (8.61 m), the fewest time steps and the least energy.
#   auvplan experiment configs/experiments/fig18_pool_dense_snr.yaml --out experiments/fig18 --jobs 2
name: fig18_pool_dense_snr
title: "Fig. 18: pool, three obstacles, SNR considered: DDPG against Q-learning and DQN"
base_config: ../paper.yaml
seeds: 10
scenarios:
  - {name: pool_dense, file: ../scenarios/pool_dense.yaml}
evaluation: {episodes: 20, seed: 1, keep_episodes: 1, which: best}
methods:
  - name: ddpg
    label: "DDPG (ours: TD3, penalties, shaping, general obs., best snapshot), parallax H+V, SNR predictor"
    overrides: {method: ddpg}
    paper: {success_path_length_m_mean: 8.61}
  - name: dqn
    label: "DQN [20] (ours: double-DQN target, Huber loss, best on validation)"
    base_config: ../paper_dqn.yaml
  - name: qlearning
    label: "Q-learning [19] (ours: grid over the general observation, best on validation)"
    base_config: ../paper_qlearning.yaml
claims:
  - {metric: success_path_length_m_mean, lower: ddpg, than: dqn, source: "Fig. 18(a): 8.61 m, the shortest"}
  - {metric: success_path_length_m_mean, lower: ddpg, than: qlearning, source: "Fig. 18(a)"}
  - {metric: success_steps_mean, lower: ddpg, than: dqn, source: "Fig. 18(g): least time"}
  - {metric: success_steps_mean, lower: ddpg, than: qlearning, source: "Fig. 18(g)"}
  - {metric: success_energy_mean, lower: ddpg, than: dqn, source: "Fig. 18(g): least energy"}
  - {metric: success_energy_mean, lower: ddpg, than: qlearning, source: "Fig. 18(g)"}
notes: >
  Fig. 18(f)'s "the maximum SNR is larger than the threshold" is the SNR >= th column.
