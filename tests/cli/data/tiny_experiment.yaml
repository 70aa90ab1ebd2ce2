# A reduced experiment for the CLI test: two methods x one scenario x two seeds,
# tiny networks (tiny_train.yaml), a few short episodes, two evaluation episodes
# and two held-out generated scenarios per run.
name: tiny
title: "Tiny experiment (CLI test)"
base_config: tiny_train.yaml
seeds: 2
train_episodes: 5
scenarios:
  - {name: paper, file: ../../../configs/scenarios/paper_sim.yaml}
evaluation: {episodes: 2, seed: 3, keep_episodes: 1}
generalisation: {generator: ../../../configs/general.yaml, episodes: 2, seed: 9}
methods:
  - name: hv
    label: "parallax H+V"
    overrides: {reward: {avoidance: parallax_hv}}
    paper: {success_steps_mean: 285}
  - name: h
    label: "parallax H only"
    overrides: {reward: {avoidance: parallax_h}, ddpg: {actor_hidden: [8, 8]}}
    paper: {success_steps_mean: 354}
claims:
  - {metric: steps_mean, lower: hv, than: h, source: "Fig. 11(d)"}
notes: "A smoke test: nothing here is trained enough to compare with the paper."
