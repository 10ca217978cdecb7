"""The planner interface (optax-style: a NamedTuple of pure functions), what a planner
registers (``Registration``), and the helpers the planners share.

A planner is made for one static context (config, grid, arm) by a factory; its
``init`` and ``plan`` are pure functions of traced values, so the trial can
``jit``/``vmap`` them and a new value of any traced parameter does not recompile.
Each planner module builds its ``Registration`` (``registration``); the registry of
them, built-ins and plugins, is ``planners.catalog``.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Mapping
from types import MappingProxyType
from typing import Any, NamedTuple

import jax
import jax.numpy as jnp
from jaxtyping import Array, Bool, Float, Int

from gsnbv_jax import config, geometry, presets
from gsnbv_jax.config import Params, StaticConfig
from gsnbv_jax.mapping import traversal
from gsnbv_jax.mapping.traversal import GridSpec
from gsnbv_jax.mapping.voxel_map import VoxelMap
from gsnbv_jax.perception.scores import FruitEstimate, ObstacleBuffer, Perception
from gsnbv_jax.sim.arm import Arm
from gsnbv_jax.types import Pose, Scene

# Why a trial or a candidate ended (trial failure reasons of DESIGN.md's schema).
OK, MAX_ITERATIONS, NO_CANDIDATE, IK_FAILED = 0, 1, 2, 3
# A plan's outcome only, never a trial's: nothing chosen, the camera stays, senses again
# and plans anew next iteration; the trial goes on to max_iterations (GS-NBV's empty
# queue, SPEC §5).
STAYED = 4
# A trial's outcome only (trial.result_of): it stopped on a view its planner believed
# pickable that is not truly pickable (docs/scores.md, "True and believed success").
FALSE_PICKABLE = 5
FAILURE_NAMES = ("", "max_iterations", "no_candidate", "ik", "stayed", "false_pickable")

# Candidate status codes in the per-iteration log (why each was kept or dropped).
CAND_EMPTY, CAND_QUEUED, CAND_CHOSEN, CAND_UNREACHABLE, CAND_SIMILAR, CAND_LOW_GAIN = range(6)
CANDIDATE_STATUS = ("empty", "queued", "chosen", "unreachable", "similar", "low_gain")


@dataclasses.dataclass(frozen=True)
class PlanContext:
    """What every planner call shares and that never changes within a batch.

    ``grid`` is the batch's grid shape (voxel counts and size) at the place of the scene
    the context was made from; the scenes of a batch may lie elsewhere (their
    ``map_frame``), so a planner reads the grid of the scene at hand with ``grid_of``."""

    static: StaticConfig
    grid: GridSpec
    arm: Arm

    def grid_of(self, scene: Scene) -> traversal.Grid:
        """The grid ``scene`` is mapped on: this shape at the scene's place (its
        ``map_frame``: data under jit), or ``grid`` itself for a scene as loaded."""
        if scene is None or scene.map_frame is None:  # None: a planner tested on its own
            return self.grid
        return traversal.place(self.grid, scene.map_frame)


class Observation(NamedTuple):
    """What the planner knows after a view."""

    pose: Pose  # the current camera pose (achieved)
    q: Float[Array, " 6"]  # the arm's joints there
    fruit: FruitEstimate  # smoothed estimate
    first_fruit: FruitEstimate  # the first estimate (GNBV clamps, SC-NBVP's Q)
    obstacles: ObstacleBuffer
    perception: Perception
    scene: Scene  # for the arm's keep-out boxes (never the fruit truth)


class PlanInfo(NamedTuple):
    """Fixed-capacity log of one planning iteration's candidates."""

    positions: Float[Array, "C 3"]
    gains: Float[Array, " C"]
    utilities: Float[Array, " C"]
    status: Int[Array, " C"]


class PlanResult(NamedTuple):
    """Where to move: the achieved pose of the chosen view (FK of its IK solution)."""

    pose: Pose
    q: Float[Array, " 6"]
    moved: Bool[Array, ""]  # False: the camera stays (IK failed or nothing chosen)
    # OK, NO_CANDIDATE (the trial ends), IK_FAILED or STAYED (the camera stays, it goes on)
    failure: Int[Array, ""]
    info: PlanInfo


class Planner(NamedTuple):
    """Pure functions: ``init(key, obs, params) -> state`` and
    ``plan(key, state, obs, voxel_map, params) -> (PlanResult, state)``."""

    init: Callable[[jax.Array, Observation, Params], Any]
    plan: Callable[[jax.Array, Any, Observation, VoxelMap, Params], tuple[PlanResult, Any]]
    candidate_capacity: int  # C of PlanInfo


