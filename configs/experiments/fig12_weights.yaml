# Fig. 12: the trade-off between communication and tracking through the weights
# (K1, K2, K3) of eq. (20): (0.6, 0.01, 26), (0.7, 0.01, 10) and (0.7, 0.01, 0).
name: fig12_weights
title: "Fig. 12: the K1-K3 trade-off between link quality and tracking"
base_config: ../paper.yaml
seeds: 10
scenarios:
  - {name: paper_sim, file: ../scenarios/paper_sim.yaml}
evaluation: {episodes: 20, seed: 1, keep_episodes: 1, which: best}
methods:
  - name: case1
    label: "DDPG (ours: TD3, penalties, shaping, general obs., best snapshot), case 1: K = (0.6, 0.01, 26)"
    overrides: {reward: {k1: 0.6, k2: 0.01, k3: 26}}
  - name: case2
    label: "DDPG (ours: TD3, penalties, shaping, general obs., best snapshot), case 2: K = (0.7, 0.01, 10)"
    overrides: {reward: {k1: 0.7, k2: 0.01, k3: 10}}
  - name: case3
    label: "DDPG (ours: TD3, penalties, shaping, general obs., best snapshot), case 3: K = (0.7, 0.01, 0), communication ignored"
    overrides: {reward: {k1: 0.7, k2: 0.01, k3: 0}}
claims:
  # Figs. 12(a)-(e): more weight on the link keeps the SNR up at the cost of tracking.
  - {metric: snr_fraction_above_mean, higher: case1, than: case3, source: "Fig. 12(b)-(d)"}
  - {metric: success_path_length_m_mean, lower: case3, than: case1, source: "Fig. 12(a), (e)"}
notes: >
  The paper states the trade-off qualitatively and prints no numbers for it.
