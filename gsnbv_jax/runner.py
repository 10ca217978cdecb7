"""The one batched entry point: ``jit(vmap(run_trial))`` over trials x scenes x param points.

A batch is a flat list of items (seed, scene index, param index). Items run in
chunks of a fixed size (one compile for all chunks), each chunk sharded over all
local devices along its batch axis; a short last chunk is padded with copies of
its first item and the padding is dropped. Returns numpy arrays.
"""

from __future__ import annotations

import dataclasses
import itertools
import time
from collections.abc import Callable, Sequence
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np
from jax._src import distributed as jax_distributed  # the barrier below; no public one
from jax.experimental import multihost_utils
from jax.sharding import Mesh, NamedSharding, PartitionSpec

from gsnbv_jax import trial
from gsnbv_jax.config import Params
from gsnbv_jax.sim.stack import stack as stack  # re-exported: runner.stack(params)
from gsnbv_jax.types import Scene


@dataclasses.dataclass(frozen=True)
class BatchItem:
    seed: int
    scene: int  # index into the stacked scenes
    point: int = 0  # index into the stacked params
    stream: int = 0  # the scene's random stream (LoadedScene.stream): key = trial_key(seed, it)


ChunkHook = Callable[[np.ndarray, trial.TrialResult, trial.ViewLog], None]


@dataclasses.dataclass
class BatchTiming:
    compile_s: float = 0.0
    run_s: float = 0.0
    chunks: int = 0
    chunk_size: int = 0
    devices: int = 1
    trials: int = 0


def _pick(tree, index: np.ndarray):
    return jax.tree.map(lambda a: a[index], tree)


