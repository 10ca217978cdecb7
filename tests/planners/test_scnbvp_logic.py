"""SC-NBVP's shielding score and utility (SPEC §6) on a hand-built voxel map.

SC(v) = the fraction of the ROI's sample points whose segment from v crosses an
occupied background voxel (the sample's own voxel excluded; avocado and peduncle
voxels never block). The reference is plain numpy: the ROI lattice from its
definition and an exact segment-box (slab) test against every blocking voxel. The
scene is built so that no segment grazes a voxel edge (checked: growing or shrinking
every box by 0.3 mm changes no answer), so the voxel walk and the slab test must
agree exactly. The utility (SC(current) - SC(v)) exp(-λ d), λ = 1, and its arg-max
over the reachable candidates are checked through a plan call whose candidate draw,
RRT and IK are stubbed.
"""

from __future__ import annotations

import itertools

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from gsnbv_jax import config
from gsnbv_jax.mapping import voxel_map
from gsnbv_jax.mapping.traversal import grid_spec
from gsnbv_jax.planners import base, catalog, scnbvp
from gsnbv_jax.sim.arm import IKResult
from gsnbv_jax.types import AVOCADO, BACKGROUND, PEDUNCLE, UNKNOWN, Pose

R = 0.03  # voxel size (m)
DIMS = (10, 10, 10)
LATTICE = (3, 4, 4)
ROI_CENTER = np.array([0.225, 0.15, 0.15])
ROI_SIZE = np.array([0.09, 0.2, 0.2])
STATIC = config.StaticConfig(voxel_size=R, kernels="xla").with_group(
    "scnbvp", scnbvp.ScnbvpStatic(roi_lattice=LATTICE, candidates_per_sphere=2)
)
GRID = grid_spec(np.zeros(3), np.full(3, 0.3), R)
CTX = base.PlanContext(static=STATIC, grid=GRID, arm=None)

# A background wall at x-index 4 over y-indices 0..4, a background post at (6, 8, *) and
# blockers that must not block: occupied avocado and peduncle voxels, a free background one.
BLOCKING_VOXELS = [(4, j, k) for j in range(5) for k in range(10)] + [(6, 8, k) for k in range(10)]
NON_BLOCKING = {
    (5, 6, 5): (AVOCADO, 2.0),
    (5, 7, 4): (PEDUNCLE, 2.0),
    (4, 6, 5): (BACKGROUND, -1.0),
}
# Viewpoints whose segments to the ROI samples stay >= 0.3 mm from every voxel edge.
CAMERA = np.array([0.0759, 0.0995, 0.234])  # SC = 1: every sample hidden
CANDIDATES = np.array(
    [
        [0.0491, 0.1576, 0.0823],  # SC 1/2
        [0.1443, 0.2784, 0.0988],  # SC 1/3
        [0.1217, 0.1763, 0.2165],  # SC 1/6, the nearest: best at λ = 1
        [0.2607, 0.2542, 0.0152],  # SC 0, the farthest: best at λ = -1
    ]
)
VIEWS = np.concatenate(
    [
        [CAMERA],
        CANDIDATES,
        [
            [0.0204, 0.0635, 0.1393],  # behind the wall
            [0.0335, 0.2744, 0.1477],  # beside it
            [0.0598, 0.1673, 0.0215],  # low, near the wall's edge
            [0.2758, 0.1676, 0.1511],  # on the ROI's far side
            [0.0949, 0.2187, 0.2841],  # high, past the non-blocking voxels
        ],
    ]
)


def hand_map() -> voxel_map.VoxelMap:
    log_odds = np.zeros(DIMS, np.float32)
    cls = np.full(DIMS, UNKNOWN, np.uint8)
    for v in BLOCKING_VOXELS:
        log_odds[v], cls[v] = 2.0, BACKGROUND
    for v, (c, lo) in NON_BLOCKING.items():
        log_odds[v], cls[v] = lo, c
    return voxel_map.VoxelMap(
        log_odds=jnp.asarray(log_odds),
        semantic_class=jnp.asarray(cls),
        confidence=jnp.full(DIMS, 0.5),
        roi_center=jnp.asarray(ROI_CENTER, jnp.float32),
        roi_size=jnp.asarray(ROI_SIZE, jnp.float32),
    )


