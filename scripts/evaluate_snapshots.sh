#!/usr/bin/env bash
# Evaluates every policy snapshot of a run folder (RUN/policies/*.auvpol) on a
# scenario or a generator and prints one line per snapshot: success and collision
# rates, mean steps and return. DDPG's learning curve is not monotone; this is how
# the shipped policies were chosen.
#   scripts/evaluate_snapshots.sh RUN (--scenario S.yaml | --generator C.yaml) [--episodes N] [--seed N]
set -euo pipefail
cd "$(dirname "$0")/.."
run=$1; shift
for p in "$run"/policies/*.auvpol; do
  out=$(mktemp -d)
  ./build/apps/auvplan evaluate --policy "$p" --out "$out" --keep-episodes 0 "$@" > /dev/null
  python3 - "$p" "$out/metrics.json" <<'PY'
import json, sys
a = json.load(open(sys.argv[2]))["aggregate"]
print(f"{sys.argv[1]}  success {a['success_rate']:.3f}  collision {a['collision_rate']:.3f}  "
      f"steps {a['steps']['mean']:.1f}  return {a['episode_return']['mean']:.1f}")
PY
  rm -rf "$out"
done
