"""Table II's sub-process times: each stage its own jitted function at batch 1 (DESIGN.md).

A fused trial cannot be timed by stage, so every stage is compiled apart (its
compile time reported apart) and timed as the median of repeated calls on the
state after the initial view of the paper scene.
"""

from __future__ import annotations

import hashlib
import threading
import time
from collections.abc import Callable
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
    compiled, compile_s = _compile(fn, *args)
    run_s, runs, out = time_compiled(compiled, *args, repeats=repeats, warm=warm)
    return Timed(compile_s, run_s, runs, out, compiled)


def _gsnbv_plan(ctx):
    static, grid = ctx.static, ctx.plan.grid
    n = static.samples_per_iteration

    def sampling(obs, params):  # the ring's samples: their indices and poses
        ring = gsnbv.ring_samples(ctx.plan, obs, params)
        idx = ring.order[gsnbv.sample_indices(ring.count, n, 0.0)]
        return idx, Pose(ring.ik.pose.position[idx], ring.ik.pose.rotation[idx])

    def evaluate(vmap_, poses, params):
        targets = visibility.semantic_targets(vmap_, grid, static)
        occ = voxel_map.occupied(vmap_)
        return jax.vmap(
            lambda p, r: visibility.semantic_gain(targets, occ, grid, Pose(p, r), static, params)
        )(poses.position, poses.rotation)

    def poses(x, k=None):  # the sampled poses (the first k)
        idx, pose = x["sampling"]
        return pose if k is None else Pose(pose.position[:k], pose.rotation[:k])

    # The evaluations take the sampling stage's poses; the selection is the planner's own
    # (positive gains first), on the queue after the initial view.
    return None, {
        "sampling": (sampling, lambda s, o, x, p: (o, p)),
        "one_evaluation": (evaluate, lambda s, o, x, p: (s.vmap, poses(x, 1), p)),
        "all_evaluations": (evaluate, lambda s, o, x, p: (s.vmap, poses(x), p)),
        "selection": (
            gsnbv.select_best,
            lambda s, o, x, p: (s.planner_state.queue, o.pose.position, p),
        ),
    }


def _scnbvp_plan(ctx):
    static = ctx.static

    def sampling(key, q_point, obs, params):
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
        return jax.vmap(lambda p: scnbvp.shielding(blocking, ctx.plan, ctx.plan.grid, targets, p))(
            positions
        )

    def extra(start, obs, params):  # five sphere views and the stages' keys
        positions = geometry.sphere_points(
            start.planner_state.picking_point,
            params.scnbvp.sphere_radius,
            jnp.radians(jnp.array([60.0, 90.0, 120.0, 100.0, 80.0])),
            jnp.full(5, jnp.pi / 2),
        )
        return {"positions": positions, "keys": jax.random.split(jax.random.key(0))}

    def select(key, q_point, goal, obs, params):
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

    def q(s):
        return s.planner_state.picking_point

    return extra, {
        "sampling": (sampling, lambda s, o, x, p: (x["keys"][0], q(s), o, p)),
        "one_evaluation": (evaluate, lambda s, o, x, p: (s.vmap, x["positions"][:1])),
        "all_evaluations": (evaluate, lambda s, o, x, p: (s.vmap, x["positions"])),
        "selection": (
            select,
            lambda s, o, x, p: (x["keys"][1], q(s), x["positions"][0], o, p),
        ),
    }


def _gnbv_plan(ctx):
    static, grid = ctx.static, ctx.plan.grid

    def evaluate(vmap_, p, target, params):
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

    def select(grad, opt_state, p, first_fruit, params):
        updates, opt_state = gnbv.optimizer(params).update(grad, opt_state, p)
        return gnbv.clamp_position(
            optax.apply_updates(p, updates), first_fruit, p[1], params
        ), opt_state

    def evaluation(s, o, x, p):
        return (s.vmap, o.pose.position, o.fruit.position, p)

    # GNBV evaluates one view at a time: "all" is the same program (SPEC §8).
    return None, {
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
    }


