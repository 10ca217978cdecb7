"""Kinova Jaco2 arm (SPEC §7): camera FK, damped-least-squares IK, link keep-out test.

One target per call; batch with ``vmap`` at the edge (``solve_ik_batch`` is that vmap).

* ``camera_fk`` is MJX ``kinematics`` (matches C ``mj_kinematics``). The IK loop uses
  ``_chain``, the same serial chain in plain jnp built from the model's own body frames
  (tested against C FK), because it also yields the geometric Jacobian for free.
* The camera frame is computer-vision (x right, y down, z forward). Its z is the end
  effector's approach axis (local +z of ``end_effector``), pointing from the wrist out
  through the fingertips. That axis is joint 6's axis (reversed) and passes through the
  camera, so roll is joint 6 alone: IK solves position + optical axis (5 residuals) and
  then turns joint 6 so the image is upright as ``geometry.look_at`` would make it.
* Keep-out: link capsules against the canopy box (axis-aligned) and obstacle geoms
  (oriented boxes). The hand capsule (joint 6 to the camera) is exempt from the canopy
  box, because the camera must work among the leaves, 0.21 m from a fruit that can sit
  deeper in the canopy than that; the hand is still kept out of obstacle geoms (boards).
"""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import NamedTuple

import jax
import jax.numpy as jnp
import mujoco
import numpy as np
from jaxtyping import Array, Bool, Float
from mujoco import mjx

from gsnbv_jax import geometry
from gsnbv_jax.config import Params, StaticConfig
from gsnbv_jax.types import GEOM_BOX, GEOM_CAPSULE, GEOM_ELLIPSOID, GEOM_SPHERE, Pose, Scene

ARM_XML = Path(__file__).resolve().parent.parent / "scenes" / "jaco2.xml"
N_JOINTS = 6
LINK_BODIES = tuple(f"link_{i}" for i in range(1, N_JOINTS + 1))
CANOPY_EXEMPT_GEOMS = ("hand",)  # see module docstring
OBSTACLE_CAPACITY = 8  # obstacle geoms kept per scene for the keep-out test
# Spread seeds tried after q_seed (rad). Chosen once by a greedy cover: the solver was run
# from 256 uniform in-limit configurations on the paper's ring and 800 poses FK'd from
# uniform in-limit angles, keeping each time the seed that solved most targets still solved
# fewer than 3 times. On 600 held-out poses the first 7 solve 99.5 % (the 15 solve 99.8 %).
RESTART_SEEDS = np.array(
    [
        [-0.197, 2.719, 4.380, 0.146, 1.450, -2.609],
        [3.081, 3.509, 0.638, 0.071, 0.026, -0.406],
        [-2.753, 2.731, 4.625, 1.981, 1.445, -2.430],
        [-1.527, 2.852, 3.081, -2.251, -0.369, 0.879],
        [-0.765, 2.769, 0.519, 2.163, 0.266, -0.707],
        [2.210, 3.984, 4.155, 3.041, -1.773, 0.050],
        [1.931, 3.336, 2.462, -0.941, -2.705, -1.518],
        [-0.807, 3.520, 5.659, 2.445, -0.772, -1.465],
        [1.800, 2.921, 1.327, -2.920, 2.208, 3.001],
        [-1.608, 4.841, 2.594, -1.185, 0.032, -3.090],
        [-3.068, 4.141, 1.774, 1.763, -0.072, 0.224],
        [-2.682, 2.050, 4.899, -0.191, -0.294, 2.944],
        [-2.215, 3.204, 2.001, 0.310, 1.531, 2.242],
        [-1.592, 2.650, 1.608, -2.357, -2.934, 0.021],
        [-0.758, 1.994, 2.897, 0.988, -2.506, -0.750],
    ],
    dtype=np.float32,
)
_STEP_MAX = 0.5  # rad per DLS step: bounds the linearisation error far from the target
_ROT_WEIGHT = 0.1  # m per rad: 2 deg of axis error weighs like 3.5 mm of position error
_GOLDEN = 0.6180339887498949
_SEGMENT_SEARCH_STEPS = 20  # golden-section steps: 0.618^20 of a link length < 0.03 mm


