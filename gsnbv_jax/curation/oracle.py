"""The brute-force oracle of SPEC §8: every point of the true picking ring, as reached.

With noise off and the true fruit pose, each ring point (camera looking at the
fruit centre) is solved by IK, rendered at the achieved pose (FK of IK) and
perceived; a point is an oracle view if it is reachable and pickable. The best
oracle view has the highest s_pick. Which ring is scored is the caller's scene-level
policy (``OracleRing``; ``TRUE_RING`` is SPEC's), never a planner's knob.
"""

from __future__ import annotations

import functools
from typing import NamedTuple

import jax
import jax.numpy as jnp
import numpy as np

from gsnbv_jax import backend, batching, geometry
from gsnbv_jax.config import Params, StaticConfig
from gsnbv_jax.perception import detector
from gsnbv_jax.perception.sense import true_view
from gsnbv_jax.sim import render
from gsnbv_jax.sim.arm import Arm, solve_ik, solve_ik_batch
from gsnbv_jax.types import Pose, Scene


class OracleRing(NamedTuple):
    """The ring the oracle scores: ``points`` evenly spaced azimuths on the circle of
    ``radius_m`` about the true fruit, normal to its true axis (``geometry.ring_points``).

    A scene-level policy, passed to every oracle call: a suite file's ``[statistics]``
    ``ring_radius`` and ``ring_points`` fill it; the defaults are the true picking ring
    of SPEC §5, §8 (0.21 m, 440 points: round(2 pi 0.21 / 0.003), one a 3 mm voxel). It
    is not read from a planner's knobs or from ``StaticConfig``, so a planner's own ring
    may change without moving the oracle.
    """

    radius_m: float = 0.21
    points: int = 440


TRUE_RING = OracleRing()  # the true picking ring (SPEC §5, §8)


def ring_targets(scene: Scene, ring: OracleRing) -> tuple[jax.Array, jax.Array]:
    """(theta (N,) rad, points (N, 3)): the ring's azimuths k 2 pi / N and its points about
    the scene's true fruit (float32)."""
    n = ring.points
    theta = jnp.arange(n, dtype=jnp.float32) * (2 * jnp.pi / n)
    points = geometry.ring_points(scene.fruit_position, scene.fruit_axis, ring.radius_m, theta)
    return theta, points


def oracle_batch() -> int:
    """Views rendered per compiled call: 8 bounds memory at 640 px on a laptop; a GPU
    takes the whole reachable arc in a few calls. A batch is sharded over the local
    devices (``batching``): rounded up to a multiple of their count."""
    return batching.device_multiple(8 if backend.on_cpu() else 64)


class OracleResult(NamedTuple):
    theta_deg: np.ndarray  # (N,) ring azimuths
    reachable: np.ndarray  # (N,) bool
    s_pick: np.ndarray  # (N,) 0 where unreachable
    unoccluded: np.ndarray  # (N,)
    pickable: np.ndarray  # (N,) bool: reachable and s_pick > threshold
    position: np.ndarray  # (N, 3) achieved camera positions
    rotation: np.ndarray  # (N, 3, 3)

    @property
    def best(self) -> int:
        """Index of the best oracle view (-1 when there is none)."""
        if not self.pickable.any():
            return -1
        return int(np.argmax(np.where(self.pickable, self.s_pick, -1.0)))


# The label detector, as a trial uses it; with noise off it ignores its key.
LABEL_DETECTOR = detector.label_detector


def view_score(scene: Scene, pose: Pose, static: StaticConfig, params: Params):
    """(s_pick, unoccluded rate, pickable) of one view, scored as a trial's views are
    truly scored (``sense.true_view``: noise off, ideal labels, the paper's rules)."""
    true_depth, labels = render.render(scene, pose, static, params)
    truth = true_view(labels, true_depth, pose, static, params)
    return truth.s_pick, truth.unoccluded, truth.pickable


# Module-level jits with the scene as an argument: a family of one geom capacity
# compiles once, not once per tree.
_solve_ik = jax.jit(solve_ik, static_argnums=4)
_solve_ik_batch = jax.jit(solve_ik_batch, static_argnums=4)


@functools.partial(jax.jit, static_argnums=3)
def _scores(scene: Scene, positions, rotations, static: StaticConfig, params: Params):
    return jax.vmap(lambda p, r: view_score(scene, Pose(p, r), static, params))(
        positions, rotations
    )


def _score_views(
    scene: Scene, views: Pose, todo: np.ndarray, static: StaticConfig, params: Params, progress
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(s_pick, unoccluded, pickable) of every view, the ones at ``todo`` rendered and
    scored (``_scores``) in batches of ``oracle_batch()`` (``batching.chunks``: padded,
    sharded over the local devices), the rest 0 / False."""
    n = len(views.position)
    s_pick, unoccluded, pickable = np.zeros(n), np.zeros(n), np.zeros(n, bool)

    def score(positions, rotations):
        return _scores(scene, positions, rotations, static, params)

    def args_of(pad: np.ndarray):
        return views.position[todo[pad]], views.rotation[todo[pad]]

    for done in batching.chunks(score, len(todo), oracle_batch(), args_of):
        idx = todo[done.index]
        s_pick[idx], unoccluded[idx], pickable[idx] = done.output
        if progress is not None:
            progress(len(idx))
    return s_pick, unoccluded, pickable


def ring_oracle(
    scene: Scene,
    arm: Arm,
    static: StaticConfig,
    params: Params,
    ring: OracleRing,
    progress=None,
    on_reachable=None,
) -> OracleResult:
    """Evaluate every point of ``ring``: IK for all, the reachable ones rendered and scored
    (``_score_views``: batches of ``oracle_batch()`` views, padded and sharded as the
    runner's trials are).

    ``ring.points`` points on the ring of ``ring.radius_m`` m around the true fruit;
    ``static`` and ``params`` are a preset's shared part (``presets.static``,
    ``config.Params()``): no planner group, and ``static.ring_points`` is not read.
    ``on_reachable(n)`` learns how many views will be rendered (once the IK is done),
    ``progress(k)`` of every ``k`` views just scored.
    """
    params = params.replace(noise_on=0.0)
    theta, points = ring_targets(scene, ring)
    axes = geometry.normalize(scene.fruit_position[None] - points)
    start = _solve_ik(
        arm,
        scene.initial_pose.position,
        scene.initial_pose.rotation[:, 2],
        arm.home,
        static,
        params,
    ).q
    dist = jnp.linalg.norm(points - params.shoulder[None], axis=1)
    shell = (dist >= params.reach_min) & (dist <= params.reach_max)
    ik = _solve_ik_batch(arm, points, axes, start, static, params, scene)
    reachable = np.asarray(shell & ik.reachable)
    position, rotation = np.asarray(ik.pose.position), np.asarray(ik.pose.rotation)
    todo = np.flatnonzero(reachable)
    if on_reachable is not None:
        on_reachable(len(todo))
    views = Pose(position, rotation)
    s_pick, unoccluded, pickable = _score_views(scene, views, todo, static, params, progress)
    return OracleResult(
        np.degrees(np.asarray(theta)),
        reachable,
        s_pick,
        unoccluded,
        pickable & reachable,
        position,
        rotation,
    )
