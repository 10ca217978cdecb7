"""GS-NBV (SPEC §5): equidistant samples on the picking ring, semantic gain, a queue.

Every iteration the ring is rebuilt around the current fruit estimate; the rear
arc and the arcs between each view's obstacle points are excluded; the rest is
filtered by reach and batched IK; n points are sampled at equal arc spacing,
dissimilar ones are scored by G_sem and queued (zero gains too), and the queue's best
(``select_best``: motion factor refreshed, gain not re-evaluated) is the next view.
An empty queue after re-sampling keeps the camera (``base.STAYED``). Two flags give
the authors' code: ``gsnbv.discard_low_gain`` and ``gsnbv.stop_on_empty_queue``.
"""

from __future__ import annotations

import functools
from typing import NamedTuple

import jax
import jax.numpy as jnp
from jaxtyping import Array, Bool, Float, Int

from gsnbv_jax import geometry
from gsnbv_jax.config import Params, StaticConfig, knob, params_group, setting, static_group
from gsnbv_jax.mapping import line_of_sight as visibility
from gsnbv_jax.mapping import voxel_map
from gsnbv_jax.planners import base
from gsnbv_jax.sim.arm import IKResult, solve_ik_batch
from gsnbv_jax.types import Pose

RESAMPLE_OFFSETS = (0.0, 0.5, 0.25, 0.75, 0.125)  # fractions of a sample spacing (SPEC §5)
NAME = "gsnbv"


@static_group
class GsnbvStatic:
    """GS-NBV's capacities and flags (SPEC §5): ``gsnbv.<field>`` in a study's [static]."""

    ring_points: int = setting(440, lo=1, was="ring_points")  # round(2*pi*0.21 / 0.003)
    samples_per_iteration: int = setting(4, lo=2, was="samples_per_iteration")  # n
    # offsets 1/2, 1/4, 3/4, 1/8 of a spacing
    resample_tries: int = setting(4, was="resample_tries")
    queue_capacity: int = setting(4 * 5 * 10, lo=1, was="queue_capacity")
    # The authors' code (docs/planners.md), each off by default: the rear arc hard-coded as
    # gsnbv.rear_arc_fixed_deg in world azimuth (the paper's [225, 315] deg) instead of
    # centred on the direction from the arm base;
    rear_arc_fixed: bool = setting(False, was="rear_arc_fixed")
    # candidates with G_sem <= gsnbv.gain_min dropped (the code's 10 bits; the paper
    # queues every gain, a zero gain ranked below every positive one);
    discard_low_gain: bool = setting(False, was="gsnbv_discard_low_gain")
    # the queue empty after re-sampling ends the trial ("no_candidate"; the paper: the
    # camera stays, senses again and plans anew until max_iterations).
    stop_on_empty_queue: bool = setting(False, was="gsnbv_stop_on_empty_queue")


def own(static: StaticConfig) -> GsnbvStatic:
    """GS-NBV's static group of ``static``."""
    return static.group(NAME, GsnbvStatic)


@params_group
class GsnbvParams:
    """GS-NBV's own knobs (SPEC §5): ``params.gsnbv.<knob>``."""

    ring_radius: jax.Array = knob(0.21, 0.05, 0.6, was="ring_radius", unit="m")
    rear_arc_deg: jax.Array = knob(90.0, 0.0, 359.0, was="rear_arc_deg", unit="deg")
    motion_lambda: jax.Array = knob(-1.0, -20.0, 20.0, was="motion_lambda", unit="1/m")
    # Read only under gsnbv.discard_low_gain (static): the authors' code's 10 bits.
    gain_min: jax.Array = knob(10.0, 0.0, 1e9, was="gain_min", unit="bits")
    dissimilarity_radius: jax.Array = knob(0.1, 0.0, 1.0, was="dissimilarity_radius", unit="m")
    # n as a traced count under gsnbv.samples_per_iteration (0 = all of it), so a
    # sweep over n shares one compile.
    active_samples: jax.Array = knob(0.0, 0.0, 1000.0, was="active_samples")
    # The authors' code's hard-coded rear arc, world ring azimuths (gsnbv.rear_arc_fixed).
    rear_arc_fixed_deg: jax.Array = knob([225.0, 315.0], 0.0, 360.0, unit="deg")

    def check(self, static: StaticConfig) -> None:
        active = float(self.active_samples)
        if active != 0 and not 2 <= active <= own(static).samples_per_iteration:
            raise ValueError(
                f"gsnbv.active_samples must be 0 (all) or in [2, samples_per_iteration="
                f"{own(static).samples_per_iteration}], got {active:g}"
            )