def _static(**kw):
    return dataclasses.field(metadata=dict(static=True), **kw)


@jax.tree_util.register_dataclass
@dataclasses.dataclass(frozen=True)
class Arm:
    """The arm model: MJX model for FK, the chain constants for IK, the link capsules."""

    model: mjx.Model
    frame_offset: Float[Array, "7 3"]  # frame k origin in frame k-1 (k = 1..6 joints, 7 camera)
    frame_rotation: Float[Array, "7 3 3"]  # R_{k-1,k} before joint k turns
    q_min: Float[Array, "6"]
    q_max: Float[Array, "6"]
    seeds: Float[Array, "S 6"]
    capsule_a: Float[Array, "L 3"]  # capsule end points in their frame's coordinates
    capsule_b: Float[Array, "L 3"]
    capsule_radius: Float[Array, " L"]
    canopy_checked: Bool[Array, " L"]
    base: Float[Array, "3"]  # world position of the arm base
    capsule_frame: tuple[int, ...] = _static()  # 0 = base, k = after joint k
    camera_site: int = _static()


class IKResult(NamedTuple):
    """IK outcome for one target: joints, achieved pose (FK), flags and errors."""

    q: Float[Array, "6"]
    pose: Pose
    reachable: Bool[Array, ""]
    position_error: Float[Array, ""]  # m
    axis_error_deg: Float[Array, ""]


class ObstacleBoxes(NamedTuple):
    """Oriented boxes the whole arm keeps out of (fixed capacity plus a mask)."""

    center: Float[Array, "K 3"]
    rotation: Float[Array, "K 3 3"]  # R_world_box
    half_size: Float[Array, "K 3"]
    valid: Bool[Array, " K"]


def load_arm(xml_path: Path | str = ARM_XML, base: tuple[float, float, float] = (0, 0, 0)) -> Arm:
    """Load the arm MJCF on the host and build its MJX model and chain constants."""
    m = mujoco.MjModel.from_xml_path(str(xml_path))
    body_ids = [m.body(name).id for name in (*LINK_BODIES, "end_effector")]
    site = m.site("camera").id
    offsets = [m.body_pos[b] for b in body_ids]
    rotations = [_quat_mat(m.body_quat[b]) for b in body_ids]
    # The camera site's own frame inside end_effector, folded into the last fixed frame.
    offsets[-1] = offsets[-1] + rotations[-1] @ m.site_pos[site]
    rotations[-1] = rotations[-1] @ _quat_mat(m.site_quat[site])
    jnt = [m.joint(f"joint_{i}").id for i in range(1, N_JOINTS + 1)]
    limited = m.jnt_limited[jnt].astype(bool)
    q_min = np.where(limited, m.jnt_range[jnt, 0], -np.inf)
    q_max = np.where(limited, m.jnt_range[jnt, 1], np.inf)
    frame_of_body = {m.body("base_link").id: 0} | {b: k + 1 for k, b in enumerate(body_ids[:6])}
    caps = [g for g in range(m.ngeom) if m.geom_type[g] == mujoco.mjtGeom.mjGEOM_CAPSULE]
    half = np.stack([_quat_mat(m.geom_quat[g]) @ [0, 0, m.geom_size[g, 1]] for g in caps])
    centre = m.geom_pos[caps]
    f32 = lambda x: jnp.asarray(np.asarray(x), jnp.float32)  # noqa: E731
    return Arm(
        model=mjx.put_model(m),
        frame_offset=f32(offsets),
        frame_rotation=f32(rotations),
        q_min=f32(q_min),
        q_max=f32(q_max),
        seeds=f32(RESTART_SEEDS),
        capsule_a=f32(centre - half),
        capsule_b=f32(centre + half),
        capsule_radius=f32(m.geom_size[caps, 0]),
        canopy_checked=jnp.asarray([m.geom(g).name not in CANOPY_EXEMPT_GEOMS for g in caps]),
        base=f32(base),
        capsule_frame=tuple(frame_of_body[int(m.geom_bodyid[g])] for g in caps),
        camera_site=int(site),
    )


def _quat_mat(quat: np.ndarray) -> np.ndarray:
    mat = np.zeros(9)
    mujoco.mju_quat2Mat(mat, np.asarray(quat, np.float64))
    return mat.reshape(3, 3)


