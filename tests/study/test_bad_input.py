"""Bad input as a new user types it: exit 2, one line naming the field, no traceback,
nothing written and nothing already written lost. Ctrl-C: exit 130, parts kept."""

from __future__ import annotations

import json
import os
import pathlib
import signal
import subprocess
import sys
import time

import pytest

from gsnbv_jax import cli
from gsnbv_jax.sim import scene
from gsnbv_jax.study import folder
from gsnbv_jax.study import spec as sweep_spec

ROOT = pathlib.Path(__file__).resolve().parents[2]
MINIMAL = (scene.SCENES_DIR / "example_minimal.xml").read_text()
SWEEP = """
name = "bad"
planners = ["gsnbv"]
trials = 1
[scenes]
groups = [1]
[static]
max_iterations = 1
[params]
{axis}
"""


def _cli(argv, capsys) -> tuple[int, list[str]]:
    """Run the CLI in process; (exit status, stderr lines)."""
    with pytest.raises(SystemExit) as exc:
        cli.main(argv)
    err = capsys.readouterr().err
    assert "Traceback" not in err
    return exc.value.code, err.strip().splitlines()


@pytest.mark.parametrize(
    "axis, key",
    [
        (
            "gsnbv.ring_radius = { values = [0.21, '0.25'] }",
            "params.gsnbv.ring_radius.values[1]: must be a",
        ),
        (
            "gsnbv.ring_radius = { values = [true] }",
            "params.gsnbv.ring_radius.values[0]: must be a number",
        ),
        (
            "gsnbv.ring_radius = { range = { start = 'abc', stop = 0.3, num = 2 } }",
            "params.gsnbv.ring_radius.range.start: must be a number",
        ),
    ],
)
def test_sweep_values_of_the_wrong_type_are_refused_by_key_and_index(axis, key, tmp_path, capsys):
    path = tmp_path / "bad.toml"
    path.write_text(SWEEP.format(axis=axis))
    out = tmp_path / "out"
    code, lines = _cli(["sweep", str(path), "--out", str(out)], capsys)
    assert code == 2 and len(lines) == 1 and key in lines[0], lines
    assert not out.exists()


def test_a_bad_preset_is_refused_whatever_the_flags(tmp_path, capsys):
    path = tmp_path / "bad.toml"
    path.write_text(
        'preset = "fast"\n' + SWEEP.format(axis="gsnbv.ring_radius = { values = [0.2] }")
    )
    code, lines = _cli(["sweep", str(path), "--quick", "--out", str(tmp_path / "o")], capsys)
    assert code == 2 and len(lines) == 1 and "preset: must be 'paper' or 'quick'" in lines[0]


def test_a_fruit_outside_the_map_box_is_refused_by_the_loader(tmp_path, capsys):
    moved = MINIMAL.replace(
        'pos="0 -0.385 0.65" size="0.21 0.225 0.42"', 'pos="0 -0.385 1.65" size="0.21 0.225 0.42"'
    )
    path = tmp_path / "outside.xml"
    path.write_text(moved)
    code, lines = _cli(["scene", "--scene", str(path), "--out", str(tmp_path / "o")], capsys)
    assert code == 2 and len(lines) == 1
    assert "fruit" in lines[0] and "map box" in lines[0] and "map_box" in lines[0]


def test_a_map_box_too_big_for_memory_is_refused_before_any_compile(tmp_path, capsys):
    huge = MINIMAL.replace('size="0.21 0.225 0.42"', 'size="5 5 5"')
    path = tmp_path / "huge.xml"
    path.write_text(huge)
    out = tmp_path / "o"
    t0 = time.perf_counter()
    code, lines = _cli(["bench", "--scene", str(path), "--trials", "1", "--out", str(out)], capsys)
    assert time.perf_counter() - t0 < 30  # refused long before a compile could finish
    assert code == 2 and len(lines) == 1
    assert "voxels" in lines[0] and "limit" in lines[0] and "map_box" in lines[0], lines
    assert not out.exists()


