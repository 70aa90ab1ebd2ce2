# Does the communication term (19) of eq. (20) change the link? (issue 11, point 2;
# docs/MODEL.md, "Reward terms".) The `ours` learner (configs/paper.yaml) on the paper
# scenario with K3 = 0 against K3 = 10 (Fig. 12 case 2, the shipped weight), everything else
# (the terminal penalties among it) as shipped. (19) pays -10^(-SNR_max/10) below SNR_th
# and 0 above it, so if it matters the vehicle spends more of its steps above SNR_th.
# Every run is measured on its best snapshot on validation (as fig09_main): final policies of
# the ours learner miss the target on some seeds (measured: 2 of the first 5 K3 = 10 seeds),
# and a link metric of a vehicle that leaves the water in 30 steps says nothing about (19).
# (reward_terms.yaml uses final policies because the snapshot choice scores contacts.)
#   auvplan experiment configs/experiments/comm_term.yaml --out experiments/comm_term --jobs 2
name: comm_term
title: "Reward terms: does the communication term (19) keep the link up?"
base_config: ../paper.yaml
seeds: 10
scenarios:
  - {name: paper_sim, file: ../scenarios/paper_sim.yaml}
evaluation: {episodes: 20, seed: 1, keep_episodes: 1, which: best}
methods:
  - name: k3_off
    label: "DDPG (ours: TD3, penalties, shaping, general obs., best snapshot), K3 = 0"
    overrides: {reward: {k3: 0}}
  - name: k3_paper
    label: "DDPG (ours: TD3, penalties, shaping, general obs., best snapshot), K3 = 10 (Fig. 12 case 2)"
    overrides: {reward: {k3: 10}}
claims:
  - {metric: snr_fraction_above_mean, higher: k3_paper, than: k3_off, source: "(19), Fig. 12"}
  - {metric: snr_settle_step_mean, lower: k3_paper, than: k3_off, source: "(19), Fig. 12 (ours: the step after which SNR_max stays above SNR_th)"}
notes: >
  A term that cannot matter is a finding: docs/MODEL.md weighs every term of (20)
  against the others (eval::reward_magnitudes, printed by `auvplan evaluate`).