class Table2Stages(NamedTuple):
    """A planner's Table II sub-processes (SPEC §8), each timed as its own program on the
    state after the initial view (``study.timing``). ``stages``: {stage: (fn, args_of)},
    ``args_of(start, obs, extra, params)`` giving ``fn``'s arguments from the start
    (``.voxel_map``, ``.planner_state``), the observation and ``extra``: ``extra_of(start,
    obs, params)``'s values (None: none) and the output of each stage named in ``feeds``,
    by name. ``same``: {stage: the stage whose compiled program it reuses}."""

    extra_of: Callable | None
    stages: Mapping[str, tuple[Callable, Callable]]
    feeds: tuple[str, ...] = ()
    same: Mapping[str, str] = MappingProxyType({})


@dataclasses.dataclass(frozen=True)
class Registration:
    """A planner as registered: everything the package knows about it, in one place.

    Its factory; its traced params group (``params.<name>``, knobs with ranges and units)
    and its defaults of shared knobs where they differ; its static group (capacities and
    flags, ``StaticConfig.group``), that group's values in each named preset and in each
    study variant; its Table II stages; how tables and figures show it; and the paper's
    reported numbers, where it has them (SPEC §9)."""

    name: str
    factory: Callable[[PlanContext], Planner]
    params: type | None  # its ``config.params_group`` class (None: no knobs of its own)
    shared_defaults: Mapping[str, float]  # its defaults of shared knobs, where they differ
    # Its Table II stages (None: its planning step is timed whole, as a plugin's)
    table2: Callable[[PlanContext], Table2Stages] | None = None
    title: str = ""  # how tables and figures name it (default: its name)
    colour: str | None = None  # its matplotlib colour in figures (None: the cycle's)
    # The ring it samples about its fruit estimate, for the top-down figure: (radius in m,
    # rear arc width in deg) from its knobs (None: it samples no ring).
    ring: Callable[[Params], tuple[float, float]] | None = None
    # Its test of the ring azimuths excluded by the obstacle pairs seen, drawn on that ring:
    # (theta (N,), centre, axis, obstacles) -> (N,) bool.
    obstacle_arcs: Callable | None = None
    # Table III by scene group (success, iterations, pos_err_m, axis_err_deg) and Table II
    # by stage, in seconds.
    paper_table3: Mapping[int, Mapping[str, float]] = MappingProxyType({})
    paper_table2: Mapping[str, float] = MappingProxyType({})
    static: type | None = None  # its ``config.static_group`` class (None: nothing static)
    static_presets: Mapping[str, Mapping[str, Any]] = MappingProxyType({})  # preset -> values
    # Study variants -> its static values there (``variants()``; "authors": its part of the
    # authors' code, which ``gsnbv bench --variant authors`` turns on with the shared flags).
    variants: Mapping[str, Mapping[str, Any]] = MappingProxyType({})

    @property
    def samples_ring(self) -> bool:
        return self.ring is not None


def _check_name(name: str) -> None:
    if not name.isidentifier():
        raise ValueError(
            f"planner name must be an identifier (it prefixes its knobs), got {name!r}"
        )
    if name in config.shared_knob_names() or name in shared_static_names():
        raise ValueError(f"planner name {name!r} is a shared knob's name")


def _check_params_group(name: str, params: type | None) -> None:
    if params is not None and not (
        dataclasses.is_dataclass(params)
        and all("range" in f.metadata for f in dataclasses.fields(params))
    ):
        raise TypeError(f"register({name!r}): params must be a config.params_group class")


def _check_shared_defaults(name: str, shared: Mapping[str, float]) -> None:
    unknown = sorted(set(shared) - set(config.shared_knob_names()))
    if unknown:
        raise ValueError(f"register({name!r}): {unknown[0]} is not a shared knob")


def _check_static_values(
    name: str, static: type | None, own_values: Mapping[str, Mapping[str, Any]]
) -> None:
    """The static group builds with its defaults and with each preset's and variant's
    values; without a group, no values may be given."""
    if static is not None:
        try:
            static()
            for values in own_values.values():
                static(**values)
        except (TypeError, ValueError) as err:
            raise ValueError(f"register({name!r}): static group: {err}") from None
    elif any(own_values.values()):
        raise ValueError(f"register({name!r}): static values given without a static group")


