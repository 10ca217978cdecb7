"""Output folders are safe everywhere (issue 25, item 1): every command that writes a
folder claims it through folder.claim_folder, so a non-empty folder holding another
kind of result, or another run's, is refused (saying what is there) unless --force.
Each command runs here against each other command's folder; every refusal comes
before any compile, and nothing in the folder changes."""

from __future__ import annotations

import json
import os
import pathlib
import shutil
import subprocess

import pytest

from gsnbv_jax import cli
from gsnbv_jax.files import output
from gsnbv_jax.sim import scene
from gsnbv_jax.study import folder

ROOT = pathlib.Path(__file__).resolve().parents[2]
SUITES = ROOT / "suites"

# A folder as each command leaves it: its marker files and, where it records one, its
# state.json (name my-<kind>, preset quick). A suite's folder records none.
FILES = {
    "study": ["manifest.json", "study.json", "trials.csv"],
    "sweep": ["manifest.json", "sweep.toml", "trials.csv"],
    "run": ["trial.json", "run.json", "views.csv"],
    "scene": ["scene.json", "stats.json", "scene.npz"],
    "family": ["family.json", "t0.xml"],
    "compare": ["index.html"],
    "suite": ["manifest.json", "progress.jsonl", "sessions.jsonl", "hard-v1-000.xml"],
}
SAID = {  # what the refusal says the folder holds
    "study": "holds a study (my-study, preset quick)",
    "sweep": "holds a sweep (my-sweep, preset quick)",
    "run": "holds a `gsnbv run` trial (my-run, preset quick)",
    "scene": "holds a `gsnbv scene` record (my-scene, preset quick)",
    "family": "holds a scene family (my-family, preset quick)",
    "compare": "holds a `gsnbv report --compare` page (my-compare)",
    "suite": "not empty: holds a scene suite (progress.jsonl)",
}
SWEEP = "[scenes]\ngroups = [1]\n[static]\nmax_iterations = 1\n[params]\ngsnbv.ring_radius = 0.2\n"
SWEEP += "gsnbv.gain_min = { values = [0.0, 1.0] }\n"


def _result_folder(path: pathlib.Path, kind: str) -> pathlib.Path:
    path.mkdir(parents=True)
    for name in FILES[kind]:
        (path / name).write_text(f"{kind} {name}\n")
    if kind != "suite":
        preset = None if kind == "compare" else "quick"
        state = {"kind": kind, "name": f"my-{kind}", "hash": "0" * 64, "preset": preset}
        (path / folder.STATE_FILE).write_text(json.dumps(state))
    return path


def _argv(command: str, out: pathlib.Path, tmp: pathlib.Path) -> list[str]:
    """The command line of ``command`` writing into ``out``."""
    if command == "replay":
        return ["replay", str(out), "--no-viewer"]
    if command == "report --compare":
        a, b = tmp / "a", tmp / "b"
        a.mkdir(exist_ok=True)
        b.mkdir(exist_ok=True)
        return ["report", str(a), str(b), "--compare", "--out", str(out)]
    if command == "build-suite":  # it writes <out>/<name>: out is named hard-v1
        assert out.name == "hard-v1"
        return ["build-suite", "hard-v1", "--suites-dir", str(SUITES), "--out", str(out.parent)]
    if command == "sweep":
        (tmp / "s.toml").write_text(SWEEP)
        return ["sweep", str(tmp / "s.toml"), "--quick", "--out", str(out)]
    if command == "bench":
        return ["bench", "--quick", "--trials", "1", "--groups", "1", "--planners", "gsnbv",
                "--no-stages", "--no-figures", "--out", str(out)]  # fmt: skip
    extra = {"run": ["--quick"], "scene": ["--quick"], "family": ["--quick", "--count", "1"]}
    return [command, *extra.get(command, []), "--out", str(out)]


COMMANDS = ["run", "scene", "bench", "sweep", "replay", "report --compare", "family"]
COMMANDS += ["build-scenes", "build-suite"]
# A command's own kind of folder with another definition is refused too ("a different
# ... definition"); these pairs would be accepted and run, so they are tested below.
ACCEPTED = {("replay", "run"), ("build-suite", "suite")}
OWN = {"bench": "study", "report --compare": "compare"} | {k: k for k in FILES}
PAIRS = [(c, k) for c in COMMANDS for k in FILES if (c, k) not in ACCEPTED]


