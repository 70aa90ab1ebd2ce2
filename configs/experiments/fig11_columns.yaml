# Fig. 11: three columns blocking the way; horizontal parallax only against both
# pairs (the paper: 354 steps against 285, and a shorter path with H+V).
# The H-only vehicle has no vertical pair: it observes no vertical parallax (env.sensors).
name: fig11_columns
title: "Fig. 11: three columns blocking the way, horizontal-only against H+V parallax"
base_config: ../paper.yaml
seeds: 10
scenarios:
  - {name: columns, file: ../scenarios/fig11_columns.yaml}
evaluation: {episodes: 20, seed: 1, keep_episodes: 1, which: best}
methods:
  - name: ddpg_hv
    label: "DDPG (ours: TD3, penalties, shaping, general obs., best snapshot), parallax H+V"
    overrides: {env: {sensors: {cameras_h: true, cameras_v: true, sonar: false}}, reward: {avoidance: parallax_hv}}
    paper: {success_steps_mean: 285}   # Section IV-A-3: "Case 2 only runs 285 time steps"
  - name: ddpg_h
    label: "DDPG (ours: TD3, penalties, shaping, general obs., best snapshot), horizontal parallax only"
    overrides: {env: {sensors: {cameras_h: true, cameras_v: false, sonar: false}}, reward: {avoidance: parallax_h}}
    paper: {success_steps_mean: 354}   # "Case 1 runs 354 time steps"
claims:
  - {metric: success_steps_mean, lower: ddpg_hv, than: ddpg_h, source: "Fig. 11(d)"}
  - {metric: success_path_length_m_mean, lower: ddpg_hv, than: ddpg_h, source: "Fig. 11(d)"}
notes: >
  The paper's column coordinates for this case are not printed; configs/scenarios/fig11_columns.yaml
  is our layout, so absolute step counts depend on it and only the ordering is the paper's claim.
  Our step is dt = 0.1 s (the paper does not print its step), which also scales the counts.
