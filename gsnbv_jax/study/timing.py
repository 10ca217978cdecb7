"""Table II's sub-process times: each stage its own jitted function at batch 1 (DESIGN.md).

A fused trial cannot be timed by stage, so every stage is compiled apart (its
compile time reported apart) and timed as the median of repeated calls on the
state after the initial view of the paper scene.
"""

from __future__ import annotations

import hashlib
import threading
import time
from collections.abc import Callable, Mapping
from typing import Any, NamedTuple

import jax
import numpy as np

from gsnbv_jax.planners import base, catalog
from gsnbv_jax.trial import TrialContext, observation, reset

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


class Start(NamedTuple):
    """What the stages read of the state after the initial view."""

    voxel_map: Any
    planner_state: Any


def _plan_step(ctx):
    def args_of(s, o, x, p):
        return (jax.random.key(2), s.planner_state, o, s.voxel_map, p)

    return ctx.planner.plan, args_of


def _own_stages(ctx) -> base.Table2Stages:
    """ctx's planner's registered Table II stages (none for a planner without them)."""
    found = catalog.registry().get(ctx.static.planner)
    if found is None or found.table2 is None:
        return base.Table2Stages(None, {})
    return found.table2(ctx.plan)


def _stages(ctx) -> base.Table2Stages:
    """ctx's planner's stages and its planning step (alone, for a plugin planner)."""
    own = _own_stages(ctx)
    return own._replace(stages={**own.stages, "planning_step": _plan_step(ctx)})


def stage_calls(ctx, obs, state, params) -> dict:
    """{stage: (fn, args)} of ctx's planner on a given state (benchmarks/profile_stages.py)."""
    own = _own_stages(ctx)
    extra = jax.jit(own.extra_of)(state, obs, params) if own.extra_of else {}
    calls = {}
    for name, (fn, args_of) in own.stages.items():
        calls[name] = (fn, args_of(state, obs, extra, params))
        if name in own.feeds:
            extra = {**extra, name: jax.jit(fn)(*calls[name][1])}
    return calls


def _first_view(ctx):
    def first(key, scene, params):  # the map and the observation after the initial view
        state = reset(key, ctx, scene, params)
        return state.voxel_map, observation(state, scene)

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
    own: base.Table2Stages  # its stages, the planning step among them

    @property
    def stages(self) -> Mapping[str, tuple[Callable, Callable]]:
        return self.own.stages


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
            self.planners[label] = _Planner(ctx, params, share, _stages(ctx))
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
        start = _start(p.ctx, p.own.extra_of)
        shapes = {"start": (key, vmap_, obs, p.params)}
        s, extra = jax.eval_shape(start, *shapes["start"])
        for name, (fn, args_of) in p.stages.items():
            args = jax.eval_shape(lambda *a, f=args_of: f(*a, p.params), s, obs, extra)
            shapes[name] = args
            if name in p.own.feeds:
                extra = {**extra, name: jax.eval_shape(fn, *args)}
        return shapes

    def jobs(self) -> dict[tuple[str, str], Callable[[], tuple[Any, float]]]:
        """{(owner, program): job returning (compiled, compile_s)}, the slowest first."""
        out = {("first", k): (lambda t=t: _compile_traced(t)) for k, (t, _) in self._first.items()}
        for label, p in self.planners.items():
            same = p.own.same
            programs = {"start": _start(p.ctx, p.own.extra_of)} | {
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
        same = p.own.same
        out = {}
        for name, (_, args_of) in p.stages.items():
            program, compile_s = compiled[(label, same.get(name, name))]
            run_s, _, output = time_compiled(
                program, *args_of(s, obs, extra, p.params), repeats=repeats
            )
            if name in p.own.feeds:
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