def camera_fk(arm: Arm, q: Float[Array, "6"]) -> Pose:
    """Camera pose (CV convention, R_world_cam) at joint angles ``q`` by MJX kinematics."""
    data = mjx.make_data(arm.model).replace(qpos=jnp.asarray(q, jnp.float32))
    data = mjx.kinematics(arm.model, data)
    return Pose(
        position=data.site_xpos[arm.camera_site] + arm.base,
        rotation=data.site_xmat[arm.camera_site],
    )


def _rot_z(angle: Float[Array, ""]) -> Float[Array, "3 3"]:
    c, s = jnp.cos(angle), jnp.sin(angle)
    zero, one = jnp.zeros_like(c), jnp.ones_like(c)
    return jnp.stack([jnp.stack([c, -s, zero]), jnp.stack([s, c, zero]),
                      jnp.stack([zero, zero, one])])


def chain_frames(arm: Arm, q: Float[Array, "6"]) -> tuple[Float[Array, "8 3"], Float[Array, "8 3 3"]]:
    """World frames of the base, the six joints (after turning) and the camera."""
    positions, rotations = [arm.base], [jnp.eye(3, dtype=jnp.float32)]
    for k in range(N_JOINTS + 1):
        positions.append(positions[-1] + rotations[-1] @ arm.frame_offset[k])
        rotation = rotations[-1] @ arm.frame_rotation[k]
        rotations.append(rotation @ _rot_z(q[k]) if k < N_JOINTS else rotation)
    return jnp.stack(positions), jnp.stack(rotations)


def link_capsules(arm: Arm, q: Float[Array, "6"]) -> tuple[Float[Array, "L 3"], Float[Array, "L 3"]]:
    """World end points (a, b) of the link capsules at joint angles ``q``."""
    positions, rotations = chain_frames(arm, q)
    idx = jnp.asarray(arm.capsule_frame)
    p, r = positions[idx], rotations[idx]
    return (p + jnp.einsum("lij,lj->li", r, arm.capsule_a),
            p + jnp.einsum("lij,lj->li", r, arm.capsule_b))


def _segment_box_distance(
    a: Float[Array, "3"], b: Float[Array, "3"], half: Float[Array, "3"]
) -> Float[Array, ""]:
    """Distance from segment ab to the origin-centred box of half extents ``half``.

    The squared distance to a convex set along a segment is convex in the segment
    parameter, so a golden-section search finds its minimum.
    """

    def dist2(t):
        p = a + t * (b - a)
        return jnp.sum(jnp.maximum(jnp.abs(p) - half, 0.0) ** 2)

    def body(_, bounds):
        lo, hi = bounds
        t1, t2 = hi - _GOLDEN * (hi - lo), lo + _GOLDEN * (hi - lo)
        left = dist2(t1) < dist2(t2)
        return jnp.where(left, lo, t1), jnp.where(left, t2, hi)

    lo, hi = jax.lax.fori_loop(0, _SEGMENT_SEARCH_STEPS, body, (0.0, 1.0), unroll=True)
    return jnp.sqrt(dist2(0.5 * (lo + hi)))


def obstacle_boxes(scene: Scene, capacity: int = OBSTACLE_CAPACITY) -> ObstacleBoxes:
    """The scene's ``obstacle`` geoms as oriented bounding boxes (first ``capacity``)."""
    idx = jnp.nonzero(scene.geom_obstacle, size=capacity, fill_value=0)[0]
    valid = jnp.arange(capacity) < jnp.sum(scene.geom_obstacle)
    kind, size = scene.geom_type[idx], scene.geom_size[idx]
    r = size[:, :1]
    half = jnp.select(
        [kind[:, None] == GEOM_BOX, kind[:, None] == GEOM_ELLIPSOID,
         kind[:, None] == GEOM_SPHERE, kind[:, None] == GEOM_CAPSULE],
        [size, size, jnp.broadcast_to(r, size.shape),
         jnp.concatenate([r, r, size[:, 1:2] + r], axis=1)],
        jnp.zeros_like(size),
    )
    # Planes, meshes and padding have no box here: they are not arm obstacles.
    boxed = (kind == GEOM_BOX) | (kind == GEOM_ELLIPSOID) | (kind == GEOM_SPHERE)
    boxed = boxed | (kind == GEOM_CAPSULE)
    return ObstacleBoxes(scene.geom_pos[idx], scene.geom_mat[idx], half, valid & boxed)


