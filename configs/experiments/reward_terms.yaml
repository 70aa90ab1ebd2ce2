# Does the avoidance term (18) of eq. (20) shape behaviour? (issue 11, point 2;
# docs/MODEL.md, "Reward terms".) With the `ours` learner (configs/paper.yaml) on the paper
# scenario, K2 is switched off against its paper weight:
# - with the terminal penalties off and contacts not ending the episode, (18) is the
#   only thing that keeps the vehicle off the obstacles (the episode ends at the target
#   or at k_m, so ending early on an obstacle cannot pay). K2 = 0 against K2 = 0.01 with
#   the angles in degrees (the unit the paper reports them in, Fig. 16), and K2 = 0.1 in
#   degrees (ten times the paper's weight: can (18) keep the vehicle clear at any weight?).
# (The K3 half, K3 = 0 against K3 = 10, is comm_term.yaml.)
# Every run is measured on its final policy: the best-snapshot choice scores collisions,
# which would hide what (18) does.
#   auvplan experiment configs/experiments/reward_terms.yaml --out experiments/reward_terms --jobs 2
name: reward_terms
title: "Reward terms: does the avoidance term (18) keep the vehicle clear?"
base_config: ../paper.yaml
seeds: 10
scenarios:
  - {name: paper_sim, file: ../scenarios/paper_sim.yaml}
evaluation: {episodes: 20, seed: 1, keep_episodes: 1, which: final}
methods:
  - name: k2_off
    label: "DDPG (ours: TD3, shaping, general obs., final policy), K2 = 0, no terminal penalty, contacts do not end episodes"
    overrides:
      env: {terminate_on_collision: false, terminate_out_of_bounds: false}
      reward: {k2: 0, collision_penalty: 0, bounds_penalty: 0}
  - name: k2_degrees
    label: "DDPG (ours: TD3, shaping, general obs., final policy), K2 = 0.01 on degrees, no terminal penalty, contacts do not end episodes"
    overrides:
      env: {terminate_on_collision: false, terminate_out_of_bounds: false}
      reward: {k2: 0.01, angle_unit: degrees, collision_penalty: 0, bounds_penalty: 0}
  - name: k2_degrees_x10
    label: "DDPG (ours: TD3, shaping, general obs., final policy), K2 = 0.1 on degrees (10 x the paper's), no terminal penalty, contacts do not end episodes"
    overrides:
      env: {terminate_on_collision: false, terminate_out_of_bounds: false}
      reward: {k2: 0.1, angle_unit: degrees, collision_penalty: 0, bounds_penalty: 0}
claims:
  - {metric: collision_rate, lower: k2_degrees, than: k2_off, source: "(18): K2 keeps the vehicle clear"}
  - {metric: clean_min_clearance_m_mean, higher: k2_degrees, than: k2_off, source: "(18)"}
  - {metric: collision_rate, lower: k2_degrees_x10, than: k2_off, source: "(18) at 10 x K2 (ours)"}
  - {metric: clean_min_clearance_m_mean, higher: k2_degrees_x10, than: k2_off, source: "(18) at 10 x K2 (ours)"}
notes: >
  A term that cannot matter is a finding: docs/MODEL.md weighs every term of (20)
  against the others (eval::reward_magnitudes, printed by `auvplan evaluate`).
