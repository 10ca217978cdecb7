"""One trial (Alg. 1): sense -> map -> s_pick -> stop or plan -> move, at most V views.

``run_trial`` is a pure function of (key, scene, params) for a fixed context, with
a ``lax.while_loop`` over views; a finished trial stops changing, so under ``vmap``
a batch ends when its last trial is done. Logs are fixed-capacity arrays.
"""

from __future__ import annotations

import dataclasses
from typing import Any, NamedTuple

import jax
import jax.numpy as jnp
import numpy as np
from jaxtyping import Array, Bool, Float, Int

from gsnbv_jax import geometry
from gsnbv_jax.config import Params, StaticConfig
from gsnbv_jax.mapping import traversal, voxel_map
from gsnbv_jax.mapping.traversal import grid_spec
from gsnbv_jax.perception import components, scores
from gsnbv_jax.perception import detector as detector_mod
from gsnbv_jax.perception.prior import no_detection_prior
from gsnbv_jax.perception.sense import sense_view
from gsnbv_jax.planners import base, catalog
from gsnbv_jax.sim import render, sensor
from gsnbv_jax.sim.arm import load_arm, solve_ik
from gsnbv_jax.types import AVOCADO, Pose, Scene

# A trial's outcome beyond the planners' codes (planners.base): it stopped on a view it
# believed pickable that is not truly pickable (docs/scores.md).
FALSE_PICKABLE = base.FALSE_PICKABLE
# What a trial's first view showed (docs/scores.md): the fruit detected; visible (some
# of its silhouette unoccluded) but not detected; not visible at all.
VIEW0_DETECTED, VIEW0_VISIBLE_UNDETECTED, VIEW0_NOT_VISIBLE = 0, 1, 2
VIEW0_STATES = ("detected", "visible_undetected", "not_visible")


@dataclasses.dataclass(frozen=True)
class TrialContext:
    """Static for a batch: config, grid shape, arm, planner and detector.

    The grid's place is not: a scene bound to the context (``bind_scenes``) carries its
    own (``Scene.map_frame``), so scenes whose map boxes differ only in position share
    the context and its compiled programs. Scenes of another grid shape or arm base need
    a context of their own (``frame_key`` tells them apart)."""

    plan: base.PlanContext
    planner: base.Planner
    detector: detector_mod.Detector

    @property
    def static(self) -> StaticConfig:
        return self.plan.static


def make_context(static: StaticConfig, scene: Scene, detector: str | None = None) -> TrialContext:
    """Host side: the grid from the scene's map box, the arm at the scene's base, the
    detector named by ``detector`` (default: ``static.detector``), resolved here."""
    found = components.DETECTORS.resolve(static.detector if detector is None else detector)
    # Every trial renders the fruit's silhouette once (view 0's visible fraction).
    count = sensor.fruit_geom_count(scene)
    if count > static.silhouette_geoms:
        raise ValueError(
            f"silhouette_geoms must be >= {count} (the scene's fruit and peduncle geoms), "
            f"got {static.silhouette_geoms}"
        )
    grid = grid_spec(np.asarray(scene.map_min), np.asarray(scene.map_max), static.voxel_size)
    arm = load_arm(base=tuple(float(v) for v in np.asarray(scene.arm_base)))
    plan_ctx = base.PlanContext(static=static, grid=grid, arm=arm)
    return TrialContext(
        plan=plan_ctx,
        planner=catalog.make_planner(plan_ctx),
        detector=found,
    )


def frame_key(static: StaticConfig, scene: Scene) -> tuple:
    """What a context fixes of a (host) scene: its grid's voxel counts at the voxel size
    and its arm base (the arm's chain is built at it, as constants). Scenes of one key
    share a context and its compiled programs, wherever their map boxes lie."""
    grid = grid_spec(np.asarray(scene.map_min), np.asarray(scene.map_max), static.voxel_size)
    return _key_of(grid, scene.arm_base)