def test_malformed_mjcf_keeps_mujocos_line_number_and_reason(tmp_path, capsys):
    path = tmp_path / "broken.xml"
    path.write_text("<mujoco>\n<worldbody>\n<geom type='sphere' size='0.1'\n</worldbody>\n")
    code, lines = _cli(["scene", "--scene", str(path), "--out", str(tmp_path / "o")], capsys)
    assert code == 2 and len(lines) == 1
    assert "not a valid MJCF file" in lines[0] and "Line number=3" in lines[0], lines


def test_a_sweep_whose_scene_fails_leaves_no_claim_and_the_fixed_rerun_runs(tmp_path, capsys):
    path = tmp_path / "s.toml"
    text = SWEEP.format(axis="gsnbv.ring_radius = { values = [0.2] }").replace(
        "groups = [1]", 'files = ["missing.xml"]'
    )
    path.write_text(text)
    out = tmp_path / "out"
    code, lines = _cli(["sweep", str(path), "--out", str(out)], capsys)
    assert code == 2 and len(lines) == 1 and "missing.xml" in lines[0]
    # Nothing claimed: a fixed file may use the same folder without --force.
    assert not (out / folder.STATE_FILE).exists()
    fixed = sweep_spec.parse(text.replace("missing.xml", "x.xml"), str(path))
    folder.prepare_folder(fixed, text, "sweep.toml", out, force=False)


def test_scene_files_resolve_against_the_sweep_files_folder(tmp_path):
    sub = tmp_path / "sweeps"
    sub.mkdir()
    path = sub / "s.toml"
    path.write_text(
        SWEEP.format(axis="gsnbv.ring_radius = { values = [0.2] }").replace(
            "groups = [1]", 'files = ["../my.xml"]'
        )
    )
    spec, _ = sweep_spec.load(path)
    assert pathlib.Path(spec.scenes.files[0]).resolve() == (tmp_path / "my.xml").resolve()


def test_ctrl_c_during_a_sweep_exits_130_keeps_parts_and_resumes(tmp_path):
    path = tmp_path / "tiny.toml"
    # Full-length trials (about half a second each on the CPU), so the signal lands
    # while later chunks are still running.
    text = SWEEP.format(axis="gsnbv.ring_radius = { values = [0.18, 0.2, 0.22, 0.24] }")
    path.write_text(text.replace("trials = 1", "trials = 3").replace("max_iterations = 1", ""))
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "gsnbv_jax", "sweep", str(path), "--quick", "--out", str(out)]
    env = {**os.environ, "JAX_PLATFORMS": "cpu"}
    proc = subprocess.Popen(
        cmd,
        cwd=ROOT,
        env=env,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
        # A job started in the background by a non-interactive shell inherits SIGINT ignored
        # (POSIX), and Python then never turns SIGINT into KeyboardInterrupt: restore it.
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
    )
    parts = out / folder.PARTS
    deadline = time.monotonic() + 900  # the compile comes first: minutes on a loaded CPU
    while time.monotonic() < deadline and proc.poll() is None:
        if parts.is_dir() and any(
            not p.name.endswith(folder.VIEW_PART_SUFFIX) for p in parts.glob("*.csv")
        ):
            break
        time.sleep(0.05)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=600)
    assert proc.returncode == 130, err[-2000:]
    assert "interrupted" in err and "Traceback" not in err
    kept = [p for p in parts.glob("*.csv") if not p.name.endswith(folder.VIEW_PART_SUFFIX)]
    assert kept, "finished parts are kept"
    done = subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr[-2000:]
    assert (out / "trials.csv").read_text().count("\n") == 1 + 12


# Limits, checked before any compile or write (issue 25).


