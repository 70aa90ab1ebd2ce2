# Generalisation: policies trained on generated water (configs/general.yaml's generator,
# a new scenario every episode) and measured on 200 generated scenarios they never saw.
# The comparison is between the paper's avoidance terms on the paper's vehicle, so every
# method turns off what configs/general.yaml adds to it (the proximity ring, the parallax
# memory, the sway limit) and trains the 3000 episodes it had before they were added.
name: generalisation
title: "Generalisation: 200 unseen generated scenarios"
base_config: ../general.yaml
seeds: 10
train_episodes: 3000
scenarios:
  - {name: generated, generator: ../general.yaml}
evaluation: {episodes: 20, seed: 1, keep_episodes: 1}
generalisation: {generator: ../general.yaml, episodes: 200, seed: 778}
methods:
  - name: ddpg_hv
    label: "DDPG (ours: TD3, penalties, general obs.), parallax H+V"
    overrides:
      env: {proximity_sectors: 0, parallax_hold_s: 0, tau_max: [80, 80, 80, 40],
            sensors: {cameras_h: true, cameras_v: true, sonar: false}}
      reward: {avoidance: parallax_hv}
  - name: ddpg_h
    label: "DDPG (ours: TD3, penalties, general obs.), horizontal parallax only"
    overrides:
      env: {proximity_sectors: 0, parallax_hold_s: 0, tau_max: [80, 80, 80, 40],
            sensors: {cameras_h: true, cameras_v: false, sonar: false}}
      reward: {avoidance: parallax_h}
  - name: ddpg_sonar
    label: "DDPG (ours: TD3, penalties, general obs.), sonar distance"
    overrides:
      env: {proximity_sectors: 0, parallax_hold_s: 0, tau_max: [80, 80, 80, 40],
            sensors: {cameras_h: false, cameras_v: false, sonar: true}}
      reward: {avoidance: sonar}
claims:
  - {metric: gen_success_rate, higher: ddpg_hv, than: ddpg_sonar, source: "Section I (parallax reflects the sizes)"}
notes: >
  Not a figure of the paper, whose policies are trained and shown on one scenario each.
  The trajectory figure draws every method on the water of evaluation episode 0 of its first seed.
