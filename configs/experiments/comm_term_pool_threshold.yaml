# Does (19) keep the link up when it is read against the modem's threshold? (issue 11,
# point 2; docs/MODEL.md, "Which reading of (19)".) Fig. 15's pool (configs/experiments/
# fig15_pool_sparse_snr.yaml), the `ours` learner, parallax H+V, best snapshots, with
# `reward.snr_reference: threshold`: below SNR_th a step costs -K3 10^((SNR_th - SNR_max)/10),
# the link's shortfall as a power ratio (1 at the threshold, for any modem), instead of the
# printed -K3 10^(-SNR_max/10) (10^(-2.5) = 0.003 at the threshold with our SNR_th = 25 dB).
# On this water the reading is the printed term times 10^2.5 = 316, so it is also K3 = 3162
# as printed, far above the K3 = 100 of comm_term_pool_unshaped, which changed nothing.
#
# Written before the run. What the pilot says (scripts/reward_paths.py --config C
# --scenario configs/scenarios/pool_single.yaml --via 4.8,2.0,-1.2 --offsets 0.6,0.9,1.2,2,
# C = configs/paper.yaml with snr_reference: threshold): the sum of K3 (19) along the
# straight line through the column is -3887, along the buoy side 2 m off -375 and along the
# far side 2 m off -5843, where the tracking sums of those paths differ by at most 114; so
# the buoy side pays by about 3500 per episode, thirty times what the tracking term asks
# for the detour. Predictions: with the term (a) the fraction of steps above SNR_th is higher
# (the pilot's buoy-side paths: 0.42-0.91, against 0.16-0.35 through or on the far side), (b)
# the step after which SNR_max stays above SNR_th comes earlier, and (c) the successful
# episodes are longer (the detour), all at p < 0.05 over 10 seeds; (d) both methods still
# reach the target (success rates not different).
#   auvplan experiment configs/experiments/comm_term_pool_threshold.yaml --out experiments/comm_term_pool_threshold --jobs 2
name: comm_term_pool_threshold
title: "(19) against the modem's threshold: pool, one obstacle, SNR considered against ignored"
base_config: ../paper.yaml
seeds: 10
scenarios:
  - {name: pool_single, file: ../scenarios/pool_single.yaml}
evaluation: {episodes: 20, seed: 1, keep_episodes: 1, which: best}
methods:
  - name: snr_threshold
    label: "DDPG (ours: TD3, penalties, shaping, general obs., best snapshot), parallax H+V, (19) against SNR_th (ours), K3 = 10"
    overrides: {env: {sensors: {cameras_h: true, cameras_v: true, sonar: false}}, reward: {avoidance: parallax_hv, comm: predictor, k3: 10, snr_reference: threshold}}
  - name: no_snr
    label: "DDPG (ours: TD3, penalties, shaping, general obs., best snapshot), parallax H+V, SNR ignored (K3 = 0)"
    overrides: {env: {sensors: {cameras_h: true, cameras_v: true, sonar: false}}, reward: {avoidance: parallax_hv, comm: off, k3: 0}}
claims:
  - {metric: snr_fraction_above_mean, higher: snr_threshold, than: no_snr, source: "Fig. 15(b): channel quality improved"}
  - {metric: snr_settle_step_mean, lower: snr_threshold, than: no_snr, source: "(19), Fig. 15(b) (ours: the step after which SNR_max stays above SNR_th)"}
  - {metric: success_path_length_m_mean, higher: snr_threshold, than: no_snr, source: "Fig. 15(a): motion stability may decrease"}
notes: >
  The no_snr arm is fig15_pool_sparse_snr's no_snr method (the same config). Only the
  reward's communication term differs between the arms; both observe the same sensors.