def default_chunk_size(static, n_items: int, n_devices: int) -> int:
    """Trials per compiled call: bounded by map memory (~9 B a voxel and a trial).

    On the CPU one trial a call: a vmapped ``while_loop`` runs every trial of a chunk
    until the slowest is done, and a CPU gains nothing from the wider batch, so the
    cost would be the chunk size times the longest trial instead of the sum.
    """
    if jax.default_backend() == "cpu":
        return n_devices
    stats = jax.local_devices()[0].memory_stats() or {}
    budget = 0.5 * stats.get("bytes_limit", 16e9) * n_devices
    voxels = (0.42 * 0.45 * 0.84) / static.voxel_size**3
    # Measured on an H100 (XLA's allocation at out-of-memory): ~200 MB a trial at
    # 320 px / 6 mm and ~525 MB at 640 px / 3 mm, mostly per-pixel temporaries of the
    # render and map walk. This bound is above both by 1.3-2.5x.
    per_trial = voxels * 80 + static.image_size**2 * 2000
    cap = max(1, int(budget // per_trial))
    size = min(cap, n_items)
    return int(-(-size // n_devices) * n_devices)  # a multiple of the device count


def _mesh() -> Mesh:
    return Mesh(np.array(jax.local_devices()), ("batch",))


def make_batched(ctx: trial.TrialContext) -> Callable:
    """jit(vmap(run_trial)) for one context; the batch axis is sharded over local devices."""

    def batched_trials(key, scene: Scene, params: Params):
        return trial.run_trial(key, ctx, scene, params)

    return jax.jit(jax.vmap(batched_trials))


_GATHERS = itertools.count()  # barrier names: one per gather, the same in every process


def _wait_for_every_process(timeout_s: float = 6 * 3600) -> None:
    """Block until every process has finished its share of the trials.

    The all-gather's CPU (Gloo) context gives up after 30 s when one process is
    still compiling or running, as on a loaded machine; the coordination service's
    barrier waits as long as a share can take. JAX's own serialization code uses the
    same client (there is no public barrier with a timeout).
    """
    client = jax_distributed.global_state.client
    if client is not None:
        client.wait_at_barrier(f"gsnbv_gather_{next(_GATHERS)}", int(timeout_s * 1000))


def init_distributed(coordinator: str, num_processes: int, process_id: int) -> None:
    """Join a multi-process run (one process a host; CPU collectives through gloo)."""
    if not 1 <= num_processes <= 65536:
        raise ValueError(f"--num-processes must be in [1, 65536], got {num_processes}")
    if not 0 <= process_id < num_processes:
        raise ValueError(f"--process-id must be in [0, {num_processes - 1}], got {process_id}")
    jax.config.update("jax_cpu_collectives_implementation", "gloo")
    jax.distributed.initialize(
        coordinator_address=coordinator, num_processes=num_processes, process_id=process_id
    )


def run_trials(
    ctx: trial.TrialContext,
    scenes: Scene,
    params: Params,
    items: Sequence[BatchItem],
    chunk_size: int = 0,
    progress: Callable[[int], None] | None = None,
    on_chunk: ChunkHook | None = None,
    compiled: Compiled | None = None,
) -> tuple[trial.TrialResult, trial.ViewLog, BatchTiming]:
    """Run every item; ``scenes``/``params`` are stacked (leading axis) pytrees.

    ``compiled`` (``compile_trials`` of the same arguments) skips the compile; a
    multi-process run compiles for its own share of the items and ignores it.
    ``on_chunk(positions, result, log)`` sees each finished chunk (positions into
    ``items``, numpy arrays), e.g. to write it out before the next one runs; it is
    called in a single process only.

    Under ``jax.distributed`` each process runs items p, p + P, p + 2P, ... on its
    local devices and every process gets all results back (in item order).
    """
    count, index = jax.process_count(), jax.process_index()
    if count == 1:
        return _run_local(ctx, scenes, params, items, chunk_size, progress, on_chunk, compiled)
    if on_chunk is not None:
        raise ValueError("on_chunk is for single-process runs (results gather at the end)")
    mine = list(items[index::count])
    per = -(-len(items) // count)
    mine += [mine[0]] * (per - len(mine))  # equal shapes for the all-gather
    result, log, timing = _run_local(ctx, scenes, params, mine, chunk_size, progress)
    _wait_for_every_process()
    gathered = multihost_utils.process_allgather((result, log))  # (P, per, ...)
    order = [(i % count, i // count) for i in range(len(items))]
    result, log = jax.tree.map(
        lambda a: np.stack([np.asarray(a)[p, j] for p, j in order]), gathered
    )
    timing.trials = len(items)
    return result, log, timing


@dataclasses.dataclass(frozen=True)
class Compiled:
    """``batched_trials`` compiled for one context and chunk shape (``compile_trials``)."""

    executable: Any
    chunk: int
    compile_s: float


def _chunk_size(ctx: trial.TrialContext, n_items: int, chunk_size: int) -> int:
    devices = jax.local_device_count()
    chunk = chunk_size or default_chunk_size(ctx.static, n_items, devices)
    return int(-(-chunk // devices) * devices)


def _chunk_args(
    scenes: Scene, params: Params, items: Sequence[BatchItem], idx: np.ndarray, chunk: int
):
    """Keys, scenes and params of items ``idx``, padded to ``chunk`` and sharded."""
    pad = np.concatenate([idx, np.full(chunk - len(idx), idx[0])])
    seeds = np.array([items[i].seed for i in pad], np.uint32)
    streams = np.array([items[i].stream for i in pad], np.uint32)
    keys = jax.vmap(trial.trial_key)(jnp.asarray(seeds), jnp.asarray(streams))
    args = (
        keys,
        _pick(scenes, np.array([items[i].scene for i in pad], np.int64)),
        _pick(params, np.array([items[i].point for i in pad], np.int64)),
    )
    return jax.device_put(args, NamedSharding(_mesh(), PartitionSpec("batch")))


def lower_trials(
    ctx: trial.TrialContext,
    scenes: Scene,
    params: Params,
    items: Sequence[BatchItem],
    chunk_size: int = 0,
) -> tuple[Any, int]:
    """``batched_trials`` traced and lowered for ``run_trials``'s chunks: (lowered, chunk)."""
    chunk = _chunk_size(ctx, len(items), chunk_size)
    args = _chunk_args(scenes, params, items, np.arange(min(chunk, len(items))), chunk)
    return make_batched(ctx).lower(*args), chunk


def compile_lowered(lowered: Any, chunk: int) -> Compiled:
    """XLA's compile of a ``lower_trials`` result. It releases the GIL, so compiles of
    several contexts from threads overlap (``study.run_study``); tracing does not."""
    t0 = time.perf_counter()
    executable = lowered.compile()
    return Compiled(executable, chunk, time.perf_counter() - t0)


def compile_trials(
    ctx: trial.TrialContext,
    scenes: Scene,
    params: Params,
    items: Sequence[BatchItem],
    chunk_size: int = 0,
) -> Compiled:
    """Compile ahead of ``run_trials`` (same arguments)."""
    return compile_lowered(*lower_trials(ctx, scenes, params, items, chunk_size))


def _run_local(
    ctx: trial.TrialContext,
    scenes: Scene,
    params: Params,
    items: Sequence[BatchItem],
    chunk_size: int = 0,
    progress: Callable[[int], None] | None = None,
    on_chunk: ChunkHook | None = None,
    compiled: Compiled | None = None,
) -> tuple[trial.TrialResult, trial.ViewLog, BatchTiming]:
    devices = jax.local_device_count()
    compiled = compiled or compile_trials(ctx, scenes, params, items, chunk_size)
    chunk = compiled.chunk
    timing = BatchTiming(
        chunk_size=chunk, devices=devices, trials=len(items), compile_s=compiled.compile_s
    )
    outputs = []
    for lo in range(0, len(items), chunk):
        idx = np.arange(lo, min(lo + chunk, len(items)))
        args = _chunk_args(scenes, params, items, idx, chunk)
        t0 = time.perf_counter()
        out = jax.block_until_ready(compiled.executable(*args))
        timing.run_s += time.perf_counter() - t0
        timing.chunks += 1
        real = len(idx)
        outputs.append(jax.tree.map(lambda a: np.asarray(a)[:real], out))  # noqa: B023
        if on_chunk is not None:
            on_chunk(idx, *outputs[-1])
        if progress is not None:
            progress(len(idx))
    result, log = jax.tree.map(lambda *xs: np.concatenate(xs), *outputs)
    return result, log, timing
