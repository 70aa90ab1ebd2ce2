# Does (18) keep the vehicle clear once nothing outweighs it? (issue 11, point 2;
# docs/MODEL.md, "Which reading of (18)".) reward_terms_pool found no effect of K2 in
# pool_single, even at K2 = 0.1 on degrees, five to ten times the weight at which the
# waypoint pilot's detours beat driving through the column. The learned vehicles stayed on
# a path their own reward ranks below a detour, and the ours learner's potential-based
# shaping (70 x the progress towards the target per step) is about ten times (18) beside
# the column. This file asks the same question with the shaping off, so that the learner
# sees (20) and nothing else. Everything else is reward_terms_pool's: the ours learner,
# terminal penalties off, contacts and leaving the bounds not ending the episode, the SNR
# term off, the final policy measured.
# Predictions, fixed before the run: with the shaping off, K2 = 0.1 on degrees lowers the
# collision rate and raises the minimum clearance against K2 = 0; K2 = 0.01 on degrees
# (the paper's weight, at the break-even of a 0.2-0.5 m pass) may or may not.
# (Without shaping the ours learner reaches the target on fewer seeds: fig09_no_shaping,
# 4 of 10 at >= 0.90 on the paper scenario. A seed that never reaches the target still
# counts here: the question is whether it drives into the column.)
#   auvplan experiment configs/experiments/reward_terms_pool_unshaped.yaml --out experiments/reward_terms_pool_unshaped --jobs 2
name: reward_terms_pool_unshaped
title: "Reward terms without shaping: does (18) keep the vehicle clear once nothing outweighs it?"
base_config: ../paper.yaml
seeds: 10
scenarios:
  - {name: pool_single, file: ../scenarios/pool_single.yaml}
evaluation: {episodes: 20, seed: 1, keep_episodes: 1, which: final}
methods:
  - name: k2_off
    label: "DDPG (ours: TD3, general obs., final policy; no shaping), K2 = 0, no terminal penalty, contacts do not end episodes"
    overrides:
      env: {terminate_on_collision: false, terminate_out_of_bounds: false}
      reward: {k2: 0, comm: off, k3: 0, collision_penalty: 0, bounds_penalty: 0}
      ddpg: {shaping: {scale: 0}}
  - name: k2_degrees
    label: "DDPG (ours: TD3, general obs., final policy; no shaping), K2 = 0.01 on degrees, no terminal penalty, contacts do not end episodes"
    overrides:
      env: {terminate_on_collision: false, terminate_out_of_bounds: false}
      reward: {k2: 0.01, angle_unit: degrees, comm: off, k3: 0, collision_penalty: 0, bounds_penalty: 0}
      ddpg: {shaping: {scale: 0}}
  - name: k2_degrees_x10
    label: "DDPG (ours: TD3, general obs., final policy; no shaping), K2 = 0.1 on degrees (10 x the paper's), no terminal penalty, contacts do not end episodes"
    overrides:
      env: {terminate_on_collision: false, terminate_out_of_bounds: false}
      reward: {k2: 0.1, angle_unit: degrees, comm: off, k3: 0, collision_penalty: 0, bounds_penalty: 0}
      ddpg: {shaping: {scale: 0}}
claims:
  - {metric: collision_rate, lower: k2_degrees_x10, than: k2_off, source: "(18) on degrees at 10 x the paper's K2, no shaping (ours)"}
  - {metric: min_clearance_m_mean, higher: k2_degrees_x10, than: k2_off, source: "(18) on degrees at 10 x the paper's K2, no shaping (ours)"}
  - {metric: collision_rate, lower: k2_degrees, than: k2_off, source: "(18) on degrees at the paper's K2, no shaping"}
  - {metric: min_clearance_m_mean, higher: k2_degrees, than: k2_off, source: "(18) on degrees at the paper's K2, no shaping"}
notes: >
  Compare with reward_terms_pool, which differs only by the shaping (scale 70 there).
  The break-even weights come from `scripts/reward_paths.py --scenario
  configs/scenarios/pool_single.yaml --via 4.8,2.0,-1.2 --offsets 0.6,0.9,1.2,2`
  (docs/results/reward_terms_pool/README.md).
