"""The brute-force oracle of SPEC §8: every point of the true picking ring, as reached.

With noise off and the true fruit pose, each ring point (camera looking at the
fruit centre) is solved by IK, rendered at the achieved pose (FK of IK) and
perceived; a point is an oracle view if it is reachable and pickable. The best
oracle view has the highest s_pick.
"""

from __future__ import annotations

from typing import NamedTuple

import jax
import jax.numpy as jnp
import numpy as np

from gsnbv_jax import arm as arm_mod
from gsnbv_jax import detector, geometry, perception, render
from gsnbv_jax.config import Params, StaticConfig
from gsnbv_jax.types import Pose, Scene

ORACLE_BATCH = 8  # views rendered per compiled call: bounds memory at 640 px on a laptop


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


def _view_score(scene: Scene, pose: Pose, static: StaticConfig, params: Params):
    depth, labels = render.render(scene, pose, static, params)
    dets = detector.detect_from_labels(jax.random.key(0), labels, static, params)
    seen = perception.perceive(dets, depth, pose, static, params)
    return seen.s_pick, seen.unoccluded, seen.pickable


def ring_oracle(
    scene: Scene, arm: arm_mod.Arm, static: StaticConfig, params: Params, progress=None
) -> OracleResult:
    """Evaluate every true-ring point (host loop over batches of ``ORACLE_BATCH`` views)."""
    params = params.replace(noise_on=0.0)
    n = static.ring_points
    theta = jnp.arange(n, dtype=jnp.float32) * (2 * jnp.pi / n)
    points = geometry.ring_points(scene.fruit_position, scene.fruit_axis, params.ring_radius,
                                  theta)
    axes = geometry.normalize(scene.fruit_position - points)
    start = arm_mod.solve_ik(arm, scene.initial_pose.position, scene.initial_pose.rotation[:, 2],
                             arm.home, static, params).q
    dist = jnp.linalg.norm(points - params.shoulder, axis=1)
    shell = (dist >= params.reach_min) & (dist <= params.reach_max)
    ik = jax.jit(arm_mod.solve_ik_batch, static_argnums=4)(arm, points, axes, start, static,
                                                          params, scene)
    reachable = np.asarray(shell & ik.reachable)
    position, rotation = np.asarray(ik.pose.position), np.asarray(ik.pose.rotation)
    s_pick, unoccluded, pickable = np.zeros(n), np.zeros(n), np.zeros(n, bool)
    score = jax.jit(jax.vmap(lambda p, r: _view_score(scene, Pose(p, r), static, params)))
    todo = np.flatnonzero(reachable)
    for lo in range(0, len(todo), ORACLE_BATCH):
        idx = todo[lo:lo + ORACLE_BATCH]
        pad = np.concatenate([idx, np.full(ORACLE_BATCH - len(idx), idx[0])])
        sp, un, pk = (np.asarray(a)[: len(idx)] for a in score(position[pad], rotation[pad]))
        s_pick[idx], unoccluded[idx], pickable[idx] = sp, un, pk
        if progress is not None:
            progress(len(idx))
    return OracleResult(np.degrees(np.asarray(theta)), reachable, s_pick, unoccluded,
                        pickable & reachable, position, rotation)