def _key_of(grid, arm_base) -> tuple:
    return grid.dims, tuple(np.asarray(arm_base, np.float32).tolist())


def bind_scenes(ctx: TrialContext, scenes: Scene, used=None) -> Scene:
    """Host side: ``scenes`` (one, or stacked on a leading axis) each with its map frame
    at the context's voxel size (``Scene.map_frame``), snapped as ``make_context`` snaps
    its grid, so that the trial maps every scene at its own place.

    The scenes at ``used`` (indices into the stack; None: all) must have the context's
    ``frame_key``; a ValueError names the first that does not.
    """
    single = np.ndim(scenes.map_min) == 1
    boxes = (scenes.map_min, scenes.map_max, scenes.arm_base)
    lo, hi, arm = (np.asarray(a).reshape(-1, 3) for a in boxes)
    grids = [grid_spec(a, b, ctx.static.voxel_size) for a, b in zip(lo, hi, strict=True)]
    want = _key_of(ctx.plan.grid, ctx.plan.arm.base)
    for i in range(len(grids)) if used is None else used:
        got = _key_of(grids[i], arm[i])
        if got != want:
            raise ValueError(
                f"scene {i}: its grid is {got[0]} voxels at {ctx.static.voxel_size} m with the "
                f"arm base at {list(got[1])}, this context's {want[0]} at {list(want[1])}; "
                "scenes of one compiled batch share the grid's voxel counts and the arm base "
                "(make a context for each trial.frame_key)"
            )
    frames = [traversal.map_frame(g) for g in grids]
    frame = jax.tree.map(lambda *xs: jnp.asarray(xs[0] if single else np.stack(xs)), *frames)
    return dataclasses.replace(scenes, map_frame=frame)


class ViewLog(NamedTuple):
    """One row per view slot (V = max_iterations + 1); ``taken`` marks real views."""

    taken: Bool[Array, " V"]
    position: Float[Array, "V 3"]
    quat: Float[Array, "V 4"]
    s_dis: Float[Array, " V"]
    s_occ: Float[Array, " V"]
    unoccluded: Float[Array, " V"]
    s_pick: Float[Array, " V"]
    fruit_position: Float[Array, "V 3"]
    fruit_axis: Float[Array, "V 3"]
    moved: Bool[Array, " V"]  # did the plan before this view move the camera
    true_s_pick: Float[Array, " V"]  # the view scored truly (sense.true_view)
    q: Float[Array, "V 6"]  # the arm's joint configuration at the view (IK's answer)
    candidates: base.PlanInfo  # leading axis V: the plan that led to view k (row 0 empty)


class TrialResult(NamedTuple):
    success: Bool[Array, ""]  # true success: stopped on a view that is truly pickable
    iterations: Int[Array, ""]  # planner calls before the view it stopped on
    position_error: Float[Array, ""]  # m, |f_pos - truth|
    axis_error_deg: Float[Array, ""]
    final_unoccluded: Float[Array, ""]
    failure: Int[Array, ""]  # OK / MAX_ITERATIONS / NO_CANDIDATE / IK_FAILED / FALSE_PICKABLE
    believed_success: Bool[Array, ""]  # the planner's own verdict: its s_pick passed
    best_true_s_pick: Float[Array, ""]  # the highest true s_pick of the views taken
    first_true_pickable: Int[Array, ""]  # the first truly pickable view (-1: none)
    view0_state: Int[Array, ""]  # VIEW0_STATES
    view0_visible_fraction: Float[Array, ""]  # visible share of the fruit's silhouette
    view0_true_s_dis: Float[Array, ""]  # s_dis of view 0 scored truly
    prior_error_m: Float[Array, ""]  # |no-detection prior - truth| (the prior is drawn always)


class TrialKeys(NamedTuple):
    """Every key a trial uses, split once up front so any view can be replayed."""

    sense: jax.Array  # (V,) one per view
    plan: jax.Array  # (V,) one per planning iteration
    init: jax.Array
    prior: jax.Array  # the no-detection prior's draws


