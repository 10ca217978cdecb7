"""GNBV (SPEC §6, Burusa et al. 2024): one AdamW step on a ray-marched semantic gain.

The camera position p is optimised (the look-at rotation is a stop-gradient),
clamped to a box around the first fruit estimate; the look-at target follows the
(unsmoothed) fruit estimate, clamped near the first one. One candidate an
iteration; if its IK fails the camera stays and the iteration still counts. That IK
tries every restart seed the arm has (``gnbv.ik_restarts``).
"""

from __future__ import annotations

import dataclasses
from typing import Any, NamedTuple

import jax
import jax.numpy as jnp
import optax
from jaxtyping import Array, Float

from gsnbv_jax import geometry
from gsnbv_jax.config import Params, StaticConfig, knob, params_group, setting, static_group
from gsnbv_jax.mapping import march
from gsnbv_jax.mapping.voxel_map import VoxelMap
from gsnbv_jax.planners import base
from gsnbv_jax.sim.arm import solve_ik

NAME = "gnbv"


@static_group
class GnbvStatic:
    """GNBV's capacities (SPEC §6): ``gnbv.<field>`` in a study's [static]."""

    samples_per_ray: int = setting(128, was="gnbv_samples_per_ray")
    ray_stride: int = setting(1, lo=1, was="gnbv_ray_stride")  # every k-th pixel row and column
    # Restarts of the IK of its one candidate an iteration; 0 = every seed the arm has. Its
    # first AdamW target (one 6.5 cm step on each axis from the initial camera) lies past a
    # wrist singularity of the initial configuration's branch: reachable only by a
    # reconfiguration that none of the first 8 seeds finds.
    ik_restarts: int = setting(0, lo=0, was="gnbv_ik_restarts")


def own(static: StaticConfig) -> GnbvStatic:
    """GNBV's static group of ``static``."""
    return static.group(NAME, GnbvStatic)


@params_group
class GnbvParams:
    """GNBV's own knobs (SPEC §6): ``params.gnbv.<knob>``."""

    learning_rate: jax.Array = knob(0.065, 1e-5, 10.0, was="gnbv_learning_rate")
    weight_decay: jax.Array = knob(0.01, 0.0, 1.0, was="gnbv_weight_decay")
    beta: jax.Array = knob(1e7, 1e-3, 1e9, was="gnbv_beta")  # opacity sigmoid's sharpness
    opacity_threshold: jax.Array = knob(0.51, 0.0, 1.0, was="gnbv_opacity_threshold")
    clamp_x: jax.Array = knob(0.26, 0.0, 1.0, was="gnbv_clamp_x", unit="m")
    clamp_y_back: jax.Array = knob(0.148, 0.0, 1.0, was="gnbv_clamp_y_back", unit="m")
    clamp_z: jax.Array = knob([-0.11, 0.21], -1.0, 1.0, was="gnbv_clamp_z", unit="m")
    target_clamp: jax.Array = knob([0.03, 0.03, 0.045], 0.0, 0.5, was="gnbv_target_clamp", unit="m")


class GNBVState(NamedTuple):
    position: Float[Array, " 3"]
    target: Float[Array, " 3"]
    y_start: Float[Array, ""]
    opt_state: Any


def optimizer(params: Params) -> optax.GradientTransformation:
    return optax.adamw(
        learning_rate=params.gnbv.learning_rate, weight_decay=params.gnbv.weight_decay
    )


def clamp_position(p, first_fruit, y_start, params: Params):
    """The box GNBV keeps its camera in (SPEC §6), around the first fruit estimate."""
    lo = jnp.stack(
        [
            first_fruit[0] - params.gnbv.clamp_x,
            first_fruit[1] - params.gnbv.clamp_y_back,
            first_fruit[2] + params.gnbv.clamp_z[0],
        ]
    )
    hi = jnp.stack(
        [first_fruit[0] + params.gnbv.clamp_x, y_start, first_fruit[2] + params.gnbv.clamp_z[1]]
    )
    return jnp.clip(p, lo, jnp.maximum(lo, hi))


def clamp_target(t, first_fruit, params: Params):
    box = params.gnbv.target_clamp
    return jnp.clip(t, first_fruit - box, first_fruit + box)


def gain_and_grad(vmap_: VoxelMap, grid, position, target, static, params: Params):
    """The ray-marched gain at the camera ``position`` looking at ``target``, and its
    gradient with respect to the position (SPEC §6)."""
    fields = march.march_fields(vmap_)

    def gain(p):
        return march.march_loss(
            fields,
            grid,
            p,
            target,
            static,
            params,
            params.gnbv.beta,
            params.gnbv.opacity_threshold,
            ray_stride=own(static).ray_stride,
            samples_per_ray=own(static).samples_per_ray,
        )

    return jax.value_and_grad(gain)(position)


