"""Compiled programs kept on disk under a key computed without tracing them.

XLA's persistent cache (``study.compile_cache``) skips the compile of a program it has
seen, but finding it there takes the program's HLO, so every run still traces and lowers
every program first: about 35 s of the 60-trial study's three planners on a CPU, 45 s on
a GPU with its Pallas kernels, where a warm compile takes a few. Here a program is kept
ready to run (``jax.experimental.serialize_executable``) under a key of what it is made
from: the package's own files (every ``.py`` and the arm model: any edit is another key),
the JAX, jaxlib and MuJoCo versions, the devices, and what the caller says fixes the
program (its static configuration, shapes, slot counts). Loading one skips its trace and
its compile; it runs the same machine code, so its results are the same bits.

Only a program XLA compiled in this process is stored (``compile_fresh``): one that XLA
loaded from its own persistent cache serialises without its machine code on a CPU
("Function ... not found" when it runs). So the store fills on a run whose compiles
were cold, and the runs after it load from it.

The store lives beside XLA's cache (``<jax_compilation_cache_dir>/executables/``) and is
on where that cache is, in one process, on a CPU and on a GPU. The GPU check: on one
H200 at 2667a02 the paper study loaded from the store (results/paper-gpu-warm, 6.5 s) gave
the same trials.csv and views.csv bytes as the cold run that stored its programs
(results/paper-gpu, 103 s; benchmarks/gpu_all.sh logs the comparison).
``GSNBV_EXECUTABLE_CACHE=0`` turns it off everywhere (the tests do: a test that patches a
function must trace it). A caller whose program reads code from outside the package (a
plugin planner, sensor or detector) does not use it, since the key covers the package's
files only.
"""

from __future__ import annotations

import hashlib
import importlib.metadata
import json
import os
import pathlib
import pickle
import sys
import threading
from collections.abc import Iterable
from typing import Any

import jax
from jax.experimental import serialize_executable

ENV = "GSNBV_EXECUTABLE_CACHE"  # "0": off; unset or "1": on
SUBDIR = "executables"
PACKAGE = pathlib.Path(__file__).resolve().parent
_counts = {"loaded": 0, "stored": 0}
_digest: dict[str, str] = {}
_XLA_CACHE_HIT = "/jax/compilation_cache/cache_hits"
_thread = threading.local()  # XLA cache hits seen by this thread's compiles


def _count_hit(event: str, **_kwargs) -> None:
    if event == _XLA_CACHE_HIT:  # recorded in the thread that compiles
        _thread.hits = getattr(_thread, "hits", 0) + 1


jax.monitoring.register_event_listener(_count_hit)


def compile_fresh(lowered) -> tuple[Any, bool]:
    """``lowered.compile()``, and whether XLA compiled it here rather than loading it from
    its persistent cache (only such a program can be stored: see the module note)."""
    before = getattr(_thread, "hits", 0)
    compiled = lowered.compile()
    return compiled, getattr(_thread, "hits", 0) == before


def package_digest() -> str:
    """sha256 of the package's source files and the arm model, read once a process."""
    if "value" not in _digest:
        h = hashlib.sha256()
        files = sorted([*PACKAGE.rglob("*.py"), *(PACKAGE / "scenes").glob("jaco2*.xml")])
        for path in files:
            h.update(str(path.relative_to(PACKAGE)).encode() + b"\0" + path.read_bytes())
        _digest["value"] = h.hexdigest()
    return _digest["value"]


def in_package(functions: Iterable) -> bool:
    """Whether every one of ``functions`` is defined in a module of this package (a key
    covers those files only)."""
    for fn in functions:
        module = sys.modules.get(getattr(fn, "__module__", None) or "")
        where = getattr(module, "__file__", None)
        if where is None or not pathlib.Path(where).resolve().is_relative_to(PACKAGE):
            return False
    return True


def directory() -> pathlib.Path | None:
    """Where programs are kept, or None where the store is off (see the module note)."""
    setting = os.environ.get(ENV, "")
    if setting == "0" or jax.process_count() > 1:
        return None
    if not jax.config.jax_enable_compilation_cache or not jax.config.jax_compilation_cache_dir:
        return None
    return pathlib.Path(jax.config.jax_compilation_cache_dir) / SUBDIR


def key(what: dict, devices: list) -> str:
    """The key of a program made from ``what`` (JSON-able, or by repr) in this package,
    these versions and on the devices ``devices`` describes (``backend.devices``: this
    module sits below ``backend`` and reads no platform itself)."""
    record = {
        "package": package_digest(),
        "versions": {
            name: importlib.metadata.version(name) for name in ("jax", "jaxlib", "mujoco")
        },
        "x64": bool(jax.config.jax_enable_x64),
        "xla_flags": os.environ.get("XLA_FLAGS", ""),
        "devices": devices,
        "what": what,
    }
    text = json.dumps(record, sort_keys=True, default=repr)
    return hashlib.sha256(text.encode()).hexdigest()


def load(name: str) -> dict | None:
    """The programs stored under key ``name`` ({part: jax.stages.Compiled}), or None
    (none stored, the store is off, or the file cannot be loaded here: it is then
    compiled again and stored anew)."""
    where = directory()
    path = where / f"{name}.pkl" if where else None
    if path is None or not path.is_file():
        return None
    try:
        parts = pickle.loads(path.read_bytes())
        loaded = {
            part: serialize_executable.deserialize_and_load(*blob) for part, blob in parts.items()
        }
    except Exception:  # a damaged or foreign file is only a miss
        return None
    _counts["loaded"] += len(loaded)
    return loaded


def store(name: str, programs: dict) -> None:
    """Keep ``programs`` ({part: jax.stages.Compiled}) under key ``name``; written to a
    temporary file and renamed, so a reader never sees half of one. A program that
    cannot be serialised is simply not kept."""
    where = directory()
    if where is None:
        return
    try:
        blob = pickle.dumps(
            {part: serialize_executable.serialize(c) for part, c in programs.items()}
        )
    except Exception:  # not every backend serialises every program
        return
    where.mkdir(parents=True, exist_ok=True)
    tmp = where / f".{name}.{os.getpid()}.tmp"
    tmp.write_bytes(blob)
    tmp.replace(where / f"{name}.pkl")
    _counts["stored"] += len(programs)


def stats() -> dict:
    """Programs loaded ready-compiled and programs stored, in this process so far."""
    return dict(_counts)
