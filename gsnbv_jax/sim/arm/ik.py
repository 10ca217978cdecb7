"""Damped-least-squares IK for a camera target (position + optical axis, roll free).

The camera's z is the end effector's approach axis, joint 6's axis (reversed), which
passes through the camera, so roll is joint 6 alone: IK solves position + optical
axis (5 residuals) and then turns joint 6 so the image is upright as
``geometry.look_at`` would make it. One target per call; ``solve_ik_batch`` is its vmap.
"""

from __future__ import annotations

from typing import NamedTuple

import jax
import jax.numpy as jnp
from jaxtyping import Array, Bool, Float

from gsnbv_jax import geometry
from gsnbv_jax.config import Params, StaticConfig
from gsnbv_jax.sim.arm.collision import link_collides, obstacle_boxes
from gsnbv_jax.sim.arm.kinematics import (
    N_JOINTS,
    chain,
    chain_frames,
    upright_roll,
    wrap_continuous,
)
from gsnbv_jax.sim.arm.model import Arm
from gsnbv_jax.types import Pose, Scene

_STEP_MAX = 0.5  # rad per DLS step: bounds the linearisation error far from the target
_ROT_WEIGHT = 0.1  # m per rad: 2 deg of axis error weighs like 3.5 mm of position error


class IKResult(NamedTuple):
    """IK outcome for one target: joints, achieved pose (FK), flag and errors (m, deg)."""

    q: Float[Array, " 6"]
    pose: Pose
    reachable: Bool[Array, ""]
    position_error: Float[Array, ""]
    axis_error_deg: Float[Array, ""]


def _spd_solve(a: list, b: list) -> list:
    """Solve a x = b for a small SPD matrix (lists of scalars) by an unrolled Cholesky."""
    n = len(b)
    low = [[None] * n for _ in range(n)]
    for i in range(n):
        for j in range(i + 1):
            s = a[i][j] - sum(low[i][k] * low[j][k] for k in range(j))
            low[i][j] = jnp.sqrt(s) if i == j else s / low[j][j]
    y = []
    for i in range(n):
        y.append((b[i] - sum(low[i][k] * y[k] for k in range(i))) / low[i][i])
    x = [None] * n
    for i in reversed(range(n)):
        x[i] = (y[i] - sum(low[k][i] * x[k] for k in range(i + 1, n))) / low[i][i]
    return x


def _dls_step(
    arm: Arm,
    q: Float[Array, " 6"],
    target_position: Float[Array, " 3"],
    target_axis: Float[Array, " 3"],
    damping: Float[Array, ""],
) -> Float[Array, " 6"]:
    """One damped-least-squares step on 5 residuals: position and optical axis, roll free."""
    positions, rotations = chain(arm, q)
    cam, rc = positions[-1], rotations[-1]
    col = lambda r, j: [r[0][j], r[1][j], r[2][j]]  # noqa: E731
    dot = lambda u, v: u[0] * v[0] + u[1] * v[1] + u[2] * v[2]  # noqa: E731
    x, y = col(rc, 0), col(rc, 1)
    a = [target_axis[i] for i in range(3)]
    ax, ay, az = dot(a, x), dot(a, y), dot(a, col(rc, 2))
    # Rotation vector angle * (z x a)/|z x a| taking the axis onto the target, in camera x, y:
    # (z x a).x = -a.y and (z x a).y = a.x. Antiparallel axes: turn about camera x.
    sin = jnp.sqrt(ax * ax + ay * ay)
    angle = jnp.arctan2(sin, az)
    scale = angle / jnp.maximum(sin, 1e-12)
    err = [target_position[i] - cam[i] for i in range(3)]
    err += [
        _ROT_WEIGHT * jnp.where(sin > 1e-6, -ay * scale, angle),
        _ROT_WEIGHT * jnp.where(sin > 1e-6, ax * scale, 0.0),
    ]
    jac = []  # per joint: d(position) = axis x (camera - joint), d(axis) on camera x and y
    for k in range(1, N_JOINTS + 1):
        w, o = col(rotations[k], 2), positions[k]
        d = [cam[i] - o[i] for i in range(3)]
        jac.append(
            [
                w[1] * d[2] - w[2] * d[1],
                w[2] * d[0] - w[0] * d[2],
                w[0] * d[1] - w[1] * d[0],
                _ROT_WEIGHT * dot(x, w),
                _ROT_WEIGHT * dot(y, w),
            ]
        )
    jac, err = jax.lax.optimization_barrier((jac, err))
    lam2 = damping * damping
    lhs = [
        [sum(jk[i] * jk[j] for jk in jac) + (lam2 if i == j else 0.0) for j in range(5)]
        for i in range(5)
    ]
    u = _spd_solve(lhs, err)
    dq = jnp.stack([sum(jk[i] * u[i] for i in range(5)) for jk in jac])
    dq = dq * jnp.minimum(1.0, _STEP_MAX / jnp.maximum(jnp.max(jnp.abs(dq)), 1e-12))
    return jnp.clip(q + dq, arm.q_min, arm.q_max)


