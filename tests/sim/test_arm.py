"""Arm (SPEC §7): MJCF vs the URDF table, MJX/jnp FK vs C, IK round trips, keep-out."""

from __future__ import annotations

import jax
import jax.numpy as jnp
import mujoco
import numpy as np
import pytest

from gsnbv_jax import geometry
from gsnbv_jax.config import Params, StaticConfig
from gsnbv_jax.sim import arm as arm_lib
from gsnbv_jax.types import GEOM_BOX, NO_GEOM, Pose, Scene

# float32 FK against float64 C: ~1e-7 observed; 1e-6 m / 1e-6 is the SPEC's bar.
FK_TOL = 1e-6
# The MJCF is parsed in float64 from the same numbers as the table: only rounding differs.
URDF_TOL = 1e-9
# SPEC §7 tolerances; the solver's own check uses params, these re-check by independent FK.
POSITION_TOL = 1e-3
AXIS_TOL_DEG = 2.0
# The upright-roll step is exact up to float32 rounding of the chain.
ROLL_TOL = 1e-4
# The exact segment-box distance is <= a dense sampling of the segment, which overshoots
# by at most (segment length / samples): 3.5 / 4000 here.
SEGMENT_TOL = 1e-3
PAPER_FRUIT = (0.01, -0.36, 0.559)
CANOPY_MIN, CANOPY_MAX = (-0.10, -0.715, 0.24), (0.12, -0.285, 0.66)
HOME = (4.71, 2.90, 1.00, 4.20, 1.40, 0.0)  # the model's "home" keyframe

PI = np.pi
URDF_TABLE = (  # joint origin xyz, rpy (SPEC §7); the last row is the fixed end effector
    ((0, 0, 0.15675), (0, PI, 0)),
    ((0, 0.0016, -0.11875), (-PI / 2, 0, PI)),
    ((0, -0.410, 0), (0, PI, 0)),
    ((0, 0.2073, -0.0114), (-PI / 2, 0, PI)),
    ((0, -0.03703, -0.06414), (PI / 3, 0, PI)),
    ((0, -0.03703, -0.06414), (PI / 3, 0, PI)),
    ((0, 0, -0.16), (PI, 0, PI / 2)),
)


@pytest.fixture(scope="module")
def arm():
    return arm_lib.load_arm()


@pytest.fixture(scope="module")
def mj():
    m = mujoco.MjModel.from_xml_path(str(arm_lib.ARM_XML))
    return m, mujoco.MjData(m)


@pytest.fixture(scope="module")
def solve():
    return jax.jit(arm_lib.solve_ik_batch, static_argnames="static")


@pytest.fixture(scope="module")
def mjx_fk():
    return jax.jit(jax.vmap(arm_lib.camera_fk, in_axes=(None, 0)))


@pytest.fixture(scope="module")
def frames():
    return jax.jit(jax.vmap(arm_lib.chain_frames, in_axes=(None, 0)))


N_RANDOM = 200  # one batch size for FK and IK tests, so each kernel compiles once


def _random_q(arm, n: int, seed: int) -> np.ndarray:
    lo = np.where(np.isfinite(arm.q_min), arm.q_min, -np.pi)
    hi = np.where(np.isfinite(arm.q_max), arm.q_max, np.pi)
    return np.random.default_rng(seed).uniform(lo, hi, (n, 6)).astype(np.float32)


def _c_fk(mj, q):
    m, d = mj
    d.qpos[:] = np.asarray(q, np.float64)
    mujoco.mj_kinematics(m, d)
    return d


def _urdf_frames(q) -> list[tuple[np.ndarray, np.ndarray]]:
    def rot(axis, a):
        c, s = np.cos(a), np.sin(a)
        i, j = [(1, 2), (2, 0), (0, 1)][axis]
        r = np.eye(3)
        r[i, i], r[i, j], r[j, i], r[j, j] = c, -s, s, c
        return r

    p, r, frames = np.zeros(3), np.eye(3), []
    for k, (xyz, (roll, pitch, yaw)) in enumerate(URDF_TABLE):
        p = p + r @ np.asarray(xyz, float)
        r = r @ rot(2, yaw) @ rot(1, pitch) @ rot(0, roll)  # URDF: R = Rz Ry Rx
        if k < 6:
            r = r @ rot(2, q[k])  # every joint turns about its local z
        frames.append((p, r))
    return frames


