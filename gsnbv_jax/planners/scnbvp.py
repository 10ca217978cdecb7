"""SC-NBVP (SPEC §6, Yi et al. 2024): random spherical candidates, a shielding score, an RRT.

SC(v) is the fraction of ROI sample points whose line of sight from v crosses an
occupied background voxel. Each iteration draws candidates on a sphere around
the picking point Q and on a small sphere around the camera, keeps the first
reachable ones, and moves along a short RRT toward the best utility.
"""

from __future__ import annotations

from typing import NamedTuple

import jax
import jax.numpy as jnp
from jaxtyping import Array, Bool, Float

from gsnbv_jax import geometry
from gsnbv_jax.config import Params, StaticConfig, knob, params_group, setting, static_group
from gsnbv_jax.mapping import voxel_map, walks
from gsnbv_jax.mapping.voxel_map import VoxelMap
from gsnbv_jax.planners import base
from gsnbv_jax.sim.arm import solve_ik, solve_ik_batch
from gsnbv_jax.types import BACKGROUND

NAME = "scnbvp"


@static_group
class ScnbvpStatic:
    """SC-NBVP's capacities and flags (SPEC §6): ``scnbvp.<field>`` in a study's [static]."""

    pool: int = setting(64, lo=1, was="scnbvp_pool")  # candidates drawn per sphere, then filtered
    candidates_per_sphere: int = setting(2, was="scnbvp_candidates_per_sphere")
    roi_lattice: tuple[int, int, int] = setting((8, 8, 12), was="scnbvp_roi_lattice")  # SC's sample
    rrt_nodes: int = setting(10, was="rrt_nodes")
    rrt_pool: int = setting(64, was="rrt_pool")  # random samples per RRT extension, then rejected
    # The implementation's choices, off by default: global azimuths drawn from [225, 315] deg;
    rear_wedge: bool = setting(False, was="scnbvp_rear_wedge")
    # RRT points rejected only near Q inside the box.
    rrt_local_reject: bool = setting(False, was="scnbvp_rrt_local_reject")


def own(static: StaticConfig) -> ScnbvpStatic:
    """SC-NBVP's static group of ``static``."""
    return static.group(NAME, ScnbvpStatic)


@params_group
class ScnbvpParams:
    """SC-NBVP's own knobs (SPEC §6): ``params.scnbvp.<knob>``."""

    picking_offset: jax.Array = knob(0.06, -0.3, 0.3, was="scnbvp_picking_offset", unit="m")
    sphere_radius: jax.Array = knob(0.21, 0.05, 0.6, was="scnbvp_sphere_radius", unit="m")
    local_radius: jax.Array = knob(0.1, 0.0, 0.5, was="scnbvp_local_radius", unit="m")
    motion_lambda: jax.Array = knob(1.0, -20.0, 20.0, was="scnbvp_lambda", unit="1/m")
    rrt_step: jax.Array = knob(0.1, 0.005, 0.5, was="rrt_step", unit="m")
    rrt_goal_radius: jax.Array = knob(0.1, 0.001, 0.5, was="rrt_goal_radius", unit="m")
    # SPEC is silent on goal bias; without any, 10 random nodes rarely head for the goal.
    rrt_goal_bias: jax.Array = knob(0.2, 0.0, 1.0, was="rrt_goal_bias")
    rrt_bounds_min: jax.Array = knob([-0.5, -0.5, 0.23], -3.0, 3.0, was="rrt_bounds_min", unit="m")
    rrt_bounds_max: jax.Array = knob([0.5, 0.5, 1.07], -3.0, 3.0, was="rrt_bounds_max", unit="m")


class SCNBVPState(NamedTuple):
    picking_point: Float[Array, " 3"]  # Q, fixed after the first view


def in_box(p, lo, hi) -> Bool[Array, ...]:
    """Points (..., 3) inside the axis-aligned box [lo, hi]."""
    lead = (1,) * (p.ndim - 1)
    return jnp.all((p >= lo.reshape(lead + (3,))) & (p <= hi.reshape(lead + (3,))), axis=-1)


