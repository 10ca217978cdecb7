"""The registry of planners: the built-ins' explicit table, plugins, and every look-up.

A planner is one ``base.Registration`` (its factory, params and static groups, presets,
variants, Table II stages, title, colour, ring and the paper's numbers). The built-ins
are ``BUILTIN``, in the paper's order; a third-party package registers through the
entry-point group ``gsnbv_jax.planners`` (or calls ``register``). ``preset`` builds a
config for any registered planner; nothing outside ``planners/`` names one.
"""

from __future__ import annotations

import dataclasses
import importlib.metadata
import types
import warnings
from collections.abc import Callable, Mapping
from types import MappingProxyType
from typing import Any

from gsnbv_jax import config, presets
from gsnbv_jax.config import Config, Params, StaticConfig
from gsnbv_jax.perception import components
from gsnbv_jax.planners import gnbv, gsnbv, scnbvp
from gsnbv_jax.planners.base import (
    PlanContext,
    Planner,
    Registration,
    registration,
    shared_static_names,
)

ENTRY_POINT_GROUP = "gsnbv_jax.planners"  # third-party planners register through it
BUILTIN: tuple[Registration, ...] = (
    gsnbv.REGISTRATION,
    scnbvp.REGISTRATION,
    gnbv.REGISTRATION,
)


# The one list of planner names: the built-ins' explicit table first, then plugins
# (``register`` calls and the entry points, loaded on the first look-up).
_REGISTRY: dict[str, Registration] = {found.name: found for found in BUILTIN}
_plugins_loaded = False


def register(name: str, params: type | None = None, shared_defaults=None, **options: Any):
    """Decorator: register a plugin's planner factory under ``name``
    (``base.registration``'s arguments). The built-ins are ``BUILTIN``."""

    checked = registration(name, None, params, shared_defaults, **options)  # refused here

    def wrap(factory: Callable[[PlanContext], Planner]):
        _REGISTRY[name] = dataclasses.replace(checked, factory=factory)
        return factory

    return wrap


def _load_plugins() -> None:
    """Import every ``gsnbv_jax.planners`` entry point, once; each registers itself.

    An entry point names a module (importing it calls ``register``) or a callable
    (called with no arguments). One that fails is reported and skipped.
    """
    global _plugins_loaded
    if _plugins_loaded:
        return
    _plugins_loaded = True
    for ep in importlib.metadata.entry_points(group=ENTRY_POINT_GROUP):
        try:
            obj = ep.load()
            if callable(obj) and not isinstance(obj, types.ModuleType):
                obj()
        except Exception as err:  # noqa: BLE001  (a broken plugin must not stop the rest)
            warnings.warn(
                f"planner plugin {ep.name} ({ep.value}) failed to load: {err!r}", stacklevel=2
            )


def registry() -> Mapping[str, Registration]:
    """Every registered planner by name, plugins included."""
    _load_plugins()
    return MappingProxyType(_REGISTRY)


def planner_names() -> tuple[str, ...]:
    return tuple(sorted(registry()))


def title_of(name: str) -> str:
    """A planner's title in tables and figures; an unregistered name (a results folder
    from a plugin not installed here) is shown as it is."""
    found = registry().get(name)
    return found.title if found else name


def samples_ring(name: str) -> bool:
    """Whether a planner samples a picking ring about the fruit estimate (figures)."""
    found = registry().get(name)
    return bool(found and found.samples_ring)


def ring_of(name: str, params: Params) -> tuple[float, float] | None:
    """(radius m, rear arc deg) of the ring a planner samples, from its knobs in
    ``params`` (None: it samples none, or it is not registered here)."""
    found = registry().get(name)
    return found.ring(params) if found and found.ring else None


def obstacle_arcs_of(name: str) -> Callable | None:
    """A ring-sampling planner's test of the azimuths its obstacle pairs exclude."""
    found = registry().get(name)
    return found.obstacle_arcs if found else None


def default_planners() -> tuple[str, ...]:
    """The built-in planners in the paper's order (a study's default)."""
    return tuple(found.name for found in BUILTIN)


def colour_of(name: str, default: str | None = None) -> str | None:
    found = registry().get(name)
    return found.colour if found and found.colour else default


def paper_table3_of(name: str, group: int | None) -> Mapping[str, float]:
    """The paper's Table III row of a planner on a paper scene group ({} if none)."""
    found = registry().get(name)
    return found.paper_table3.get(group, {}) if found else {}


def paper_table2_of(name: str) -> Mapping[str, float]:
    """The paper's Table II stage times of a planner, seconds ({} if none)."""
    found = registry().get(name)
    return found.paper_table2 if found else {}