def _scene(boards=(), canopy=(CANOPY_MIN, CANOPY_MAX), n_geoms: int = 16) -> Scene:
    kind = np.full(n_geoms, NO_GEOM)
    size, pos = np.zeros((n_geoms, 3)), np.zeros((n_geoms, 3))
    mat, obstacle = np.tile(np.eye(3), (n_geoms, 1, 1)), np.zeros(n_geoms, bool)
    for i, (centre, rotation, half) in enumerate(boards):
        kind[i], size[i], pos[i], mat[i], obstacle[i] = GEOM_BOX, half, centre, rotation, True
    f = lambda x: jnp.asarray(x, jnp.float32)  # noqa: E731
    return Scene(
        geom_type=jnp.asarray(kind, jnp.int32),
        geom_size=f(size),
        geom_pos=f(pos),
        geom_mat=f(mat),
        geom_class=jnp.zeros(n_geoms, jnp.int32),
        geom_obstacle=jnp.asarray(obstacle),
        geom_radius=f(np.linalg.norm(size, axis=1)),
        fruit_position=f(PAPER_FRUIT),
        fruit_axis=f((0, 0, 1)),
        initial_pose=Pose(f(np.zeros(3)), f(np.eye(3))),
        map_min=f(canopy[0]),
        map_max=f(canopy[1]),
        canopy_min=f(canopy[0]),
        canopy_max=f(canopy[1]),
        arm_base=f(np.zeros(3)),
    )


def _axis_error_deg(rotation, axis):
    cos = np.sum(np.asarray(rotation)[:, :, 2] * np.asarray(axis), axis=1)
    return np.degrees(np.arccos(np.clip(cos, -1.0, 1.0)))


def test_mjcf_frames_equal_urdf_table(mj):
    m, _ = mj
    bodies = [m.body(f"link_{i}").id for i in range(1, 7)] + [m.body("end_effector").id]
    for q in np.random.default_rng(0).uniform(-2 * np.pi, 2 * np.pi, (10, 6)):
        d = _c_fk(mj, q)
        for body, (p, r) in zip(bodies, _urdf_frames(q), strict=True):
            np.testing.assert_allclose(d.xpos[body], p, atol=URDF_TOL)
            np.testing.assert_allclose(d.xmat[body].reshape(3, 3), r, atol=URDF_TOL)


def test_joint_limits_are_the_urdf_degrees(arm):
    np.testing.assert_allclose(np.degrees(arm.q_min[1:3]), [47.0, 19.0], atol=1e-4)
    np.testing.assert_allclose(np.degrees(arm.q_max[1:3]), [313.0, 341.0], atol=1e-4)
    assert not np.any(np.isfinite(np.asarray(arm.q_min)[[0, 3, 4, 5]]))


def test_camera_axis_points_away_from_the_wrist(arm, mj):
    for q in _random_q(arm, 5, seed=1):
        d = _c_fk(mj, q)
        wrist = d.xpos[mj[0].body("link_6").id]
        forward = d.site_xmat[arm.camera_site].reshape(3, 3)[:, 2]
        np.testing.assert_allclose(
            d.site_xpos[arm.camera_site] - wrist, 0.16 * forward, atol=URDF_TOL
        )


def test_fk_matches_c_mj_kinematics(arm, mj, mjx_fk, frames):
    qs = _random_q(arm, N_RANDOM, seed=2)
    mjx_pose = mjx_fk(arm, qs)
    positions, rotations = frames(arm, qs)
    a, b = jax.jit(jax.vmap(lambda q: arm_lib.link_capsules(arm, q)))(qs)
    m = mj[0]
    bodies = [m.body("base_link").id] + [m.body(f"link_{i}").id for i in range(1, 7)]
    caps = [g for g in range(m.ngeom) if m.geom_type[g] == mujoco.mjtGeom.mjGEOM_CAPSULE]
    for i, q in enumerate(qs):
        d = _c_fk(mj, q)
        site_p, site_r = d.site_xpos[arm.camera_site], d.site_xmat[arm.camera_site].reshape(3, 3)
        np.testing.assert_allclose(mjx_pose.position[i], site_p, atol=FK_TOL)
        np.testing.assert_allclose(mjx_pose.rotation[i], site_r, atol=FK_TOL)
        np.testing.assert_allclose(positions[i, -1], site_p, atol=FK_TOL)
        np.testing.assert_allclose(rotations[i, -1], site_r, atol=FK_TOL)
        np.testing.assert_allclose(positions[i, :7], d.xpos[bodies], atol=FK_TOL)
        np.testing.assert_allclose(rotations[i, :7], d.xmat[bodies].reshape(-1, 3, 3), atol=FK_TOL)
        half = d.geom_xmat[caps].reshape(-1, 3, 3)[:, :, 2] * m.geom_size[caps, 1:2]
        np.testing.assert_allclose(a[i], d.geom_xpos[caps] - half, atol=FK_TOL)
        np.testing.assert_allclose(b[i], d.geom_xpos[caps] + half, atol=FK_TOL)


