# Does (18) keep the vehicle clear when an obstacle too near to see reads the largest
# parallax? (issue 11, point 2; docs/MODEL.md, "Too near to see".) reward_terms_pool_unshaped
# found that (18) as printed cannot make contact cost: an obstacle at the bow or around the
# rig is in neither camera pair's common view, so it reads 0, and among the paths through the
# column of pool_single the deeper ones cost *less* (-3150 deg through the axis against -3237
# at 0.2 m off; scripts/reward_paths.py). cameras.too_near: saturate (ours) reads such an
# obstacle at the largest vergence angle the pair can measure (64.7 deg horizontal, 50.8 deg
# vertical for the default rig), which is what a parallax does as the obstacle closes in.
# The pilot then prices every step aside (`scripts/reward_paths.py --scenario
# configs/scenarios/pool_single.yaml --via 4.8,2.0,-1.2 --offsets 0.1,0.2,0.3,0.45,0.6,1.0
# --too-near saturate`): -5451 deg through the axis, -5277 at 0.2 m, -4759 at 0.3 m, -2439 at
# 0.45 m, -1973 at 0.6 m (clear); a clear pass breaks even at K2 = 0.0025-0.0032 (discounted
# 0.0021-0.0032), below the paper's 0.01.
# Everything else is reward_terms_pool_unshaped's: the ours learner without shaping, terminal
# penalties off, contacts and leaving the bounds not ending the episode, the SNR term off,
# the final policy measured. K2 = 0 reads the cameras the same way (its observation is the
# same), so only the reward differs between the methods.
# Predictions, fixed before the run: K2 = 0.01 and K2 = 0.1 on degrees, each against K2 = 0,
# raise the minimum clearance (Welch, p < 0.05); K2 = 0.1 also lowers the collision rate.
#   auvplan experiment configs/experiments/reward_terms_pool_saturate.yaml --out experiments/reward_terms_pool_saturate --jobs 2
name: reward_terms_pool_saturate
title: "Reward terms, too-near obstacles at the largest parallax: does (18) keep the vehicle clear?"
base_config: ../paper.yaml
seeds: 10
scenarios:
  - {name: pool_single, file: ../scenarios/pool_single.yaml}
evaluation: {episodes: 20, seed: 1, keep_episodes: 1, which: final}
methods:
  - name: k2_off
    label: "DDPG (ours: TD3, general obs., final policy; no shaping), too-near saturated, K2 = 0, no terminal penalty, contacts do not end episodes"
    overrides:
      env: {terminate_on_collision: false, terminate_out_of_bounds: false}
      cameras: {too_near: saturate}
      reward: {k2: 0, comm: off, k3: 0, collision_penalty: 0, bounds_penalty: 0}
      ddpg: {shaping: {scale: 0}}
  - name: k2_degrees
    label: "DDPG (ours: TD3, general obs., final policy; no shaping), too-near saturated, K2 = 0.01 on degrees, no terminal penalty, contacts do not end episodes"
    overrides:
      env: {terminate_on_collision: false, terminate_out_of_bounds: false}
      cameras: {too_near: saturate}
      reward: {k2: 0.01, angle_unit: degrees, comm: off, k3: 0, collision_penalty: 0, bounds_penalty: 0}
      ddpg: {shaping: {scale: 0}}
  - name: k2_degrees_x10
    label: "DDPG (ours: TD3, general obs., final policy; no shaping), too-near saturated, K2 = 0.1 on degrees (10 x the paper's), no terminal penalty, contacts do not end episodes"
    overrides:
      env: {terminate_on_collision: false, terminate_out_of_bounds: false}
      cameras: {too_near: saturate}
      reward: {k2: 0.1, angle_unit: degrees, comm: off, k3: 0, collision_penalty: 0, bounds_penalty: 0}
      ddpg: {shaping: {scale: 0}}
claims:
  - {metric: min_clearance_m_mean, higher: k2_degrees, than: k2_off, source: "(18) on degrees at the paper's K2, too-near saturated (ours)"}
  - {metric: collision_rate, lower: k2_degrees, than: k2_off, source: "(18) on degrees at the paper's K2, too-near saturated (ours)"}
  - {metric: min_clearance_m_mean, higher: k2_degrees_x10, than: k2_off, source: "(18) on degrees at 10 x the paper's K2, too-near saturated (ours)"}
  - {metric: collision_rate, lower: k2_degrees_x10, than: k2_off, source: "(18) on degrees at 10 x the paper's K2, too-near saturated (ours)"}
notes: >
  Compare with reward_terms_pool_unshaped, which differs only by cameras.too_near (unseen
  there, as printed).
