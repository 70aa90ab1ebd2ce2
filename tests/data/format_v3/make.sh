#!/usr/bin/env bash
# Writes the run folders of this directory with the auvplan binary given (see ddpg.yaml).
set -euo pipefail
bin=$1
cd "$(dirname "$0")"
for m in ddpg dqn qlearning; do
  rm -rf "$m"
  "$bin" train --config "$m.yaml" --out "$m" > /dev/null
  rm -rf "$m/policies" "$m/learning_curve.png"
done
