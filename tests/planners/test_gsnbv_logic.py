"""GS-NBV's selection logic (SPEC §5) on hand-built rings and gains.

The ring (``gsnbv.ring_samples``: geometry, filters, IK) and the gain
(``line_of_sight.semantic_gain``) have their own tests; here both are replaced by
stubs, so a plan call sees a known ring of candidate points and a known gain per
point, and every expectation below is computed independently in numpy or by hand:
the utility U = G exp(-λ d) and its arg-max (with the sign of λ), the queue's
refresh of the motion factor from the new camera (gains kept), zero-gain candidates
queued and ranked below every positive one, the resampling offsets ½, ¼, ¾, ⅛ of a
spacing, the camera staying when nothing is left to choose, and the authors' code's
two flags (the g_min filter, the trial ending on an empty queue).
"""

from __future__ import annotations

from fractions import Fraction

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from gsnbv_jax import config
from gsnbv_jax.mapping import line_of_sight, voxel_map
from gsnbv_jax.planners import base, catalog, gsnbv
from gsnbv_jax.sim.arm import IKResult
from gsnbv_jax.types import Pose

N_SAMPLES = 4  # SPEC's n
STATIC = config.StaticConfig().with_group(
    "gsnbv", gsnbv.GsnbvStatic(samples_per_iteration=N_SAMPLES, resample_tries=4)
)


def flagged(discard: bool = False, stop: bool = False) -> config.StaticConfig:
    """STATIC with the authors' code's GS-NBV flags (both, with g_min 0: the old default)."""
    return catalog.replace_static(
        STATIC, {"gsnbv.discard_low_gain": discard, "gsnbv.stop_on_empty_queue": stop}
    )


EYE = np.eye(3, dtype=np.float32)


def line_ring(count: int, spacing: float = 0.2, origin=(0.0, 0.0, 0.5)) -> np.ndarray:
    """Ring points on a straight line along +x, `spacing` apart (arc order = index order)."""
    return np.asarray(origin, np.float32) + spacing * np.arange(count, dtype=np.float32)[
        :, None
    ] * np.array([1.0, 0.0, 0.0], np.float32)


def stub_ring(points: np.ndarray) -> gsnbv.RingSamples:
    """Every point usable and reachable at itself (FK = the target), in index order."""
    n = len(points)
    pts = jnp.asarray(points, jnp.float32)
    ik = IKResult(
        q=jnp.tile(jnp.arange(n, dtype=jnp.float32)[:, None], (1, 6)),  # q tells the index
        pose=Pose(pts, jnp.tile(jnp.asarray(EYE), (n, 1, 1))),
        reachable=jnp.ones(n, bool),
        position_error=jnp.zeros(n),
        axis_error_deg=jnp.zeros(n),
    )
    return gsnbv.RingSamples(
        points=pts,
        usable=jnp.ones(n, bool),
        order=jnp.arange(n, dtype=jnp.int32),
        count=jnp.asarray(n, jnp.int32),
        ik=ik,
    )