def reference_lattice() -> np.ndarray:
    """Cell centres of a LATTICE subdivision of the ROI box."""
    lo = ROI_CENTER - ROI_SIZE / 2
    cells = [lo[a] + (np.arange(n) + 0.5) * ROI_SIZE[a] / n for a, n in enumerate(LATTICE)]
    return np.array(list(itertools.product(*cells)))


def segment_hits_box(p, q, lo, hi) -> bool:
    """Slab test: does the closed segment p -> q meet the box [lo, hi]?"""
    t0, t1 = 0.0, 1.0
    d = q - p
    for a in range(3):
        if abs(d[a]) < 1e-15:
            if p[a] < lo[a] or p[a] > hi[a]:
                return False
            continue
        ta, tb = sorted(((lo[a] - p[a]) / d[a], (hi[a] - p[a]) / d[a]))
        t0, t1 = max(t0, ta), min(t1, tb)
        if t0 > t1:
            return False
    return True


def reference_sc(view, voxels=BLOCKING_VOXELS, margin=0.0) -> float:
    blocked = 0
    targets = reference_lattice()
    for x in targets:
        own = tuple(np.floor(x / R).astype(int))
        hit = any(
            segment_hits_box(view, x, np.array(v) * R - margin, (np.array(v) + 1) * R + margin)
            for v in voxels
            if tuple(v) != own
        )
        blocked += hit
    return blocked / len(targets)


@pytest.fixture(scope="module")
def shielding_fn():
    vmap_ = hand_map()
    blocking = scnbvp.background_blocking(vmap_)
    targets = scnbvp.roi_lattice(vmap_, LATTICE)
    return jax.jit(
        jax.vmap(lambda p: scnbvp.shielding(blocking, CTX, CTX.grid, targets, p))
    ), targets


def test_roi_lattice_is_the_roi_cell_centres(shielding_fn):
    _, targets = shielding_fn
    np.testing.assert_allclose(np.asarray(targets), reference_lattice(), atol=1e-6)


def test_reference_scene_is_unambiguous_and_discriminating():
    for view in VIEWS:
        sc = reference_sc(view)
        assert reference_sc(view, margin=3e-4) == sc == reference_sc(view, margin=-3e-4)
    scores = [reference_sc(v) for v in VIEWS]
    assert len(set(scores)) >= 6
    # Counting the avocado/peduncle voxels as blockers would change some answer.
    every = BLOCKING_VOXELS + [v for v, (_, lo) in NON_BLOCKING.items() if lo > 0]
    assert any(reference_sc(v, voxels=every) != reference_sc(v) for v in VIEWS)


def test_shielding_matches_numpy(shielding_fn):
    sc, targets = shielding_fn
    got = np.asarray(sc(jnp.asarray(VIEWS, jnp.float32)))
    want = np.array([reference_sc(v) for v in VIEWS])
    n = len(reference_lattice())
    np.testing.assert_allclose(got * n, want * n, atol=1e-3)  # equal counts of blocked points


# ----------------------------------------------------------------------------- utility


def stubbed_plan(monkeypatch, candidates: np.ndarray, ok: np.ndarray):
    """A plan whose 2 + 2 candidates are given; the RRT reaches its goal; IK reaches all."""
    calls = iter([(candidates[:2], ok[:2]), (candidates[2:], ok[2:])])

    def first_reachable(ctx, positions, obs, q_point, per_sphere, params):
        c, k = next(calls)  # the global sphere's draw first, then the local one's
        return jnp.asarray(c, jnp.float32), jnp.asarray(k)

    def rrt_toward(key, start, goal, *args):
        return goal, None, None

    def solve_ik(arm, position, axis, q_seed, static, params, scene=None):
        return IKResult(jnp.ones(6), Pose(position, jnp.eye(3)), jnp.asarray(True), 0.0, 0.0)

    monkeypatch.setattr(scnbvp, "first_reachable", first_reachable)
    monkeypatch.setattr(scnbvp, "rrt_toward", rrt_toward)
    monkeypatch.setattr(scnbvp, "solve_ik", solve_ik)  # where the planner looks it up
    return scnbvp.make(CTX).plan