def _descend(arm: Arm, q0, target_position, target_axis, static: StaticConfig, params: Params):
    """``static.ik_iterations`` DLS steps from ``q0``, the joints wrapped continuous."""

    def step(_, q):
        return _dls_step(arm, q, target_position, target_axis, params.ik_damping)

    return wrap_continuous(
        arm,
        jax.lax.fori_loop(
            0, static.ik_iterations, step, q0, unroll=static.unroll(static.ik_iterations)
        ),
    )


def _restart_errors(arm: Arm, qs, target_position, target_axis, params: Params, scene):
    """Each restart's (position error, axis error in deg, reachable): within tolerance,
    inside the joint limits and, given a scene, collision-free."""
    positions, rotations = jax.vmap(chain_frames, in_axes=(None, 0))(arm, qs)
    pos_err = jnp.linalg.norm(positions[:, -1] - target_position[None], axis=-1)
    axis_err = jnp.degrees(
        jax.vmap(geometry.angle_between, in_axes=(0, None))(rotations[:, -1, :, 2], target_axis)
    )
    ok = (pos_err <= params.ik_position_tol) & (axis_err <= params.ik_axis_tol_deg)
    ok = ok & jnp.all((qs >= arm.q_min[None]) & (qs <= arm.q_max[None]), axis=1)
    if scene is not None:
        collides = jax.vmap(link_collides, in_axes=(None, 0, None, None, None))(
            arm, qs, scene.canopy_min, scene.canopy_max, obstacle_boxes(scene)
        )
        ok = ok & ~collides
    return pos_err, axis_err, ok


def solve_ik(
    arm: Arm,
    target_position: Float[Array, " 3"],
    target_axis: Float[Array, " 3"],
    q_seed: Float[Array, " 6"],
    static: StaticConfig,
    params: Params,
    scene: Scene | None = None,
) -> IKResult:
    """Joints putting the camera at ``target_position`` with its optical axis ``target_axis``.

    Runs ``static.ik_iterations`` DLS steps from q_seed and from ``static.ik_restarts - 1``
    fixed spread seeds, then keeps, of the restarts that are reachable (within tolerance,
    inside the limits and, given a scene, collision-free), the one moving the joints least
    from q_seed; if none is, the one with the smallest error. The target is never clamped.
    """
    n_seeds = static.ik_restarts - 1
    if not 0 <= n_seeds <= arm.seeds.shape[0]:
        raise ValueError(
            f"ik_restarts must be in [1, {arm.seeds.shape[0] + 1}], got {static.ik_restarts}"
        )
    target_position = jnp.asarray(target_position, jnp.float32)
    target_axis = geometry.normalize(jnp.asarray(target_axis, jnp.float32))
    q_seed = jnp.clip(jnp.asarray(q_seed, jnp.float32), arm.q_min, arm.q_max)
    qs = jax.vmap(lambda q0: _descend(arm, q0, target_position, target_axis, static, params))(
        jnp.concatenate([q_seed[None], arm.seeds[:n_seeds]])
    )
    pos_err, axis_err, ok = _restart_errors(arm, qs, target_position, target_axis, params, scene)
    motion = jnp.sum(jnp.abs(wrap_continuous(arm, qs - q_seed[None])), axis=1)
    miss = pos_err / params.ik_position_tol + axis_err / params.ik_axis_tol_deg
    best = jnp.argmin(jnp.where(ok, motion, 1e6 + miss))
    q = upright_roll(arm, qs[best])
    position, rotation = (x[-1] for x in chain_frames(arm, q))
    return IKResult(
        q=q,
        pose=Pose(position=position, rotation=rotation),
        reachable=ok[best],
        position_error=pos_err[best],
        axis_error_deg=axis_err[best],
    )


def solve_ik_batch(
    arm: Arm,
    target_positions: Float[Array, "N 3"],
    target_axes: Float[Array, "N 3"],
    q_seed: Float[Array, " 6"],
    static: StaticConfig,
    params: Params,
    scene: Scene | None = None,
) -> IKResult:
    """``solve_ik`` vmapped over targets sharing one seed (e.g. the ring from the current q)."""
    return jax.vmap(solve_ik, in_axes=(None, 0, 0, None, None, None, None))(
        arm, target_positions, target_axes, q_seed, static, params, scene
    )


def reachable(
    arm: Arm,
    target_position: Float[Array, " 3"],
    target_axis: Float[Array, " 3"],
    q_seed: Float[Array, " 6"],
    scene: Scene,
    static: StaticConfig,
    params: Params,
) -> Bool[Array, ""]:
    """SPEC §5's filter: within the shoulder shell and reachable by collision-free IK."""
    distance = jnp.linalg.norm(jnp.asarray(target_position) - params.shoulder)
    shell = (distance >= params.reach_min) & (distance <= params.reach_max)
    return (
        shell & solve_ik(arm, target_position, target_axis, q_seed, static, params, scene).reachable
    )
