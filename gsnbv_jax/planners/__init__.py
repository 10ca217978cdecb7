"""Next-best-view planners behind one interface (``base.Planner``), found by name in the
registry (``catalog.registry``: the built-ins' table ``catalog.BUILTIN``, then plugins)."""

from gsnbv_jax.planners.base import PlanContext, Planner
from gsnbv_jax.planners.catalog import (
    check_planner,
    default_params,
    make_planner,
    planner_names,
    preset,
    register,
    registry,
)

__all__ = [
    "PlanContext",
    "Planner",
    "check_planner",
    "default_params",
    "make_planner",
    "planner_names",
    "preset",
    "register",
    "registry",
]
