# The control of reward_terms_pool_saturate_nosway (issue 11, point 2), written after its run.
# There, with the sway held at 0.001 N and too-near obstacles read at the largest parallax,
# (18) kept the vehicle clear: against K2 = 0 (collision rate 1.00, minimum clearance
# -0.33 m), K2 = 0.01 on degrees gave 0.15 and +0.10 m, K2 = 0.1 gave 0.00 and +0.58 m (all
# p < 0.0001). Two things differed from reward_terms_pool_unshaped, where (18) did nothing:
# the sway limit and the reading. This file keeps the sway limit and goes back to the reading
# as printed (cameras.too_near: unseen), so that the two can be told apart.
# Predictions, fixed before the run: as printed, (18) cannot make contact cost (the pilot:
# -3150 deg through the axis against -3237 at 0.2 m off), so K2 = 0.01 and K2 = 0.1 on degrees
# do not lower the collision rate against K2 = 0 (p >= 0.05); what the no-sway run gained
# is then the reading's.
#   auvplan experiment configs/experiments/reward_terms_pool_nosway.yaml --out experiments/reward_terms_pool_nosway --jobs 2
name: reward_terms_pool_nosway
title: "Reward terms as printed, no sway: does (18) keep the vehicle clear?"
base_config: ../paper.yaml
seeds: 10
scenarios:
  - {name: pool_single, file: ../scenarios/pool_single.yaml}
evaluation: {episodes: 20, seed: 1, keep_episodes: 1, which: final}
methods:
  - name: k2_off
    label: "DDPG (ours: TD3, general obs., final policy; no shaping), as printed (too-near unseen), no sway, K2 = 0, no terminal penalty, contacts do not end episodes"
    overrides:
      env: {terminate_on_collision: false, terminate_out_of_bounds: false, tau_max: [80, 0.001, 80, 40]}
      cameras: {too_near: unseen}
      reward: {k2: 0, comm: off, k3: 0, collision_penalty: 0, bounds_penalty: 0}
      ddpg: {shaping: {scale: 0}}
  - name: k2_degrees
    label: "DDPG (ours: TD3, general obs., final policy; no shaping), as printed (too-near unseen), no sway, K2 = 0.01 on degrees, no terminal penalty, contacts do not end episodes"
    overrides:
      env: {terminate_on_collision: false, terminate_out_of_bounds: false, tau_max: [80, 0.001, 80, 40]}
      cameras: {too_near: unseen}
      reward: {k2: 0.01, angle_unit: degrees, comm: off, k3: 0, collision_penalty: 0, bounds_penalty: 0}
      ddpg: {shaping: {scale: 0}}
  - name: k2_degrees_x10
    label: "DDPG (ours: TD3, general obs., final policy; no shaping), as printed (too-near unseen), no sway, K2 = 0.1 on degrees (10 x the paper's), no terminal penalty, contacts do not end episodes"
    overrides:
      env: {terminate_on_collision: false, terminate_out_of_bounds: false, tau_max: [80, 0.001, 80, 40]}
      cameras: {too_near: unseen}
      reward: {k2: 0.1, angle_unit: degrees, comm: off, k3: 0, collision_penalty: 0, bounds_penalty: 0}
      ddpg: {shaping: {scale: 0}}
claims:
  - {metric: min_clearance_m_mean, higher: k2_degrees, than: k2_off, source: "(18) on degrees at the paper's K2, as printed (too-near unseen), no sway (ours)"}
  - {metric: collision_rate, lower: k2_degrees, than: k2_off, source: "(18) on degrees at the paper's K2, as printed (too-near unseen), no sway (ours)"}
  - {metric: min_clearance_m_mean, higher: k2_degrees_x10, than: k2_off, source: "(18) on degrees at 10 x the paper's K2, as printed (too-near unseen), no sway (ours)"}
  - {metric: collision_rate, lower: k2_degrees_x10, than: k2_off, source: "(18) on degrees at 10 x the paper's K2, as printed (too-near unseen), no sway (ours)"}
notes: >
  Compare with reward_terms_pool_saturate_nosway, which differs only by cameras.too_near
  (saturate there).
