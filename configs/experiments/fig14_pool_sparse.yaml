# Fig. 14: the obstacle-sparse pool trial with the SNR ignored: parallax against
# distance (sonar) obstacle avoidance. The vehicle is the BlueROV2-sized one of
# configs/paper.yaml (the paper's pool vehicle is a BlueROV2); the pool, its one column,
# the start and the target are ours (configs/scenarios/pool_single.yaml: the paper prints
# only results). Each method observes only the sensors its vehicle carries.
#   auvplan experiment configs/experiments/fig14_pool_sparse.yaml --out experiments/fig14 --jobs 2
name: fig14_pool_sparse
title: "Fig. 14: pool, one obstacle, SNR ignored: parallax against distance"
base_config: ../paper.yaml
seeds: 10
scenarios:
  - {name: pool_single, file: ../scenarios/pool_single.yaml}
evaluation: {episodes: 20, seed: 1, keep_episodes: 1, which: best}
methods:
  - name: parallax
    label: "DDPG (ours: TD3, penalties, shaping, general obs., best snapshot), parallax H+V"
    overrides: {env: {sensors: {cameras_h: true, cameras_v: true, sonar: false}}, reward: {avoidance: parallax_hv, comm: off, k3: 0}}
    paper: {success_path_length_m_mean: 9.09, success_min_clearance_m_min: 0.23}
  - name: sonar
    label: "DDPG (ours: TD3, penalties, shaping, general obs., best snapshot), sonar distance"
    overrides: {env: {sensors: {cameras_h: false, cameras_v: false, sonar: true}}, reward: {avoidance: sonar, comm: off, k3: 0}}
    paper: {success_path_length_m_mean: 10.29}
claims:
  - {metric: success_path_length_m_mean, lower: parallax, than: sonar, source: "Fig. 14(b): 9.09 m against 10.29 m"}
  - {metric: success_energy_mean, lower: parallax, than: sonar, source: "Section IV-B-1: control efforts"}
  - {metric: success_min_clearance_m_min, lower: parallax, than: sonar, source: "Fig. 14(d): a closer pass (0.23 m)"}
notes: >
  The paper's path lengths are of one trial each; ours are means over seeds of each
  run's successful test episodes. Its closest pass (0.23 m) is read here as the
  minimum clearance of the successful episodes.
