"""Table II's sub-process times: each stage its own jitted function at batch 1 (DESIGN.md).

A fused trial cannot be timed by stage, so every stage is compiled apart (its
compile time reported apart) and timed as the median of repeated calls on the
state after the initial view of the paper scene.
"""

from __future__ import annotations

import time
from typing import Any, NamedTuple

import jax
import jax.numpy as jnp
import numpy as np
import optax

from gsnbv_jax import geometry
from gsnbv_jax.mapping import line_of_sight as visibility
from gsnbv_jax.mapping import march, voxel_map
from gsnbv_jax.planners import gnbv, gsnbv, scnbvp
from gsnbv_jax.trial import TrialContext, observation, reset
from gsnbv_jax.types import Pose

STAGES = ("sampling", "one_evaluation", "all_evaluations", "selection", "planning_step")


class Timed(NamedTuple):
    """One jitted call timed: compile apart from run (STYLE: benchmarks report both)."""

    compile_s: float  # lower + XLA compile
    run_s: float  # median of the timed calls
    runs: list[float]  # every timed call, seconds
    output: Any  # the last call's output
    compiled: Any  # the compiled program (call it again without compiling)

    def as_dict(self) -> dict:
        return {"compile_s": self.compile_s, "run_s": self.run_s}


def timed(fn, *args, repeats: int = 5, warm: bool = True) -> Timed:
    """Compile ``jax.jit(fn)`` for ``args``, then time ``repeats`` calls (after one untimed
    call when ``warm``: the first call may still allocate). The one timer of the study's
    stage times and of every script in benchmarks/."""
    t0 = time.perf_counter()
    compiled = jax.jit(fn).lower(*args).compile()
    compile_s = time.perf_counter() - t0
    out = jax.block_until_ready(compiled(*args)) if warm else None
    runs = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = jax.block_until_ready(compiled(*args))
        runs.append(time.perf_counter() - t0)
    return Timed(compile_s, float(np.median(runs)), runs, out, compiled)


def _gsnbv_stages(ctx, obs, state, params):
    static, grid = ctx.static, ctx.plan.grid
    n = static.samples_per_iteration

    def sampling(obs, params):
        ring = gsnbv.ring_samples(ctx.plan, obs, params)
        return ring.order[gsnbv.sample_indices(ring.count, n, 0.0)]

    ring = jax.jit(lambda o, p: gsnbv.ring_samples(ctx.plan, o, p))(obs, params)
    idx = ring.order[gsnbv.sample_indices(ring.count, n, 0.0)]
    poses = Pose(ring.ik.pose.position[idx], ring.ik.pose.rotation[idx])

    def evaluate(vmap_, poses, params):
        targets = visibility.semantic_targets(vmap_, grid, static)
        occ = voxel_map.occupied(vmap_)
        return jax.vmap(
            lambda p, r: visibility.semantic_gain(targets, occ, grid, Pose(p, r), static, params)
        )(poses.position, poses.rotation)

    one = Pose(poses.position[:1], poses.rotation[:1])

    # The planner's own selection (positive gains first), on the queue after the initial view.
    return {
        "sampling": (sampling, (obs, params)),
        "one_evaluation": (evaluate, (state.vmap, one, params)),
        "all_evaluations": (evaluate, (state.vmap, poses, params)),
        "selection": (gsnbv.select_best, (state.planner_state.queue, obs.pose.position, params)),
    }


def _scnbvp_stages(ctx, obs, state, params):
    static = ctx.static
    q_point = state.planner_state.picking_point

    def sampling(key, obs, params):
        kg, kl = jax.random.split(key)
        pg = scnbvp.global_candidates(
            kg, q_point, obs.scene.arm_base, static.scnbvp_pool, static.scnbvp_rear_wedge, params
        )
        pl = scnbvp.local_candidates(kl, obs.pose.position, static.scnbvp_pool, params)
        per_sphere = static.scnbvp_candidates_per_sphere
        return (
            scnbvp.first_reachable(ctx.plan, pg, obs, q_point, per_sphere, params),
            scnbvp.first_reachable(ctx.plan, pl, obs, q_point, per_sphere, params),
        )

    def evaluate(vmap_, positions):
        blocking = scnbvp.background_blocking(vmap_)
        targets = scnbvp.roi_lattice(vmap_, static.scnbvp_roi_lattice)
        return jax.vmap(lambda p: scnbvp.shielding(blocking, ctx.plan, targets, p))(positions)

    positions = geometry.sphere_points(
        q_point,
        params.scnbvp.sphere_radius,
        jnp.radians(jnp.array([60.0, 90.0, 120.0, 100.0, 80.0])),
        jnp.full(5, jnp.pi / 2),
    )

    def select(key, goal, obs, params):
        return scnbvp.rrt_toward(
            key,
            obs.pose.position,
            goal,
            obs.scene.canopy_min,
            obs.scene.canopy_max,
            q_point,
            ctx.plan,
            params,
        )[0]

    return {
        "sampling": (sampling, (jax.random.key(0), obs, params)),
        "one_evaluation": (evaluate, (state.vmap, positions[:1])),
        "all_evaluations": (evaluate, (state.vmap, positions)),
        "selection": (select, (jax.random.key(1), positions[0], obs, params)),
    }


def _gnbv_stages(ctx, obs, state, params):
    static, grid = ctx.static, ctx.plan.grid
    target = obs.fruit.position

    def evaluate(vmap_, p, params):
        fields = march.gnbv_fields(vmap_)
        return jax.value_and_grad(
            lambda x: march.gnbv_gain(
                fields,
                grid,
                x,
                target,
                static,
                params,
                params.gnbv.beta,
                params.gnbv.opacity_threshold,
            )
        )(p)

    def select(grad, opt_state, p, params):
        updates, opt_state = gnbv.optimizer(params).update(grad, opt_state, p)
        return gnbv.clamp_position(
            optax.apply_updates(p, updates), obs.first_fruit.position, p[1], params
        ), opt_state

    p = obs.pose.position
    return {
        "one_evaluation": (evaluate, (state.vmap, p, params)),
        "all_evaluations": (evaluate, (state.vmap, p, params)),
        "selection": (select, (jnp.ones(3), state.planner_state.opt_state, p, params)),
    }


def time_stages(ctx: TrialContext, scene, params, repeats: int = 5) -> dict:
    """{stage: {"compile_s", "run_s"}} for ctx's planner on ``scene``'s initial view."""
    state = jax.jit(lambda k, s, p: reset(k, ctx, s, p))(jax.random.key(0), scene, params)
    obs = observation(state, scene)
    make = {"gsnbv": _gsnbv_stages, "scnbvp": _scnbvp_stages, "gnbv": _gnbv_stages}
    # A plugin planner has no stage breakdown here: only its whole planning step is timed.
    make_stages = make.get(ctx.static.planner)
    stages = make_stages(ctx, obs, state, params) if make_stages else {}
    out = {}
    for name, (fn, args) in stages.items():
        out[name] = timed(fn, *args, repeats=repeats).as_dict()
    if "sampling" not in out and make_stages:  # GNBV samples nothing (SPEC §8)
        out["sampling"] = {"compile_s": 0.0, "run_s": 0.0}
    out["planning_step"] = timed(
        ctx.planner.plan,
        jax.random.key(2),
        state.planner_state,
        obs,
        state.vmap,
        params,
        repeats=repeats,
    ).as_dict()
    return {name: out[name] for name in STAGES if name in out}
