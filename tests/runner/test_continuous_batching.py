"""The slots executor (continuous batching) gives the chunked runner's trials bit for bit.

Trials of very different lengths share the slots: the paper scenes, scene 1 with its
first camera turned away from the fruit (the trial runs on the prior) and three param
points, one as the preset, one whose pick threshold of 0 ends a trial at view 0 and one
whose threshold of 1 runs it to ``max_iterations``. Fewer slots than items, so slots are
refilled while others still run. Every field of TrialResult and ViewLog must be equal to
the chunked runner's at the same chunk size: in this process, on four host devices and
under ``jax.distributed``.
"""

from __future__ import annotations

import dataclasses
import json
import os
import pathlib
import socket
import subprocess
import sys
import textwrap

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from gsnbv_jax import runner, trial
from gsnbv_jax.planners import catalog
from gsnbv_jax.sim import scene as scene_mod
from gsnbv_jax.sim.stack import stack, stacked_scenes
from gsnbv_jax.types import Pose

TESTS = pathlib.Path(__file__).resolve().parent
SMALL = {**dict(max_iterations=3, ik_iterations=30, ik_restarts=4), "scnbvp.pool": 16}
TURN_DEG = 120.0  # the fruit is far out of the first view: the longest trials
# (seed, scene, point): scenes 0, 1 (paper groups) and 2 (group 1 turned away); points
# 0 (the preset), 1 (pick threshold 0: most end at view 0), 2 (threshold 1: never pickable).
SPEC = ((0, 0, 2), (0, 0, 1), (1, 1, 0), (0, 2, 0), (1, 0, 1), (2, 1, 2), (1, 2, 1), (3, 0, 0))
SPEC += ((4, 2, 2),)


def _turned(scene):
    c, s = np.cos(np.radians(TURN_DEG)), np.sin(np.radians(TURN_DEG))
    yaw = jnp.asarray([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]], jnp.float32)
    pose = scene.initial_pose
    return dataclasses.replace(scene, initial_pose=Pose(pose.position, yaw @ pose.rotation))


def build(planner: str = "gsnbv"):
    """(ctx, scenes, params, items) of the mixed-length batch."""
    cfg = catalog.preset("quick", planner=planner, **SMALL)
    g1, g2 = scene_mod.load_paper_scene(1), scene_mod.load_paper_scene(2)
    both = stacked_scenes([g1, g2])
    first, second = (jax.tree.map(lambda a, i=i: a[i], both) for i in (0, 1))
    scenes = stack([first, second, _turned(first)])
    params = runner.stack(
        [cfg.params, cfg.params.replace(pick_threshold=0.0), cfg.params.replace(pick_threshold=1.0)]
    )
    streams = (g1.stream, g2.stream, g1.stream + 1)  # the turned scene draws its own keys
    items = [runner.BatchItem(seed, s, p, streams[s]) for seed, s, p in SPEC]
    return trial.make_context(cfg.static, g1.scene), scenes, params, items


def assert_same(a, b) -> None:
    """Every leaf of two (TrialResult, ViewLog) pairs equal, NaN where NaN."""
    paths = jax.tree_util.tree_flatten_with_path(a)[0]
    for (path, x), y in zip(paths, jax.tree.leaves(b), strict=True):
        np.testing.assert_array_equal(
            np.asarray(x), np.asarray(y), err_msg=jax.tree_util.keystr(path)
        )


@pytest.fixture(scope="module")
def batch():
    ctx, scenes, params, items = build()
    chunks = runner.run_trials(ctx, scenes, params, items, chunk_size=3, executor="chunks")
    return ctx, scenes, params, items, chunks


def test_the_batch_mixes_lengths(batch):
    *_, (result, _, timing) = batch
    steps = runner._trial_steps(result)
    assert 0 in steps and ctx_max(batch) in steps and len(set(steps.tolist())) >= 3, steps
    # The chunked runner's occupancy, from the trials' lengths: each chunk of 3 runs as
    # long as its longest trial.
    per_chunk = [steps[i : i + 3] for i in range(0, len(steps), 3)]
    assert timing.busy_slot_steps == steps.sum()
    assert timing.offered_slot_steps == sum(3 * c.max() for c in per_chunk)


def ctx_max(batch) -> int:
    return batch[0].static.max_iterations


@pytest.mark.parametrize(
    "options",
    [
        {},
        # CI time: 56 s cold; the default slots run in CI
        pytest.param({"refill_width": 3, "steps_per_call": 2}, marks=pytest.mark.slow),
    ],
    ids=["default", "wide-k2"],
)
def test_slots_give_the_chunks_trials_bit_for_bit(batch, options):
    ctx, scenes, params, items, chunks = batch
    compiled = runner.compile_trials(ctx, scenes, params, items, 3, "slots", **options)
    seen, told = [], []

    def on_chunk(pos, result, log):
        seen.append((pos, result, log))

    result, log, timing = runner.run_trials(
        ctx, scenes, params, items, 3, told.append, on_chunk, compiled
    )
    assert_same(chunks[:2], (result, log))
    assert timing.executor == "slots" and timing.chunk_size == 3 and timing.refill_calls > 3
    assert timing.busy_slot_steps == chunks[2].busy_slot_steps  # the same iterations ran
    if not options:  # one iteration a call: a slot idles only once the queue is empty
        assert timing.occupancy > chunks[2].occupancy
    # Every trial reaches on_chunk once, with the arrays the run returns.
    pos = np.concatenate([p for p, *_ in seen])
    assert sorted(pos.tolist()) == list(range(len(items))) and sum(told) == len(items)
    for p, res, lg in seen:
        assert_same(jax.tree.map(lambda a, p=p: a[p], (result, log)), (res, lg))


