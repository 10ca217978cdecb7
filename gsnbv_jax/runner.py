"""The one batched entry point: trials x scenes x param points on a fixed set of slots.

A batch is a flat list of items (seed, scene index, param index). Two executors run
them, each sharded over all local devices along its batch axis; both return numpy
arrays in item order, bit-identical for the same chunk size (DESIGN.md: batch by
slots, not by chunks).

* ``"slots"`` (the default, continuous batching): ``chunk`` trial slots live on the
  device as one batched ``TrialState``. ``advance`` runs every live slot for up to
  ``steps_per_call`` planning iterations (``trial.advance``; a done slot is frozen),
  then the host reads the done flags and ``refill`` collects finished slots (their
  ``result_of`` and ``ViewLog``) and writes the next items' ``reset`` into them. No
  slot waits for the slowest trial of a batch; the share of slot-iterations doing
  work is the run's ``occupancy``.
* ``"chunks"``: ``jit(vmap(run_trial))`` on chunks of ``chunk`` items; a vmapped
  ``while_loop`` runs every trial of a chunk until the chunk's slowest is done. A
  short last chunk is padded with copies of its first item and the padding dropped.

What is not about trials (the mesh and its shardings, padding and running chunks, the
processes' shares and the gather) is ``batching``'s, which the ring oracle's views run
through too. ``run_one`` runs a single trial unbatched, for ``gsnbv run``.
"""

from __future__ import annotations

import concurrent.futures
import dataclasses
import time
from collections.abc import Callable, Sequence
from typing import Any, NamedTuple

import jax
import jax.numpy as jnp
import numpy as np
from jax.sharding import PartitionSpec

from gsnbv_jax import backend, batching, executables, trial
from gsnbv_jax.config import Params
from gsnbv_jax.perception import components
from gsnbv_jax.planners import base
from gsnbv_jax.sim.stack import stack as stack  # re-exported: runner.stack(params)
from gsnbv_jax.types import Scene


@dataclasses.dataclass(frozen=True)
class BatchItem:
    seed: int
    scene: int  # index into the stacked scenes
    point: int = 0  # index into the stacked params
    stream: int = 0  # the scene's random stream (LoadedScene.stream): key = trial_key(seed, it)


ChunkHook = Callable[[np.ndarray, trial.TrialResult, trial.ViewLog], None]


EXECUTORS = ("slots", "chunks")
STEPS_PER_CALL = 1  # planning iterations an ``advance`` call runs (see lower_trials)


@dataclasses.dataclass
class BatchTiming:
    compile_s: float = 0.0
    run_s: float = 0.0
    # Chunks run; "slots": slot counts of trials (ceil(trials / slots)), so that
    # chunks x chunk_size reads the same for both executors.
    chunks: int = 0
    chunk_size: int = 0  # trials in flight: the chunk, or the slot count
    devices: int = 1
    trials: int = 0
    executor: str = "slots"  # or "chunks"; "one": run_one
    # Slot-iterations: ``offered`` = calls x iterations a call x slots (a chunk offers its
    # size times its longest trial), ``busy`` = those that ran a live trial's step.
    busy_slot_steps: int = 0
    offered_slot_steps: int = 0
    occupancy: float = 0.0  # busy / offered: the share of slot-iterations doing work
    advance_calls: int = 0  # "slots": compiled calls of advance
    refill_calls: int = 0  # "slots": compiled calls of refill
    steps_per_call: int = 0  # "slots": planning iterations an advance call runs at most
    refill_width: int = 0  # "slots": slots a refill call can collect and fill


def _pick(tree, index: np.ndarray):
    return jax.tree.map(lambda a: a[index], tree)


# Device bytes a trial takes, measured: results/suite-hard-v2-realistic-gpu (one H100,
# 640 px / 3 mm, realistic sensing, the three planners in chunks of 96) peaked at
# 18.85 GB, 196 MB a trial. Other presets scale it by the work-size model below, and
# MEMORY_MARGIN leaves room for what one study did not exercise.
MEASURED_BYTES_PER_TRIAL = 18.85e9 / 96
MEASURED_AT = (640, 0.003)  # (image size, voxel size) of that measurement
MEMORY_MARGIN = 1.5


