"""Scene curation: which scenes a study runs on, chosen by scene statistics only.

``suite`` (frozen scene suites: the rules, the build, a built suite's scenes for a
study), ``families`` (seeded trees kept where the oracle finds a view), ``oracle`` (the
brute-force ring oracle; its ring, ``OracleRing``, is a scene-level policy),
``canopy_stats`` and ``scene_stats`` (initial-view and oracle statistics, ``gsnbv
scene``'s record), ``parse`` (the one parser of its files: suite files, a built suite's
manifest and progress, a family's family.json). It sits below ``study`` and imports no
planner, trial, runner or study module (import-linter contracts in pyproject.toml):
scenes are never chosen by how a planner did.
"""

from gsnbv_jax.curation import canopy_stats, families, oracle, parse, scene_stats, suite

__all__ = ["canopy_stats", "families", "oracle", "parse", "scene_stats", "suite"]
