"""Next-best-view planners behind one interface (``base.Planner``), found by name."""

from gsnbv_jax.planners import gnbv, gsnbv, scnbvp  # noqa: F401  (register themselves)
from gsnbv_jax.planners.base import PLANNERS, PlanContext, Planner, make_planner

__all__ = ["PLANNERS", "PlanContext", "Planner", "make_planner"]
