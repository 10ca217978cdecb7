#!/usr/bin/env bash
# hard-v2's GPU work (issue 27), resumable across device commands of at most 10 minutes.
#
#   bash benchmarks/gpu_hard_v2.sh OUT [SECONDS]
#
# Run from a clean copy of the commit being measured (.devtree/, made here with
#   rm -rf .devtree && mkdir .devtree &&
#   git archive HEAD gsnbv_jax benchmarks sweeps pyproject.toml | tar x -C .devtree
# so that files being edited in the checkout do not travel into the run), with the
# device's missing packages unpacked from .devcarry/devsite.tar.xz (mujoco, mujoco-mjx,
# typer and its dependencies, tqdm, jaxtyping: pruned site-packages made and checked by
# benchmarks/device_site.sh)
# and the state of an earlier call from .devcarry/state.tgz. The command:
#   mkdir -p /tmp/site && tar xJf .devcarry/devsite.tar.xz -C /tmp/site && cd .devtree &&
#   PYTHONPATH=/tmp/site:$PWD GSNBV_GIT_COMMIT=$(cat ../.devcommit) \
#   STEPS="build ..." bash benchmarks/gpu_hard_v2.sh $OUT 560
#
# STEPS, in order, each skipped once its folder is complete:
#   build             gsnbv build-suite hard-v2 (into suites/hard-v2/)
#   v2-realistic      bench --suite hard-v2, realistic sensing, the three planners
#   v2-authors        bench --suite hard-v2 --planners gsnbv --variant authors-gsnbv, realistic
#   v2-ideal          bench --suite hard-v2, ideal sensing
#   v2-authors-ideal  bench --suite hard-v2 --planners gsnbv --variant authors-gsnbv, ideal
#   v1-realistic      bench --suite hard-v1, realistic sensing (the fixes on unchanged scenes)
#   detector          gsnbv sweep sweeps/detector-gpu.toml (the discoverable track, one seed)
# TRIALS (default 10) seeds a scene; CHUNK trials a compiled call (default automatic).
# Side by side: e.g. STEPS=v2-ideal MEM_FRACTION=0.3 bash ... OUT/a & STEPS=detector ... OUT/b.
# OUT/state.tgz holds suites/hard-v2 and every results folder made here, packed every
# minute and at the end; OUT/log-*.txt the logs.
set -u
OUT=${1:?usage: gpu_hard_v2.sh OUT [SECONDS]}
LIMIT=${2:-560}
T0=$SECONDS
left() { echo $((LIMIT - (SECONDS - T0))); }
# The built suites travel as tracked files of the checkout, one folder up.
[ -e suites ] || ln -s ../suites suites
# A suite that travelled built is not packed again (the working tree's size is limited).
built_here=suites/hard-v2
[ -f suites/hard-v2/manifest.json ] && built_here=
if [ -f ../.devcarry/state.tgz ]; then tar xzf ../.devcarry/state.tgz
fi
export XLA_PYTHON_CLIENT_MEM_FRACTION=${MEM_FRACTION:-0.9} PYTHONUNBUFFERED=1 MUJOCO_GL=disable
export JAX_COMPILATION_CACHE_DIR=/tmp/jaxcache XDG_CACHE_HOME=/tmp/xdgcache
nvidia-smi --query-gpu=name,memory.total --format=csv,noheader >"$OUT/log-device.txt" 2>&1
stop_in() { timeout --signal=INT --kill-after=30 "$@"; }
TRIALS=${TRIALS:-10}
chunk=${CHUNK:+--chunk $CHUNK}

bench() {  # bench FOLDER ARGS...: one study, resumed where an earlier call stopped
    local folder=$1
    shift
    [ -f "$folder/manifest.json" ] && [ ! -d "$folder/parts" ] && return 0
    [ "$(left)" -gt 120 ] || return 1
    # shellcheck disable=SC2086
    stop_in $(($(left) - 40)) python -m gsnbv_jax bench "$@" --trials "$TRIALS" $chunk \
        --out "$folder" --no-figures --no-stages
}

step() {
    case $1 in
    build)
        [ -f suites/hard-v2/manifest.json ] && return 0
        stop_in $(($(left) - 20)) python -m gsnbv_jax build-suite hard-v2 --budget $(($(left) - 60)) ;;
    v2-realistic) bench results/suite-hard-v2-realistic-gpu --suite hard-v2 --sensor realistic ;;
    v2-authors)
        bench results/suite-hard-v2-realistic-authors-gpu --suite hard-v2 --sensor realistic \
            --planners gsnbv --variant authors-gsnbv ;;
    v2-ideal) bench results/suite-hard-v2-ideal-gpu --suite hard-v2 --sensor ideal ;;
    v2-authors-ideal)
        bench results/suite-hard-v2-ideal-authors-gpu --suite hard-v2 --sensor ideal \
            --planners gsnbv --variant authors-gsnbv ;;
    v1-realistic) bench results/suite-hard-v1-realistic-gpu --suite hard-v1 --sensor realistic ;;
    detector)
        [ -f results/sweeps/detector-gpu/manifest.json ] && return 0
        # shellcheck disable=SC2086
        stop_in $(($(left) - 40)) python -m gsnbv_jax sweep sweeps/detector-gpu.toml $chunk \
            --out results/sweeps/detector-gpu ;;
    *) echo "unknown step $1" ;;
    esac
}

folder_of() {
    case $1 in
    build) echo "$built_here" ;;
    v2-realistic) echo results/suite-hard-v2-realistic-gpu ;;
    v2-authors) echo results/suite-hard-v2-realistic-authors-gpu ;;
    v2-ideal) echo results/suite-hard-v2-ideal-gpu ;;
    v2-authors-ideal) echo results/suite-hard-v2-ideal-authors-gpu ;;
    v1-realistic) echo results/suite-hard-v1-realistic-gpu ;;
    detector) echo results/sweeps/detector-gpu ;;
    esac
}
# Only this call's steps' folders are packed: calls may run side by side on one GPU, each
# with its own OUT and STEPS (MEM_FRACTION shared out between them).
mine=$(for s in ${STEPS:-build}; do folder_of "$s"; done)
pack() {
    local tmp="$OUT/.state.$BASHPID.tgz"
    # shellcheck disable=SC2046,SC2086  # the folders that exist yet, by name
    tar czf "$tmp" $(ls -d $mine 2>/dev/null) 2>>"$OUT/log-device.txt" && mv "$tmp" "$OUT/state.tgz"
}
(while sleep 60; do pack; done) &
packer=$!
for s in ${STEPS:-build}; do
    [ "$(left)" -gt 60 ] || break
    echo "== $s ($(left) s left)"
    step "$s" 2>&1 | tee -a "$OUT/log-$s.txt" | tail -n 3
done
pkill -P $packer 2>/dev/null; kill $packer 2>/dev/null
wait $packer 2>/dev/null
pack
rm -f "$OUT"/.state.*.tgz
cp "$OUT/state.tgz" "/tmp/gsnbv-state-${STEPS// /-}.tgz" 2>/dev/null
ls -la "$OUT"