def check_planner(name: str, field: str = "planner") -> None:
    """Reject an unregistered planner name, naming ``field`` and the registered names."""
    if name not in registry():
        raise ValueError(f"{field} must be one of {', '.join(planner_names())}, got {name!r}")


def default_params(planner: str | None = None) -> Params:
    """Every registered planner's params group at its defaults; with ``planner``, that
    planner's defaults of shared knobs applied."""
    groups = {n: r.params() for n, r in registry().items() if r.params is not None}
    params = Params(groups=groups)
    if planner is not None:
        check_planner(planner)
        params = params.replace(**_REGISTRY[planner].shared_defaults)
    return params


def preset(name: str, planner: str = "gsnbv", **static_changes: Any) -> Config:
    """Named presets: ``paper`` (640 px, 3 mm voxels) and ``quick`` (320 px, 6 mm),
    for ``planner``: the shared static fields, every registered planner's static group at
    its values in the preset, then ``static_changes`` (``replace_static``'s names: a
    planner's field dotted, ``**{"gnbv.ray_stride": 4}``), and every planner's params group."""
    check_planner(planner)
    static = presets.static(name, planner=planner)
    for found in registry().values():
        values = found.static_presets.get(name)
        if values:
            static = static.with_group(found.name, found.static(**values))
    static = replace_static(static, static_changes)
    return Config(static=static, params=default_params(planner))


def static_field_names() -> tuple[str, ...]:
    """Every static field a study may set: the shared ones, then each registered planner's
    as ``planner.field``."""
    own = [
        f"{found.name}.{field.name}"
        for found in registry().values()
        if found.static is not None
        for field in dataclasses.fields(found.static)
    ]
    return (*shared_static_names(), *own)


def static_field(name: str) -> dataclasses.Field:
    """A static field's declaration by its (dotted) name (KeyError: none such)."""
    group, dot, field = name.rpartition(".")
    if dot:
        found = registry().get(group)
        cls = found.static if found else None
    else:
        cls = StaticConfig if name in shared_static_names() else None
    for candidate in dataclasses.fields(cls) if cls is not None else ():
        if candidate.name == field:
            return candidate
    raise KeyError(name)


def static_renamed() -> dict[str, str]:
    """Flat StaticConfig names that moved (a field's ``was=``), to their names now."""
    out = {}
    for name in static_field_names():
        was = static_field(name).metadata.get("was")
        if was is not None:
            out[was] = name
    return out


def get_static(static: StaticConfig, name: str) -> Any:
    """A static field's value by its (dotted) name."""
    group, dot, field = name.rpartition(".")
    if not dot:
        return getattr(static, name)
    check_planner(group, name)
    return getattr(static.group(group, _REGISTRY[group].static), field)


def replace_static(static: StaticConfig, changes: Mapping[str, Any]) -> StaticConfig:
    """``static`` with new values by name: shared fields plain, a planner's own as
    ``planner.field``; each checked against its declared range (a sensor or detector
    against the registered ones, ``components.check``), named in the error."""
    renamed = static_renamed()
    for key in changes:
        if key in renamed:
            raise ValueError(f"{key}: renamed; use {renamed[key]}")
        try:
            static_field(key)
        except KeyError:
            raise ValueError(
                f"{key}: no such static field (static fields: {', '.join(static_field_names())})"
            ) from None
    by_group: dict[str, dict[str, Any]] = {"": {}}  # "": the shared fields
    for key, value in changes.items():
        group, _, field = key.rpartition(".")
        by_group.setdefault(group, {})[field] = value
    out = dataclasses.replace(static, **by_group.pop(""))
    for group, values in by_group.items():
        current = out.group(group, _REGISTRY[group].static)
        try:
            out = out.with_group(group, dataclasses.replace(current, **values))
        except ValueError as err:
            raise ValueError(f"{group}.{err}") from None
    components.check(out)
    return out


def variants() -> dict[str, dict[str, Any]]:
    """Study variants by name -> static values (``replace_static``'s names): ``paper``
    (the paper's text), ``authors`` (every flag of the authors' code: the shared ones,
    ``config.AUTHORS_CODE``, and each planner's ``variants["authors"]``), and any other
    variant a planner names (``authors-gsnbv``: GS-NBV's queue flags alone)."""
    out: dict[str, dict[str, Any]] = {"paper": {}, "authors": dict(config.AUTHORS_CODE)}
    for found in registry().values():
        for variant, values in found.variants.items():
            dotted = {f"{found.name}.{k}": v for k, v in values.items()}
            out.setdefault(variant, {}).update(dotted)
    return out


def make_planner(ctx: PlanContext) -> Planner:
    """The planner named by ``ctx.static.planner``, built for this context."""
    check_planner(ctx.static.planner)
    return _REGISTRY[ctx.static.planner].factory(ctx)