def _work_size(image_size: int, voxel_size: float) -> float:
    """Per-trial memory up to a constant: the map (~80 B a voxel with its per-frame
    flags) plus the per-pixel temporaries of the render and map walk (~2 kB a pixel)."""
    return (0.42 * 0.45 * 0.84) / voxel_size**3 * 80 + image_size**2 * 2000


def bytes_per_trial(static) -> float:
    """The device bytes budgeted for one trial of ``static``: the measured figure scaled
    to its image and voxel size, times MEMORY_MARGIN."""
    scale = _work_size(static.image_size, static.voxel_size) / _work_size(*MEASURED_AT)
    return MEMORY_MARGIN * MEASURED_BYTES_PER_TRIAL * scale


def default_chunk_size(static, n_items: int, n_devices: int) -> int:
    """Trials in flight: half the device memory over ``bytes_per_trial`` (measured).

    On the CPU one trial a device: a CPU gains nothing from a wider batch, which
    costs about its width in time. Chunks would also run every trial as long as the
    slowest; slots would reset a quarter of them (``default_width``) at each refill.
    """
    if backend.on_cpu():
        return n_devices
    stats = jax.local_devices()[0].memory_stats() or {}
    budget = 0.5 * stats.get("bytes_limit", 16e9) * n_devices
    cap = max(1, int(budget // bytes_per_trial(static)))
    size = min(cap, n_items)
    return int(-(-size // n_devices) * n_devices)  # a multiple of the device count


def make_batched(ctx: trial.TrialContext) -> Callable:
    """jit(vmap(run_trial)) for one context; the batch axis is sharded over local devices."""

    def batched_trials(key, scene: Scene, params: Params):
        return trial.run_trial(key, ctx, scene, params)

    return jax.jit(jax.vmap(batched_trials))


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
    batching.open_collectives()


def run_trials(
    ctx: trial.TrialContext,
    scenes: Scene,
    params: Params,
    items: Sequence[BatchItem],
    chunk_size: int = 0,
    progress: Callable[[int], None] | None = None,
    on_chunk: ChunkHook | None = None,
    compiled: Compiled | None = None,
    executor: str = "slots",
) -> tuple[trial.TrialResult, trial.ViewLog, BatchTiming]:
    """Run every item; ``scenes``/``params`` are stacked (leading axis) pytrees.

    ``executor``: ``"slots"`` (continuous batching) or ``"chunks"`` (the module
    docstring); ``chunk_size`` is the slot count or the chunk. ``compiled``
    (``compile_trials`` of the same arguments) skips the compile; its executor wins; a
    multi-process run compiles for its own share of the items and ignores it.
    ``on_chunk(positions, result, log)`` sees finished trials in batches (positions
    into ``items``, numpy arrays; a chunk, or about a slot count of trials as they
    finish), e.g. to write them out while the rest run; it is called in a single
    process only. ``progress(n)`` is told of every ``n`` trials just finished.

    Under ``jax.distributed`` each process runs items p, p + P, p + 2P, ... on its
    local devices with the same executor and every process gets all results back (in
    item order).

    Each scene is mapped at its own place (``trial.bind_scenes``): the items' scenes may
    lie anywhere but must share the context's grid shape and arm base.
    """
    if executor not in EXECUTORS:
        raise ValueError(f"executor must be one of {EXECUTORS}, got {executor!r}")
    scenes = _bound(ctx, scenes, items)
    if jax.process_count() == 1:
        compiled = compiled or compile_trials(
            ctx, scenes, params, items, chunk_size, executor=executor
        )
        return _RUNS[compiled.executor](compiled, scenes, params, items, progress, on_chunk)
    if on_chunk is not None:
        raise ValueError("on_chunk is for single-process runs (results gather at the end)")
    mine = batching.share(items)
    own = compile_trials(ctx, scenes, params, mine, chunk_size, executor=executor)
    result, log, timing = _RUNS[executor](own, scenes, params, mine, progress, None)
    result, log = batching.gather((result, log), len(items))
    timing.trials = len(items)
    return result, log, timing


@dataclasses.dataclass(frozen=True)
class Compiled:
    """An executor's programs compiled for one context and slot count (``compile_trials``).

    ``executable`` is the chunk program (``"chunks"``) or ``advance`` (``"slots"``,
    whose ``refill`` and ``blank`` come beside it)."""

    executable: Any
    chunk: int
    compile_s: float
    executor: str = "chunks"
    refill: Any = None
    blank: Any = None
    width: int = 0  # refill width
    steps: int = 0  # planning iterations an advance call runs at most
    loaded: bool = False  # loaded ready-compiled (``executables``): no trace, no compile
    fresh: bool = False  # every program compiled here, none an XLA cache load: storable


def _chunk_size(ctx: trial.TrialContext, n_items: int, chunk_size: int) -> int:
    devices = jax.local_device_count()
    return batching.device_multiple(chunk_size or default_chunk_size(ctx.static, n_items, devices))


def _item_args(scenes: Scene, params: Params, items: Sequence[BatchItem], pad: np.ndarray):
    """Keys, scenes and params of the items at positions ``pad`` (a padded chunk)."""
    seeds = np.array([items[i].seed for i in pad], np.uint32)
    streams = np.array([items[i].stream for i in pad], np.uint32)
    keys = jax.vmap(trial.trial_key)(jnp.asarray(seeds), jnp.asarray(streams))
    return (
        keys,
        _pick(scenes, np.array([items[i].scene for i in pad], np.int64)),
        _pick(params, np.array([items[i].point for i in pad], np.int64)),
    )


def _chunk_args(
    scenes: Scene, params: Params, items: Sequence[BatchItem], idx: np.ndarray, chunk: int
):
    """Keys, scenes and params of items ``idx``, padded to ``chunk`` and sharded."""
    args = _item_args(scenes, params, items, batching.padded(idx, chunk))
    return jax.device_put(args, batching.sharded())


class Lowering(NamedTuple):
    """What fixes ``lower_trials``'s programs besides the context: the bound scenes, the
    slot or chunk count, and the slots executor's refill width and steps a call."""

    scenes: Scene
    chunk: int
    executor: str
    width: int
    steps: int


def _lowering(
    ctx: trial.TrialContext,
    scenes: Scene,
    items: Sequence[BatchItem],
    chunk_size: int,
    executor: str,
    steps_per_call: int,
    refill_width: int,
) -> Lowering:
    scenes = _bound(ctx, scenes, items)
    chunk = _chunk_size(ctx, len(items), chunk_size)
    if executor != "slots":
        return Lowering(scenes, chunk, executor, 0, 0)
    width = refill_width or default_width(chunk, jax.local_device_count())
    return Lowering(scenes, chunk, executor, width, steps_per_call)


def lower_trials(
    ctx: trial.TrialContext,
    scenes: Scene,
    params: Params,
    items: Sequence[BatchItem],
    chunk_size: int = 0,
    executor: str = "slots",
    steps_per_call: int = STEPS_PER_CALL,
    refill_width: int = 0,
) -> tuple[Any, int]:
    """The executor's programs traced and lowered for ``run_trials``: (lowered, chunk).

    ``"slots"``: ``steps_per_call`` iterations an ``advance`` call (1: a slot waits at
    most for the rest of one iteration; more amortise the dispatch and the host's read
    of the done flags), ``refill_width`` slots a refill call (0: ``default_width``)."""
    how = _lowering(ctx, scenes, items, chunk_size, executor, steps_per_call, refill_width)
    if executor == "slots":
        return lower_slots(ctx, how.scenes, params, how.chunk, how.width, how.steps), how.chunk
    args = _chunk_args(how.scenes, params, items, np.arange(min(how.chunk, len(items))), how.chunk)
    return make_batched(ctx).lower(*args), how.chunk


def program_key(ctx: trial.TrialContext, params: Params, how: Lowering) -> str | None:
    """The executable store's key of ``lower_trials``'s programs, from what fixes them
    (the context's static config, grid and arm base, the shapes of the scenes and params,
    the executor's sizes), with no trace; None where a planner, sensor or detector in the
    context is defined outside the package (``executables.in_package``)."""
    code = (ctx.planner.init, ctx.planner.plan, ctx.detector.detect)
    if not executables.in_package((*code, components.SENSORS.resolve(ctx.static.sensor).measure)):
        return None
    # The types alone (shape, dtype, weak type): no array is read back from the device.
    types = [str(jax.typeof(a)) for a in jax.tree.leaves((how.scenes, params))]
    return executables.key(
        {
            "programs": "runner.lower_trials",
            "static": repr(ctx.static),
            "grid": repr(ctx.plan.grid),
            "arm_base": np.asarray(ctx.plan.arm.base).tolist(),
            "code": [f"{f.__module__}.{f.__qualname__}" for f in code],
            "detector_needs_unoccluded": ctx.detector.needs_unoccluded,
            "capacity": ctx.planner.candidate_capacity,
            "shapes": [str(jax.tree.structure((how.scenes, params))), types],
            "lowering": [how.chunk, how.executor, how.width, how.steps],
        },
        backend.devices(),
    )


_PARTS = ("executable", "refill", "blank")  # a Compiled's programs, as the store keeps them


def compile_stored(
    ctx: trial.TrialContext,
    scenes: Scene,
    params: Params,
    items: Sequence[BatchItem],
    chunk_size: int = 0,
    executor: str = "slots",
    steps_per_call: int = STEPS_PER_CALL,
    refill_width: int = 0,
    on_traced: Callable[[], None] | None = None,
) -> Compiled:
    """``compile_trials`` through the executable store: the programs loaded ready-compiled
    where a run on this package's code stored them (no trace: ``executables``), else
    traced, compiled and, where XLA compiled them here, stored. ``on_traced`` is called
    once the trace is done (or skipped), so that a caller can start the next trace while
    XLA compiles."""
    how = _lowering(ctx, scenes, items, chunk_size, executor, steps_per_call, refill_width)
    name = program_key(ctx, params, how)
    t0 = time.perf_counter()
    found = executables.load(name) if name else None
    if found is not None:
        if on_traced is not None:
            on_traced()
        parts = {part: found.get(part) for part in _PARTS}
        return Compiled(
            chunk=how.chunk,
            compile_s=time.perf_counter() - t0,
            executor=executor,
            width=how.width,
            steps=how.steps,
            loaded=True,
            **parts,
        )
    lowered = lower_trials(
        ctx, scenes, params, items, chunk_size, executor, steps_per_call, refill_width
    )
    if on_traced is not None:
        on_traced()
    compiled = compile_lowered(*lowered)
    if name and compiled.fresh:  # one loaded from XLA's cache does not serialise whole
        programs = {part: getattr(compiled, part) for part in _PARTS}
        executables.store(name, {k: v for k, v in programs.items() if v is not None})
    return compiled


def _bound(ctx: trial.TrialContext, scenes: Scene, items: Sequence[BatchItem]) -> Scene:
    """The stacked scenes with their map frames at the context's voxel size, the items'
    scenes checked against the context (``trial.bind_scenes``): the place of each map is
    data, so one compiled program serves scenes wherever their map boxes lie."""
    return trial.bind_scenes(ctx, scenes, sorted({it.scene for it in items}))


def compile_lowered(lowered: Any, chunk: int) -> Compiled:
    """XLA's compile of a ``lower_trials`` result. It releases the GIL, so compiles of
    several contexts from threads overlap (``study.driver.run_study``); tracing does not."""
    t0 = time.perf_counter()
    if isinstance(lowered, SlotsLowered):
        return compile_slots(lowered, chunk)
    executable, fresh = executables.compile_fresh(lowered)
    return Compiled(executable, chunk, time.perf_counter() - t0, fresh=fresh)


def compile_trials(
    ctx: trial.TrialContext,
    scenes: Scene,
    params: Params,
    items: Sequence[BatchItem],
    chunk_size: int = 0,
    executor: str = "slots",
    **slot_options: int,
) -> Compiled:
    """Compile ahead of ``run_trials`` (same arguments; ``lower_trials``'s options)."""
    return compile_lowered(
        *lower_trials(ctx, scenes, params, items, chunk_size, executor, **slot_options)
    )


def _trial_steps(result: trial.TrialResult) -> np.ndarray:
    """Planning iterations each trial ran: one a view after the first, plus the one that
    found no candidate (it ends the trial without a view)."""
    failure = np.asarray(result.failure)
    return np.asarray(result.iterations) + (failure == base.NO_CANDIDATE)


def _run_chunks(
    compiled: Compiled,
    scenes: Scene,
    params: Params,
    items: Sequence[BatchItem],
    progress: Callable[[int], None] | None = None,
    on_chunk: ChunkHook | None = None,
) -> tuple[trial.TrialResult, trial.ViewLog, BatchTiming]:
    """The chunks executor on this process's devices."""
    chunk = compiled.chunk
    timing = BatchTiming(
        chunk_size=chunk,
        devices=jax.local_device_count(),
        trials=len(items),
        compile_s=compiled.compile_s,
        executor="chunks",
    )
    outputs = []

    def args_of(pad: np.ndarray):
        return _item_args(scenes, params, items, pad)

    for done in batching.chunks(compiled.executable, len(items), chunk, args_of):
        timing.run_s += done.run_s
        timing.chunks += 1
        outputs.append(done.output)
        steps = _trial_steps(done.output[0])
        timing.busy_slot_steps += int(steps.sum())
        timing.offered_slot_steps += chunk * int(steps.max())
        if on_chunk is not None:
            on_chunk(done.index, *done.output)
        if progress is not None:
            progress(len(done.index))
    timing.occupancy = timing.busy_slot_steps / max(timing.offered_slot_steps, 1)
    result, log = batching.concatenate(outputs)
    return result, log, timing


# The slots executor (continuous batching): programs, then the host's bookkeeping.


class Slots(NamedTuple):
    """The device side of the slots executor: the trial in flight in each slot."""

    state: trial.TrialState
    scene: Scene
    params: Params


class Request(NamedTuple):
    """One refill call's entries (device d's in the d-th of D equal blocks): the slot
    each collects and may fill, as an index among its own device's slots (the local
    slot count: none), and the item that goes in."""

    pos: jax.Array  # int32
    seed: jax.Array  # uint32
    stream: jax.Array  # uint32
    scene: jax.Array  # int32, into the stacked scenes
    point: jax.Array  # int32, into the stacked params
    fill: jax.Array  # bool: write the item's reset (else the slot keeps its state)
    hold: jax.Array  # bool: the reset only pads an unused slot: mark it done


def default_width(n_slots: int, n_devices: int) -> int:
    """Slots a refill call collects and fills: a quarter of them, at least one a device.

    A call resets every entry, used or not (static shapes), so a call as wide as the
    slots would reset them all where a few trials ended; one a device per call would
    take many calls when many end at once. On hard-v1 a trial runs 0-10 iterations,
    about a quarter of the slots ending in an iteration; more take more calls."""
    quarter = -(-n_slots // 4)
    return min(n_slots, -(-quarter // n_devices) * n_devices)


def _tree_where(pred, a, b):
    return jax.tree.map(lambda x, y: jnp.where(pred, x, y), a, b)


def _fresh(ctx: trial.TrialContext, scenes: Scene, params: Params, req: Request) -> Slots:
    """The request's items reset (one lane an entry), their scenes and params gathered."""
    scene, par = _pick(scenes, req.scene), _pick(params, req.point)

    def one(seed, stream, sc, pa):
        return trial.reset(trial.trial_key(seed, stream), ctx, sc, pa)

    state = jax.vmap(one)(req.seed, req.stream, scene, par)
    return Slots(state._replace(done=state.done | req.hold), scene, par)


def _advance_local(ctx: trial.TrialContext, steps: int) -> Callable:
    """One device's slots, each run for up to ``steps`` iterations; how many each ran."""

    def advance(slots: Slots):
        def one(scene, par, state):
            return trial.advance(ctx, scene, par, state, steps)

        state, ran = jax.vmap(one)(slots.scene, slots.params, slots.state)
        return slots._replace(state=state), ran

    return advance


def _refill_local(ctx: trial.TrialContext) -> Callable:
    """One device's refill: collect the requested slots' results and logs, then write
    the new items' resets into the slots marked ``fill``."""

    def refill(slots: Slots, scenes: Scene, params: Params, req: Request):
        old = jax.tree.map(lambda a: a.at[req.pos].get(mode="clip"), slots)
        result = jax.vmap(trial.result_of)(old.state, old.scene, old.params)
        # A call that only collects (the queue is empty) skips the resets: lax.cond at
        # this level is a real branch, not a select.
        new = jax.lax.cond(jnp.any(req.fill), lambda: _fresh(ctx, scenes, params, req), lambda: old)
        new = jax.vmap(_tree_where)(req.fill, new, old)
        slots = jax.tree.map(lambda a, b: a.at[req.pos].set(b, mode="drop"), slots, new)
        return slots, (result, old.state.log), new.state.done

    return refill


def _blank_local(shapes: Slots) -> Callable:
    """Zero slots marked done: placeholders until the first refill writes real resets."""

    def leaf(s):
        if jax.dtypes.issubdtype(s.dtype, jax.dtypes.prng_key):
            return jnp.broadcast_to(jax.random.key(0), s.shape)
        return jnp.zeros(s.shape, s.dtype)

    def blank():
        slots = jax.tree.map(leaf, shapes)
        return slots._replace(
            state=slots.state._replace(done=jnp.ones(slots.state.done.shape, bool))
        )

    return blank


@dataclasses.dataclass(frozen=True)
class SlotsLowered:
    """The slots executor's three programs, lowered (``lower_slots``)."""

    blank: Any
    advance: Any
    refill: Any
    width: int
    steps: int


def _request_shapes(width: int, sharding) -> Request:
    dtypes = (jnp.int32, jnp.uint32, jnp.uint32, jnp.int32, jnp.int32, jnp.bool_, jnp.bool_)
    return Request(*(jax.ShapeDtypeStruct((width,), d, sharding=sharding) for d in dtypes))


def lower_slots(
    ctx: trial.TrialContext, scenes: Scene, params: Params, n_slots: int, width: int, steps: int
) -> SlotsLowered:
    """``blank``, ``advance`` and ``refill`` for ``n_slots`` slots, traced and lowered.

    Each is jitted once for the context and slot count; ``advance`` and ``refill`` are
    ``shard_map``s over the local devices, so a device only touches its own slots (a
    refill's scatter never crosses devices) and donate the slots they are given."""
    mesh = batching.mesh()
    if n_slots % mesh.size or width % mesh.size or not 0 < width <= n_slots or steps < 1:
        raise ValueError(
            f"slots ({n_slots}) and refill width ({width}) must be multiples of the "
            f"{mesh.size} devices, 0 < width <= slots, and steps a call ({steps}) >= 1"
        )
    batch, whole = batching.sharded(), batching.replicated()

    def shaped(tree, sharding):
        return jax.tree.map(
            lambda s: jax.ShapeDtypeStruct(s.shape, s.dtype, sharding=sharding), tree
        )

    shapes = jax.eval_shape(
        lambda sc, pa, r: _fresh(ctx, sc, pa, r), scenes, params, _request_shapes(n_slots, None)
    )
    slots, tables = shaped(shapes, batch), shaped((scenes, params), whole)

    def smap(f, in_specs):
        b = PartitionSpec(batching.AXIS)
        return jax.shard_map(f, mesh=mesh, in_specs=in_specs, out_specs=b, check_vma=False)

    b, r = PartitionSpec(batching.AXIS), PartitionSpec()
    advance = jax.jit(smap(_advance_local(ctx, steps), (b,)), donate_argnums=0)
    refill = jax.jit(smap(_refill_local(ctx), (b, r, r, b)), donate_argnums=0)
    return SlotsLowered(
        blank=jax.jit(_blank_local(shapes), out_shardings=batch).lower(),
        advance=advance.lower(slots),
        refill=refill.lower(slots, *tables, _request_shapes(width, batch)),
        width=width,
        steps=steps,
    )


def compile_slots(lowered: SlotsLowered, n_slots: int) -> Compiled:
    """The three programs compiled side by side (XLA's compile releases the GIL)."""
    t0 = time.perf_counter()
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        advance = pool.submit(executables.compile_fresh, lowered.advance)
        refill = pool.submit(executables.compile_fresh, lowered.refill)
        blank = executables.compile_fresh(lowered.blank)
        advance, refill = advance.result(), refill.result()
    return Compiled(
        executable=advance[0],
        chunk=n_slots,
        compile_s=time.perf_counter() - t0,
        executor="slots",
        refill=refill[0],
        blank=blank[0],
        width=lowered.width,
        steps=lowered.steps,
        fresh=advance[1] and refill[1] and blank[1],
    )


class _Board:
    """The host's book of the slots, in small numpy arrays: the item each holds, which
    are done, and the queue's head. Nothing here reads the device."""

    def __init__(self, items: Sequence[BatchItem], n_slots: int, devices: int, width: int):
        self.items = items
        self.item = np.full(n_slots, -1)  # the item a slot holds (-1: none)
        self.done = np.ones(n_slots, bool)  # from the device after each advance
        self.blank = np.ones(n_slots, bool)  # no valid state yet: filled first, even as padding
        self.head = 0  # the next item of the queue
        self.local, self.per_call, self.devices = n_slots // devices, width // devices, devices

    def pending(self) -> np.ndarray:
        """Slots a refill must visit: finished ones (to collect), empty ones while the
        queue lasts, and blank ones."""
        finished = (self.item >= 0) & self.done
        empty = (self.item < 0) & (self.head < len(self.items))
        return finished | empty | self.blank

    def live(self) -> bool:
        return bool(np.any((self.item >= 0) & ~self.done))

    def plan(self) -> tuple[Request, np.ndarray, np.ndarray, np.ndarray]:
        """One refill call: its request, and per entry the slot (-1: none), the item it
        collects and the item it starts (-1: none). Up to ``per_call`` a device."""
        width = self.per_call * self.devices
        slot, collect, start = (np.full(width, -1) for _ in range(3))
        pending = self.pending().reshape(self.devices, self.local)
        for d in range(self.devices):
            mine = np.flatnonzero(pending[d])[: self.per_call]
            entries = d * self.per_call + np.arange(len(mine))
            slot[entries] = d * self.local + mine
        for e in np.flatnonzero(slot >= 0):
            s = slot[e]
            collect[e] = self.item[s] if self.item[s] >= 0 and self.done[s] else -1
            if self.head < len(self.items):
                start[e], self.head = self.head, self.head + 1
        return self._request(slot, start), slot, collect, start

    def _request(self, slot: np.ndarray, start: np.ndarray) -> Request:
        # An entry without a new item resets item 0, a valid trial: its lane is dropped
        # (fill off), or pads a blank slot, held done so that it never runs.
        chosen = [self.items[i] for i in np.maximum(start, 0)]
        local = np.where(slot >= 0, slot % self.local, self.local)  # local count: dropped
        return Request(
            pos=local.astype(np.int32),
            seed=np.array([it.seed for it in chosen], np.uint32),
            stream=np.array([it.stream for it in chosen], np.uint32),
            scene=np.array([it.scene for it in chosen], np.int32),
            point=np.array([it.point for it in chosen], np.int32),
            fill=(start >= 0) | ((slot >= 0) & self.blank[slot]),
            hold=(start < 0) & (slot >= 0) & self.blank[slot],
        )

    def update(self, slot: np.ndarray, start: np.ndarray, started_done: np.ndarray) -> None:
        """After a refill: the slots hold their new items (done ones are collected next)."""
        used = slot >= 0
        s = slot[used]
        self.item[s] = start[used]
        self.done[s] = np.where(start[used] >= 0, started_done[used], True)
        self.blank[s] = False


class _Collected:
    """Finished trials by item (numpy), told to ``progress`` as they come and handed to
    ``on_chunk`` about a slot count at a time (one parts file each, as a chunk was)."""

    def __init__(self, n_items: int, batch: int, progress, on_chunk):
        self.n_items, self.batch, self.progress, self.on_chunk = n_items, batch, progress, on_chunk
        self.out: Any = None
        self.waiting: list[int] = []
        self.callback_s = 0.0  # time in the callers' hooks, not the runner's

    def take(self, harvest, collect: np.ndarray) -> None:
        rows = np.flatnonzero(collect >= 0)
        if not len(rows):
            return
        got = jax.tree.map(lambda a: a[rows], jax.device_get(harvest))
        if self.out is None:
            self.out = jax.tree.map(lambda a: np.zeros((self.n_items, *a.shape[1:]), a.dtype), got)
        for out, new in zip(jax.tree.leaves(self.out), jax.tree.leaves(got), strict=True):
            out[collect[rows]] = new
        t0 = time.perf_counter()
        if self.progress is not None:
            self.progress(len(rows))
        self.waiting.extend(int(i) for i in collect[rows])
        if len(self.waiting) >= self.batch:
            self.flush()
        self.callback_s += time.perf_counter() - t0

    def flush(self) -> None:
        if self.waiting and self.on_chunk is not None:
            idx = np.sort(np.asarray(self.waiting))
            self.on_chunk(idx, *_pick(self.out, idx))
        self.waiting = []


def _run_slots(
    compiled: Compiled,
    scenes: Scene,
    params: Params,
    items: Sequence[BatchItem],
    progress: Callable[[int], None] | None = None,
    on_chunk: ChunkHook | None = None,
) -> tuple[trial.TrialResult, trial.ViewLog, BatchTiming]:
    """The slots executor on this process's devices: refill what is pending, advance
    every slot, read the done flags; until the queue is empty and every slot done."""
    n, mesh = compiled.chunk, batching.mesh()
    timing = BatchTiming(
        chunk_size=n,
        devices=mesh.size,
        trials=len(items),
        compile_s=compiled.compile_s,
        executor="slots",
        steps_per_call=compiled.steps,
        refill_width=compiled.width,
    )
    t0 = time.perf_counter()
    tables = jax.device_put((scenes, params), batching.replicated())
    batch = batching.sharded()
    board, got = (
        _Board(items, n, mesh.size, compiled.width),
        _Collected(len(items), n, progress, on_chunk),
    )
    slots = compiled.blank()
    while True:
        while board.pending().any():
            req, slot, collect, start = board.plan()
            slots, harvest, started = compiled.refill(slots, *tables, jax.device_put(req, batch))
            board.update(slot, start, np.asarray(started))
            got.take(harvest, collect)
            timing.refill_calls += 1
        if not board.live():
            break
        slots, ran = compiled.executable(slots)
        board.done = np.array(slots.state.done)  # the one read an iteration: n flags
        timing.advance_calls += 1
        timing.busy_slot_steps += int(np.asarray(ran).sum())
    got.flush()
    timing.run_s = time.perf_counter() - t0 - got.callback_s
    timing.chunks = -(-len(items) // n)
    timing.offered_slot_steps = timing.advance_calls * compiled.steps * n
    timing.occupancy = timing.busy_slot_steps / max(timing.offered_slot_steps, 1)
    return *got.out, timing


_RUNS = {"slots": _run_slots, "chunks": _run_chunks}


# One trial on its own (``gsnbv run``).


def run_one(
    ctx: trial.TrialContext, scene: Scene, params: Params, item: BatchItem
) -> tuple[trial.TrialResult, trial.ViewLog, BatchTiming]:
    """One trial, unbatched, on the default device: ``run_trial`` jitted for ``scene``
    and ``params`` as given (one scene, one param point; ``item``'s seed and stream draw
    its key, its scene and point indices are not read). Numpy arrays, no batch axis.

    ``gsnbv run``'s executor, whose records need one trial's every view (the ViewLog with
    its candidates, as ``run_trials`` returns them too). It runs no ``vmap`` and maps the
    scene at its map box as loaded (no ``bind_scenes``: the frame is the program's
    constant), so its bits are the ones `gsnbv run` has always recorded; the same trial
    in a batch agrees with it within DESIGN.md's float tolerance, not to the bit (the
    batched program fuses differently)."""
    key = trial.trial_key(item.seed, item.stream)

    def one(key, scene: Scene, params: Params):
        return trial.run_trial(key, ctx, scene, params)

    t0 = time.perf_counter()
    executable, _ = executables.compile_fresh(jax.jit(one).lower(key, scene, params))
    timing = BatchTiming(compile_s=time.perf_counter() - t0, executor="one")
    t0 = time.perf_counter()
    result, log = jax.block_until_ready(executable(key, scene, params))
    timing.run_s = time.perf_counter() - t0
    result, log = jax.device_get((result, log))
    steps = int(_trial_steps(result))
    timing.chunks, timing.chunk_size, timing.trials = 1, 1, 1
    timing.busy_slot_steps = timing.offered_slot_steps = steps
    timing.occupancy = 1.0
    return result, log, timing