class Stubbed:
    """A GS-NBV planner whose ring and per-point gains are given (monkeypatched)."""

    def __init__(self, monkeypatch, points, gains, static=STATIC, ring=None):
        self.points = np.asarray(points, np.float32)
        self.static = static
        self.set_gains(monkeypatch, gains)
        ring = stub_ring(self.points) if ring is None else ring
        monkeypatch.setattr(gsnbv, "ring_samples", lambda ctx, obs, params: ring)
        monkeypatch.setattr(line_of_sight, "semantic_targets", lambda *a: None)
        monkeypatch.setattr(voxel_map, "occupied", lambda *a: None)
        planner = gsnbv.make(base.PlanContext(static=static, grid=None, arm=None))
        self.init = planner.init
        self.capacity = planner.candidate_capacity

    def set_gains(self, monkeypatch, gains):
        """Gain of a candidate = the table's value at its (nearest) ring point."""
        table = jnp.asarray(gains, jnp.float32)
        pts = jnp.asarray(self.points)

        def gain(targets, blocking, grid, pose, static, params):
            return table[jnp.argmin(jnp.linalg.norm(pts - pose.position[None], axis=1))]

        monkeypatch.setattr(line_of_sight, "semantic_gain", gain)
        planner = gsnbv.make(base.PlanContext(static=self.static, grid=None, arm=None))
        self.plan = jax.jit(planner.plan)  # a fresh trace sees the new table

    def index_of(self, position) -> int:
        d = np.linalg.norm(self.points - np.asarray(position), axis=1)
        assert d.min() < 1e-6, "not a ring point"
        return int(np.argmin(d))

    def first_plan(self, camera, params):
        """(PlanResult, state) of the first plan call from ``camera``, as numpy."""
        obs = observation(camera)
        state = self.init(jax.random.key(0), obs, params)
        result, state = self.plan(jax.random.key(0), state, obs, None, params)
        return jax.tree.map(np.asarray, result), state


def observation(camera) -> base.Observation:
    pose = Pose(jnp.asarray(camera, jnp.float32), jnp.asarray(EYE))
    return base.Observation(pose, jnp.full(6, -1.0), None, None, None, None, None)


def numpy_utility(gains, positions, camera, lam):
    d = np.linalg.norm(np.asarray(positions, np.float64) - np.asarray(camera, np.float64), axis=1)
    return np.asarray(gains, np.float64) * np.exp(-lam * d)


# ----------------------------------------------------------------------------- utility


def test_motion_factor_is_exp_minus_lambda_d():
    rng = np.random.default_rng(0)
    positions = rng.uniform(-0.5, 0.5, (9, 3))
    current = rng.uniform(-0.5, 0.5, 3)
    for lam in (-1.0, 0.0, 1.0, 2.5):
        got = base.motion_factor(jnp.asarray(positions), jnp.asarray(current), jnp.float32(lam))
        want = np.exp(-lam * np.linalg.norm(positions - current, axis=1))
        np.testing.assert_allclose(np.asarray(got), want, rtol=1e-6)
    # SPEC's default λ = -1 favours distant views: the factor grows with distance.
    assert float(catalog.default_params().gsnbv.motion_lambda) == -1.0
    far = base.motion_factor(jnp.asarray([[1.0, 0, 0], [0.1, 0, 0]]), jnp.zeros(3), -1.0)
    assert float(far[0]) > float(far[1]) > 1.0


@pytest.mark.parametrize("lam, expected", [(-1.0, 2), (1.0, 0), (0.0, 0)])
def test_utility_argmax_follows_the_sign_of_lambda(monkeypatch, lam, expected):
    # Four ring points, exactly the four samples (N = n), at 0.2..0.8 m from the camera.
    points = line_ring(4, origin=(0.2, 0.0, 0.5))
    camera = np.array([0.0, 0.0, 0.5], np.float32)
    gains = np.array([1.0, 0.9, 0.8, 0.5])
    planner = Stubbed(monkeypatch, points, gains)
    params = catalog.default_params().replace_dotted({"gsnbv.motion_lambda": lam})
    obs = observation(camera)
    state = planner.init(jax.random.key(0), obs, params)
    result, _ = planner.plan(jax.random.key(0), state, obs, None, params)
    utility = numpy_utility(gains, points, camera, lam)
    assert int(np.argmax(utility)) == expected  # the hand computation
    info = jax.tree.map(np.asarray, result.info)
    np.testing.assert_allclose(info.positions[:N_SAMPLES], points, atol=1e-6)
    np.testing.assert_allclose(info.gains[:N_SAMPLES], gains, rtol=1e-6)
    np.testing.assert_allclose(info.utilities[:N_SAMPLES], utility, rtol=1e-5)
    status = info.status[:N_SAMPLES]
    assert status[expected] == base.CAND_CHOSEN
    assert np.all(np.delete(status, expected) == base.CAND_QUEUED)
    assert bool(result.moved) and int(result.failure) == base.OK
    assert planner.index_of(result.pose.position) == expected
    assert int(result.q[0]) == expected  # the chosen point's own IK solution