class Queue(NamedTuple):
    position: Float[Array, "Q 3"]
    rotation: Float[Array, "Q 3 3"]
    q: Float[Array, "Q 6"]
    gain: Float[Array, " Q"]
    valid: Bool[Array, " Q"]


class GSNBVState(NamedTuple):
    queue: Queue
    history: Float[Array, "H 3"]  # every viewpoint sampled or visited
    history_valid: Bool[Array, " H"]


class RingSamples(NamedTuple):
    """The ring this iteration: points, which are usable, their arc order and IK."""

    points: Float[Array, "N 3"]
    usable: Bool[Array, " N"]
    order: Int[Array, " N"]  # ring indices sorted along the arc from p_b1 (usable first)
    count: Int[Array, ""]
    ik: IKResult


def excluded_by_obstacles(theta: Float[Array, " N"], center, axis, obstacles) -> Bool[Array, " N"]:
    """Ring azimuths inside the minor arc between any view's two obstacle points."""
    pair_theta = jax.vmap(lambda pair: geometry.ring_azimuth(center, axis, pair))(obstacles.pairs)
    a1, a2 = pair_theta[:, 0], pair_theta[:, 1]
    span = base.wrap_angle(a2 - a1)  # signed minor arc from a1 to a2
    rel = base.wrap_angle(theta[None, :] - a1[:, None])
    safe = jnp.where(jnp.abs(span) < 1e-9, 1.0, span)[:, None]
    inside = (rel / safe >= 0) & (rel / safe <= 1) & (jnp.abs(span)[:, None] >= 1e-9)
    return jnp.any(inside & obstacles.valid[:, None], axis=0)


def rear_arc(
    static: StaticConfig,
    params: Params,
    center: Float[Array, " 3"],
    axis: Float[Array, " 3"],
    arm_base: Float[Array, " 3"],
    theta: Float[Array, " N"],
) -> tuple[Bool[Array, " N"], Float[Array, ""], Float[Array, ""]]:
    """The ring azimuths GS-NBV never samples: (mask, the arc's centre, its half width).

    The paper centres ``gsnbv.rear_arc_deg`` on the direction from the arm base to the
    fruit; with ``gsnbv.rear_arc_fixed`` (the authors' code) the arc is the fixed world
    azimuths ``gsnbv.rear_arc_fixed_deg``.
    """
    if own(static).rear_arc_fixed:
        lo, hi = params.gsnbv.rear_arc_fixed_deg[0], params.gsnbv.rear_arc_fixed_deg[1]
        centre, width = jnp.deg2rad((lo + hi) / 2), hi - lo
    else:
        centre, width = base.arm_azimuth(center, axis, arm_base), params.gsnbv.rear_arc_deg
    return base.in_rear_arc(theta, centre, width), centre, jnp.deg2rad(width) / 2


def ring_samples(ctx: base.PlanContext, obs: base.Observation, params: Params) -> RingSamples:
    """Build the current ring and filter it (rear arc, obstacle arcs, reach, IK)."""
    n_ring = own(ctx.static).ring_points
    center, axis = obs.fruit.position, geometry.normalize(obs.fruit.axis)
    theta = jnp.arange(n_ring, dtype=jnp.float32) * (2 * jnp.pi / n_ring)
    points = geometry.ring_points(center, axis, params.gsnbv.ring_radius, theta)
    rear, theta_base, half_rear = rear_arc(
        ctx.static, params, center, axis, obs.scene.arm_base, theta
    )
    blocked = excluded_by_obstacles(theta, center, axis, obs.obstacles)
    shoulder_dist = jnp.linalg.norm(points - params.shoulder[None], axis=1)
    shell = (shoulder_dist >= params.reach_min) & (shoulder_dist <= params.reach_max)
    ik = solve_ik_batch(
        ctx.arm,
        points,
        geometry.normalize(center[None] - points),
        obs.q,
        ctx.static,
        params,
        obs.scene,
    )
    usable = ~rear & ~blocked & shell & ik.reachable
    arc_key = jnp.mod(theta - (theta_base + half_rear), 2 * jnp.pi)
    order = jnp.argsort(jnp.where(usable, arc_key, jnp.inf))
    return RingSamples(points, usable, order, jnp.sum(usable).astype(jnp.int32), ik)


