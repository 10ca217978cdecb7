#!/usr/bin/env bash
# The device's missing packages as one pruned tarball (the GPU machine has jax, numpy,
# scipy, optax, opencv, pillow, matplotlib, absl, etils; not mujoco, mujoco-mjx, typer
# >= 0.29 and what they need). The working tree that travels is limited to 64 MiB, so the
# parts nothing here imports are left out: MuJoCo's studio, its filament renderer and
# simulate viewer, mjx's test data and tests, PyOpenGL, pygments' lexers but Python's.
# trimesh/resources stays: mjx imports trimesh, whose import reads it.
#
#   bash benchmarks/device_site.sh .devcarry/devsite.tar.xz   # about 8 MB
#
# Check it before a device call, with only the device's packages on the path:
#   mkdir /tmp/s && tar xJf .devcarry/devsite.tar.xz -C /tmp/s &&
#   PYTHONPATH=/tmp/s:<a folder linking jax, numpy, scipy, optax, cv2, PIL, matplotlib,
#   absl, etils and their dist-info>:$PWD python3.12 -S -m gsnbv_jax bench --quick \
#   --trials 1 --groups 1 --planners gsnbv --no-figures --no-stages --out /tmp/x
set -euo pipefail
out=$(realpath -m "${1:?usage: device_site.sh OUT.tar.xz}")  # the script cds into its work folder
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
python3.12 -m pip download -q --only-binary=:all: --no-deps --python-version 3.12 \
    --platform manylinux2014_x86_64 --platform manylinux_2_17_x86_64 \
    --platform manylinux_2_27_x86_64 --platform manylinux_2_28_x86_64 --platform any \
    -d "$work/whl" mujoco==3.17.0 mujoco-mjx==3.17.0 trimesh==5.2.5 'typer>=0.29,<0.30' \
    click rich shellingham markdown-it-py mdurl pygments tqdm jaxtyping wadler_lindig \
    pydantic pydantic-core annotated-doc annotated-types typing-inspection typing_extensions
mkdir -p "$work/site"
for w in "$work"/whl/*.whl; do unzip -q -o "$w" -d "$work/site"; done
cd "$work/site"
rm -rf mujoco/experimental mujoco/mjx/test_data mujoco/mjx/warp/test_data mujoco/include \
    mujoco/plugin mujoco/_render_filament* mujoco/_simulate* bin
find . -name "*_test.py" -delete
find pygments/lexers -mindepth 1 ! -name __init__.py ! -name _mapping.py ! -name python.py \
    -exec rm -rf {} +
tar cJf "$out" .
ls -la "$out"
