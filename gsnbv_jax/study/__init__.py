"""Experiments: specs, the one driver and its folders, records, metrics, tables, timing."""

from gsnbv_jax.study import (
    canopy_stats,
    compile_cache,
    families,
    folder,
    metrics,
    oracle,
    records,
    run,
    scene_stats,
    single,
    spec,
    suite,
    tables,
    timing,
)

__all__ = [
    "canopy_stats",
    "compile_cache",
    "families",
    "folder",
    "metrics",
    "oracle",
    "records",
    "run",
    "scene_stats",
    "single",
    "spec",
    "suite",
    "tables",
    "timing",
]