def test_queue_refreshes_motion_from_the_new_camera_and_keeps_gains(monkeypatch):
    points = line_ring(4, origin=(0.2, 0.0, 0.5))
    camera = np.array([0.0, 0.0, 0.5], np.float32)
    gains = np.array([1.0, 0.9, 0.8, 0.5])
    planner = Stubbed(monkeypatch, points, gains)
    params = catalog.default_params()  # λ = -1
    obs = observation(camera)
    state = planner.init(jax.random.key(0), obs, params)
    first, state = planner.plan(jax.random.key(0), state, obs, None, params)
    assert planner.index_of(first.pose.position) == 2  # 0.8 e^0.6 is the largest
    queued = np.asarray(state.queue.valid)
    assert queued.sum() == 3
    np.testing.assert_allclose(np.sort(np.asarray(state.queue.gain)[queued]), [0.5, 0.9, 1.0])

    # The gain evaluator now answers differently (reversed, x10): queued items must keep
    # the gains they were scored with. The same ring is re-sampled from the new camera;
    # every sample lies within 0.1 m of a viewpoint sampled before, so nothing new joins.
    planner.set_gains(monkeypatch, 10 * gains[::-1])
    moved_camera = np.asarray(first.pose.position)
    obs2 = observation(moved_camera)
    second, state2 = planner.plan(jax.random.key(1), state, obs2, None, params)
    status = np.asarray(second.info.status)
    assert np.all(status[:N_SAMPLES] == base.CAND_SIMILAR)
    left = np.array([0, 1, 3])
    fresh = numpy_utility(gains[left], points[left], moved_camera, -1.0)  # refreshed
    stale = numpy_utility(gains[left], points[left], camera, -1.0)  # first camera's
    assert left[np.argmax(fresh)] == 0 and left[np.argmax(stale)] == 1  # they disagree
    assert planner.index_of(second.pose.position) == 0
    remaining = np.asarray(state2.queue.valid)
    np.testing.assert_allclose(np.sort(np.asarray(state2.queue.gain)[remaining]), [0.5, 0.9])


# ----------------------------------------------------------------------------- zero gain


def queue_of(gains, positions, valid) -> gsnbv.Queue:
    n = len(gains)
    return gsnbv.Queue(
        position=jnp.asarray(positions, jnp.float32),
        rotation=jnp.tile(jnp.asarray(EYE), (n, 1, 1)),
        q=jnp.zeros((n, 6)),
        gain=jnp.asarray(gains, jnp.float32),
        valid=jnp.asarray(valid, bool),
    )


# Slots 0-5 on +x at 0.1..0.6 m from the camera at the origin (λ = -1: farther is better).
SLOTS = np.array([[0.1 * (k + 1), 0.0, 0.0] for k in range(6)], np.float32)


@pytest.mark.parametrize(
    "gains, valid, lam, best",
    [
        # U = G e^d: 0.5 e^0.1 = 0.55 < 0.45 e^0.3 = 0.61; the invalid slot 5 is ignored.
        ([0.5, 0.0, 0.45, 0.0, 0.0, 99.0], [1, 1, 1, 1, 1, 0], -1.0, 2),
        # 0.1 e^0.2 = 0.12 outranks the zero gains, whose motion factors are e^0.1..e^0.6.
        ([0.0, 0.1, 0.0, 0.0, 0.0, 0.0], [1, 1, 1, 1, 1, 1], -1.0, 1),
        # No positive gain: the largest motion factor, e^0.5 (slot 4; slot 5 is invalid) ...
        ([0.0] * 6, [1, 1, 1, 1, 1, 0], -1.0, 4),
        # ... or e^-0.2 with λ = +1 (slot 1; slot 0 is invalid) ...
        ([0.0] * 6, [0, 1, 1, 1, 1, 1], 1.0, 1),
        # ... and with λ = 0 every factor is 1: the lowest valid slot.
        ([0.0] * 6, [0, 0, 1, 1, 1, 1], 0.0, 2),
        # Equal utilities: the lowest slot.
        ([0.0, 0.3, 0.0, 0.3, 0.0, 0.0], [1, 1, 1, 1, 1, 1], 0.0, 1),
    ],
)
def test_select_best_ranks_positive_gains_first(gains, valid, lam, best):
    params = catalog.default_params().replace_dotted({"gsnbv.motion_lambda": lam})
    index, found = gsnbv.select_best(queue_of(gains, SLOTS, valid), jnp.zeros(3), params)
    assert bool(found) and int(index) == best


