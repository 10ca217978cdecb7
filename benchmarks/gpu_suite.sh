#!/usr/bin/env bash
# The hard-suite work on one GPU, resumable across device commands of at most 10 minutes.
#
#   bash benchmarks/gpu_suite.sh OUT [SECONDS]
#
# Unpacks the state an earlier call packed (.devcarry/state.tgz, when carried), then, in
# two processes sharing the GPU (each takes under half its memory):
#   A. `gsnbv build-suite hard-v1` until the suite is complete, then the study on it
#      (`bench --suite hard-v1 --sensor realistic`, paper fidelity, 10 seeds a scene);
#   B. the paper study on the dense paper scenes with both sensors.
# Every command is resumable (progress.jsonl, parts/); each is stopped with SIGINT (the
# CLI's clean stop) before SECONDS are up. OUT/state.tgz holds the suite and the results
# folders; OUT/log-*.txt the logs. Unpack state.tgz into .devcarry/ here and carry it.
#
# The device has jax but not this package's other dependencies: carry wheels (.whl/, git-
# ignored) of mujoco, mujoco-mjx, typer and its dependencies (click, rich, shellingham,
# annotated-doc, markdown-it-py, mdurl, pygments; typer >= 0.29 also needs pydantic,
# pydantic-core, annotated-types, typing-inspection, typing-extensions), tqdm, jaxtyping,
# wadler-lindig, and install them first:
#   pip install -q --no-index --no-deps --target /tmp/site .whl/*.whl
#   export PYTHONPATH=/tmp/site:$PWD GSNBV_GIT_COMMIT=<the commit sent>
# SKIP_DENSE=1 leaves out B and gives A the GPU memory both would share (MEM_FRACTION,
# default 0.45 with B and 0.9 without): larger chunks of the suite study.
set -u
OUT=${1:?usage: gpu_suite.sh OUT [SECONDS]}
LIMIT=${2:-560}
T0=$SECONDS
left() { echo $((LIMIT - (SECONDS - T0))); }
# The latest state: carried in (.devcarry/, a fresh machine) or left by the previous
# call on this warm machine (.devstate/, git-ignored, kept between calls).
if [ -f .devcarry/state.tgz ]; then tar xzf .devcarry/state.tgz
elif [ -f .devstate/state.tgz ]; then tar xzf .devstate/state.tgz; fi
SKIP_DENSE=${SKIP_DENSE:-0}
if [ "$SKIP_DENSE" = 1 ]; then MEM_FRACTION=${MEM_FRACTION:-0.9}; else MEM_FRACTION=${MEM_FRACTION:-0.45}; fi
export XLA_PYTHON_CLIENT_MEM_FRACTION=$MEM_FRACTION PYTHONUNBUFFERED=1 MUJOCO_GL=disable
export JAX_COMPILATION_CACHE_DIR=/tmp/jaxcache
nvidia-smi --query-gpu=name,memory.total --format=csv,noheader >"$OUT/log-device.txt" 2>&1
stop_in() { timeout --signal=INT --kill-after=30 "$@"; }

suite_work() {
    if [ ! -f suites/hard-v1/manifest.json ]; then
        stop_in $(($(left) - 30)) python -m gsnbv_jax build-suite hard-v1 --budget $(($(left) - 90))
    fi
    [ -f suites/hard-v1/manifest.json ] || return
    # SUITE_SCENES=N: the suite's first N scenes only (manifest order); default all.
    stop_in $(($(left) - 40)) python -m gsnbv_jax bench --suite hard-v1 --sensor realistic \
        ${SUITE_SCENES:+--scenes $SUITE_SCENES} --out results/suite-hard-v1-gpu --no-figures
}

dense_work() {
    local sensor
    [ "$SKIP_DENSE" = 1 ] && return
    for sensor in ideal realistic; do
        [ "$(left)" -gt 120 ] || return
        stop_in $(($(left) - 40)) python -m gsnbv_jax bench --sensor $sensor \
            --scene gsnbv_jax/scenes/paper_dense_group1.xml \
            --scene gsnbv_jax/scenes/paper_dense_group2.xml \
            --out results/paper-dense-$sensor-gpu --no-figures
    done
}

# The state goes to OUT/state.tgz every minute as well, so a command killed at the
# device's limit (a shorter one when little device time is left) still returns the
# finished parts. tar's temporary file is renamed over, never left half-written.
pack() {
    local tmp="$OUT/.state.$BASHPID.tgz"  # one per packer: the last pack may overlap one
    # shellcheck disable=SC2046  # the folders that exist yet, by name
    tar czf "$tmp" $(ls -d suites/hard-v1 results/suite-hard-v1-gpu results/paper-dense-*-gpu \
        2>/dev/null) 2>>"$OUT/log-device.txt" && mv "$tmp" "$OUT/state.tgz"
}
(while sleep 60; do pack; done) &
packer=$!
suite_work >"$OUT/log-suite.txt" 2>&1 &
a=$!
dense_work >"$OUT/log-dense.txt" 2>&1 &
b=$!
wait $a $b
pkill -P $packer 2>/dev/null; kill $packer 2>/dev/null  # its tar first, then the loop
wait $packer 2>/dev/null
pack
rm -f "$OUT"/.state.*.tgz
mkdir -p .devstate && cp "$OUT/state.tgz" .devstate/state.tgz
ls -la "$OUT"
