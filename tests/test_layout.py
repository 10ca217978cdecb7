"""The package's shape: a quiet import, imports at the top only, the shipped data inside."""

from __future__ import annotations

import ast
import json
import os
import pathlib
import subprocess
import sys
import tomllib
from importlib.metadata import version

PACKAGE = pathlib.Path(__file__).resolve().parent.parent / "gsnbv_jax"
# Imported inside functions on purpose: optional and heavy (a bare GPU machine lacks
# matplotlib; MuJoCo's interactive viewer needs a display).
LAZY_ALLOWED = ("matplotlib", "mujoco.viewer")


def test_import_is_quiet_and_changes_no_environment():
    script = (
        "import json, os, sys\n"
        "before = dict(os.environ)\n"
        "import gsnbv_jax as gj\n"
        "gj.preset, gj.load_scene, gj.run_trials\n"
        "print(json.dumps({'env': dict(os.environ) == before,"
        " 'mujoco_gl': os.environ.get('MUJOCO_GL')}))\n"
    )
    env = {k: v for k, v in os.environ.items() if k != "MUJOCO_GL"}
    out = subprocess.run(
        [sys.executable, "-c", script], capture_output=True, text=True, env=env, timeout=120
    )
    assert out.returncode == 0, out.stderr[-2000:]
    lines = out.stdout.strip().splitlines()
    assert len(lines) == 1, f"the import printed: {lines[:-1]}"
    got = json.loads(lines[0])
    assert got == {"env": True, "mujoco_gl": None}


def test_no_function_level_imports():
    """Imports sit at the top, where import-linter's layer contract sees every edge."""
    found = []
    for path in sorted(PACKAGE.rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text())):
            if not isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
                continue
            for sub in ast.walk(node):
                names = []
                if isinstance(sub, ast.ImportFrom) and sub.level == 0:
                    names = [sub.module or ""]
                elif isinstance(sub, ast.Import):
                    names = [a.name for a in sub.names]
                for name in names:
                    if not name.startswith(LAZY_ALLOWED):
                        found.append(f"{path.relative_to(PACKAGE.parent)}:{sub.lineno} {name}")
    assert not found, "function-level imports:\n" + "\n".join(found)


# A function fits on a screen (issue 24): its lines from ``def`` to its last, nested
# functions counted in the function that holds them.
MAX_FUNCTION_LINES = 60
# "path:qualified name" of a function allowed to be longer (a generated table, say): none.
LONG_FUNCTIONS_ALLOWED: frozenset[str] = frozenset()


def _outermost_functions(node: ast.AST, prefix: str = ""):
    """(qualified name, node) of every function not inside another, methods included."""
    for child in ast.iter_child_nodes(node):
        if isinstance(child, ast.FunctionDef | ast.AsyncFunctionDef):
            yield prefix + child.name, child
        elif isinstance(child, ast.ClassDef):
            yield from _outermost_functions(child, f"{prefix}{child.name}.")
        else:
            yield from _outermost_functions(child, prefix)


def test_functions_fit_on_a_screen():
    found, lengths = [], {}
    for path in sorted(PACKAGE.rglob("*.py")):
        for name, node in _outermost_functions(ast.parse(path.read_text())):
            where = f"{path.relative_to(PACKAGE.parent)}:{name}"
            lengths[where] = node.end_lineno - node.lineno + 1
            if lengths[where] > MAX_FUNCTION_LINES and where not in LONG_FUNCTIONS_ALLOWED:
                found.append(f"{where}: {lengths[where]} lines")
    assert not found, f"functions over {MAX_FUNCTION_LINES} lines (split them):\n" + "\n".join(
        found
    )
    stale = [w for w in LONG_FUNCTIONS_ALLOWED if lengths.get(w, 0) <= MAX_FUNCTION_LINES]
    assert not stale, f"allowed long functions that are gone or short now: {stale}"


def test_the_shipped_scenes_are_package_data():
    from gsnbv_jax.sim import scene
    from gsnbv_jax.sim.arm import ARM_XML

    assert scene.SCENES_DIR.parent == PACKAGE
    assert ARM_XML.is_file() and scene.paper_scene_path(1).is_file()


def test_version_answers_without_loading_jax_or_mujoco():
    # The gsnbv command's --version took 5 s: the CLI module imports JAX and MuJoCo.
    out = subprocess.run(
        [sys.executable, "-X", "importtime", "-m", "gsnbv_jax", "--version"],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert out.returncode == 0 and out.stdout == f"gsnbv_jax {version('gsnbv_jax')}\n"
    imported = {line.rsplit("|", 1)[-1].strip() for line in out.stderr.splitlines()}
    assert not imported & {"jax", "mujoco", "numpy", "typer", "gsnbv_jax.cli"}
    scripts = tomllib.loads((PACKAGE.parent / "pyproject.toml").read_text())["project"]["scripts"]
    assert scripts["gsnbv"] == "gsnbv_jax.__main__:main"  # the command goes the same way
