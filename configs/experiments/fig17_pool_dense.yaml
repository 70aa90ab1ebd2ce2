# Fig. 17: the obstacle-dense pool trial (three columns) with the SNR ignored: parallax
# against distance (sonar). Pool, columns, start and target are ours
# (configs/scenarios/pool_dense.yaml); the vehicle is the BlueROV2-sized one.
#   auvplan experiment configs/experiments/fig17_pool_dense.yaml --out experiments/fig17 --jobs 2
name: fig17_pool_dense
title: "Fig. 17: pool, three obstacles, SNR ignored: parallax against distance"
base_config: ../paper.yaml
seeds: 10
scenarios:
  - {name: pool_dense, file: ../scenarios/pool_dense.yaml}
evaluation: {episodes: 20, seed: 1, keep_episodes: 1, which: best}
methods:
  - name: parallax
    label: "DDPG (ours: TD3, penalties, shaping, general obs., best snapshot), parallax H+V"
    overrides: {env: {sensors: {cameras_h: true, cameras_v: true, sonar: false}}, reward: {avoidance: parallax_hv, comm: off, k3: 0}}
    paper: {success_path_length_m_mean: 8.03}
  - name: sonar
    label: "DDPG (ours: TD3, penalties, shaping, general obs., best snapshot), sonar distance"
    overrides: {env: {sensors: {cameras_h: false, cameras_v: false, sonar: true}}, reward: {avoidance: sonar, comm: off, k3: 0}}
    paper: {success_path_length_m_mean: 8.47}
claims:
  - {metric: success_path_length_m_mean, lower: parallax, than: sonar, source: "Fig. 17(b): 8.03 m against 8.47 m"}
  - {metric: success_min_clearance_m_min, lower: parallax, than: sonar, source: "Fig. 17(d): a closer pass"}
notes: >
  The paper's path lengths are of one trial each; ours are means over seeds.