def test_select_best_on_an_empty_queue_finds_nothing():
    queue = queue_of([1.0] * 6, SLOTS, [0] * 6)
    _, found = gsnbv.select_best(queue, jnp.zeros(3), catalog.default_params())
    assert not bool(found)


@pytest.mark.parametrize("lam, expected", [(-1.0, 3), (1.0, 0), (0.0, 0)])
def test_zero_gain_candidates_are_queued_and_the_farthest_is_chosen(monkeypatch, lam, expected):
    # Four zero-gain samples at 0.2..0.8 m: all join the queue; with no positive gain the
    # largest motion factor e^(-λ d) wins (λ = 0: all 1, the lowest slot, ring index 0).
    points = line_ring(4, origin=(0.2, 0.0, 0.5))
    planner = Stubbed(monkeypatch, points, np.zeros(4))
    params = catalog.default_params().replace_dotted({"gsnbv.motion_lambda": lam})
    result, state = planner.first_plan([0.0, 0.0, 0.5], params)
    status = result.info.status[:N_SAMPLES]
    assert status[expected] == base.CAND_CHOSEN
    assert np.all(np.delete(status, expected) == base.CAND_QUEUED)
    assert np.all(result.info.status[N_SAMPLES:] == base.CAND_EMPTY)  # no re-sampling
    assert bool(result.moved) and int(result.failure) == base.OK
    assert planner.index_of(result.pose.position) == expected
    assert int(result.q[0]) == expected
    assert int(np.asarray(state.queue.valid).sum()) == 3


def test_a_positive_gain_outranks_zero_gains_that_move_farther(monkeypatch):
    # Only the nearest sample (0.2 m) sees anything: U = 0.1 e^0.2 = 0.12, below the motion
    # factors e^0.4..e^0.8 of the zero-gain samples, which still rank below it.
    points = line_ring(4, origin=(0.2, 0.0, 0.5))
    planner = Stubbed(monkeypatch, points, np.array([0.1, 0.0, 0.0, 0.0]))
    params = catalog.default_params()
    result, state = planner.first_plan([0.0, 0.0, 0.5], params)
    assert planner.index_of(result.pose.position) == 0
    np.testing.assert_array_equal(
        result.info.status[:N_SAMPLES], [base.CAND_CHOSEN] + [base.CAND_QUEUED] * 3
    )
    # Next iteration nothing new joins (every sample was sampled before): the zero-gain
    # item farthest from the new camera (0.2, 0, 0.5), ring index 3 at 0.6 m, is chosen.
    obs = observation(result.pose.position)
    second, _ = planner.plan(jax.random.key(1), state, obs, None, params)
    assert np.all(np.asarray(second.info.status)[:N_SAMPLES] == base.CAND_SIMILAR)
    assert planner.index_of(second.pose.position) == 3 and int(second.failure) == base.OK


# ----------------------------------------------------------------------------- g_min (flag)