def trial_keys(key: jax.Array, views: int) -> TrialKeys:
    keys = jax.random.split(key, 2 * views + 2)
    return TrialKeys(
        sense=keys[:views],
        plan=keys[views : 2 * views],
        init=keys[2 * views],
        prior=keys[2 * views + 1],
    )


def trial_key(seed, scene_stream) -> jax.Array:
    """The key of trial ``seed`` on a scene: ``scene_stream`` (uint32, the scene's own
    number: ``sim.scene.scene_stream``) folded into ``key(seed)``, so every planner
    sees the same draws on a scene and the scenes' draws are independent."""
    return jax.random.fold_in(jax.random.key(seed), scene_stream)


class TrialState(NamedTuple):
    keys: TrialKeys
    view: Int[Array, ""]  # index of the last view taken
    pose: Pose
    q: Float[Array, " 6"]
    voxel_map: voxel_map.VoxelMap
    fruit: scores.FruitEstimate
    first_fruit: scores.FruitEstimate
    obstacles: scores.ObstacleBuffer
    last: scores.Perception
    prior: Float[Array, " 3"]  # the no-detection prior (used where view 0 found no fruit)
    view0_visible_fraction: Float[Array, ""]
    view0_true_s_dis: Float[Array, ""]
    planner_state: Any
    done: Bool[Array, ""]
    failure: Int[Array, ""]
    last_ik_failed: Bool[Array, ""]
    log: ViewLog


def _log_view(log: ViewLog, k, pose: Pose, q, view, fruit, moved, info):
    seen = view.seen

    def put(arr, value):
        return arr.at[k].set(value)

    return ViewLog(
        taken=put(log.taken, True),
        position=put(log.position, pose.position),
        quat=put(log.quat, geometry.mat_to_quat(pose.rotation)),
        s_dis=put(log.s_dis, seen.s_dis),
        s_occ=put(log.s_occ, seen.s_occ),
        unoccluded=put(log.unoccluded, seen.unoccluded),
        s_pick=put(log.s_pick, seen.s_pick),
        fruit_position=put(log.fruit_position, fruit.position),
        fruit_axis=put(log.fruit_axis, fruit.axis),
        moved=put(log.moved, moved),
        true_s_pick=put(log.true_s_pick, view.truth.s_pick),
        q=put(log.q, q),
        candidates=jax.tree.map(put, log.candidates, info),
    )


def _empty_log(views: int, capacity: int) -> ViewLog:
    z = jnp.zeros
    info = jax.tree.map(lambda a: jnp.broadcast_to(a, (views, *a.shape)), base.empty_info(capacity))
    return ViewLog(
        z(views, bool),
        z((views, 3)),
        z((views, 4)),
        z(views),
        z(views),
        z(views),
        z(views),
        z((views, 3)),
        z((views, 3)),
        z(views, bool),
        z(views),
        z((views, 6)),
        info,
    )


def _map_update(ctx: TrialContext, grid, vmap_, depth, detections, pose, params):
    pixel_class, pixel_conf = detector_mod.pixel_semantics(detections, params)
    return voxel_map.update_map(
        vmap_, depth, pixel_class, pixel_conf, pose, ctx.static, params, grid
    )


def observation(state: TrialState, scene: Scene) -> base.Observation:
    """What the planner is shown after the state's last view."""
    return base.Observation(
        pose=state.pose,
        q=state.q,
        fruit=state.fruit,
        first_fruit=state.first_fruit,
        obstacles=state.obstacles,
        perception=state.last,
        scene=scene,
    )


