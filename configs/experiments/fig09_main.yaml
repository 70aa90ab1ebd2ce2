# Fig. 9: the main result, DDPG with both stereo pairs and the SNR predictor on the
# paper's simulation scenario (Section IV-A). Run with
#   auvplan experiment configs/experiments/fig09_main.yaml --out experiments/fig09
name: fig09_main
title: "Fig. 9: vision-based motion planning with SNR and DDPG"
base_config: ../paper.yaml
seeds: 5
scenarios:
  - {name: paper_sim, file: ../scenarios/paper_sim.yaml}
evaluation: {episodes: 20, seed: 1, keep_episodes: 1}
generalisation: {generator: ../general.yaml, episodes: 200, seed: 778}
methods:
  - name: ddpg
    label: "DDPG, parallax H+V, SNR predictor (paper)"
    overrides: {}
notes: >
  The paper prints no number for Fig. 9 beyond "the reward converges within 1500
  episodes" and a collision-free, connected path; success rate, minimum clearance and
  the SNR fraction are the quantities to read here. The held-out column shows how a
  policy trained on one scenario fares on generated water (it is not meant to).