def test_g_min_is_the_authors_10_bits_and_read_only_under_the_flag(monkeypatch):
    assert float(catalog.default_params().gsnbv.gain_min) == 10.0
    points = line_ring(4, origin=(0.2, 0.0, 0.5))
    planner = Stubbed(monkeypatch, points, np.array([12.0, 9.0, 10.0, 0.0]))
    result, _ = planner.first_plan([0.0, 0.0, 0.5], catalog.default_params())
    status = result.info.status[:N_SAMPLES]
    assert np.all((status == base.CAND_QUEUED) | (status == base.CAND_CHOSEN))


@pytest.mark.parametrize(
    "g_min, gains, queued",
    [
        (0.0, [0.0, 0.3, 0.0, 0.2], [1, 3]),  # G = 0 (nothing visible) is dropped at g_min = 0
        (0.5, [1.0, 0.5, 0.51, 0.2], [0, 2]),  # G = g_min is dropped: strictly greater stays
        (10.0, [12.0, 9.0, 10.0, 11.0], [0, 3]),  # the authors' 10 bits
    ],
)
def test_g_min_discards_candidates_at_or_below_it(monkeypatch, g_min, gains, queued):
    points = line_ring(4, origin=(0.2, 0.0, 0.5))
    planner = Stubbed(monkeypatch, points, np.asarray(gains), static=flagged(discard=True))
    params = catalog.default_params().replace_dotted({"gsnbv.gain_min": g_min})
    result, state = planner.first_plan([0.0, 0.0, 0.5], params)
    status = result.info.status[:N_SAMPLES]
    kept = np.nonzero((status == base.CAND_QUEUED) | (status == base.CAND_CHOSEN))[0]
    np.testing.assert_array_equal(kept, queued)
    low = np.setdiff1d(np.arange(4), queued)
    assert np.all(status[low] == base.CAND_LOW_GAIN)
    # One of the survivors was chosen, the others wait in the queue.
    assert int(np.asarray(state.queue.valid).sum()) == len(queued) - 1


# ----------------------------------------------------------------------------- resampling