MAKE_STAGES = {"gsnbv": _gsnbv_plan, "scnbvp": _scnbvp_plan, "gnbv": _gnbv_plan}
FEEDS = {"gsnbv": ("sampling",)}  # stages whose output a later stage takes (its poses)
# GNBV evaluates one view at a time: its "all" is the "one" program, compiled once.
SAME = {"gnbv": {"all_evaluations": "one_evaluation"}}


class Start(NamedTuple):
    """What the stages read of the state after the initial view."""

    vmap: Any
    planner_state: Any


def _plan_step(ctx):
    def args_of(s, o, x, p):
        return (jax.random.key(2), s.planner_state, o, s.vmap, p)

    return ctx.planner.plan, args_of


def _stages(ctx) -> tuple[Callable | None, dict]:
    """(extra_of, {stage: (fn, args_of)}) of ctx's planner; a plugin planner: its planning
    step alone. ``args_of(start, obs, extra, params)``: ``extra`` holds ``extra_of``'s
    output and each stage's output (``FEEDS``) by name."""
    make = MAKE_STAGES.get(ctx.static.planner)
    extra_of, stages = make(ctx) if make else (None, {})
    return extra_of, {**stages, "planning_step": _plan_step(ctx)}


def _concrete(make, ctx, obs, state, params) -> dict:
    """{stage: (fn, args)} on a given state (benchmarks/profile_stages.py's entry)."""
    extra_of, stages = make(ctx)
    extra = jax.jit(extra_of)(state, obs, params) if extra_of else {}
    calls = {}
    for name, (fn, args_of) in stages.items():
        calls[name] = (fn, args_of(state, obs, extra, params))
        if name in FEEDS.get(ctx.static.planner, ()):
            extra = {**extra, name: jax.jit(fn)(*calls[name][1])}
    return calls


def _gsnbv_stages(ctx, obs, state, params) -> dict:
    return _concrete(_gsnbv_plan, ctx, obs, state, params)


def _scnbvp_stages(ctx, obs, state, params) -> dict:
    return _concrete(_scnbvp_plan, ctx, obs, state, params)


def _gnbv_stages(ctx, obs, state, params) -> dict:
    return _concrete(_gnbv_plan, ctx, obs, state, params)


def _first_view(ctx):
    def first(key, scene, params):  # the map and the observation after the initial view
        state = reset(key, ctx, scene, params)
        return state.vmap, observation(state, scene)

    return first


def _start(ctx, extra_of):
    def start(key, vmap_, obs, params):  # the planner's state after the initial view
        s = Start(vmap_, ctx.planner.init(key, obs, params))
        return s, extra_of(s, obs, params) if extra_of else {}

    return start


def _compile(fn, *args) -> tuple[Any, float]:
    t0 = time.perf_counter()
    return jax.jit(fn).lower(*args).compile(), time.perf_counter() - t0


def _compile_traced(traced) -> tuple[Any, float]:
    t0 = time.perf_counter()
    return traced.lower().compile(), time.perf_counter() - t0


class _Planner(NamedTuple):
    ctx: TrialContext
    params: Any
    first: str  # the key of the first-view program it takes
    extra_of: Callable | None
    stages: dict


def _share_key(traced, params) -> str:
    """Planners whose first view has the same shapes and whose knobs are the same share
    it: the map and observation after the initial view do not depend on the planner."""
    leaves = [np.asarray(a) for a in jax.tree.leaves(params)]
    blob = repr(traced.out_info).encode() + b"".join(a.tobytes() for a in leaves)
    return hashlib.sha256(blob).hexdigest()[:16]


