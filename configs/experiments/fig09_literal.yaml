# Fig. 9 with Algorithm 1 exactly as printed (configs/paper_literal.yaml): one critic, no
# delay, Table II's learning rates, s(k), theta* fixed, the reward (20) with no added
# penalty, and the final policy. Beside fig09_main.yaml (`ours`). Run with
#   auvplan experiment configs/experiments/fig09_literal.yaml --out experiments/fig09_literal --jobs 2
name: fig09_literal
title: "Fig. 9: vision-based motion planning with SNR and DDPG (Algorithm 1 as printed)"
base_config: ../paper_literal.yaml
seeds: 10
scenarios:
  - {name: paper_sim, file: ../scenarios/paper_sim.yaml}
evaluation: {episodes: 20, seed: 1, keep_episodes: 1, which: final}
generalisation: {generator: ../general.yaml, episodes: 200, seed: 778}
methods:
  - name: ddpg
    label: "DDPG (paper, literal), parallax H+V, SNR predictor"
    overrides: {}
notes: >
  The paper prints no number for Fig. 9 beyond "the reward converges within 1500
  episodes" and a collision-free, connected path; success rate, minimum clearance and
  the SNR fraction are the quantities to read here. The held-out column shows how a
  policy trained on one scenario fares on generated water (it is not meant to).