def sample_indices(count: Int[Array, ""], n: int, offset: float, active=None) -> Int[Array, " n"]:
    """Arc indices floor((i + offset)(N - 1)/(n - 1)), clipped to the arc (SPEC §5).

    ``active`` (traced, <= n) spaces the samples as if n were ``active``; slots past it
    repeat the last index and are masked by the caller.
    """
    active = n if active is None else active
    i = jnp.arange(n, dtype=jnp.float32) + offset
    spacing = (count - 1).astype(jnp.float32) / (jnp.asarray(active, jnp.float32) - 1)
    idx = jnp.floor(i * spacing).astype(jnp.int32)
    return jnp.clip(idx, 0, jnp.maximum(count - 1, 0))


def active_samples(n: int, params: Params) -> Int[Array, ""]:
    """n of SPEC §5 as a traced count under the static capacity (0 = the capacity)."""
    wanted = jnp.round(params.gsnbv.active_samples).astype(jnp.int32)
    return jnp.where(wanted >= 2, jnp.minimum(wanted, n), n)


def _push(queue: Queue, items: Queue) -> Queue:
    """Insert the valid items into free queue slots (overflow is dropped)."""
    free_rank = jnp.cumsum(~queue.valid) - 1  # rank of each free slot
    item_rank = jnp.cumsum(items.valid) - 1
    # slot for item j: the free slot whose rank equals item j's rank
    match = (~queue.valid)[:, None] & (free_rank[:, None] == item_rank[None, :]) & items.valid[None]
    take = jnp.any(match, axis=1)
    src = jnp.argmax(match, axis=1)
    pick = lambda old, new: jnp.where(  # noqa: E731
        take.reshape((-1,) + (1,) * (old.ndim - 1)), new[src], old
    )
    return Queue(*(pick(o, n) for o, n in zip(queue, items, strict=True)))


def select_best(
    queue: Queue, current: Float[Array, " 3"], params: Params
) -> tuple[Int[Array, ""], Bool[Array, ""]]:
    """(slot, found): the next best view among the queue's valid items (SPEC §5).

    Every positive gain ranks above every zero gain: among positive gains the arg-max of
    U = G_sem exp(-λ d); with none, the largest motion factor exp(-λ d). Ties go to the
    lowest slot (items are queued in arc order).
    """
    motion = base.motion_factor(queue.position, current, params.gsnbv.motion_lambda)
    positive = queue.valid & (queue.gain > 0)
    # Scores compare within one tier only: the tier is picked first, so U and the bare
    # motion factor never compete.
    score = jnp.where(
        jnp.any(positive),
        jnp.where(positive, queue.gain * motion, -jnp.inf),
        jnp.where(queue.valid, motion, -jnp.inf),
    )
    return jnp.argmax(score), jnp.any(queue.valid)


def candidate_status(
    exists: Bool[Array, " n"], dissimilar: Bool[Array, " n"], low_gain: Bool[Array, " n"]
) -> Int[Array, " n"]:
    """Why each sample was kept or dropped (base.CAND_*), first reason first."""
    return jnp.where(
        ~exists,
        base.CAND_UNREACHABLE,
        jnp.where(
            ~dissimilar,
            base.CAND_SIMILAR,
            jnp.where(low_gain, base.CAND_LOW_GAIN, base.CAND_QUEUED),
        ),
    ).astype(jnp.int32)


