# Generalisation: policies trained on generated water (configs/general.yaml's generator,
# a new scenario every episode) and measured on 200 generated scenarios they never saw.
name: generalisation
title: "Generalisation: 200 unseen generated scenarios"
base_config: ../general.yaml
seeds: 5
scenarios:
  - {name: generated, generator: ../general.yaml}
evaluation: {episodes: 20, seed: 1, keep_episodes: 1}
generalisation: {generator: ../general.yaml, episodes: 200, seed: 778}
methods:
  - name: ddpg_hv
    label: "DDPG, parallax H+V (paper)"
    overrides: {reward: {avoidance: parallax_hv}}
  - name: ddpg_h
    label: "DDPG, horizontal parallax only"
    overrides: {reward: {avoidance: parallax_h}}
  - name: ddpg_sonar
    label: "DDPG, sonar distance"
    overrides: {reward: {avoidance: sonar}}
claims:
  - {metric: gen_success_rate, higher: ddpg_hv, than: ddpg_sonar, source: "Section I (parallax reflects the sizes)"}
notes: >
  Not a figure of the paper, whose policies are trained and shown on one scenario each.
  The trajectory figure draws every method on the water of evaluation episode 0 of its first seed.
