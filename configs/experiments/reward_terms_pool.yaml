# Does (18) keep the vehicle clear where the straight line is blocked? (issue 11, point 2;
# docs/MODEL.md, "Which reading of (18)".) reward_terms.yaml found no effect of K2 on the
# paper scenario, and scripts/reward_paths.py says why: there the straight line to the
# target passes over C3 (0.15 m of clearance), so no detour is ever needed and (18) has
# nothing to decide. In pool_single the line runs through the column, and the same script
# prices the detours: with the angles in degrees, the paper's K2 = 0.01 pays for a detour
# that passes the column at 0.2-0.5 m (break-even K2 0.006-0.019, discounted by gamma
# 0.006-0.011); in radians the break-even is 57 times larger, so K2 = 0.01 cannot pay.
# Predictions, fixed before the run: on degrees the collision rate falls and the minimum
# clearance rises against K2 = 0; on radians neither changes. (The first three methods ran
# first: K2 = 0.01 on degrees sits at the break-even of the smallest detours, and its vehicles
# drove through the column as often as K2 = 0's. k2_degrees_x10, added after that result and
# before its own run, asks the same at five to ten times the break-even weight.)
# As in reward_terms: the `ours` learner, terminal penalties off, contacts and leaving the
# bounds not ending the episode, the final policy measured; the SNR term off (fig14's
# setting), so that (18) is the only term besides tracking.
#   auvplan experiment configs/experiments/reward_terms_pool.yaml --out experiments/reward_terms_pool --jobs 2
name: reward_terms_pool
title: "Reward terms: does (18) keep the vehicle clear where the straight line is blocked?"
base_config: ../paper.yaml
seeds: 10
scenarios:
  - {name: pool_single, file: ../scenarios/pool_single.yaml}
evaluation: {episodes: 20, seed: 1, keep_episodes: 1, which: final}
methods:
  - name: k2_off
    label: "DDPG (ours: TD3, shaping, general obs., final policy), K2 = 0, no terminal penalty, contacts do not end episodes"
    overrides:
      env: {terminate_on_collision: false, terminate_out_of_bounds: false}
      reward: {k2: 0, comm: off, k3: 0, collision_penalty: 0, bounds_penalty: 0}
  - name: k2_degrees
    label: "DDPG (ours: TD3, shaping, general obs., final policy), K2 = 0.01 on degrees, no terminal penalty, contacts do not end episodes"
    overrides:
      env: {terminate_on_collision: false, terminate_out_of_bounds: false}
      reward: {k2: 0.01, angle_unit: degrees, comm: off, k3: 0, collision_penalty: 0, bounds_penalty: 0}
  - name: k2_radians
    label: "DDPG (ours: TD3, shaping, general obs., final policy), K2 = 0.01 on radians (literal), no terminal penalty, contacts do not end episodes"
    overrides:
      env: {terminate_on_collision: false, terminate_out_of_bounds: false}
      reward: {k2: 0.01, angle_unit: radians, comm: off, k3: 0, collision_penalty: 0, bounds_penalty: 0}
  - name: k2_degrees_x10
    label: "DDPG (ours: TD3, shaping, general obs., final policy), K2 = 0.1 on degrees (10 x the paper's), no terminal penalty, contacts do not end episodes"
    overrides:
      env: {terminate_on_collision: false, terminate_out_of_bounds: false}
      reward: {k2: 0.1, angle_unit: degrees, comm: off, k3: 0, collision_penalty: 0, bounds_penalty: 0}
claims:
  - {metric: collision_rate, lower: k2_degrees, than: k2_off, source: "(18) on degrees at the paper's K2"}
  - {metric: min_clearance_m_mean, higher: k2_degrees, than: k2_off, source: "(18) on degrees at the paper's K2"}
  - {metric: collision_rate, lower: k2_radians, than: k2_off, source: "(18) on radians at the paper's K2"}
  - {metric: min_clearance_m_mean, higher: k2_radians, than: k2_off, source: "(18) on radians at the paper's K2"}
  - {metric: collision_rate, lower: k2_degrees_x10, than: k2_off, source: "(18) on degrees at 10 x the paper's K2 (ours)"}
  - {metric: min_clearance_m_mean, higher: k2_degrees_x10, than: k2_off, source: "(18) on degrees at 10 x the paper's K2 (ours)"}
notes: >
  The break-even weights come from `scripts/reward_paths.py --scenario
  configs/scenarios/pool_single.yaml --via 4.8,2.0,-1.2 --offsets 0.6,0.9,1.2,2`
  (a waypoint pilot, docs/results/reward_terms_pool/README.md).