def empty_queue_failure(static: StaticConfig) -> int:
    """Nothing to choose: the paper stays and plans anew; the authors' code ends the trial."""
    return base.NO_CANDIDATE if own(static).stop_on_empty_queue else base.STAYED


def candidate_gains(targets, blocking, grid, positions, rotations, static, params: Params):
    """G_sem of each candidate pose (N,), in bits."""
    return jax.vmap(
        lambda p, r: visibility.semantic_gain(targets, blocking, grid, Pose(p, r), static, params)
    )(positions, rotations)


def visit(history, history_valid, position):
    """The history with ``position`` in its first free slot (visited viewpoints count as
    sampled)."""
    slot = jnp.argmin(history_valid)
    return history.at[slot].set(position), history_valid.at[slot].set(True)


def dissimilar_to_history(positions, exists, history, history_valid, radius):
    """Each sample's dissimilarity test against the history (SPEC §5: no viewpoint within
    ``radius`` of one already sampled or visited), one sample after another, each
    existing sample joining the history as it is tested. (history, valid, ok)."""

    def one(carry, j):
        hist, hist_valid = carry
        p = positions[j]
        far = jnp.all(
            jnp.where(hist_valid, jnp.linalg.norm(hist - p[None], axis=1), jnp.inf) >= radius
        )
        ok = far & exists[j]
        put = jnp.argmin(hist_valid)
        hist = jnp.where(exists[j], hist.at[put].set(p), hist)
        hist_valid = jnp.where(exists[j], hist_valid.at[put].set(True), hist_valid)
        return (hist, hist_valid), ok

    (history, history_valid), ok = jax.lax.scan(
        one, (history, history_valid), jnp.arange(positions.shape[0])
    )
    return history, history_valid, ok


def low_gain_mask(gains, static: StaticConfig, params: Params):
    """The paper discards nothing for its gain; the authors' code keeps G > g_min only
    (written as the old code's test, so a NaN gain is dropped as before)."""
    if own(static).discard_low_gain:
        return ~(gains > params.gsnbv.gain_min)
    return jnp.zeros(gains.shape[0], bool)


def record_samples(info: base.PlanInfo, t, n: int, positions, gains, utilities, status):
    """``info`` with sampling round ``t``'s n candidates written at slots t*n ..."""
    sl = t * n
    return base.PlanInfo(
        positions=jax.lax.dynamic_update_slice(info.positions, positions, (sl, 0)),
        gains=jax.lax.dynamic_update_slice(info.gains, gains, (sl,)),
        utilities=jax.lax.dynamic_update_slice(info.utilities, utilities, (sl,)),
        status=jax.lax.dynamic_update_slice(info.status, status, (sl,)),
    )


class _Round(NamedTuple):
    """What one sampling round carries to the next."""

    t: Int[Array, ""]
    queue: Queue
    history: Float[Array, "H 3"]
    history_valid: Bool[Array, " H"]
    info: base.PlanInfo


def sampling_round(ring: RingSamples, gain_of, current, static, params, r: _Round) -> _Round:
    """One sampling of n ring points at round ``r.t``'s offset: dissimilarity against the
    history, G_sem of each (``gain_of(positions, rotations)``), the survivors queued."""
    n = own(static).samples_per_iteration
    offset = jnp.asarray(RESAMPLE_OFFSETS)[r.t]
    n_active = active_samples(n, params)
    idx = ring.order[sample_indices(ring.count, n, offset, n_active)]
    # Clipped indices may repeat; slots past the active count are never candidates.
    exists = (ring.count > 0) & (jnp.arange(n) < n_active)
    positions = ring.ik.pose.position[idx]
    rotations = ring.ik.pose.rotation[idx]
    history, history_valid, similar_ok = dissimilar_to_history(
        positions, exists, r.history, r.history_valid, params.gsnbv.dissimilarity_radius
    )
    gains = gain_of(positions, rotations)
    low_gain = low_gain_mask(gains, static, params)
    keep = similar_ok & ~low_gain
    utilities = gains * base.motion_factor(positions, current, params.gsnbv.motion_lambda)
    status = candidate_status(exists, similar_ok, low_gain)
    queue = _push(r.queue, Queue(positions, rotations, ring.ik.q[idx], gains, keep))
    info = record_samples(r.info, r.t, n, positions, gains, utilities, status)
    return _Round(r.t + 1, queue, history, history_valid, info)


