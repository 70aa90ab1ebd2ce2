# Fig. 9: the main result, DDPG with both stereo pairs and the SNR predictor on the
# paper's simulation scenario (Section IV-A), with the `ours` preset (configs/paper.yaml);
# Algorithm 1 as printed is fig09_literal.yaml. Run with
#   auvplan experiment configs/experiments/fig09_main.yaml --out experiments/fig09 --jobs 2
name: fig09_main
title: "Fig. 9: vision-based motion planning with SNR and DDPG"
base_config: ../paper.yaml
seeds: 10
scenarios:
  - {name: paper_sim, file: ../scenarios/paper_sim.yaml}
evaluation: {episodes: 20, seed: 1, keep_episodes: 1, which: best}
generalisation: {generator: ../general.yaml, episodes: 200, seed: 778}
methods:
  - name: ddpg
    label: "DDPG (ours: TD3, penalties, shaping, general obs., best snapshot), parallax H+V, SNR predictor"
    overrides: {}
notes: >
  The paper prints no number for Fig. 9 beyond "the reward converges within 1500
  episodes" and a collision-free, connected path; success rate, minimum clearance and
  the SNR fraction are the quantities to read here. The held-out column shows how a
  policy trained on one scenario fares on generated water (it is not meant to).
