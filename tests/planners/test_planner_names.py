"""No module outside ``gsnbv_jax/planners/`` names a planner (issue 24): what a planner
is (its knobs, capacities, flags, stages, title, colour, ring, the paper's numbers) lives
in its registration, and everything else asks the registry.

The scan reads each module's syntax tree: identifiers, attribute and keyword names,
imports, and every string literal but docstrings (comments are not in the tree).
A planner's name is any registered built-in's, in any case, as a word or a prefix
(``gnbv_gain``, ``params.gsnbv``, ``"scnbvp"``), and its title (``"GS-NBV"``).
"""

from __future__ import annotations

import ast
import pathlib
import re

import pytest

from gsnbv_jax import cli
from gsnbv_jax.planners import catalog

PACKAGE = pathlib.Path(__file__).resolve().parents[2] / "gsnbv_jax"
NAMES = tuple(found.name for found in catalog.BUILTIN)
TITLES = tuple(found.title for found in catalog.BUILTIN)
# Allowed: the command is called gsnbv (pyproject's [project.scripts]) and the package
# gsnbv_jax, neither the planner; a field's old flat name (``was="gnbv_..."``, for files
# written before it moved) is history, not a use; GSNBV_* are the package's variables.
ALLOWED = {("cli.py", "PROGRAM")}
WORD = "|".join(NAMES)
# Identifiers: a planner's name or any name it begins (gnbv_gain, GnbvFields), the package's
# aside. Strings: a planner's name alone, dotted or prefixing (gsnbv.ring_radius,
# gsnbv_discard_low_gain), in a list (gsnbv,scnbvp) or after a dash (authors-gsnbv); a name
# that is not also the command's anywhere as a word; a title anywhere.
IDENTIFIER = re.compile(rf"(?i)^({WORD})(?!_jax)")
OTHERS = "|".join(n for n in NAMES if n != cli.PROGRAM)
TEXT = re.compile(
    rf"^({WORD})$|\b({WORD})(\.|_(?!jax)|,)|-({WORD})\b|\b({OTHERS})\b|"
    + "|".join(map(re.escape, TITLES))
)


def _docstrings(tree: ast.AST) -> set[int]:
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Module | ast.FunctionDef | ast.AsyncFunctionDef | ast.ClassDef):
            body = node.body
            if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant):
                out.add(id(body[0].value))
    return out


def _names(node: ast.AST) -> list[str]:
    if isinstance(node, ast.Name):
        return [node.id]
    if isinstance(node, ast.Attribute):
        return [node.attr]
    if isinstance(node, ast.arg):
        return [node.arg]
    if isinstance(node, ast.keyword) and node.arg:
        return [node.arg]
    if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef | ast.ClassDef):
        return [node.name]
    if isinstance(node, ast.alias):
        return [*node.name.split("."), *([node.asname] if node.asname else [])]
    if isinstance(node, ast.ImportFrom) and node.module:
        return node.module.split(".")
    return []


def _assigned_to(tree: ast.AST) -> dict[int, str]:
    """id of each string constant assigned to a plain name or given as a keyword -> that
    name."""
    out = {}
    for node in ast.walk(tree):
        if isinstance(node, ast.keyword) and isinstance(node.value, ast.Constant):
            out[id(node.value)] = f"{node.arg}="
        if isinstance(node, ast.Assign) and isinstance(node.value, ast.Constant):
            for target in node.targets:
                if isinstance(target, ast.Name):
                    out[id(node.value)] = target.id
    return out


def planner_names_in(source: str, module: str) -> list[str]:
    """Each place ``source`` names a built-in planner: "line: what"."""
    tree = ast.parse(source)
    docs, assigned = _docstrings(tree), _assigned_to(tree)
    hits = []
    for node in ast.walk(tree):
        hits += [f"{node.lineno}: name {n}" for n in _names(node) if IDENTIFIER.search(n)]
        if isinstance(node, ast.Constant) and isinstance(node.value, str):
            name = assigned.get(id(node))
            if id(node) in docs or name == "was=" or (module, name) in ALLOWED:
                continue
            if TEXT.search(node.value):
                hits.append(f"{node.lineno}: text {node.value[:60]!r}")
    return hits


def test_no_module_outside_planners_names_a_planner():
    found = []
    for path in sorted(PACKAGE.rglob("*.py")):
        rel = path.relative_to(PACKAGE)
        if rel.parts[0] == "planners":
            continue
        found += [f"{rel}:{hit}" for hit in planner_names_in(path.read_text(), str(rel))]
    assert not found, "planner names outside planners/:\n" + "\n".join(found)


@pytest.mark.parametrize(
    "line",
    [
        "x = params.gsnbv.ring_radius",
        "from gsnbv_jax.planners import gnbv",
        "from gsnbv_jax.planners.gsnbv import excluded_by_obstacles",
        'planners = "gsnbv,scnbvp,gnbv"',
        'title = "SC-NBVP"',
        "def gnbv_gain(x): return x",
        "top_down(ax, gsnbv_ring=True)",
        'static = {"gsnbv_discard_low_gain": True}',
        'f"{a} GS-NBV {b}"',
    ],
)
def test_the_scan_finds_each_kind_of_use(line):
    assert planner_names_in(line, "x.py"), line


@pytest.mark.parametrize(
    "line",
    [
        "import gsnbv_jax",
        "from gsnbv_jax.planners import base",
        'PROGRAM = "gsnbv"',  # allowed in cli.py only
        '"""GS-NBV in a docstring."""',
        'path = "gsnbv_jax/data"',
        'help = "`gsnbv report DIR` draws them"',  # the command
        'field = setting(False, was="gnbv_undiscovered_pickable")',
        'os.environ.get("GSNBV_GIT_COMMIT")',
    ],
)
def test_the_scan_leaves_the_package_and_the_command_alone(line):
    module = "cli.py" if line.startswith("PROGRAM") else "x.py"
    assert not planner_names_in(line, module), line