@pytest.mark.parametrize("lam", [1.0, -1.0])
def test_utility_is_sc_drop_times_motion_factor(monkeypatch, paper_scenes, lam):
    camera, candidates = CAMERA, CANDIDATES
    ok = np.array([True, True, True, True])
    plan = stubbed_plan(monkeypatch, candidates, ok)
    params = catalog.default_params("scnbvp").replace_dotted({"scnbvp.motion_lambda": lam})
    obs = base.Observation(
        pose=Pose(jnp.asarray(camera, jnp.float32), jnp.eye(3)),
        q=jnp.zeros(6),
        fruit=None,
        first_fruit=None,
        obstacles=None,
        perception=None,
        scene=paper_scenes[1].scene,
    )
    state = scnbvp.SCNBVPState(jnp.asarray(ROI_CENTER, jnp.float32))
    result, _ = jax.jit(plan)(jax.random.key(0), state, obs, hand_map(), params)
    sc_now = reference_sc(camera)
    sc = np.array([reference_sc(v) for v in candidates])
    d = np.linalg.norm(candidates - camera, axis=1)
    utility = (sc_now - sc) * np.exp(-lam * d)
    info = jax.tree.map(np.asarray, result.info)
    np.testing.assert_allclose(info.utilities, utility, atol=1e-5)
    np.testing.assert_allclose(info.gains, 1.0 - sc, atol=1e-5)
    best = int(np.argmax(utility))
    assert info.status[best] == base.CAND_CHOSEN
    assert np.all(np.delete(info.status, best) == base.CAND_QUEUED)
    np.testing.assert_allclose(np.asarray(result.pose.position), candidates[best], atol=1e-6)
    assert bool(result.moved)


def test_utility_sign_and_reachability_decide_the_choice(monkeypatch, paper_scenes):
    camera, candidates = CAMERA, CANDIDATES
    sc_now = reference_sc(camera)
    sc = np.array([reference_sc(v) for v in candidates])
    d = np.linalg.norm(candidates - camera, axis=1)
    near, far = (sc_now - sc) * np.exp(-d), (sc_now - sc) * np.exp(d)
    assert (np.argmax(near), np.argmax(far)) == (2, 3)  # λ's sign matters on this set
    # The best candidate unreachable: the next best is chosen; none reachable: stay.
    ok = np.ones(4, bool)
    ok[np.argmax(near)] = False
    plan = stubbed_plan(monkeypatch, candidates, ok)
    obs = base.Observation(
        Pose(jnp.asarray(camera, jnp.float32), jnp.eye(3)),
        jnp.zeros(6),
        None,
        None,
        None,
        None,
        paper_scenes[1].scene,
    )
    state = scnbvp.SCNBVPState(jnp.asarray(ROI_CENTER, jnp.float32))
    result, _ = jax.jit(plan)(jax.random.key(0), state, obs, hand_map(), catalog.default_params())
    second = int(np.argmax(np.where(ok, near, -np.inf)))
    np.testing.assert_allclose(np.asarray(result.pose.position), candidates[second], atol=1e-6)
    assert np.asarray(result.info.status)[np.argmax(near)] == base.CAND_UNREACHABLE

    plan = stubbed_plan(monkeypatch, candidates, np.zeros(4, bool))
    result, _ = jax.jit(plan)(jax.random.key(0), state, obs, hand_map(), catalog.default_params())
    assert not bool(result.moved)
    np.testing.assert_allclose(np.asarray(result.pose.position), camera, atol=1e-6)
