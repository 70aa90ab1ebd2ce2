#!/usr/bin/env bash
# The README's main job after the build: a short training run on the paper scenario,
# then the shipped policy (data/paper_policy.auvpol, trained with the full preset)
# evaluated on the paper scenario, and its first episode replayed, checked and drawn
# as the panels of the paper's Fig. 9. Everything goes to out/main_job/ (removed
# first, so it can be rerun).
set -euo pipefail
cd "$(dirname "$0")/.."
out=out/main_job
rm -rf "$out"
./build/apps/auvplan train --config configs/paper.yaml --out "$out/short_run" --episodes 30 --print-every 10
./build/apps/auvplan evaluate --policy data/paper_policy.auvpol --scenario configs/scenarios/paper_sim.yaml \
  --episodes 5 --out "$out/eval"
./build/apps/auvplan replay --episode "$out/eval/episodes/episode_000.csv" --png "$out/episode_000.png"
echo "main job: $out/short_run/learning_curve.png, $out/eval/metrics.json, $out/episode_000.png"