def roi_lattice(vmap_: VoxelMap, shape: tuple[int, int, int]) -> Float[Array, "K 3"]:
    """A regular lattice of points filling the ROI box (SC's fixed-size ROI sample)."""
    axes = [(jnp.arange(n, dtype=jnp.float32) + 0.5) / n - 0.5 for n in shape]
    grid = jnp.stack(jnp.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
    return vmap_.roi_center[None] + grid * vmap_.roi_size[None]


def background_blocking(vmap_: VoxelMap) -> Bool[Array, " N"]:
    """Occupied background voxels, flattened: fruit and peduncle voxels do not block."""
    return (voxel_map.occupied(vmap_) & (vmap_.semantic_class == BACKGROUND)).reshape(-1)


def shielding(blocking_flat, ctx, grid, targets, position) -> Float[Array, ""]:
    """SC(v): fraction of ROI points whose line of sight from v is blocked, on ``grid``
    (the scene's: ``ctx.grid_of``)."""
    clear = walks.segments_clear(blocking_flat, grid, position, targets, ctx.static)
    return 1.0 - jnp.mean(clear.astype(jnp.float32))


def global_candidates(key, q_point, arm_base, pool: int, rear_wedge: bool, params: Params):
    """Pool on the sphere around Q: azimuth in the half facing the arm base (or the rear wedge)."""
    k_az, k_pol = jax.random.split(key)
    toward_base = arm_base - q_point
    facing = jnp.arctan2(toward_base[1], toward_base[0])
    if rear_wedge:  # the implementation's draw: theta in [225, 315] deg
        az = jnp.deg2rad(jax.random.uniform(k_az, (pool,), minval=225.0, maxval=315.0))
    else:
        az = facing + jax.random.uniform(k_az, (pool,), minval=-jnp.pi / 2, maxval=jnp.pi / 2)
    polar = jax.random.uniform(k_pol, (pool,), minval=0.0, maxval=jnp.pi)
    return geometry.sphere_points(q_point, params.scnbvp.sphere_radius, az, polar)


def local_candidates(key, camera, pool: int, params: Params):
    """Pool uniform on the small sphere around the current camera."""
    k_az, k_z = jax.random.split(key)
    az = jax.random.uniform(k_az, (pool,), minval=0.0, maxval=2 * jnp.pi)
    polar = jnp.arccos(jax.random.uniform(k_z, (pool,), minval=-1.0, maxval=1.0))
    return geometry.sphere_points(camera, params.scnbvp.local_radius, az, polar)


def rrt_toward(key, start, goal, canopy_min, canopy_max, q_point, ctx, params: Params):
    """Grow an RRT from start toward goal; return the goal if reached, else the last node."""
    static = ctx.static
    n_nodes = own(static).rrt_nodes + 1

    def allowed(p):
        inside = in_box(p, canopy_min, canopy_max)
        if own(static).rrt_local_reject:  # the implementation: only near Q counts
            inside = inside & (jnp.linalg.norm(p - q_point, axis=-1) < params.scnbvp.sphere_radius)
        return ~inside

    def extend(carry, key_k):
        nodes, count, last, reached = carry
        k_pool, k_bias = jax.random.split(key_k)
        pool = jax.random.uniform(
            k_pool,
            (own(static).rrt_pool, 3),
            minval=params.scnbvp.rrt_bounds_min,
            maxval=params.scnbvp.rrt_bounds_max,
        )
        ok = allowed(pool)
        sample = jnp.where(
            jax.random.uniform(k_bias) < params.scnbvp.rrt_goal_bias, goal, pool[jnp.argmax(ok)]
        )
        valid_nodes = jnp.arange(n_nodes) < count
        dist = jnp.where(valid_nodes, jnp.linalg.norm(nodes - sample[None], axis=1), jnp.inf)
        near = nodes[jnp.argmin(dist)]
        step = sample - near
        length = jnp.linalg.norm(step)
        new = near + step * jnp.minimum(1.0, params.scnbvp.rrt_step / jnp.maximum(length, 1e-9))
        add = allowed(new) & ~reached & (count < n_nodes)
        nodes = jnp.where(add, nodes.at[count].set(new), nodes)
        last = jnp.where(add, new, last)
        reached = reached | (add & (jnp.linalg.norm(new - goal) <= params.scnbvp.rrt_goal_radius))
        return (nodes, count + add.astype(jnp.int32), last, reached), None

    nodes = jnp.zeros((n_nodes, 3)).at[0].set(start)
    init = (
        nodes,
        jnp.asarray(1, jnp.int32),
        start,
        jnp.linalg.norm(start - goal) <= params.scnbvp.rrt_goal_radius,
    )
    (nodes, count, last, reached), _ = jax.lax.scan(
        extend, init, jax.random.split(key, own(static).rrt_nodes)
    )
    return jnp.where(reached, goal, last), nodes, count


def first_reachable(
    ctx: base.PlanContext,
    positions,
    obs: base.Observation,
    q_point,
    per_sphere: int,
    params: Params,
):
    """The first ``per_sphere`` pool points within reach and reachable by IK (and a mask)."""
    dist = jnp.linalg.norm(positions - params.shoulder[None], axis=1)
    shell = (dist >= params.reach_min) & (dist <= params.reach_max)
    ik = solve_ik_batch(
        ctx.arm,
        positions,
        geometry.normalize(q_point[None] - positions),
        obs.q,
        ctx.static,
        params,
        obs.scene,
    )
    ok = shell & ik.reachable
    rank = jnp.cumsum(ok) - 1
    slots = jnp.arange(per_sphere)
    pick = jnp.argmax(ok[None, :] & (rank[None, :] == slots[:, None]), axis=1)
    return positions[pick], ok[pick] & (rank[pick] == slots)


def initial_state(key, obs: base.Observation, params: Params) -> SCNBVPState:
    """Q: the first fruit estimate moved ``scnbvp.picking_offset`` along its axis (fixed
    from then on)."""
    del key
    fruit = obs.first_fruit
    return SCNBVPState(
        fruit.position + params.scnbvp.picking_offset * geometry.normalize(fruit.axis)
    )


def reachable_candidates(
    ctx: base.PlanContext, k_global, k_local, q_point, obs: base.Observation, params: Params
):
    """The candidates of both spheres (global about Q, then local about the camera), the
    first ``candidates_per_sphere`` reachable of each pool: (positions (C, 3), ok (C,))."""
    static = ctx.static
    per_sphere = own(static).candidates_per_sphere
    pool_g = global_candidates(
        k_global,
        q_point,
        obs.scene.arm_base,
        own(static).pool,
        own(static).rear_wedge,
        params,
    )
    pool_l = local_candidates(k_local, obs.pose.position, own(static).pool, params)
    cand_g, ok_g = first_reachable(ctx, pool_g, obs, q_point, per_sphere, params)
    cand_l, ok_l = first_reachable(ctx, pool_l, obs, q_point, per_sphere, params)
    return jnp.concatenate([cand_g, cand_l]), jnp.concatenate([ok_g, ok_l])


def shielding_utilities(
    ctx: base.PlanContext, blocking, targets, obs: base.Observation, positions, params: Params
):
    """(SC of each candidate, its utility): the drop in SC from the current view, times
    the motion factor."""
    grid = ctx.grid_of(obs.scene)
    sc_now = shielding(blocking, ctx, grid, targets, obs.pose.position)
    sc = jax.vmap(lambda p: shielding(blocking, ctx, grid, targets, p))(positions)
    utility = (sc_now - sc) * base.motion_factor(
        positions, obs.pose.position, params.scnbvp.motion_lambda
    )
    return sc, utility


def rrt_pose(ctx: base.PlanContext, key, obs: base.Observation, goal, q_point, params: Params):
    """The IK solution at the end of the RRT toward ``goal``, looking at Q."""
    end, _, _ = rrt_toward(
        key,
        obs.pose.position,
        goal,
        obs.scene.canopy_min,
        obs.scene.canopy_max,
        q_point,
        ctx,
        params,
    )
    return solve_ik(
        ctx.arm, end, geometry.normalize(q_point - end), obs.q, ctx.static, params, obs.scene
    )


def chosen_result(obs: base.Observation, ok, best, any_ok, ik, positions, sc, utility):
    """The plan's result: the RRT's end where one candidate was reachable and IK reaches
    it; else the camera stays (IK_FAILED)."""
    moved = any_ok & ik.reachable
    status = jnp.where(~ok, base.CAND_UNREACHABLE, base.CAND_QUEUED)
    status = jnp.where((jnp.arange(ok.shape[0]) == best) & any_ok, base.CAND_CHOSEN, status)
    info = base.PlanInfo(
        positions=positions, gains=1.0 - sc, utilities=utility, status=status.astype(jnp.int32)
    )
    return base.PlanResult(
        pose=jax.tree.map(lambda new, old: jnp.where(moved, new, old), ik.pose, obs.pose),
        q=jnp.where(moved, ik.q, obs.q),
        moved=moved,
        failure=jnp.where(moved, base.OK, base.IK_FAILED).astype(jnp.int32),
        info=info,
    )


def next_view(
    ctx: base.PlanContext,
    key,
    state: SCNBVPState,
    obs: base.Observation,
    vmap_: VoxelMap,
    params: Params,
) -> tuple[base.PlanResult, SCNBVPState]:
    """One SC-NBVP plan (SPEC §6): candidates on both spheres, the best utility, an RRT."""
    k_global, k_local, k_rrt = jax.random.split(key, 3)
    q_point = state.picking_point
    blocking = background_blocking(vmap_)
    targets = roi_lattice(vmap_, own(ctx.static).roi_lattice)
    positions, ok = reachable_candidates(ctx, k_global, k_local, q_point, obs, params)
    sc, utility = shielding_utilities(ctx, blocking, targets, obs, positions, params)
    best = jnp.argmax(jnp.where(ok, utility, -jnp.inf))
    any_ok = jnp.any(ok)
    ik = rrt_pose(ctx, k_rrt, obs, positions[best], q_point, params)
    return chosen_result(obs, ok, best, any_ok, ik, positions, sc, utility), state


def make(ctx: base.PlanContext) -> base.Planner:
    # Named functions, not partials: the executable store keys a program by its
    # planner's functions' module and qualified name (runner.program_key).
    def init(key, obs: base.Observation, params: Params) -> SCNBVPState:
        return initial_state(key, obs, params)

    def plan(key, state: SCNBVPState, obs: base.Observation, vmap_: VoxelMap, params: Params):
        return next_view(ctx, key, state, obs, vmap_, params)

    capacity = 2 * own(ctx.static).candidates_per_sphere
    return base.Planner(init=init, plan=plan, candidate_capacity=capacity)


def table2_stages(ctx: base.PlanContext) -> base.Table2Stages:
    """Table II's sub-processes of SC-NBVP (SPEC §8), each its own program."""
    static = ctx.static

    def sampling(key, q_point, obs, params):
        kg, kl = jax.random.split(key)
        pg = global_candidates(
            kg, q_point, obs.scene.arm_base, own(static).pool, own(static).rear_wedge, params
        )
        pl = local_candidates(kl, obs.pose.position, own(static).pool, params)
        per_sphere = own(static).candidates_per_sphere
        return (
            first_reachable(ctx, pg, obs, q_point, per_sphere, params),
            first_reachable(ctx, pl, obs, q_point, per_sphere, params),
        )

    def evaluate(vmap_, positions):
        blocking = background_blocking(vmap_)
        targets = roi_lattice(vmap_, own(static).roi_lattice)
        return jax.vmap(lambda p: shielding(blocking, ctx, ctx.grid, targets, p))(positions)

    def extra(start, obs, params):  # five sphere views and the stages' keys
        positions = geometry.sphere_points(
            start.planner_state.picking_point,
            params.scnbvp.sphere_radius,
            jnp.radians(jnp.array([60.0, 90.0, 120.0, 100.0, 80.0])),
            jnp.full(5, jnp.pi / 2),
        )
        return {"positions": positions, "keys": jax.random.split(jax.random.key(0))}

    def select(key, q_point, goal, obs, params):
        return rrt_toward(
            key,
            obs.pose.position,
            goal,
            obs.scene.canopy_min,
            obs.scene.canopy_max,
            q_point,
            ctx,
            params,
        )[0]

    def q(s):
        return s.planner_state.picking_point

    return base.Table2Stages(
        extra,
        {
            "sampling": (sampling, lambda s, o, x, p: (x["keys"][0], q(s), o, p)),
            "one_evaluation": (evaluate, lambda s, o, x, p: (s.voxel_map, x["positions"][:1])),
            "all_evaluations": (evaluate, lambda s, o, x, p: (s.voxel_map, x["positions"])),
            "selection": (
                select,
                lambda s, o, x, p: (x["keys"][1], q(s), x["positions"][0], o, p),
            ),
        },
    )


# The paper's numbers (SPEC §9): Table III, 10 trials a group; Table II, seconds.
REGISTRATION = base.registration(
    NAME,
    make,
    params=ScnbvpParams,
    static=ScnbvpStatic,
    shared_defaults={"semantic_kappa": 0.9},
    table2=table2_stages,
    title="SC-NBVP",
    colour="tab:blue",
    paper_table3={
        1: dict(success=0.3, iterations=6.0, pos_err_m=0.07, axis_err_deg=22.5),
        2: dict(success=0.6, iterations=4.5, pos_err_m=0.09, axis_err_deg=24.1),
    },
    paper_table2=dict(
        sampling=0.040,
        one_evaluation=0.645,
        all_evaluations=3.765,
        selection=0.072,
        planning_step=4.054,
    ),
)