def no_obstacles() -> ObstacleBoxes:
    """An empty obstacle set (capacity 1, masked out)."""
    return ObstacleBoxes(jnp.zeros((1, 3)), jnp.eye(3)[None], jnp.zeros((1, 3)),
                         jnp.zeros((1,), bool))


def link_collides(
    arm: Arm, q: Float[Array, "6"], canopy_min: Float[Array, "3"], canopy_max: Float[Array, "3"],
    obstacles: ObstacleBoxes,
) -> Bool[Array, ""]:
    """True if a checked link capsule enters the canopy box or any valid obstacle box."""
    a, b = link_capsules(arm, q)
    centre, half = 0.5 * (canopy_min + canopy_max), 0.5 * (canopy_max - canopy_min)
    per_link = jax.vmap(_segment_box_distance, in_axes=(0, 0, None))
    canopy_hit = (per_link(a - centre, b - centre, half) < arm.capsule_radius) & arm.canopy_checked

    def obstacle_hit(c, rot, h, valid):
        d = per_link((a - c) @ rot, (b - c) @ rot, h)  # into the box frame: R^T (p - c)
        return jnp.any(d < arm.capsule_radius) & valid

    hits = jax.vmap(obstacle_hit)(obstacles.center, obstacles.rotation, obstacles.half_size,
                                  obstacles.valid)
    return jnp.any(canopy_hit) | jnp.any(hits)


def _errors(
    position: Float[Array, "3"], rotation: Float[Array, "3 3"], target_position: Float[Array, "3"],
    target_axis: Float[Array, "3"],
) -> tuple[Float[Array, "3"], Float[Array, "3"]]:
    """Position error and the rotation vector turning the optical axis onto the target's."""
    z = rotation[:, 2]
    cross = jnp.cross(z, target_axis)
    sin, cos = jnp.linalg.norm(cross), jnp.dot(z, target_axis)
    angle = jnp.arctan2(sin, cos)
    # Antiparallel axes give no cross direction: turn about the camera's x instead.
    direction = jnp.where(sin > 1e-6, cross / jnp.maximum(sin, 1e-12), rotation[:, 0])
    return target_position - position, angle * direction


def _dls_step(
    arm: Arm, q: Float[Array, "6"], target_position: Float[Array, "3"],
    target_axis: Float[Array, "3"], damping: Float[Array, ""],
) -> Float[Array, "6"]:
    """One damped-least-squares step on the 5 residuals (position, axis; roll is free)."""
    positions, rotations = chain_frames(arm, q)
    cam_p, cam_r = positions[-1], rotations[-1]
    e_pos, e_rot = _errors(cam_p, cam_r, target_position, target_axis)
    axes = rotations[1:7, :, 2]  # joint k turns about its frame's z
    j_pos = jnp.cross(axes, cam_p - positions[1:7]).T  # (3, 6)
    # Only angular velocity across the optical axis moves it: project on camera x and y.
    j_rot = _ROT_WEIGHT * (cam_r[:, :2].T @ axes.T)  # (2, 6)
    jac = jnp.concatenate([j_pos, j_rot])
    err = jnp.concatenate([e_pos, _ROT_WEIGHT * (cam_r[:, :2].T @ e_rot)])
    lhs = jac @ jac.T + damping**2 * jnp.eye(5)
    dq = jac.T @ jnp.linalg.solve(lhs, err)
    dq = dq * jnp.minimum(1.0, _STEP_MAX / jnp.maximum(jnp.max(jnp.abs(dq)), 1e-12))
    return jnp.clip(q + dq, arm.q_min, arm.q_max)


def _wrap_continuous(arm: Arm, q: Float[Array, "6"]) -> Float[Array, "6"]:
    wrapped = jnp.mod(q + jnp.pi, 2 * jnp.pi) - jnp.pi
    return jnp.where(jnp.isfinite(arm.q_min), q, wrapped)


