# Fig. 15: the obstacle-sparse pool trial with the SNR considered: the parallax method
# with the communication term (K3 = 10, Fig. 12 case 2) against the same method with it
# off (Fig. 14's). The paper: with SNR "the channel quality ... will be improved" while
# "the performance of motion stability may decrease", and both avoid the obstacle.
#   auvplan experiment configs/experiments/fig15_pool_sparse_snr.yaml --out experiments/fig15 --jobs 2
name: fig15_pool_sparse_snr
title: "Fig. 15: pool, one obstacle, SNR considered against ignored (parallax)"
base_config: ../paper.yaml
seeds: 10
scenarios:
  - {name: pool_single, file: ../scenarios/pool_single.yaml}
evaluation: {episodes: 20, seed: 1, keep_episodes: 1, which: best}
methods:
  - name: snr
    label: "DDPG (ours: TD3, penalties, shaping, general obs., best snapshot), parallax H+V, SNR predictor (K3 = 10)"
    overrides: {env: {sensors: {cameras_h: true, cameras_v: true, sonar: false}}, reward: {avoidance: parallax_hv, comm: predictor, k3: 10}}
  - name: no_snr
    label: "DDPG (ours: TD3, penalties, shaping, general obs., best snapshot), parallax H+V, SNR ignored (K3 = 0)"
    overrides: {env: {sensors: {cameras_h: true, cameras_v: true, sonar: false}}, reward: {avoidance: parallax_hv, comm: off, k3: 0}}
claims:
  - {metric: snr_fraction_above_mean, higher: snr, than: no_snr, source: "Fig. 15(b): channel quality improved"}
  - {metric: success_path_length_m_mean, higher: snr, than: no_snr, source: "Fig. 15(a): motion stability may decrease"}
notes: >
  Both methods observe the same sensors (the two stereo pairs and SNR_max); only the
  reward's communication term differs.