@pytest.mark.parametrize(
    "argv, key",
    [
        (["run", "--quick", "--seed", str(2**32)], "--seed: must be an integer in [0, 2**32)"),
        (["run", "--quick", "--seed", str(10**20)], "--seed: must be an integer in [0, 2**32)"),
        (["family", "--quick", "--seed", str(2**32)], "--seed: must be an integer in [0, 2**32)"),
    ],
)
def test_seeds_outside_32_bits_are_refused_before_any_write(argv, key, tmp_path, capsys):
    # 2**32 would alias seed 0 and 10**20 overflowed after the folder was made.
    out = tmp_path / "out"
    code, lines = _cli([*argv, "--out", str(out)], capsys)
    assert code == 2 and len(lines) == 1 and key in lines[0], lines
    assert not out.exists()


@pytest.mark.parametrize(
    "top, key",
    [
        (
            "first_seed = 4294967295\ntrials = 2",
            "first_seed: must be an integer in [0, 4294967294]",
        ),
        ("first_seed = -1\ntrials = 1", "first_seed: must be an integer in [0, 2**32)"),
    ],
)
def test_sweep_seeds_must_keep_every_trial_below_2_to_the_32(top, key, tmp_path, capsys):
    path = tmp_path / "s.toml"
    text = SWEEP.format(axis="gsnbv.ring_radius = { values = [0.2] }").replace("trials = 1", "")
    path.write_text(top + "\n" + text)
    code, lines = _cli(["sweep", str(path), "--dry-run"], capsys)
    assert code == 2 and len(lines) == 1 and key in lines[0], lines


def _two_fruit_scene(tmp_path: pathlib.Path) -> pathlib.Path:
    second = (
        '<body name="avocado2" pos="0.08 -0.36 0.559">\n'
        '  <geom name="avocado_b" type="ellipsoid" size="0.02 0.02 0.032" material="green"/>\n'
        "</body>\n"
        '<site name="map_box"'
    )
    path = tmp_path / "two_fruit.xml"
    path.write_text(MINIMAL.replace('<site name="map_box"', second, 1))
    return path


def test_a_scene_with_a_second_fruit_body_is_refused_by_the_loader(tmp_path):
    path = _two_fruit_scene(tmp_path)
    with pytest.raises(scene.SceneError) as err:
        scene.load_scene(path)
    message = str(err.value)
    assert str(path) in message and "avocado_b" in message and "avocado2" in message
    assert "exactly one fruit body" in message


def test_a_second_fruit_body_is_one_line_from_the_cli_with_nothing_written(tmp_path, capsys):
    out = tmp_path / "o"
    path = _two_fruit_scene(tmp_path)
    code, lines = _cli(["scene", "--quick", "--scene", str(path), "--out", str(out)], capsys)
    assert code == 2 and len(lines) == 1 and "exactly one fruit body" in lines[0], lines
    assert not out.exists()


@pytest.mark.parametrize(
    "text, key",
    [
        (  # a knob of a planner the sweep does not run: three identical points
            SWEEP.format(axis="gnbv.learning_rate = { values = [0.01, 0.1, 1.0] }"),
            "params.gnbv.learning_rate: is a knob of gnbv, which this sweep does not run "
            "(planners: gsnbv)",
        ),
        (
            SWEEP.format(axis="gsnbv.ring_radius = { values = [0.2] }\nscnbvp.rrt_step = 0.2"),
            "params.scnbvp.rrt_step: is a knob of scnbvp",
        ),
        (
            SWEEP.format(
                axis="gsnbv.ring_radius = { range = { start = 0.2, stop = 0.2, num = 3 } }"
            ),
            "params.gsnbv.ring_radius.range: start = stop = 0.2 gives 3 identical points",
        ),
        (
            SWEEP.format(axis="gsnbv.ring_radius = { values = [0.2, 0.25, 0.2] }"),
            "params.gsnbv.ring_radius.values: gives 0.2 twice (entries 0 and 2)",
        ),
        (  # integers rounded from a range: 1, 1.5 -> 2, 2
            SWEEP.format(axis="gsnbv.ring_radius = 0.2").replace(
                "max_iterations = 1",
                "max_iterations = { range = { start = 1, stop = 2, num = 3 } }",
            ),
            "static.max_iterations.range: gives 2 twice (entries 1 and 2)",
        ),
        (
            SWEEP.format(axis="gsnbv.ring_radius = { values = [0.2] }").replace(
                "groups = [1]", "groups = [1, 1]"
            ),
            "scenes.groups: lists a group twice",
        ),
    ],
)
def test_sweeps_that_would_run_identical_points_are_refused(text, key, tmp_path, capsys):
    path = tmp_path / "s.toml"
    path.write_text(text)
    code, lines = _cli(["sweep", str(path), "--dry-run"], capsys)
    assert code == 2 and len(lines) == 1 and key in lines[0], lines


