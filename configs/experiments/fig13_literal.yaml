# Fig. 13 on the literal task: Algorithm 1 as printed (configs/paper_literal.yaml) against
# DQN [20] and tabular Q-learning [19] on the same task as printed: the observation s(k),
# theta* fixed in (3), the reward (20) alone (no added penalty, no reward scaling, no
# shaping) and the policy each run ends with. The paper prints neither baseline's
# discretisation or constants; their action sets, networks and schedules are those of
# configs/paper_dqn.yaml and configs/paper_qlearning.yaml (ours), the Q-learning grid is
# re-cut for s(k)'s 11 entries (ours), and DQN's target is Mnih et al.'s (no double-DQN).
# Beside fig13_discrete.yaml (`ours`). Run with
#   auvplan experiment configs/experiments/fig13_literal.yaml --out experiments/fig13_literal --jobs 2
name: fig13_literal
title: "Fig. 13 on the task as printed: DDPG, DQN and Q-learning, literal"
base_config: ../paper_literal.yaml
seeds: 10
scenarios:
  - {name: paper_sim, file: ../scenarios/paper_sim.yaml}
evaluation: {episodes: 20, seed: 1, keep_episodes: 1, which: final}
methods:
  - name: ddpg
    label: "DDPG (paper, literal)"
    overrides: {}
  - name: dqn
    label: "DQN [20] on the literal task (ours: 27 wrenches, Huber loss, final policy)"
    base_config: ../paper_dqn.yaml
    overrides:
      env: {observation: paper}
      predictor: {trend: fixed, theta_fixed: [-50, 3.95]}
      reward: {collision_penalty: 0, bounds_penalty: 0}
      dqn: {double_q: false, reward_scale: 1, shaping: {scale: 0}}
  - name: qlearning
    label: "Q-learning [19] on the literal task (ours: 27 wrenches, a grid over s(k), final policy)"
    base_config: ../paper_qlearning.yaml
    overrides:
      env: {observation: paper}
      predictor: {trend: fixed, theta_fixed: [-50, 3.95]}
      reward: {collision_penalty: 0, bounds_penalty: 0}
      qlearning:
        reward_scale: 1
        shaping: {scale: 0}
        #      x    y    z   psi   u    v    w    r   θH   θV  snr
        bins: [4,   4,   3,   4,   2,   1,   3,   3,   2,   2,   1]
        low:  [-3, -3,  -4, -3.15, 0,  -1, -0.3, -0.3, 0,   0,  -1]
        high: [13, 13,   0,  3.15, 1,   1,  0.3,  0.3, 1,   1,   1]
claims:
  - {metric: success_path_length_m_mean, lower: ddpg, than: dqn, source: "Fig. 13(b)"}
  - {metric: success_path_length_m_mean, lower: ddpg, than: qlearning, source: "Fig. 13(b)"}
  - {metric: success_steps_mean, lower: ddpg, than: dqn, source: "Fig. 13(b)"}
  - {metric: success_steps_mean, lower: ddpg, than: qlearning, source: "Fig. 13(b)"}
  - {metric: success_energy_mean, lower: ddpg, than: dqn, source: "Fig. 13(f)"}
  - {metric: success_energy_mean, lower: ddpg, than: qlearning, source: "Fig. 13(f)"}
notes: >
  On the task as printed every reward is negative and an episode may end before the target,
  so ending it early is the optimum a learner can find (docs/MODEL.md, "How the literal
  preset fails"); fig09_literal measured it for DDPG. This run asks whether the value-based
  baselines, on the same task, fare otherwise. Claims over successful episodes are
  undecided where a method never reaches the target.
