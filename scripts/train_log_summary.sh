#!/usr/bin/env bash
# One line per training run: how its episodes ended and what it learned, from train_log.csv.
#   scripts/train_log_summary.sh EXPERIMENT_DIR/runs/METHOD/SCENARIO/seed_*
# Columns: run, episodes, first episode that reached the target, episodes ending at the
# target / on an obstacle / out of bounds / at k_m, mean steps, the largest and the last
# per-episode mean Q (scaled; without shaping every reward of (20) is negative, so Q > 0 is
# overestimation; shaped rewards can be positive),
# the best validation score (success, then return: policy_best.auvpol) and its episode.
set -euo pipefail
[ $# -ge 1 ] || { echo "usage: $0 RUN_DIR..." >&2; exit 2; }
printf '%-40s %6s %6s %6s %6s %6s %6s %7s %8s %8s %5s %6s\n' run eps first target obst bounds k_m steps maxQ lastQ best at
for d in "$@"; do
  log="$d/train_log.csv"
  [ -f "$log" ] || { echo "$0: $log: no train log" >&2; exit 2; }
  awk -F, -v run="$d" '
    NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
    {
      n++; steps += $col["steps"]; end[$col["end"]]++
      if ($col["success"] == 1 && first == "") first = $col["episode"]
      q = $col["mean_q"]; if (q != "nan") { if (maxq == "" || q + 0 > maxq) maxq = q + 0; lastq = q + 0 }
      if ("val_success" in col) { v = $col["val_success"]; r = $col["val_return"]
        if (v != "nan" && (best == "" || v + 0 > best || (v + 0 == best && r + 0 > bestr))) {
          best = v + 0; bestr = r + 0; at = $col["episode"] } }
    }
    END {
      printf "%-40s %6d %6s %6d %6d %6d %6d %7.1f %8.3f %8.3f %5s %6s\n", substr(run, length(run) - 39),
        n, first == "" ? "-" : first, end[1], end[2], end[3], end[4], steps / n,
        maxq, lastq, best == "" ? "nan" : best, at == "" ? "-" : at
    }' "$log"
done