@pytest.mark.parametrize(
    "flag, value, key",
    [
        ("--groups", "1,1", "--groups: '1' is given twice (1,1)"),
        ("--planners", "gsnbv,gnbv,gsnbv", "--planners: 'gsnbv' is given twice"),
    ],
)
def test_a_repeated_group_or_planner_is_refused_as_a_duplicate(flag, value, key, tmp_path, capsys):
    out = tmp_path / "o"
    code, lines = _cli(["bench", flag, value, "--trials", "1", "--out", str(out)], capsys)
    assert code == 2 and len(lines) == 1 and key in lines[0], lines
    assert not out.exists()


# Output folders: run and scene claim theirs like bench and sweep (folder.claim_folder).


def _result_folder(root: pathlib.Path, kind: str) -> pathlib.Path:
    """A folder as each command leaves it (its marker files and state.json)."""
    out = root / kind
    out.mkdir()
    files = {
        "study": ["manifest.json", "study.json", "trials.csv"],
        "sweep": ["manifest.json", "sweep.toml", "trials.csv"],
        "run": ["trial.json", "run.json", "views.csv"],
        "legacy": ["manifest.json", "trials.csv"],  # written before folders were claimed
    }[kind]
    for name in files:
        (out / name).write_text(f"{kind} {name}\n")
    if kind != "legacy":
        state = {"kind": kind, "name": f"my-{kind}", "hash": "0" * 64, "preset": "quick"}
        (out / folder.STATE_FILE).write_text(json.dumps(state))
    return out


def _snapshot(path: pathlib.Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted(path.iterdir())}


@pytest.mark.parametrize(
    "command, kind, said",
    [
        (["run", "--quick"], "study", "holds a study (my-study, preset quick), not a `gsnbv run`"),
        (["run", "--quick"], "sweep", "holds a sweep (my-sweep, preset quick)"),
        (["run", "--quick"], "run", "holds a run of a different run definition (my-run"),
        (["scene", "--quick"], "study", "holds a study (my-study, preset quick), not a `gsnbv"),
        (["scene", "--quick"], "run", "holds a `gsnbv run` trial (my-run, preset quick)"),
        (["scene", "--quick"], "legacy", "not empty: holds a study or a sweep (manifest.json)"),
        (["bench", "--quick", "--trials", "1"], "run", "holds a `gsnbv run` trial (my-run"),
    ],
)
def test_run_and_scene_refuse_another_results_folder_saying_what_is_there(
    command, kind, said, tmp_path, capsys
):
    out = _result_folder(tmp_path, kind)
    before = _snapshot(out)
    code, lines = _cli([*command, "--out", str(out)], capsys)
    assert code == 2 and len(lines) == 1 and said in lines[0], lines
    assert "--force" in lines[0] and _snapshot(out) == before  # nothing lost


def test_force_clears_another_results_folder_and_the_same_run_keeps_its_own(tmp_path):
    state = {"kind": "run", "name": "r", "hash": "1" * 64, "preset": "quick"}
    out = _result_folder(tmp_path, "study")
    (out / "notes.txt").write_text("mine")
    folder.claim_folder(out, state, force=True)
    assert sorted(p.name for p in out.iterdir()) == ["notes.txt", folder.STATE_FILE]
    (out / "trial.json").write_text("{}")  # the run's own file, then the same run again
    folder.claim_folder(out, state, force=False)
    assert (out / "trial.json").is_file()