def exact_indices(count: int, n: int, offset: Fraction) -> list[int]:
    """SPEC §5 in exact arithmetic: floor((i + offset)(N - 1)/(n - 1)), clipped."""
    out = []
    for i in range(n):
        k = (i + offset) * (count - 1) / (n - 1)
        out.append(min(max(int(k // 1), 0), max(count - 1, 0)))
    return out


OFFSETS = [Fraction(0), Fraction(1, 2), Fraction(1, 4), Fraction(3, 4), Fraction(1, 8)]


def test_resample_offsets_are_half_quarter_three_quarters_eighth():
    assert [Fraction(o) for o in gsnbv.RESAMPLE_OFFSETS] == OFFSETS


@pytest.mark.parametrize("n", [2, 3, 4, 5])
def test_sample_indices_match_exact_floor(n):
    counts = np.arange(1, 441)  # up to the paper ring's 440 points
    for offset in OFFSETS:
        got = np.asarray(
            jax.vmap(lambda c: gsnbv.sample_indices(c, n, float(offset)))(jnp.asarray(counts))  # noqa: B023
        )
        for count, row in zip(counts, got, strict=True):
            assert row.tolist() == exact_indices(int(count), n, offset), (count, offset)


def test_empty_queue_resamples_at_each_offset_in_turn(monkeypatch):
    # N = 23 usable points 0.2 m apart: a spacing of 22/3 indices. Only ring index 8 has
    # a gain, and only the 1/8 offset samples it, so all five samplings must run.
    count = 23
    points = line_ring(count, origin=(0.0, 0.0, 0.5))
    per_try = [exact_indices(count, N_SAMPLES, o) for o in OFFSETS]
    assert per_try == [
        [0, 7, 14, 22],
        [3, 11, 18, 22],
        [1, 9, 16, 22],
        [5, 12, 20, 22],
        [0, 8, 15, 22],
    ]
    assert all(8 not in idx for idx in per_try[:4])
    gains = np.zeros(count)
    gains[8] = 1.0
    # Re-sampling needs an empty queue: zero gains are discarded only under the flag.
    planner = Stubbed(monkeypatch, points, gains, static=flagged(discard=True))
    params = catalog.default_params().replace_dotted({"gsnbv.gain_min": 0.0})
    obs = observation([0.0, 5.0, 0.5])  # far from every ring point
    state = planner.init(jax.random.key(0), obs, params)
    result, _ = planner.plan(jax.random.key(0), state, obs, None, params)
    info = jax.tree.map(np.asarray, result.info)
    assert planner.capacity == N_SAMPLES * len(OFFSETS)
    seen = set()
    for t, idx in enumerate(per_try):
        rows = slice(t * N_SAMPLES, (t + 1) * N_SAMPLES)
        np.testing.assert_allclose(info.positions[rows], points[idx], atol=1e-6)
        for j, k in enumerate(idx):
            status = info.status[rows][j]
            if k in seen:  # sampled before (a clipped end repeats): similar
                assert status == base.CAND_SIMILAR, (t, k)
            elif k == 8:
                assert status == base.CAND_CHOSEN
            else:
                assert status == base.CAND_LOW_GAIN, (t, k)
            seen.add(k)
    assert planner.index_of(result.pose.position) == 8
    assert bool(result.moved) and int(result.failure) == base.OK


def test_no_gain_anywhere_is_no_candidate_under_both_flags(monkeypatch):
    # The old default: zero gains discarded (g_min 0), the empty queue ends the trial.
    count = 23
    points = line_ring(count)
    planner = Stubbed(monkeypatch, points, np.zeros(count), static=flagged(True, True))
    params = catalog.default_params().replace_dotted({"gsnbv.gain_min": 0.0})
    camera = np.array([0.0, 5.0, 0.5], np.float32)
    result, state = planner.first_plan(camera, params)
    status = result.info.status
    assert not np.any((status == base.CAND_QUEUED) | (status == base.CAND_CHOSEN))
    assert np.all(status != base.CAND_EMPTY)  # all five samplings ran
    assert int(result.failure) == base.NO_CANDIDATE and not bool(result.moved)
    np.testing.assert_array_equal(result.pose.position, camera)
    np.testing.assert_array_equal(result.q, np.full(6, -1.0))
    assert not np.asarray(state.queue.valid).any()


def crowded_ring() -> np.ndarray:
    """Nine ring points 1 cm apart, every one within 0.1 m of CROWD_CAMERA."""
    return line_ring(9, spacing=0.01, origin=(0.0, 0.0, 0.5))


CROWD_CAMERA = np.array([0.04, 0.0, 0.52], np.float32)


def no_usable_point(points) -> gsnbv.RingSamples:
    ring = stub_ring(points)
    return ring._replace(usable=jnp.zeros(len(points), bool), count=jnp.asarray(0, jnp.int32))


@pytest.mark.parametrize(
    "stop, failure", [(False, base.STAYED), (True, base.NO_CANDIDATE)], ids=["paper", "stop_flag"]
)
@pytest.mark.parametrize("why", ["similar", "unusable"])
def test_empty_queue_after_every_try_stays_or_ends(monkeypatch, stop, failure, why):
    # Every sample is within the dissimilarity radius of the camera (or the ring has no
    # usable point), though each would see plenty: the queue stays empty after all five
    # samplings. The paper keeps the camera (it senses again and plans anew); the
    # authors' code ends the trial.
    points = crowded_ring()
    ring = no_usable_point(points) if why == "unusable" else None
    planner = Stubbed(monkeypatch, points, np.full(9, 50.0), static=flagged(stop=stop), ring=ring)
    result, state = planner.first_plan(CROWD_CAMERA, catalog.default_params())
    dropped = base.CAND_SIMILAR if why == "similar" else base.CAND_UNREACHABLE
    assert np.all(result.info.status == dropped)  # all five samplings ran
    assert int(result.failure) == failure and not bool(result.moved)
    np.testing.assert_array_equal(result.pose.position, CROWD_CAMERA)
    np.testing.assert_array_equal(result.pose.rotation, EYE)
    np.testing.assert_array_equal(result.q, np.full(6, -1.0))
    assert not np.asarray(state.queue.valid).any()


# ------------------------------------------------------------- the plan's pure pieces


@pytest.mark.parametrize(
    "n, tries, queue, iterations",
    [(4, 4, 200, 10), (2, 0, 1, 0), (6, 2, 30, 5), (4, 9, 10, 3)],
    ids=["default", "no_resampling", "fewer_tries", "tries_past_the_offsets"],
)
def test_capacities_count_every_sampling_and_every_view(n, tries, queue, iterations):
    static = config.StaticConfig(max_iterations=iterations).with_group(
        "gsnbv",
        gsnbv.GsnbvStatic(samples_per_iteration=n, resample_tries=tries, queue_capacity=queue),
    )
    samplings = 1 + min(tries, 4)  # the first, then one a re-sampling offset (four of them)
    assert gsnbv.sample_tries(static) == samplings
    assert gsnbv.candidate_capacity(static) == n * samplings
    # Every queued, sampled or visited viewpoint of a trial has a history slot.
    assert gsnbv.history_size(static) == queue + n * samplings * iterations + iterations + 1
    planner = gsnbv.make(base.PlanContext(static=static, grid=None, arm=None))
    assert planner.candidate_capacity == n * samplings
    state = gsnbv.initial_state(static, jax.random.key(0), None, None)
    assert state.history.shape == (gsnbv.history_size(static), 3)
    assert not np.asarray(state.history_valid).any()
    assert state.queue.valid.shape == (queue,) and not np.asarray(state.queue.valid).any()


@pytest.mark.parametrize(
    "t, any_queued, more", [(1, False, True), (4, False, True), (5, False, False), (1, True, False)]
)
def test_need_more_samples_while_the_queue_is_empty_and_tries_are_left(t, any_queued, more):
    queue = queue_of([1.0, 0.0], line_ring(2), [any_queued, False])
    r = gsnbv._Round(jnp.asarray(t), queue, None, None, None)
    assert bool(gsnbv.need_more_samples(5, r)) == more


def numpy_dissimilar(positions, exists, history, history_valid, radius):
    """SPEC §5's test one sample after another: far from every recorded viewpoint; each
    existing sample joins the history (in its first free slot) as it is tested."""
    history, history_valid = history.copy(), history_valid.copy()
    ok = []
    for p, e in zip(positions, exists, strict=True):
        d = np.linalg.norm(history[history_valid] - p, axis=1)
        ok.append(bool(e and np.all(d >= radius)))
        if e:
            slot = int(np.argmin(history_valid))
            history[slot], history_valid[slot] = p, True
    return history, history_valid, np.array(ok)


@pytest.mark.parametrize("seed", range(4))
def test_dissimilar_to_history_matches_a_numpy_loop(seed):
    rng = np.random.default_rng(seed)
    positions = rng.uniform(-0.2, 0.2, (6, 3)).astype(np.float32)
    positions[3] = positions[1] + 0.01  # close to an earlier sample of the same round
    exists = rng.uniform(size=6) < 0.8
    exists[1] = exists[3] = True
    history = np.zeros((12, 3), np.float32)
    history[:3] = rng.uniform(-0.2, 0.2, (3, 3))
    history_valid = np.arange(12) < 3
    want = numpy_dissimilar(positions, exists, history, history_valid, 0.1)
    got = gsnbv.dissimilar_to_history(
        jnp.asarray(positions), jnp.asarray(exists), jnp.asarray(history),
        jnp.asarray(history_valid), 0.1,
    )  # fmt: skip
    for w, g in zip(want, got, strict=True):
        np.testing.assert_array_equal(np.asarray(g), w)
    assert want[2][1] and not want[2][3]  # sample 3, 1 cm from sample 1, is similar