def take_best(queue: Queue, info: base.PlanInfo, current, params: Params):
    """The queue's best candidate (``select_best``), marked chosen in ``info`` and taken
    off the queue. (best, found, queue, info)."""
    best, found = select_best(queue, current, params)
    chosen = found & jnp.all(info.positions == queue.position[best][None], axis=1)
    info = info._replace(
        status=jnp.where(chosen & (info.status == base.CAND_QUEUED), base.CAND_CHOSEN, info.status)
    )
    queue = queue._replace(valid=queue.valid.at[best].set(queue.valid[best] & ~found))
    return best, found, queue, info


def move_to(queue: Queue, best, found, obs: base.Observation, info, static) -> base.PlanResult:
    """The plan's result: the chosen candidate's pose and joints, or stay where it is."""
    return base.PlanResult(
        pose=Pose(
            jnp.where(found, queue.position[best], obs.pose.position),
            jnp.where(found, queue.rotation[best], obs.pose.rotation),
        ),
        q=jnp.where(found, queue.q[best], obs.q),
        moved=found,
        failure=jnp.where(found, base.OK, empty_queue_failure(static)).astype(jnp.int32),
        info=info,
    )


def empty_state(static: StaticConfig, history_size: int) -> GSNBVState:
    qcap = own(static).queue_capacity
    queue = Queue(
        jnp.zeros((qcap, 3)),
        jnp.tile(jnp.eye(3), (qcap, 1, 1)),
        jnp.zeros((qcap, 6)),
        jnp.zeros(qcap),
        jnp.zeros(qcap, bool),
    )
    history = jnp.zeros((history_size, 3))
    return GSNBVState(queue, history, jnp.zeros(history_size, bool))


def sample_tries(static: StaticConfig) -> int:
    """Samplings a plan may run: the first, then one re-sampling per offset left, at most
    ``gsnbv.resample_tries`` of them (RESAMPLE_OFFSETS bounds the count)."""
    return min(own(static).resample_tries, len(RESAMPLE_OFFSETS) - 1) + 1


def candidate_capacity(static: StaticConfig) -> int:
    """C of PlanInfo: n candidates for each sampling a plan may run."""
    return own(static).samples_per_iteration * sample_tries(static)


def history_size(static: StaticConfig) -> int:
    """Slots of the sampled-or-visited history: a plan's candidates for every planning
    iteration, one a view visited, and the queue's capacity besides."""
    return (
        own(static).queue_capacity
        + candidate_capacity(static) * static.max_iterations
        + static.views
    )


def initial_state(static: StaticConfig, key, obs: base.Observation, params: Params) -> GSNBVState:
    """The planner's state before the first plan: an empty queue and history."""
    del key, obs, params
    return empty_state(static, history_size(static))


def need_more_samples(tries: int, r: _Round) -> Bool[Array, ""]:
    """Re-sample while the queue is empty, up to ``tries`` samplings in all."""
    return (r.t < tries) & ~jnp.any(r.queue.valid)


def next_view(
    ctx: base.PlanContext,
    key,
    state: GSNBVState,
    obs: base.Observation,
    vmap_: voxel_map.VoxelMap,
    params: Params,
) -> tuple[base.PlanResult, GSNBVState]:
    """One GS-NBV plan (SPEC §5): sample the ring, queue the candidates, take the best."""
    del key  # GS-NBV is deterministic given the observation
    static = ctx.static
    ring = ring_samples(ctx, obs, params)
    grid = ctx.grid_of(obs.scene)
    targets = visibility.semantic_targets(vmap_, grid, static)
    blocking = voxel_map.occupied(vmap_)
    current = obs.pose.position
    history, history_valid = visit(state.history, state.history_valid, current)
    gain_of = functools.partial(
        candidate_gains, targets, blocking, grid, static=static, params=params
    )
    one_round = functools.partial(sampling_round, ring, gain_of, current, static, params)
    r = _Round(
        jnp.asarray(0),
        state.queue,
        history,
        history_valid,
        base.empty_info(candidate_capacity(static)),
    )
    r = one_round(r)  # the first sampling always runs
    r = jax.lax.while_loop(functools.partial(need_more_samples, sample_tries(static)), one_round, r)
    best, found, queue, info = take_best(r.queue, r.info, current, params)
    result = move_to(queue, best, found, obs, info, static)
    return result, GSNBVState(queue, r.history, r.history_valid)