def test_ik_round_trip_of_reachable_poses(arm, solve, mjx_fk, frames):
    """FK(IK(pose)) within 1 mm / 2 deg for >= 99 % of poses FK'd from in-limit joints."""
    qs = _random_q(arm, N_RANDOM, seed=3)
    positions, rotations = frames(arm, qs)
    targets, axes = positions[:, -1], rotations[:, -1, :, 2]
    result = solve(arm, targets, axes, jnp.asarray(HOME), static=StaticConfig(), params=Params())
    achieved = mjx_fk(arm, result.q)  # MJX FK, not the IK's own chain
    pos_err = np.linalg.norm(np.asarray(achieved.position) - np.asarray(targets), axis=1)
    axis_err = _axis_error_deg(achieved.rotation, axes)
    solved = (pos_err <= POSITION_TOL) & (axis_err <= AXIS_TOL_DEG)
    assert solved.mean() >= 0.99, solved.mean()
    np.testing.assert_array_equal(np.asarray(result.reachable), solved)
    q = np.asarray(result.q)
    assert np.all((q >= np.asarray(arm.q_min)) & (q <= np.asarray(arm.q_max)))
    # Roll is free and is set upright: the achieved frame is look_at's along the achieved axis.
    rot = result.pose.rotation
    want = jax.vmap(lambda p, z: geometry.look_at(p, p + z).rotation)(
        result.pose.position, rot[:, :, 2]
    )
    assert np.abs(np.asarray(rot) - np.asarray(want))[solved].max() < ROLL_TOL


def _paper_ring():
    theta = jnp.arange(440) * 2 * jnp.pi / 440
    fruit = jnp.asarray(PAPER_FRUIT)
    points = geometry.ring_points(fruit, jnp.array([0.0, 0.0, 1.0]), 0.21, theta)
    return np.degrees(np.asarray(theta)), points, geometry.normalize(fruit[None] - points)


def test_paper_ring_reachable_arc(arm, solve):
    theta, points, axes = _paper_ring()
    result = solve(arm, points, axes, jnp.asarray(HOME), static=StaticConfig(), params=Params())
    reach = np.asarray(result.reachable)
    front = (theta >= 10) & (theta <= 175)
    rear = (theta >= 200) & (theta <= 340)
    assert reach[front].all(), theta[front & ~reach]
    assert not reach[rear].any(), theta[rear & reach]
    # The arc found (printed with -s): about [-1.6, 184.9] deg.
    low, high = theta[reach & (theta > 270)], theta[reach & (theta < 270)]
    start = low.min() - 360 if low.size else high.min()
    print(f"reachable ring arc: {start:.1f}..{high.max():.1f} deg ({reach.sum()} points)")


def test_ring_with_the_canopy_box(arm, solve):
    """The camera works 0.135 m from the canopy face: the front arc stays reachable."""
    theta, points, axes = _paper_ring()
    front = (theta >= 10) & (theta <= 175)
    result = solve(
        arm,
        points[front],
        axes[front],
        jnp.asarray(HOME),
        static=StaticConfig(),
        params=Params(),
        scene=_scene(),
    )
    assert np.asarray(result.reachable).all()


def test_out_of_reach_poses_are_flagged(arm, solve):
    shoulder = np.array([0.0, 0.0, 0.2755])
    targets = jnp.asarray(
        [
            shoulder + [0.0, -1.0, 0.0],  # 1 m from the shoulder
            [0.01, -0.55, 0.45],  # deep inside the canopy box, looking at its back
            [0.01, -0.15, 0.559],  # the paper ring at 90 deg: reachable control
        ]
    )
    axes = jnp.asarray([[0.0, -1.0, 0.0], [0.0, -1.0, 0.0], [0.0, -1.0, 0.0]])
    static, params = StaticConfig(), Params()
    free = solve(arm, targets, axes, jnp.asarray(HOME), static=static, params=params)
    boxed = solve(
        arm, targets, axes, jnp.asarray(HOME), static=static, params=params, scene=_scene()
    )
    # Never clamped: the far target comes back with its real miss, not a nearby pose.
    assert float(free.position_error[0]) > 0.05
    np.testing.assert_array_equal(np.asarray(free.reachable), [False, True, True])
    np.testing.assert_array_equal(np.asarray(boxed.reachable), [False, False, True])
    in_shell = jax.jit(arm_lib.reachable, static_argnames="static")
    assert not in_shell(arm, targets[0], axes[0], jnp.asarray(HOME), _scene(), static, params)