class StageSet:
    """Table II's programs for several planners on one scene: each planner's stages, and
    the first view (``reset``: render, perception, first map update) compiled once for
    every planner it serves. ``jobs()`` compile them (threads may run them at once);
    ``time(compiled)`` times every stage."""

    def __init__(self, planners: dict[str, tuple[TrialContext, Any]], scene):
        self.scene, self.planners, self._first = scene, {}, {}
        key = jax.random.key(0)
        for label, (ctx, params) in planners.items():
            traced = jax.jit(_first_view(ctx)).trace(key, scene, params)
            share = _share_key(traced, params)
            self._first.setdefault(share, (traced, params))
            self.planners[label] = _Planner(ctx, params, share, *_stages(ctx))
        self._lock, self._shapes = threading.Lock(), {}

    def _shapes_of(self, label: str) -> dict:
        """{program: its arguments as shapes} of one planner (traced once, under a lock)."""
        with self._lock:
            if label not in self._shapes:
                self._shapes[label] = self._trace(self.planners[label])
            return self._shapes[label]

    def _trace(self, p: _Planner) -> dict:
        vmap_, obs = self._first[p.first][0].out_info
        key = jax.random.key(0)
        start = _start(p.ctx, p.extra_of)
        shapes = {"start": (key, vmap_, obs, p.params)}
        s, extra = jax.eval_shape(start, *shapes["start"])
        for name, (fn, args_of) in p.stages.items():
            args = jax.eval_shape(lambda *a, f=args_of: f(*a, p.params), s, obs, extra)
            shapes[name] = args
            if name in FEEDS.get(p.ctx.static.planner, ()):
                extra = {**extra, name: jax.eval_shape(fn, *args)}
        return shapes

    def jobs(self) -> dict[tuple[str, str], Callable[[], tuple[Any, float]]]:
        """{(owner, program): job returning (compiled, compile_s)}, the slowest first."""
        out = {("first", k): (lambda t=t: _compile_traced(t)) for k, (t, _) in self._first.items()}
        for label, p in self.planners.items():
            same = SAME.get(p.ctx.static.planner, {})
            programs = {"start": _start(p.ctx, p.extra_of)} | {
                name: fn for name, (fn, _) in p.stages.items() if name not in same
            }
            for name, fn in programs.items():
                job = lambda fn=fn, label=label, name=name: _compile(  # noqa: E731
                    fn, *self._shapes_of(label)[name]
                )
                out[(label, name)] = job
        return out

    def time(self, compiled: dict, repeats: int = 5) -> dict[str, dict]:
        """{planner: {stage: {"compile_s", "run_s"}}} from ``jobs()``' results."""
        firsts = {
            k: jax.block_until_ready(compiled[("first", k)][0](jax.random.key(0), self.scene, pa))
            for k, (_, pa) in self._first.items()
        }
        return {
            label: self._time_one(label, p, firsts[p.first], compiled, repeats)
            for label, p in self.planners.items()
        }

    def _time_one(self, label, p: _Planner, first, compiled, repeats) -> dict:
        vmap_, obs = first
        s, extra = compiled[(label, "start")][0](jax.random.key(0), vmap_, obs, p.params)
        same = SAME.get(p.ctx.static.planner, {})
        out = {}
        for name, (_, args_of) in p.stages.items():
            program, compile_s = compiled[(label, same.get(name, name))]
            run_s, _, output = time_compiled(
                program, *args_of(s, obs, extra, p.params), repeats=repeats
            )
            if name in FEEDS.get(p.ctx.static.planner, ()):
                extra = {**extra, name: output}
            out[name] = {"compile_s": 0.0 if name in same else compile_s, "run_s": run_s}
        if "sampling" not in out and len(p.stages) > 1:  # GNBV samples nothing (SPEC §8)
            out["sampling"] = {"compile_s": 0.0, "run_s": 0.0}
        return {name: out[name] for name in STAGES if name in out}


def time_compiled(compiled, *args, repeats: int = 5, warm: bool = True) -> tuple[float, list, Any]:
    """(median s, every call's s, last output) of ``repeats`` calls of a compiled program,
    after one untimed call when ``warm``."""
    out = jax.block_until_ready(compiled(*args)) if warm else None
    runs = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = jax.block_until_ready(compiled(*args))
        runs.append(time.perf_counter() - t0)
    return float(np.median(runs)), runs, out


def time_stages(ctx: TrialContext, scene, params, repeats: int = 5) -> dict:
    """{stage: {"compile_s", "run_s"}} for ctx's planner on ``scene``'s initial view,
    compiled here one program after another (the study compiles them in threads)."""
    stage_set = StageSet({"planner": (ctx, params)}, scene)
    compiled = {key: job() for key, job in stage_set.jobs().items()}
    return stage_set.time(compiled, repeats)["planner"]
