# Does (19) keep the link up when it is read against the modem's threshold? (issue 11,
# point 2; docs/MODEL.md, "Which reading of (19)".) comm_term.yaml on the paper scenario
# (the `ours` learner, best snapshots, everything else as shipped) with
# `reward.snr_reference: threshold`: below SNR_th a step costs -K3 10^((SNR_th -
# SNR_max)/10), the link's shortfall as a power ratio (1 at the threshold, for any modem),
# instead of the printed -K3 10^(-SNR_max/10) (0.003 at the threshold with our SNR_th =
# 25 dB). Here that is the printed term times 316.
#
# Written before the run. What the pilot says (scripts/reward_paths.py --config C, C =
# configs/paper.yaml with snr_reference: threshold): along its scripted paths round C3 the
# sum of K3 (19) is -4870 to -6210 per episode against tracking sums of -2270 to -2550; at
# the start (SNR_max 18.8 dB, 6.2 dB short) a step costs about 42, eight times the tracking
# term, and the link is 1.9 m away towards buoy 1. Predictions: with the term (a) the
# fraction of steps above SNR_th is higher, (b) the step after which SNR_max stays above it
# comes earlier, and (c) the successful episodes are longer (Fig. 12's trade-off), at
# p < 0.05 over 10 seeds.
#   auvplan experiment configs/experiments/comm_term_threshold.yaml --out experiments/comm_term_threshold --jobs 2
name: comm_term_threshold
title: "(19) against the modem's threshold: does the communication term keep the link up?"
base_config: ../paper.yaml
seeds: 10
scenarios:
  - {name: paper_sim, file: ../scenarios/paper_sim.yaml}
evaluation: {episodes: 20, seed: 1, keep_episodes: 1, which: best}
methods:
  - name: k3_off
    label: "DDPG (ours: TD3, penalties, shaping, general obs., best snapshot), K3 = 0"
    overrides: {reward: {k3: 0}}
  - name: k3_threshold
    label: "DDPG (ours: TD3, penalties, shaping, general obs., best snapshot), K3 = 10, (19) against SNR_th (ours)"
    overrides: {reward: {k3: 10, snr_reference: threshold}}
claims:
  - {metric: snr_fraction_above_mean, higher: k3_threshold, than: k3_off, source: "(19), Fig. 12"}
  - {metric: snr_settle_step_mean, lower: k3_threshold, than: k3_off, source: "(19), Fig. 12 (ours: the step after which SNR_max stays above SNR_th)"}
  - {metric: success_path_length_m_mean, higher: k3_threshold, than: k3_off, source: "Fig. 12(a), (e): the link costs path"}
notes: >
  The k3_off arm is comm_term's k3_off method (the same config). A term that cannot matter
  is a finding: docs/MODEL.md weighs every term of (20) against the others.
