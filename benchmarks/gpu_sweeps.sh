#!/usr/bin/env bash
# The shipped GS-NBV sweeps, the family study and the trial-batch throughput on one GPU,
# as one run (baselines_tuned runs apart: `gsnbv sweep sweeps/baselines_tuned.toml`).
#
#   bash benchmarks/gpu_sweeps.sh OUT_DIR [FAMILY_PRESET]
#
# Writes OUT_DIR/sweeps.tgz (one folder per sweep, as `gsnbv sweep` writes it, no
# figures where matplotlib is missing: `gsnbv report DIR` draws them), OUT_DIR/perf_trials.json
# and OUT_DIR/run.log. One persistent XLA cache is shared by the sweeps, so sweeps with
# the same static config (ring_radius, motion_lambda, occlusion_offset) compile once.
# FAMILY_PRESET (default: paper) is the preset of the scene-family sweep.
set -uo pipefail
out=${1:?usage: gpu_sweeps.sh OUT_DIR [FAMILY_PRESET]}
family_preset=${2:-paper}
mkdir -p "$out" sw
export JAX_COMPILATION_CACHE_DIR=${JAX_COMPILATION_CACHE_DIR:-/tmp/gsnbv-xla}
log="$out/run.log"
sweep() {  # name, timeout (s), extra flags
  echo "== $1 ($(date +%T))" >> "$log"
  timeout "$2" python -m gsnbv_jax sweep "sweeps/$1.toml" --out "sw/$1" "${@:3}" 2>&1 \
    | tr '\r' '\n' | grep -v 'trial/s\]$' | grep -v '^$' | tail -25 >> "$log"
}
quick=(); [ "$family_preset" = quick ] && quick=(--quick)
# Timeouts keep the whole run inside one 10-minute device call; a sweep cut off
# resumes where it stopped when run again on the same folder.
sweep ring_radius 70
sweep motion_lambda 35
sweep occlusion_offset 35
sweep samples_per_iteration 70
sweep families 240 "${quick[@]}"
if [ "${PERF_TRIALS:-1}" = 1 ]; then
  echo "== perf trials ($(date +%T))" >> "$log"
  timeout 70 python benchmarks/bench_perf.py --sections trials --trial-batches 1,64,max \
    --out "$out/perf_trials.json" 2>&1 | grep -v 'slow_operation\|onstant.fold\|bug\|^ *%\|^$' \
    | tail -8 >> "$log"
fi
echo "== done ($(date +%T))" >> "$log"
tar czf "$out/sweeps.tgz" sw