def reset(key, ctx: TrialContext, scene: Scene, params: Params) -> TrialState:
    """The initial view: sense, first fruit estimate, ROI, first map update, planner init."""
    keys = trial_keys(key, ctx.static.views)
    pose = scene.initial_pose
    q0 = solve_ik(
        ctx.plan.arm, pose.position, pose.rotation[:, 2], ctx.plan.arm.home, ctx.static, params
    ).q
    view = sense_view(keys.sense[0], ctx.static, ctx.detector, scene, pose, params)
    seen = view.seen
    fruit = scores.update_fruit(scores.init_fruit_estimate(), seen, params)
    # No fruit found: every planner is told the same prior, drawn from the camera pose
    # and a stated error model, never from the truth (perception/prior.py).
    prior = no_detection_prior(keys.prior, pose, params)
    roi_center = jnp.where(fruit.valid, fruit.position, prior)
    fruit = dataclasses.replace(fruit, position=roi_center)
    grid = ctx.plan.grid_of(scene)
    if ctx.static.roi_at_truth:  # the authors' code (its one read of the truth): ROI at it
        roi_params = params.replace(roi_size=params.roi_size_truth)
        vmap_ = voxel_map.init_map(grid, scene.fruit_position, roi_params)
    else:
        vmap_ = voxel_map.init_map(grid, roi_center, params)
    vmap_ = _map_update(ctx, grid, vmap_, view.depth, view.detections, pose, params)
    obstacles = scores.append_obstacles(scores.init_obstacles(ctx.static), seen)
    log = _empty_log(ctx.static.views, ctx.planner.candidate_capacity)
    log = _log_view(
        log,
        0,
        pose,
        q0,
        view,
        fruit,
        jnp.asarray(False),
        base.empty_info(ctx.planner.candidate_capacity),
    )
    state = TrialState(
        keys=keys,
        view=jnp.asarray(0, jnp.int32),
        pose=pose,
        q=q0,
        voxel_map=vmap_,
        fruit=fruit,
        first_fruit=fruit,
        obstacles=obstacles,
        last=seen,
        prior=prior,
        view0_visible_fraction=visible_fraction(ctx, scene, pose, params, view.labels),
        view0_true_s_dis=view.truth.s_dis,
        planner_state=None,
        done=seen.pickable | (ctx.static.max_iterations == 0),
        failure=jnp.where(seen.pickable, base.OK, base.MAX_ITERATIONS).astype(jnp.int32),
        last_ik_failed=jnp.asarray(False),
        log=log,
    )
    planner_state = ctx.planner.init(keys.init, observation(state, scene), params)
    return state._replace(planner_state=planner_state)


def step(ctx: TrialContext, scene: Scene, params: Params, state: TrialState) -> TrialState:
    """Plan, move to the achieved pose, take and integrate the next view."""
    view = state.view + 1
    result, planner_state = ctx.planner.plan(
        state.keys.plan[view],
        state.planner_state,
        observation(state, scene),
        state.voxel_map,
        params,
    )
    no_candidate = result.failure == base.NO_CANDIDATE
    pose, q = result.pose, result.q
    sensed = sense_view(state.keys.sense[view], ctx.static, ctx.detector, scene, pose, params)
    seen = sensed.seen
    fruit = scores.update_fruit(state.fruit, seen, params)
    if ctx.static.freeze_fruit_on_discovery:  # the authors' code: no update once s_dis = 1
        discovered = jnp.any(state.log.taken & (state.log.s_dis > 0.5))
        fruit = jax.tree.map(lambda old, new: jnp.where(discovered, old, new), state.fruit, fruit)
    grid = ctx.plan.grid_of(scene)
    vmap_ = _map_update(ctx, grid, state.voxel_map, sensed.depth, sensed.detections, pose, params)
    obstacles = scores.append_obstacles(state.obstacles, seen)
    log = _log_view(state.log, view, pose, q, sensed, fruit, result.moved, result.info)
    new = state._replace(
        keys=state.keys,
        view=view,
        pose=pose,
        q=q,
        voxel_map=vmap_,
        fruit=fruit,
        first_fruit=state.first_fruit,
        obstacles=obstacles,
        last=seen,
        planner_state=planner_state,
        done=seen.pickable | (view >= ctx.static.max_iterations),
        failure=jnp.where(seen.pickable, base.OK, base.MAX_ITERATIONS).astype(jnp.int32),
        last_ik_failed=result.failure == base.IK_FAILED,
        log=log,
    )
    # No candidate: the trial ends where it stands, without a new view.
    ended = state._replace(
        done=jnp.asarray(True), failure=jnp.asarray(base.NO_CANDIDATE, jnp.int32)
    )
    return jax.tree.map(lambda a, b: jnp.where(no_candidate, a, b), ended, new)


