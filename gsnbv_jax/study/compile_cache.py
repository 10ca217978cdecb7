"""The persistent XLA compilation cache: on by default, in the user's cache folder.

A second run of the same study loads its compiled programs from disk instead of
compiling them (minutes on a laptop CPU). ``JAX_COMPILATION_CACHE_DIR``, where set,
wins (the tests share one); otherwise ``$XDG_CACHE_HOME/gsnbv_jax`` (``~/.cache``).
``stats()`` counts the cache's hits and misses so a manifest can say whether its
compile time was a cache load.

Beside it, ``gsnbv_jax.executables`` keeps each study's programs ready to run under a
key computed without tracing, so a warm run skips the trace and lowering too (most of a
warm compile's time); it is on exactly when this cache is.
"""

from __future__ import annotations

import os
import pathlib

import jax

from gsnbv_jax import executables

_EVENTS = {
    "/jax/compilation_cache/cache_hits": "hits",
    "/jax/compilation_cache/cache_misses": "misses",
}
_counts = {"hits": 0, "misses": 0}
_state: dict = {"enabled": False, "dir": None}


def _count(event: str, **_kwargs) -> None:
    if event in _EVENTS:
        _counts[_EVENTS[event]] += 1


jax.monitoring.register_event_listener(_count)


def default_dir() -> pathlib.Path:
    base = os.environ.get("XDG_CACHE_HOME") or pathlib.Path.home() / ".cache"
    return pathlib.Path(base) / "gsnbv_jax"


def cache_dir() -> pathlib.Path:
    """Where the cache lives: ``JAX_COMPILATION_CACHE_DIR`` where set, else the default."""
    return pathlib.Path(os.environ.get("JAX_COMPILATION_CACHE_DIR") or default_dir())


def enable(enabled: bool = True) -> None:
    """Turn the cache on (``JAX_COMPILATION_CACHE_DIR`` or the default folder) or off."""
    if not enabled:
        jax.config.update("jax_enable_compilation_cache", False)
        _state.update(enabled=False, dir=None)
        return
    where = str(cache_dir())
    pathlib.Path(where).mkdir(parents=True, exist_ok=True)
    jax.config.update("jax_compilation_cache_dir", where)
    jax.config.update("jax_enable_compilation_cache", True)
    _state.update(enabled=True, dir=where)


def stats() -> dict:
    """What the cache did so far in this process (for manifests): XLA's hits and misses,
    and the programs loaded ready-compiled or stored by ``executables``."""
    kept = executables.stats()
    return {
        **_state,
        **_counts,
        "programs_loaded": kept["loaded"],
        "programs_stored": kept["stored"],
    }


def state_of(stats: dict) -> str:
    """A ``stats()`` record in a word, for manifests: ``cold`` (no compile was a disk
    load), ``warm`` (every compile worth keeping was one), ``partly warm`` (some of
    each), ``off``, or ``unused`` (nothing compiled long enough to be kept).

    JAX counts a miss only where it writes the program (its compile took at least
    ``jax_persistent_cache_min_compile_time_secs``, 1 s), so a warm run's small
    programs, compiled again in milliseconds, do not count against it."""
    if not stats.get("enabled", True):
        return "off"
    hits = stats.get("hits", 0) + stats.get("programs_loaded", 0)
    misses = stats.get("misses", 0)
    if hits and misses:
        return "partly warm"
    return "warm" if hits else "cold" if misses else "unused"


def state() -> str:
    """This process's cache so far in a word (``state_of``)."""
    return state_of(stats())
