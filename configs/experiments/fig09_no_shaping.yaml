# Fig. 9 with the `ours` preset but without potential-based shaping (ddpg.shaping.scale 0):
# the one change that took the `ours` learner from 4 of 10 seeds at >= 90% test success to
# 10 of 10 (docs/MODEL.md, "Learning on every seed"). Run with
#   auvplan experiment configs/experiments/fig09_no_shaping.yaml --out experiments/fig09_no_shaping --jobs 2
name: fig09_no_shaping
title: "Fig. 9 without shaping: the ours preset, ddpg.shaping off"
base_config: ../paper.yaml
seeds: 10
scenarios:
  - {name: paper_sim, file: ../scenarios/paper_sim.yaml}
evaluation: {episodes: 20, seed: 1, keep_episodes: 1, which: best}
methods:
  - name: ddpg
    label: "DDPG (ours: TD3, penalties, general obs., best snapshot; no shaping)"
    overrides: {ddpg: {shaping: {scale: 0}}}
notes: >
  Compare with fig09_main, which differs only by the shaping term.