def adamw_step(grad, opt_state, position, first_fruit, y_start, params: Params):
    """One AdamW step of the camera position, clamped to its box. (position, opt_state)."""
    updates, opt_state = optimizer(params).update(grad, opt_state, position)
    moved = clamp_position(optax.apply_updates(position, updates), first_fruit, y_start, params)
    return moved, opt_state


def make(ctx: base.PlanContext) -> base.Planner:
    static = ctx.static
    # One target an iteration, so IK affords every restart asked for (0 = all the arm's
    # seeds): the first AdamW target is reachable only by a reconfiguration that the
    # default 8 restarts miss (gnbv.ik_restarts).
    ik_static = dataclasses.replace(
        static, ik_restarts=own(static).ik_restarts or ctx.arm.seeds.shape[0] + 1
    )

    def init(key, obs: base.Observation, params: Params) -> GNBVState:
        del key
        p = obs.pose.position
        return GNBVState(p, obs.first_fruit.position, p[1], optimizer(params).init(p))

    def plan(key, state: GNBVState, obs: base.Observation, vmap_: VoxelMap, params: Params):
        del key  # deterministic given the observation
        first = obs.first_fruit.position
        target = clamp_target(obs.fruit.position, first, params)
        grid = ctx.grid_of(obs.scene)
        value, grad = gain_and_grad(vmap_, grid, state.position, target, static, params)
        grad = jnp.where(jnp.isfinite(grad), grad, 0.0)
        position, opt_state = adamw_step(
            grad, state.opt_state, state.position, first, state.y_start, params
        )
        ik = solve_ik(
            ctx.arm,
            position,
            geometry.normalize(target - position),
            obs.q,
            ik_static,
            params,
            obs.scene,
        )
        info = base.PlanInfo(
            positions=position[None],
            gains=-value[None],
            utilities=-value[None],
            status=jnp.where(ik.reachable, base.CAND_CHOSEN, base.CAND_UNREACHABLE)[None].astype(
                jnp.int32
            ),
        )
        result = base.PlanResult(
            pose=jax.tree.map(
                lambda new, old: jnp.where(ik.reachable, new, old), ik.pose, obs.pose
            ),
            q=jnp.where(ik.reachable, ik.q, obs.q),
            moved=ik.reachable,
            failure=jnp.where(ik.reachable, base.OK, base.IK_FAILED).astype(jnp.int32),
            info=info,
        )
        return result, GNBVState(position, target, state.y_start, opt_state)

    return base.Planner(init=init, plan=plan, candidate_capacity=1)


def table2_stages(ctx: base.PlanContext) -> base.Table2Stages:
    """Table II's sub-processes of GNBV (SPEC §8): it samples nothing."""
    static, grid = ctx.static, ctx.grid

    def evaluate(vmap_, p, target, params):
        return gain_and_grad(vmap_, grid, p, target, static, params)

    def select(grad, opt_state, p, first_fruit, params):
        return adamw_step(grad, opt_state, p, first_fruit, p[1], params)

    def evaluation(s, o, x, p):
        return (s.voxel_map, o.pose.position, o.fruit.position, p)

    # GNBV evaluates one view at a time: "all" is the same program (SPEC §8).
    return base.Table2Stages(
        None,
        {
            "one_evaluation": (evaluate, evaluation),
            "all_evaluations": (evaluate, evaluation),
            "selection": (
                select,
                lambda s, o, x, p: (
                    jnp.ones(3),
                    s.planner_state.opt_state,
                    o.pose.position,
                    o.first_fruit.position,
                    p,
                ),
            ),
        },
        same={"all_evaluations": "one_evaluation"},  # one program, compiled once
    )


# Re-estimated fruit, no smoothing; semantic kappa 1 (SPEC §4, §6). The paper's numbers
# (SPEC §9): Table III, 10 trials a group; Table II, seconds.
REGISTRATION = base.registration(
    NAME,
    make,
    params=GnbvParams,
    static=GnbvStatic,
    # GNBV's gain on every 2nd pixel row and column at 320 px: its gradient is the CPU's
    # costliest kernel (1.3 s at 320² vs 0.17 s at 160², 2 cores).
    static_presets={"quick": {"ray_stride": 2}},
    shared_defaults={"semantic_kappa": 1.0, "fruit_update_gain": 1.0},
    table2=table2_stages,
    title="GNBV",
    colour="tab:green",
    paper_table3={
        1: dict(success=0.6, iterations=2.7, pos_err_m=0.15, axis_err_deg=30.0),
        2: dict(success=0.5, iterations=2.6, pos_err_m=0.13, axis_err_deg=28.8),
    },
    paper_table2=dict(
        sampling=0.0,
        one_evaluation=0.130,
        all_evaluations=0.130,
        selection=0.328,
        planning_step=0.461,
    ),
)
