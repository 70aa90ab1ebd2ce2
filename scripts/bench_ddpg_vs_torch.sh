#!/usr/bin/env bash
# One DDPG gradient step (batch 128, actor and critic 256-256, observation 11, action 4),
# auvplan against PyTorch on one thread, side by side in one run:
#   1. bench_ddpg's BM_DdpgGradientStep (and the step/products ratio), medians of REPS runs;
#   2. the torch reference as the environment has it (OPENBLAS_CORETYPE / OPENBLAS_L2_SIZE
#      as set, e.g. Haswell kernels);
#   3. the torch reference with those two variables unset, so OpenBLAS picks its kernels
#      for this CPU (AVX-512 on Zen 4 / Cooper Lake).
# PyTorch runs against OpenBLAS (the openblas-pthread build, through LD_LIBRARY_PATH, so
# the system's libblas alternative is left alone) with OPENBLAS_NUM_THREADS=1.
# Needs the Debian packages python3-torch and libopenblas0-pthread (benchmarking only;
# never needed to build or test auvplan).
#
# Usage: scripts/bench_ddpg_vs_torch.sh [path/to/ddpg_torch_reference.py]
# Environment:
#   TORCH_REF    torch reference script (default: ../shared/bench/ddpg_torch_reference.py
#                next to the repository, i.e. /work/shared/bench/...); the argument wins
#   BENCH_DDPG   bench_ddpg binary (default: build/bench/bench_ddpg in the repository).
#                bench/CMakeLists.txt builds bench_<m>.cpp per module <m>; until it builds
#                bench_ddpg with `rl`, configure with -DAUVPLAN_ONLY_MODULES="core;nn;rl;ddpg"
#   OPENBLAS_DIR directory holding OpenBLAS's libblas.so.3 (default: the openblas-pthread one)
#   REPS         repetitions of the C++ benchmark (default 5); UPDATES torch updates (2000)
set -euo pipefail

repo=$(cd "$(dirname "$0")/.." && pwd)
torch_ref=${1:-${TORCH_REF:-$repo/../shared/bench/ddpg_torch_reference.py}}
bench=${BENCH_DDPG:-$repo/build/bench/bench_ddpg}
openblas_dir=${OPENBLAS_DIR:-/usr/lib/x86_64-linux-gnu/openblas-pthread}
reps=${REPS:-5}
updates=${UPDATES:-2000}
python=/usr/bin/python3

fail() { echo "bench_ddpg_vs_torch: $*" >&2; exit 1; }
[[ -x $bench ]] || fail "no bench_ddpg at $bench (set BENCH_DDPG)"
[[ -f $torch_ref ]] || fail "no torch reference at $torch_ref (give its path or set TORCH_REF)"
[[ -f $openblas_dir/libblas.so.3 ]] || fail "no OpenBLAS in $openblas_dir (apt-get install libopenblas0-pthread)"
$python -c 'import torch' 2>/dev/null || fail "$python cannot import torch (apt-get install python3-torch)"

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

echo "== load before: $(uptime)"
echo "== auvplan: $bench ($reps repetitions)"
"$bench" --benchmark_filter='BM_DdpgGradientStep$|BM_DdpgStepMatrixProducts$|BM_DdpgStepOverProducts' \
  --benchmark_repetitions="$reps" --benchmark_report_aggregates_only=true \
  --benchmark_format=console --benchmark_out="$tmp/cpp.json" --benchmark_out_format=json

run_torch() {  # label, then env(1) arguments
  local label=$1
  shift
  echo "== torch ($label): $torch_ref --threads 1 --h1 256 --h2 256 --updates $updates"
  env "$@" LD_LIBRARY_PATH="$openblas_dir${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" OPENBLAS_NUM_THREADS=1 \
    "$python" "$torch_ref" --threads 1 --h1 256 --h2 256 --updates "$updates" --label "$label" \
    | tee "$tmp/torch_$label.json"
}
run_torch as_is
run_torch native_kernels -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE
echo "== load after: $(uptime)"

"$python" - "$tmp" <<'EOF'
import json, sys, os
tmp = sys.argv[1]
cpp = json.load(open(os.path.join(tmp, "cpp.json")))
med = {b["run_name"]: b for b in cpp["benchmarks"] if b.get("aggregate_name") == "median"}
def us(b, key):  # Google Benchmark reports in its time unit (ns here)
    return b[key] / 1e3
step = med["BM_DdpgGradientStep"]
ours_wall, ours_cpu = us(step, "real_time"), us(step, "cpu_time")
prod = med.get("BM_DdpgStepMatrixProducts")
ratio = next((b for n, b in med.items() if n.startswith("BM_DdpgStepOverProducts")), None)
torch = []
for label in ("as_is", "native_kernels"):
    line = [l for l in open(os.path.join(tmp, f"torch_{label}.json")) if l.startswith("{")][-1]
    t = json.loads(line)
    torch.append((label, t["us_per_update"], t["cpu_seconds"] / t["updates"] * 1e6, t.get("openblas_core", "?")))
print()
print(f"{'run':34s} {'wall us/step':>13s} {'CPU us/step':>12s}")
print(f"{'auvplan DdpgAgent (median)':34s} {ours_wall:13.1f} {ours_cpu:12.1f}")
if prod:
    print(f"{'auvplan products only (median)':34s} {us(prod, 'real_time'):13.1f} {us(prod, 'cpu_time'):12.1f}")
for label, wall, cpu, core in torch:
    print(f"{'torch ' + label + ' (' + core + ')':34s} {wall:13.1f} {cpu:12.1f}")
best_wall = min(t[1] for t in torch)
best_cpu = min(t[2] for t in torch)
print()
print(f"speed-up over the faster torch run: wall {best_wall / ours_wall:.2f}x, CPU {best_cpu / ours_cpu:.2f}x"
      f" (target >= 1.25x: {'met' if min(best_wall / ours_wall, best_cpu / ours_cpu) >= 1.25 else 'NOT met'})")
if prod:
    r = ours_cpu / us(prod, "cpu_time")
    print(f"step / products (CPU medians): {r:.3f} (target <= 1.15: {'met' if r <= 1.15 else 'NOT met'})")
if ratio:
    print(f"step / products (fastest of each, interleaved): {ratio['ratio']:.3f}")
EOF