def test_segment_box_distance_matches_dense_sampling():
    rng = np.random.default_rng(4)
    a, b = rng.uniform(-1, 1, (2, 500, 3)).astype(np.float32)
    b[:20] = a[:20]  # points
    b[20:40, 1:] = a[20:40, 1:]  # axis-parallel segments
    half = rng.uniform(0.05, 0.5, (500, 3)).astype(np.float32)
    got = np.asarray(jax.jit(jax.vmap(arm_lib.collision.segment_box_distance))(a, b, half))
    t = np.linspace(0.0, 1.0, 4001)[None, :, None]
    p = a[:, None] + t * (b - a)[:, None]
    want = np.sqrt((np.maximum(np.abs(p) - half[:, None], 0.0) ** 2).sum(-1)).min(1)
    assert np.all(got <= want + 1e-6)
    assert np.all(want - got <= SEGMENT_TOL)


def test_link_collides_canopy_and_obstacles(arm, mj):
    q = jnp.asarray(HOME)
    a, b = map(np.asarray, arm_lib.link_capsules(arm, q))
    names = [mj[0].geom(g).name for g in range(len(a))]  # every arm geom is a capsule
    hand = names.index("hand")
    mid = 0.5 * (a[hand] + b[hand])
    small = np.full(3, 0.01)
    far = (np.array([5.0, 5.0, 5.0]), np.array([5.1, 5.1, 5.1]))
    collides = jax.jit(arm_lib.link_collides)
    empty = arm_lib.obstacle_boxes(_scene(canopy=far))
    assert not collides(arm, q, *far, empty)
    # The hand is exempt from the canopy box but not from obstacles.
    assert not collides(arm, q, mid - small, mid + small, empty)
    yaw = np.array(
        [[np.cos(0.7), -np.sin(0.7), 0.0], [np.sin(0.7), np.cos(0.7), 0.0], [0.0, 0.0, 1.0]]
    )
    board = arm_lib.obstacle_boxes(_scene([(mid, yaw, small)], canopy=far))
    assert collides(arm, q, *far, board)
    upper = names.index("link_2")
    mid_upper = 0.5 * (a[upper] + b[upper])
    assert collides(arm, q, mid_upper - small, mid_upper + small, empty)
    # A box just beyond the capsule radius does not touch it.
    gap = float(arm.capsule_radius[upper]) + 0.005
    side = np.cross(b[upper] - a[upper], [0.0, 0.0, 1.0])
    side = mid_upper + gap * side / np.linalg.norm(side)
    assert not collides(arm, q, side - 1e-4, side + 1e-4, empty)


def test_obstacle_overflow_blocks_everything(arm):
    boards = [
        ((3.0 + i, 3.0, 3.0), np.eye(3), (0.01, 0.01, 0.01))
        for i in range(arm_lib.OBSTACLE_CAPACITY + 1)
    ]
    far = (np.array([5.0, 5.0, 5.0]), np.array([5.1, 5.1, 5.1]))
    boxes = arm_lib.obstacle_boxes(_scene(boards, canopy=far))
    assert jax.jit(arm_lib.link_collides)(arm, jnp.asarray(HOME), *far, boxes)


def test_restart_count_is_checked(arm):
    with pytest.raises(ValueError, match="ik_restarts"):
        arm_lib.solve_ik(
            arm,
            jnp.zeros(3),
            jnp.array([0.0, 0.0, 1.0]),
            jnp.asarray(HOME),
            StaticConfig(ik_restarts=100),
            Params(),
        )


def test_home_and_seed_keyframes(arm):
    np.testing.assert_allclose(arm.home, HOME, atol=1e-6)
    assert arm.seeds.shape[0] >= StaticConfig().ik_restarts - 1
    for q in np.asarray(jnp.concatenate([arm.home[None], arm.seeds])):
        assert np.all((q >= np.asarray(arm.q_min)) & (q <= np.asarray(arm.q_max)))
