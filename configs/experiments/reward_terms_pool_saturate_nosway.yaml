# Follow-up of reward_terms_pool_saturate (issue 11, point 2; docs/MODEL.md, "Too near to
# see"), written after its run. There, with too-near obstacles read at the largest parallax,
# neither K2 = 0.01 nor K2 = 0.1 on degrees kept the vehicles clearer than K2 = 0 (p = 0.21 to
# 0.95), and post hoc the vehicles moved sideways more as K2 grew (the share of moving steps
# with the heading more than 45 deg off the direction of travel: 0.13, 0.21, 0.35; p = 0.24
# and 0.087 against K2 = 0), with most of their contacts outside the cameras' view (10 of 20,
# 28 of 34, 22 of 24 contact steps saw nothing; scripts/heading_offsets.py). The cameras look
# only ahead, so a vehicle that sways can keep (18) at 0 by not looking at the obstacle it
# passes. This file removes that way out: sway is held at 0.001 N (env.tau_max), so the
# vehicle moves where it looks (yaw and surge, as a torpedo-shaped AUV does). Everything else
# is reward_terms_pool_saturate's.
# Predictions, fixed before the run: K2 = 0.01 and K2 = 0.1 on degrees, each against K2 = 0,
# raise the minimum clearance (Welch, p < 0.05); K2 = 0.1 also lowers the collision rate.
#   auvplan experiment configs/experiments/reward_terms_pool_saturate_nosway.yaml --out experiments/reward_terms_pool_saturate_nosway --jobs 2
name: reward_terms_pool_saturate_nosway
title: "Reward terms, too-near obstacles at the largest parallax, no sway: does (18) keep the vehicle clear?"
base_config: ../paper.yaml
seeds: 10
scenarios:
  - {name: pool_single, file: ../scenarios/pool_single.yaml}
evaluation: {episodes: 20, seed: 1, keep_episodes: 1, which: final}
methods:
  - name: k2_off
    label: "DDPG (ours: TD3, general obs., final policy; no shaping), too-near saturated, no sway, K2 = 0, no terminal penalty, contacts do not end episodes"
    overrides:
      env: {terminate_on_collision: false, terminate_out_of_bounds: false, tau_max: [80, 0.001, 80, 40]}
      cameras: {too_near: saturate}
      reward: {k2: 0, comm: off, k3: 0, collision_penalty: 0, bounds_penalty: 0}
      ddpg: {shaping: {scale: 0}}
  - name: k2_degrees
    label: "DDPG (ours: TD3, general obs., final policy; no shaping), too-near saturated, no sway, K2 = 0.01 on degrees, no terminal penalty, contacts do not end episodes"
    overrides:
      env: {terminate_on_collision: false, terminate_out_of_bounds: false, tau_max: [80, 0.001, 80, 40]}
      cameras: {too_near: saturate}
      reward: {k2: 0.01, angle_unit: degrees, comm: off, k3: 0, collision_penalty: 0, bounds_penalty: 0}
      ddpg: {shaping: {scale: 0}}
  - name: k2_degrees_x10
    label: "DDPG (ours: TD3, general obs., final policy; no shaping), too-near saturated, no sway, K2 = 0.1 on degrees (10 x the paper's), no terminal penalty, contacts do not end episodes"
    overrides:
      env: {terminate_on_collision: false, terminate_out_of_bounds: false, tau_max: [80, 0.001, 80, 40]}
      cameras: {too_near: saturate}
      reward: {k2: 0.1, angle_unit: degrees, comm: off, k3: 0, collision_penalty: 0, bounds_penalty: 0}
      ddpg: {shaping: {scale: 0}}
claims:
  - {metric: min_clearance_m_mean, higher: k2_degrees, than: k2_off, source: "(18) on degrees at the paper's K2, too-near saturated, no sway (ours)"}
  - {metric: collision_rate, lower: k2_degrees, than: k2_off, source: "(18) on degrees at the paper's K2, too-near saturated, no sway (ours)"}
  - {metric: min_clearance_m_mean, higher: k2_degrees_x10, than: k2_off, source: "(18) on degrees at 10 x the paper's K2, too-near saturated, no sway (ours)"}
  - {metric: collision_rate, lower: k2_degrees_x10, than: k2_off, source: "(18) on degrees at 10 x the paper's K2, too-near saturated, no sway (ours)"}
notes: >
  Compare with reward_terms_pool_saturate, which differs only by the sway limit (80 N there).
