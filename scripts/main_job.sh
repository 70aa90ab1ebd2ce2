#!/usr/bin/env bash
# The README's main job after the build: a short DDPG run on the paper scenario,
# an evaluation of its policy, and a replay that checks the episode reproduces and
# draws it. Everything goes to out/main_job/ (removed first, so it can be rerun).
set -euo pipefail
cd "$(dirname "$0")/.."
out=out/main_job
rm -rf "$out"
./build/apps/auvplan train --config configs/paper.yaml --out "$out/run" --episodes 30 --print-every 10
./build/apps/auvplan evaluate --policy "$out/run/policy.auvpol" --scenario configs/scenarios/paper_sim.yaml \
  --episodes 3 --out "$out/eval"
./build/apps/auvplan replay --episode "$out/eval/episodes/episode_000.csv" --png "$out/episode_000.png"
echo "main job: see $out/run/learning_curve.png, $out/eval/metrics.json and $out/episode_000.png"
