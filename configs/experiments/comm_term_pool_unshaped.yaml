# Does (19) move the vehicle towards the buoys once nothing outweighs it? (issue 11, point 2;
# docs/MODEL.md, "Which reading of (18)", the (19) part.) comm_term (the paper scenario) and
# fig15_pool_sparse_snr (pool_single, K3 = 10 against 0) found no effect of (19) on the
# fraction of steps above SNR_th, both with the ours learner's potential-based shaping on.
# The waypoint pilot prices the paths round pool_single's column (at K3 = 10):
#   PYTHONPATH=build/python /usr/bin/python3 scripts/reward_paths.py \
#     --scenario configs/scenarios/pool_single.yaml --via 4.8,2.0,-1.2 --offsets 0.6,1.2,2,3
# The side towards the buoys keeps the link (0.42-0.93 of the steps above SNR_th against
# 0.15-0.22 on the other side), and at K3 = 10 it is 7-17 per episode cheaper in (19) than the
# same detour on the other side, at the same tracking cost. A wider detour on the buoy side
# does not pay at K3 = 10: from 1.2 m to 2 m off the axis (19) gains 3.6 and tracking loses 69,
# so the break-even is K3 = 190. So at K3 = 10 (19) can only choose the side, and at K3 = 100
# it chooses it by 70-170 per episode. This file runs K3 = 0, 10 and 100 with the shaping off
# (the rest is fig15's: the ours learner, two stereo pairs, terminal penalties on, best
# snapshots).
# Predictions, fixed before the run: K3 = 100 raises the fraction of steps above SNR_th
# against K3 = 0; K3 = 10 may or may not (its margin is 1-2% of an episode's return).
#   auvplan experiment configs/experiments/comm_term_pool_unshaped.yaml --out experiments/comm_term_pool_unshaped --jobs 2
name: comm_term_pool_unshaped
title: "Communication term without shaping: does (19) move the vehicle towards the buoys in the pool?"
base_config: ../paper.yaml
seeds: 10
scenarios:
  - {name: pool_single, file: ../scenarios/pool_single.yaml}
evaluation: {episodes: 20, seed: 1, keep_episodes: 1, which: best}
methods:
  - name: k3_off
    label: "DDPG (ours: TD3, penalties, general obs., best snapshot; no shaping), parallax H+V, K3 = 0"
    overrides:
      env: {sensors: {cameras_h: true, cameras_v: true, sonar: false}}
      reward: {avoidance: parallax_hv, comm: off, k3: 0}
      ddpg: {shaping: {scale: 0}}
  - name: k3_paper
    label: "DDPG (ours: TD3, penalties, general obs., best snapshot; no shaping), parallax H+V, K3 = 10 (Fig. 12 case 2)"
    overrides:
      env: {sensors: {cameras_h: true, cameras_v: true, sonar: false}}
      reward: {avoidance: parallax_hv, comm: predictor, k3: 10}
      ddpg: {shaping: {scale: 0}}
  - name: k3_x10
    label: "DDPG (ours: TD3, penalties, general obs., best snapshot; no shaping), parallax H+V, K3 = 100 (10 x Fig. 12 case 2)"
    overrides:
      env: {sensors: {cameras_h: true, cameras_v: true, sonar: false}}
      reward: {avoidance: parallax_hv, comm: predictor, k3: 100}
      ddpg: {shaping: {scale: 0}}
claims:
  - {metric: snr_fraction_above_mean, higher: k3_x10, than: k3_off, source: "(19) at 10 x Fig. 12 case 2's K3, no shaping (ours)"}
  - {metric: snr_fraction_above_mean, higher: k3_paper, than: k3_off, source: "(19) at Fig. 12 case 2's K3, no shaping"}
  - {metric: snr_settle_step_mean, lower: k3_x10, than: k3_off, source: "(19) at 10 x Fig. 12 case 2's K3, no shaping (ours)"}
notes: >
  Compare with fig15_pool_sparse_snr, which differs by the shaping (scale 70 there) and has
  no K3 = 100 arm. The pilot's prices are in the file's comment.
