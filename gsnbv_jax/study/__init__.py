"""Experiments: specs, the one driver and its folders, records, metrics, tables, timing.

The scenes a study runs on are curated below it (``gsnbv_jax.curation``: suites,
families, scene statistics, the ring oracle); a study reads them, never the reverse.
"""

from gsnbv_jax.study import (
    compile_cache,
    driver,
    folder,
    metrics,
    records,
    single,
    spec,
    tables,
    timing,
)

__all__ = [
    "compile_cache",
    "driver",
    "folder",
    "metrics",
    "records",
    "single",
    "spec",
    "tables",
    "timing",
]