def _upright_roll(arm: Arm, q: Float[Array, "6"]) -> Float[Array, "6"]:
    """Turn joint 6 (the optical axis) so the camera x is horizontal, as look_at's."""
    positions, rotations = chain_frames(arm, q)
    cam_r = rotations[-1]
    z = cam_r[:, 2]
    want_x = geometry.look_at(positions[-1], positions[-1] + z).rotation[:, 0]
    phi = jnp.arctan2(jnp.dot(jnp.cross(cam_r[:, 0], want_x), z), jnp.dot(cam_r[:, 0], want_x))
    # Joint 6 turns about its own z; the camera turns about z by the projection on it.
    sign = jnp.sign(jnp.dot(rotations[N_JOINTS][:, 2], z))
    return _wrap_continuous(arm, q.at[N_JOINTS - 1].add(sign * phi))


def within_limits(arm: Arm, q: Float[Array, "6"]) -> Bool[Array, ""]:
    return jnp.all((q >= arm.q_min) & (q <= arm.q_max))


def _pose_errors(
    arm: Arm, q: Float[Array, "6"], target_position: Float[Array, "3"],
    target_axis: Float[Array, "3"],
) -> tuple[Float[Array, ""], Float[Array, ""]]:
    positions, rotations = chain_frames(arm, q)
    position_error = jnp.linalg.norm(positions[-1] - target_position)
    axis_error = jnp.degrees(geometry.angle_between(rotations[-1][:, 2], target_axis))
    return position_error, axis_error


def solve_ik(
    arm: Arm, target_position: Float[Array, "3"], target_axis: Float[Array, "3"],
    q_seed: Float[Array, "6"], static: StaticConfig, params: Params,
    scene: Scene | None = None,
) -> IKResult:
    """Joint angles putting the camera at ``target_position`` looking along ``target_axis``.

    Runs ``static.ik_iterations`` DLS steps from q_seed and ``static.ik_restarts - 1`` fixed
    spread seeds, then keeps the restart that is reachable (converged within tolerances,
    inside the limits and, with a scene, collision-free) with the least joint motion from
    q_seed; if none is, the one with the smallest error. The target is never clamped.
    """
    n_seeds = static.ik_restarts - 1
    if not 0 <= n_seeds <= arm.seeds.shape[0]:
        raise ValueError(f"ik_restarts must be in [1, {arm.seeds.shape[0] + 1}]")
    target_position = jnp.asarray(target_position, jnp.float32)
    target_axis = geometry.normalize(jnp.asarray(target_axis, jnp.float32))
    q_seed = jnp.clip(jnp.asarray(q_seed, jnp.float32), arm.q_min, arm.q_max)
    starts = jnp.concatenate([q_seed[None], arm.seeds[:n_seeds]])

    def descend(q0):
        step = lambda _, q: _dls_step(arm, q, target_position, target_axis, params.ik_damping)  # noqa: E731
        return _wrap_continuous(arm, jax.lax.fori_loop(0, static.ik_iterations, step, q0))

    qs = jax.vmap(descend)(starts)
    pos_err, axis_err = jax.vmap(_pose_errors, in_axes=(None, 0, None, None))(
        arm, qs, target_position, target_axis)
    ok = (pos_err <= params.ik_position_tol) & (axis_err <= params.ik_axis_tol_deg)
    ok = ok & jax.vmap(within_limits, in_axes=(None, 0))(arm, qs)
    if scene is not None:
        obstacles = obstacle_boxes(scene)
        collides = jax.vmap(link_collides, in_axes=(None, 0, None, None, None))(
            arm, qs, scene.canopy_min, scene.canopy_max, obstacles)
        ok = ok & ~collides
    motion = jnp.sum(jnp.abs(_wrap_continuous(arm, qs - q_seed)), axis=1)
    miss = pos_err / params.ik_position_tol + axis_err / params.ik_axis_tol_deg
    best = jnp.argmin(jnp.where(ok, motion, 1e6 + miss))
    q = _upright_roll(arm, qs[best])
    return IKResult(q=q, pose=camera_fk(arm, q), reachable=ok[best],
                    position_error=pos_err[best], axis_error_deg=axis_err[best])
