# Fig. 13: Q-learning and DQN (discretised actions) against DDPG on the paper
# scenario: path length and time cost (b), time per step (c), energy (f).
# The baselines start from their own configs (same vehicle, observation, reward and
# budget as configs/paper.yaml; docs/MODEL.md, "The value-based baselines"). Every
# learner is measured on its best snapshot on validation (train.eval_every_episodes).
name: fig13_discrete
title: "Fig. 13: Q-learning and DQN against DDPG"
base_config: ../paper.yaml
seeds: 10
scenarios:
  - {name: paper_sim, file: ../scenarios/paper_sim.yaml}
evaluation: {episodes: 20, seed: 1, keep_episodes: 1, which: best}
methods:
  - name: ddpg
    label: "DDPG (ours: TD3, penalties, shaping, general obs., best snapshot)"
    overrides: {method: ddpg}
  - name: dqn
    label: "DQN [20] (ours: double-DQN target, Huber loss, best on validation)"
    base_config: ../paper_dqn.yaml
  - name: qlearning
    label: "Q-learning [19] (ours: grid over the general observation, best on validation)"
    base_config: ../paper_qlearning.yaml
claims:
  - {metric: success_path_length_m_mean, lower: ddpg, than: dqn, source: "Fig. 13(b)"}
  - {metric: success_path_length_m_mean, lower: ddpg, than: qlearning, source: "Fig. 13(b)"}
  - {metric: success_steps_mean, lower: ddpg, than: dqn, source: "Fig. 13(b)"}
  - {metric: success_steps_mean, lower: ddpg, than: qlearning, source: "Fig. 13(b)"}
  - {metric: success_energy_mean, lower: ddpg, than: dqn, source: "Fig. 13(f)"}
  - {metric: success_energy_mean, lower: ddpg, than: qlearning, source: "Fig. 13(f)"}
notes: >
  Fig. 13(c)'s time per step is the planner's; our `train us/step` is training wall time
  per environment step (updates included), so it compares the learners' cost, not the paper's.