def visible_fraction(ctx: TrialContext, scene: Scene, pose: Pose, params: Params, labels):
    """Visible fruit pixels over the fruit's pixels with every occluder removed."""
    _, clear = render.render(sensor.silhouette_scene(scene, ctx.static), pose, ctx.static, params)
    return jnp.sum(labels == AVOCADO) / jnp.maximum(jnp.sum(clear == AVOCADO), 1)


def view0_state(first_fruit_valid, visible) -> Int[Array, ""]:
    """VIEW0_STATES of a first view: the fruit detected, visible but not, or hidden."""
    hidden = jnp.where(visible > 0, VIEW0_VISIBLE_UNDETECTED, VIEW0_NOT_VISIBLE)
    return jnp.where(first_fruit_valid, VIEW0_DETECTED, hidden).astype(jnp.int32)


def result_of(state: TrialState, scene: Scene, params: Params) -> TrialResult:
    """The trial's outcome; the truth (scene.fruit_*) is read here, by the metrics only."""
    log = state.log
    believed = state.failure == base.OK
    truly = log.true_s_pick[state.view] > params.pick_threshold
    failure = jnp.where(
        (state.failure == base.MAX_ITERATIONS) & state.last_ik_failed, base.IK_FAILED, state.failure
    )
    failure = jnp.where(believed & ~truly, FALSE_PICKABLE, failure)
    true_pickable = log.taken & (log.true_s_pick > params.pick_threshold)
    return TrialResult(
        success=believed & truly,
        iterations=state.view,
        position_error=jnp.linalg.norm(state.fruit.position - scene.fruit_position),
        axis_error_deg=jnp.rad2deg(geometry.angle_between(state.fruit.axis, scene.fruit_axis)),
        final_unoccluded=state.last.unoccluded,
        failure=failure.astype(jnp.int32),
        believed_success=believed,
        best_true_s_pick=jnp.max(jnp.where(log.taken, log.true_s_pick, 0.0)),
        first_true_pickable=jnp.where(jnp.any(true_pickable), jnp.argmax(true_pickable), -1).astype(
            jnp.int32
        ),
        view0_state=view0_state(state.first_fruit.valid, state.view0_visible_fraction),
        view0_visible_fraction=state.view0_visible_fraction,
        view0_true_s_dis=state.view0_true_s_dis,
        prior_error_m=jnp.linalg.norm(state.prior - scene.fruit_position),
    )


def run_trial(key, ctx: TrialContext, scene: Scene, params: Params):
    """One whole trial: (TrialResult, ViewLog). Pure; jit/vmap it at the edge."""
    state = reset(key, ctx, scene, params)
    state = jax.lax.while_loop(lambda s: ~s.done, lambda s: step(ctx, scene, params, s), state)
    return result_of(state, scene, params), state.log


def advance(ctx: TrialContext, scene: Scene, params: Params, state: TrialState, steps: int):
    """At most ``steps`` more planning iterations (none once the trial is done), and how
    many ran: ``run_trial``'s loop cut into pieces, for the runner's slots. It is the same
    ``while_loop`` over ``step``, so under ``vmap`` a slot runs the same ops as a chunk's
    trial and ends with the same bits (tests/runner/test_continuous_batching.py)."""

    def more(carry):
        ran, s = carry
        return ~s.done & (ran < steps)

    def one(carry):
        ran, s = carry
        return ran + 1, step(ctx, scene, params, s)

    ran, state = jax.lax.while_loop(more, one, (jnp.asarray(0, jnp.int32), state))
    return state, ran