def test_board_starts_and_collects_every_item_once():
    """The host's bookkeeping alone, with made-up trial lengths on 3 devices."""
    rng = np.random.default_rng(0)
    items = [runner.BatchItem(seed=i, scene=0) for i in range(40)]
    board = runner._Board(items, n_slots=6, devices=3, width=3)
    started, collected = [], []
    while True:
        while board.pending().any():
            req, slot, collect, start = board.plan()
            used = slot >= 0
            assert np.all(slot[used] // 2 == np.flatnonzero(used))  # entry d is device d's
            assert np.all(req.pos[~used] == 2) and np.all(req.pos[used] == slot[used] % 2)
            started += start[start >= 0].tolist()
            collected += collect[collect >= 0].tolist()
            board.update(slot, start, rng.random(len(slot)) < 0.3)  # some end at view 0
        if not board.live():
            break
        board.done = board.done | (rng.random(6) < 0.4)
    assert sorted(started) == sorted(collected) == list(range(40))
    assert np.all(board.item == -1)


def test_unknown_executor_is_refused():
    with pytest.raises(ValueError, match="executor"):
        runner.run_trials(None, None, None, [], 3, executor="waves")


FOUR_DEVICES = textwrap.dedent("""
    import sys
    sys.path.insert(0, sys.argv[1])
    import jax
    from gsnbv_jax import runner
    from test_continuous_batching import assert_same, build
    assert jax.local_device_count() == 4, jax.local_device_count()
    ctx, scenes, params, items = build()
    chunks = runner.run_trials(ctx, scenes, params, items, 4, executor="chunks")
    # One slot a device; a refill call takes one a device, so devices refill apart.
    slots = runner.run_trials(ctx, scenes, params, items, 4, executor="slots")
    assert slots[2].devices == 4 and slots[2].refill_width == 4, slots[2]
    assert_same(chunks[:2], slots[:2])
    print("ITERATIONS", slots[0].iterations.tolist())
""")


@pytest.mark.slow  # CI time: 119 s cold; test_runner.py covers the device split
def test_four_host_devices(batch):
    env = dict(
        os.environ, XLA_FLAGS="--xla_force_host_platform_device_count=4", JAX_PLATFORMS="cpu"
    )
    out = subprocess.run(
        [sys.executable, "-c", FOUR_DEVICES, str(TESTS)],
        env=env,
        capture_output=True,
        text=True,
        timeout=1200,
    )
    assert out.returncode == 0, out.stderr[-3000:]
    iterations = json.loads(out.stdout.split("ITERATIONS", 1)[1])
    assert iterations == batch[4][0].iterations.tolist()  # the discrete outcome holds


DISTRIBUTED = textwrap.dedent("""
    import sys
    sys.path.insert(0, sys.argv[1])
    import jax
    import numpy as np
    from gsnbv_jax import runner
    runner.init_distributed(sys.argv[2], 2, int(sys.argv[3]))
    from test_continuous_batching import build
    ctx, scenes, params, items = build()
    result, log, timing = runner.run_trials(ctx, scenes, params, items, 3)  # slots
    assert timing.executor == "slots" and timing.trials == len(items), timing
    if jax.process_index() == 0:
        np.savez(sys.argv[4], *jax.tree.leaves((result, log)))
""")


@pytest.mark.slow  # CI time: 89 s cold; run with -m slow
def test_two_processes_joined_by_jax_distributed(batch, tmp_path):
    """Each process runs its share (items p, p + 2, ...) on three slots of its own; the
    gathered trials are the chunked runner's of this process, chunks of three."""
    with socket.socket() as sock:  # a free localhost port for the coordinator
        sock.bind(("127.0.0.1", 0))
        port = sock.getsockname()[1]
    env = dict(os.environ, JAX_PLATFORMS="cpu")
    saved = tmp_path / "trials.npz"
    procs = [
        subprocess.Popen(
            [sys.executable, "-c", DISTRIBUTED, str(TESTS), f"127.0.0.1:{port}", str(pid), saved],
            env=env,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        for pid in (0, 1)
    ]
    outputs = [p.communicate(timeout=1500) for p in procs]
    for p, (_, err) in zip(procs, outputs, strict=True):
        assert p.returncode == 0, err[-3000:]
    with np.load(saved) as got:
        leaves = [got[f"arr_{i}"] for i in range(len(got.files))]
    chunks = batch[4][:2]
    assert_same(chunks, jax.tree.unflatten(jax.tree.structure(chunks), leaves))
