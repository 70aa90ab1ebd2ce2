# The abstract's claim 1: planning with the SNR predictor (3)-(5) in the communication
# term "balances the communication quality and motion stability over the disk
# model-based methods". Both methods are the same learner, sensors and observation
# (SNR_max of the predictor is observed by both: the vehicle carries the same modem);
# only the reward's communication term differs: (19) on the predicted SNR_max, or the
# disk model (0 within disk_range = 4.3 m of a buoy, SNR_th's range at the defaults,
# else what (19) pays just below SNR_th). K3 = 10 for both (Fig. 12 case 2).
#   auvplan experiment configs/experiments/disk_model.yaml --out experiments/disk_model --jobs 2
name: disk_model
title: "Claim 1: the SNR predictor against the disk model"
base_config: ../paper.yaml
seeds: 10
scenarios:
  - {name: paper_sim, file: ../scenarios/paper_sim.yaml}
evaluation: {episodes: 20, seed: 1, keep_episodes: 1, which: best}
methods:
  - name: predictor
    label: "DDPG (ours: TD3, penalties, shaping, general obs., best snapshot), parallax H+V, SNR predictor (19)"
    overrides: {reward: {comm: predictor, k3: 10}}
  - name: disk
    label: "DDPG (ours: TD3, penalties, shaping, general obs., best snapshot), parallax H+V, disk model"
    overrides: {reward: {comm: disk, k3: 10}}
claims:
  - {metric: snr_fraction_above_mean, higher: predictor, than: disk, source: "Abstract, claim 1: communication quality"}
  - {metric: snr_mean_db_mean, higher: predictor, than: disk, source: "Abstract, claim 1"}
  - {metric: success_path_length_m_mean, lower: predictor, than: disk, source: "Abstract, claim 1: motion stability"}
  - {metric: success_energy_mean, lower: predictor, than: disk, source: "Abstract, claim 1"}
notes: >
  The paper shows no disk-model run; these claims are our reading of its abstract.
  The SNR metrics, like every SNR metric here, are of the predicted SNR_max (the episode
  table's snr_max), the quantity the vehicle's link decisions rest on.