def _snapshot(path: pathlib.Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted(path.iterdir())}


@pytest.mark.parametrize("command, kind", PAIRS)
def test_each_command_refuses_each_other_commands_folder(command, kind, tmp_path, capsys):
    out = _result_folder(tmp_path / "hard-v1", kind)
    before = _snapshot(out)
    with pytest.raises(SystemExit) as exc:
        cli.main(_argv(command, out, tmp_path))
    err = capsys.readouterr().err
    lines = err.strip().splitlines()
    assert exc.value.code == 2 and len(lines) == 1 and "Traceback" not in err, lines
    own = OWN.get(command) == kind
    said = f"holds a run of a different {kind} definition (my-{kind}" if own else SAID[kind]
    assert said in lines[0], lines
    fix = "give a folder written by `gsnbv run`" if command == "replay" else "--force"
    assert fix in lines[0] and _snapshot(out) == before  # nothing written, nothing lost


def test_replay_takes_any_run_folder_and_keeps_its_state(tmp_path):
    out = _result_folder(tmp_path / "r", "run")
    before = _snapshot(out)
    folder.claim_folder(out, {"kind": "run"}, False, own=cli.RUN_FILES, record=False)
    assert _snapshot(out) == before
    (out / folder.STATE_FILE).unlink()  # a run folder from before folders were claimed
    (out / "view_00.png").write_bytes(b"png")
    folder.claim_folder(out, {"kind": "run"}, False, own=cli.RUN_FILES, record=False)
    assert not (out / folder.STATE_FILE).exists()


def test_build_suite_and_build_scenes_take_their_stateless_folders(tmp_path):
    built = _result_folder(tmp_path / "hard-v1", "suite")
    state = {"kind": "suite", "name": "hard-v1", "preset": "quick"}
    own = ("*.xml", "manifest.json", "progress.jsonl", "sessions.jsonl")
    folder.claim_folder(built, state, False, own=own, record=False)
    assert sorted(p.name for p in built.iterdir()) == sorted(FILES["suite"])
    scenes = tmp_path / "scenes"
    shutil.copytree(scene.SCENES_DIR, scenes)  # the shipped folder: MJCF files, paper_dense.json
    claimed = {"kind": "scenes", "name": "paper scenes"}
    folder.claim_folder(scenes, claimed, False, own=("*.xml", "paper_dense.json"), record=False)
    assert not (scenes / folder.STATE_FILE).exists()
    (scenes / "notes.txt").write_text("mine")  # not a scene file: no longer only scenes
    with pytest.raises(folder.FolderStateError, match="scenes: not empty: holds"):
        folder.claim_folder(scenes, claimed, False, own=("*.xml", "paper_dense.json"))


def test_family_and_compare_keep_their_own_folder_and_force_clears_another(tmp_path):
    out = _result_folder(tmp_path / "f", "family")
    state = json.loads((out / folder.STATE_FILE).read_text())
    folder.claim_folder(out, state, False)  # the same family: kept
    assert sorted(p.name for p in out.iterdir()) == sorted([*FILES["family"], "state.json"])
    study = _result_folder(tmp_path / "s", "study")
    folder.claim_folder(study, state, True)
    assert sorted(p.name for p in study.iterdir()) == [folder.STATE_FILE]


def _lscpu() -> dict[str, str]:
    out = subprocess.run(
        ["lscpu"], capture_output=True, text=True, env={**os.environ, "LC_ALL": "C"}, check=True
    ).stdout
    return {k.strip(): v.strip() for k, _, v in (line.partition(":") for line in out.splitlines())}


@pytest.mark.skipif(shutil.which("lscpu") is None, reason="lscpu (util-linux) not installed")
def test_manifests_name_the_host_cpu_as_lscpu_does():
    """XLA compiles for the host CPU, so a result's last digits may differ between hosts:
    every manifest names the CPU model and its widest vector instruction set."""
    env, ref = output.environment(), _lscpu()
    if "model name" in pathlib.Path("/proc/cpuinfo").read_text():
        assert env["cpu_model"] == ref["Model name"]
    flags = ref.get("Flags", "").split()
    widest = next((i for i in ("avx512f", "avx2", "avx", "sse4_2") if i in flags), "")
    assert env["cpu_vector_isa"] == widest