def make(ctx: base.PlanContext) -> base.Planner:
    # Named functions, not partials: the executable store keys a program by its
    # planner's functions' module and qualified name (runner.program_key).
    def init(key, obs: base.Observation, params: Params) -> GSNBVState:
        return initial_state(ctx.static, key, obs, params)

    def plan(
        key, state: GSNBVState, obs: base.Observation, vmap_: voxel_map.VoxelMap, params: Params
    ):
        return next_view(ctx, key, state, obs, vmap_, params)

    return base.Planner(init=init, plan=plan, candidate_capacity=candidate_capacity(ctx.static))


def table2_stages(ctx: base.PlanContext) -> base.Table2Stages:
    """Table II's sub-processes of GS-NBV (SPEC §8), each its own program."""
    static, grid = ctx.static, ctx.grid
    n = own(static).samples_per_iteration

    def sampling(obs, params):  # the ring's samples: their indices and poses
        ring = ring_samples(ctx, obs, params)
        idx = ring.order[sample_indices(ring.count, n, 0.0)]
        return idx, Pose(ring.ik.pose.position[idx], ring.ik.pose.rotation[idx])

    def evaluate(vmap_, poses, params):
        targets = visibility.semantic_targets(vmap_, grid, static)
        occ = voxel_map.occupied(vmap_)
        return candidate_gains(targets, occ, grid, poses.position, poses.rotation, static, params)

    def poses(x, k=None):  # the sampled poses (the first k)
        idx, pose = x["sampling"]
        return pose if k is None else Pose(pose.position[:k], pose.rotation[:k])

    # The evaluations take the sampling stage's poses; the selection is the planner's own
    # (positive gains first), on the queue after the initial view.
    return base.Table2Stages(
        None,
        {
            "sampling": (sampling, lambda s, o, x, p: (o, p)),
            "one_evaluation": (evaluate, lambda s, o, x, p: (s.voxel_map, poses(x, 1), p)),
            "all_evaluations": (evaluate, lambda s, o, x, p: (s.voxel_map, poses(x), p)),
            "selection": (
                select_best,
                lambda s, o, x, p: (s.planner_state.queue, o.pose.position, p),
            ),
        },
        feeds=("sampling",),  # the evaluations take its poses
    )


def drawn_ring(params: Params) -> tuple[float, float]:
    """The ring the top-down figure draws about the estimate: (radius m, rear arc deg)."""
    return float(params.gsnbv.ring_radius), float(params.gsnbv.rear_arc_deg)


# The paper's numbers (SPEC §9): Table III, 10 trials a group; Table II, seconds on an
# i7-9750H + RTX 2070.
REGISTRATION = base.registration(
    NAME,
    make,
    params=GsnbvParams,
    static=GsnbvStatic,
    variants={
        "authors": {"rear_arc_fixed": True, "discard_low_gain": True, "stop_on_empty_queue": True},
        # GS-NBV's two queue flags alone, to measure what the paper's queue rule changes
        "authors-gsnbv": {"discard_low_gain": True, "stop_on_empty_queue": True},
    },
    table2=table2_stages,
    title="GS-NBV",
    colour="tab:red",
    ring=drawn_ring,
    obstacle_arcs=excluded_by_obstacles,
    paper_table3={
        1: dict(success=1.0, iterations=1.5, pos_err_m=0.04, axis_err_deg=22.6),
        2: dict(success=1.0, iterations=1.2, pos_err_m=0.02, axis_err_deg=30.0),
    },
    paper_table2=dict(
        sampling=0.017,
        one_evaluation=0.199,
        all_evaluations=1.473,
        selection=0.000,
        planning_step=1.576,
    ),
)