def registration(
    name: str,
    factory: Callable[[PlanContext], Planner],
    params: type | None = None,
    shared_defaults: Mapping[str, float] | None = None,
    *,
    static: type | None = None,
    static_presets: Mapping[str, Mapping[str, Any]] | None = None,
    variants: Mapping[str, Mapping[str, Any]] | None = None,
    table2: Callable[[PlanContext], Table2Stages] | None = None,
    title: str | None = None,
    colour: str | None = None,
    ring: Callable[[Params], tuple[float, float]] | None = None,
    obstacle_arcs: Callable | None = None,
    paper_table3: Mapping[int, Mapping[str, float]] | None = None,
    paper_table2: Mapping[str, float] | None = None,
) -> Registration:
    """A checked ``Registration`` (``register``'s and the built-in table's).

    ``params`` is the planner's own params group (``params.<name>`` in every preset);
    ``shared_defaults`` its defaults of shared knobs where they differ from
    ``config.Params``'s (GNBV: ``semantic_kappa = 1``). ``static`` its static group
    (``config.static_group``): ``static_presets`` gives its values in a named preset,
    ``variants`` in a study variant, by field name. ``table2`` builds its Table II stages
    (``Table2Stages``) for a context; without it only its planning step is timed.
    ``title`` and ``colour`` are how tables and figures show it; ``ring`` and
    ``obstacle_arcs`` what the top-down figure draws of a ring-sampling planner;
    ``paper_table3`` / ``paper_table2`` the paper's reported numbers, printed beside ours
    where a study has them.
    """
    _check_name(name)
    _check_params_group(name, params)
    shared = dict(shared_defaults or {})
    _check_shared_defaults(name, shared)
    for preset in static_presets or {}:
        if problem := presets.refusal(preset):
            raise ValueError(f"register({name!r}): static_presets: {problem}")
    _check_static_values(name, static, {**(static_presets or {}), **(variants or {})})
    return Registration(
        name,
        factory,
        params,
        MappingProxyType(shared),
        table2=table2,
        title=title or name,
        colour=colour,
        ring=ring,
        obstacle_arcs=obstacle_arcs,
        paper_table3=MappingProxyType(
            {g: MappingProxyType(dict(v)) for g, v in (paper_table3 or {}).items()}
        ),
        paper_table2=MappingProxyType(dict(paper_table2 or {})),
        static=static,
        static_presets=_frozen_values(static_presets),
        variants=_frozen_values(variants),
    )


def _frozen_values(table: Mapping[str, Mapping[str, Any]] | None) -> Mapping:
    return MappingProxyType({k: MappingProxyType(dict(v)) for k, v in (table or {}).items()})


def shared_static_names() -> tuple[str, ...]:
    return tuple(f.name for f in dataclasses.fields(StaticConfig) if f.name != "groups")


def empty_info(capacity: int) -> PlanInfo:
    return PlanInfo(
        positions=jnp.zeros((capacity, 3), jnp.float32),
        gains=jnp.zeros(capacity, jnp.float32),
        utilities=jnp.zeros(capacity, jnp.float32),
        status=jnp.full(capacity, CAND_EMPTY, jnp.int32),
    )


def stay(obs: Observation, failure: int | Array, info: PlanInfo) -> PlanResult:
    """A result that keeps the camera where it is."""
    return PlanResult(
        pose=obs.pose,
        q=obs.q,
        moved=jnp.asarray(False),
        failure=jnp.asarray(failure, jnp.int32),
        info=info,
    )


def motion_factor(
    positions: Float[Array, "N 3"], current: Float[Array, " 3"], lam: Float[Array, ""]
) -> Float[Array, " N"]:
    """exp(-lambda d), d the distance from the current camera (SPEC §5, §6)."""
    return jnp.exp(-lam * jnp.linalg.norm(positions - current[None], axis=-1))


def arm_azimuth(
    center: Float[Array, " 3"], axis: Float[Array, " 3"], arm_base: Float[Array, " 3"]
) -> Float[Array, ""]:
    """Ring azimuth of the direction from the arm base to the fruit (the rear arc's centre)."""
    return geometry.ring_azimuth(center, axis, (2 * center - arm_base)[None])[0]


def wrap_angle(angle: Float[Array, "..."]) -> Float[Array, "..."]:
    """Angles (rad) wrapped to [-pi, pi)."""
    return jnp.mod(angle + jnp.pi, 2 * jnp.pi) - jnp.pi


def in_rear_arc(
    theta: Float[Array, " N"], rear_center: Float[Array, ""], width_deg: Float[Array, ""]
) -> Bool[Array, " N"]:
    """Ring azimuths (rad) inside the rear arc: ``width_deg`` wide, centred on
    ``rear_center`` (``arm_azimuth``), the side GS-NBV never samples (SPEC §5)."""
    return jnp.abs(wrap_angle(theta - rear_center)) < jnp.deg2rad(width_deg) / 2
