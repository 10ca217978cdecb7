#!/usr/bin/env bash
# Every row of results/perf-gpu/targets.json, measured in one device command (issue 26).
#
#   bash benchmarks/gpu_all.sh OUT [SECONDS]      # SECONDS: the command's budget (540)
#
# Run from a clean copy of the commit being measured, with mujoco, mujoco-mjx, typer and
# the rest on PYTHONPATH (gpu_hard_v2.sh says how) and GSNBV_GIT_COMMIT set. In order of
# what each row needs, each step given what is left of SECONDS:
#   1. the 60-trial paper study from a cold compile cache, with the stage times (GNBV's
#      gradient step, GS-NBV's planning step)        -> results/paper-gpu/
#   2. the same study again, the cache warm          -> results/paper-gpu-warm/
#      With GSNBV_EXECUTABLE_CACHE=1 step 1 stores its trial programs ready-compiled and
#      step 2 loads them (gsnbv_jax/executables.py, on by default on a CPU only): the
#      store's GPU check. log-steps.txt says whether the two studies' trials.csv and
#      views.csv are the same bytes.
#   3. bench_perf.py: one view, render/gain batches, G_sem amortised in a compiled loop
#      of 100, C mj_multiRay in the same process     -> results/perf-gpu/perf.json
#   4. bench_render.py --scaling, 640² first: render vs geom count culled and not, C
#      mj_multiRay and mjx.ray beside it, one view on the 400-leaf canopy
#                                                     -> results/perf-gpu/render_scaling.json
#   5. bench_march.py: one GNBV value + grad step at 640², the XLA scan and the Pallas
#      march kernel, compile and run apart            -> results/perf-gpu/march.json
#   6. the hard-v1 study, realistic sensing, 10 seeds a scene (6,300 trials), as far as
#      the time allows (resumable: parts/)            -> results/suite-hard-v1-gpu-all/
# Then `python benchmarks/targets.py` here turns them into targets.{md,json}.
# OUT/results.tgz holds every folder above (unpack it in the checkout's root); OUT/log-*.txt
# the logs. OctoMap's bindings (8 MB) do not fit the working tree's limit beside the
# committed results, so perf.json's OctoMap peer is left empty on the device.
set -u
OUT=${1:?usage: gpu_all.sh OUT [SECONDS]}
LIMIT=${2:-540}
T0=$SECONDS
left() { echo $((LIMIT - (SECONDS - T0))); }
[ -e suites ] || ln -s ../suites suites
export XLA_PYTHON_CLIENT_MEM_FRACTION=0.9 PYTHONUNBUFFERED=1 MUJOCO_GL=disable
export XDG_CACHE_HOME=/tmp/xdgcache JAX_COMPILATION_CACHE_DIR=/tmp/xdgcache/gsnbv_jax/xla
rm -rf /tmp/xdgcache  # step 1 is the cold-cache figure
export GSNBV_EXECUTABLE_CACHE=1  # the store on the GPU too: steps 1 and 2 check it
export PYTHONPATH=$PYTHONPATH:$PWD/benchmarks
nvidia-smi --query-gpu=name,memory.total --format=csv,noheader >"$OUT/log-device.txt" 2>&1
stop_in() { timeout --signal=INT --kill-after=20 "$@"; }
mkdir -p results/perf-gpu

step() {  # step NAME SECONDS COMMAND...: run when SECONDS (at least) are left
    local name=$1 need=$2
    shift 2
    if [ "$(left)" -lt "$need" ]; then echo "== $name skipped: $(left) s left" | tee -a "$OUT/log-steps.txt"; return; fi
    echo "== $name ($(left) s left)" | tee -a "$OUT/log-steps.txt"
    stop_in $(($(left) - 25)) "$@" >"$OUT/log-$name.txt" 2>&1
    echo "   rc $? at $((SECONDS - T0)) s" | tee -a "$OUT/log-steps.txt"
}

step study-cold 120 python -m gsnbv_jax bench --out results/paper-gpu --no-figures
step study-warm 60 python -m gsnbv_jax bench --out results/paper-gpu-warm --no-figures --no-stages
for f in trials.csv views.csv; do  # the store's check: programs loaded in step 2, compiled in 1
    if cmp -s results/paper-gpu/$f results/paper-gpu-warm/$f; then echo "   $f: warm == cold"
    else echo "   $f: warm DIFFERS from cold (or is missing)"; fi
done | tee -a "$OUT/log-steps.txt"
step perf 90 python benchmarks/bench_perf.py --sections kernels,render,gain \
    --out results/perf-gpu/perf.json
step render 120 python benchmarks/bench_render.py --scaling --geoms 32,128,400,1024 \
    --out results/perf-gpu/render_scaling.json
step march 60 python benchmarks/bench_march.py --out results/perf-gpu/march.json
step hard-v1 200 python -m gsnbv_jax bench --suite hard-v1 --sensor realistic --trials 10 \
    --out results/suite-hard-v1-gpu-all --no-figures --no-stages
# shellcheck disable=SC2046  # the folders that exist, by name
tar czf "$OUT/results.tgz" $(ls -d results/paper-gpu results/paper-gpu-warm results/perf-gpu \
    results/suite-hard-v1-gpu-all 2>/dev/null)
ls -la "$OUT"
cat "$OUT/log-steps.txt"
