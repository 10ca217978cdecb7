"""Every script in benchmarks/ run at tiny sizes (issue 26 item 8), so that a change to
the library breaks a test here rather than a benchmark on the GPU machine.

Each script runs in this process as ``python benchmarks/NAME.py ARGS`` would run it
(``runpy`` as ``__main__``, benchmarks/ on ``sys.path`` for its sibling imports), with
its own small options (``--smoke`` where it had none: coarse voxels, one or two of each
batch, short IK) and its output in ``tmp_path``; the output is read back. The numbers
mean nothing at these sizes; only that the script runs and writes what it always
writes. The scripts run under this suite's strict rank promotion (conftest), so their own
array code must pass it as the library's does. ``--smoke`` runs share one static config
(``bench_perf.SMOKE_STATIC``), so a program two scripts compile (the trial's reset, one
view) is compiled once and loaded from the persistent cache after.

Marked slow (``-m slow``; CI runs ``-m "not slow"``): the scripts that must compile a
whole trial (bench_perf's trials section, gnbv_first_move, trial_memory, scaling's two
``gsnbv bench`` processes) and the two GPU diagnostics that compile dozens of programs
(kernel_check, profile_stages), and suite_recheck (a suite scene's statistics), which
the fast set has no room for. The rest took 200 s (134 CPU seconds) with ``-n 0`` from
a cold compile cache, on 2 cores shared with other work; the slow ones 16 minutes more.

The shell scripts are for the GPU machine: ``bash -n`` parses them, and what they call
(benchmarks/ scripts and their flags, ``gsnbv`` commands and options, sweep and scene
files) must exist.
"""

from __future__ import annotations

import json
import math
import pathlib
import re
import runpy
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parent.parent
BENCH = ROOT / "benchmarks"

# Modules the scripts import rather than scripts of their own: name -> the test that runs it.
IMPORTED = {"render_scaling.py": "test_bench_render_scaling"}  # bench_render.py --scaling


def run_script(monkeypatch, name: str, *args) -> None:
    """``python benchmarks/<name> args`` in this process, from the repository root."""
    monkeypatch.setattr(sys, "argv", [str(BENCH / name), *map(str, args)])
    monkeypatch.syspath_prepend(str(BENCH))
    monkeypatch.chdir(ROOT)
    runpy.run_path(str(BENCH / name), run_name="__main__")


def read_json(path: pathlib.Path):
    assert path.is_file(), f"{path.name} was not written"
    return json.loads(path.read_text())


def finite(x) -> bool:
    return isinstance(x, (int, float)) and math.isfinite(x)


def test_every_script_has_a_smoke_test():
    tests = {name for name in globals() if name.startswith("test_")}
    for path in sorted(BENCH.glob("*.py")):
        test = IMPORTED.get(path.name, f"test_{path.stem}")
        assert test in tests, f"benchmarks/{path.name} has no smoke test here"


def test_bench_voxel_map(monkeypatch, tmp_path, octomap):
    out = tmp_path / "voxel_map.json"
    run_script(
        monkeypatch, "bench_voxel_map.py", "--profiles", "quick", "--repeats", 1, "--out", out
    )
    (row,) = read_json(out)["results"]
    assert row["profile"] == "quick" and len(row["update_s_all"]) == 1
    assert finite(row["update_s_median"]) and finite(row["octomap_insert_s"])


def test_bench_visibility(monkeypatch, tmp_path):
    out = tmp_path / "visibility.json"
    args = ("--profiles", "quick", "--repeats", 1, "--smoke", "--out", out)
    run_script(monkeypatch, "bench_visibility.py", *args)
    (row,) = read_json(out)["profiles"]
    assert [b["candidates"] for b in row["semantic_gain"]] == [1, 4]
    assert all(finite(b["gain_bits_mean"]) for b in row["semantic_gain"])
    (gnbv,) = row["gnbv"]
    for label in ("fused", "kernel", "naive"):
        assert finite(gnbv[label]["loss"]) and len(gnbv[label]["grad"]) == 3


def test_bench_march(monkeypatch, tmp_path):
    out = tmp_path / "march.json"
    run_script(monkeypatch, "bench_march.py", "--smoke", "--repeats", 1, "--out", out)
    payload = read_json(out)
    assert [r["kernels"] for r in payload["results"]] == ["xla", "pallas"]
    assert all(finite(r["value_and_grad_s"]) and len(r["grad"]) == 3 for r in payload["results"])
    assert payload["agreement"]["pallas"]["grad_rel_diff"] < 1e-4  # the same math


def test_axis_sensitivity(monkeypatch, tmp_path):
    run_script(monkeypatch, "axis_sensitivity.py", "--quick", "--keys", 1, "--out", tmp_path)
    payload = read_json(tmp_path / "axis_sensitivity_quick.json")
    assert payload["meta"]["keys"] == 1 and len(payload["rows"]) == 6 * 3  # views x noises
    assert (tmp_path / "axis_sensitivity_quick.md").is_file()


def test_bench_arm(monkeypatch, tmp_path):
    out = tmp_path / "arm.json"
    args = ("--repeats", 1, "--ik-iterations", 5, "--ik-restarts", 1)
    run_script(monkeypatch, "bench_arm.py", *args, "--poses", 8, "--ring-points", 8, "--out", out)
    rows = read_json(out)["results"]
    assert rows["fk_mjx"]["n"] == 8 and rows["fk_c_loop"]["n"] == 8
    for name in ("random_poses", "paper_ring"):
        for scene in ("no_scene", "group2_scene"):
            assert rows[f"ik_{name}_{scene}"]["n"] == 8


@pytest.mark.slow  # CI time: 54 s cold
def test_bench_perf(monkeypatch, tmp_path, octomap):
    """Every section but the trials (test_bench_perf_trials)."""
    out = tmp_path / "perf.json"
    args = ("--smoke", "--sections", "kernels,render,gain", "--out", out)
    run_script(monkeypatch, "bench_perf.py", *args)
    perf = read_json(out)
    for key in ("render_1", "perception_1", "map_update_1", "one_view_1", "render_batch_2"):
        assert finite(perf[key]["run_s"]), key
    assert finite(perf["c_multiray_s"]) and finite(perf["octomap_insert_s"])
    assert finite(perf["gain_batch_4"]["evaluations_per_s"])
    loop = perf["gain_loop_100"]
    assert loop["evaluations"] == 100 and finite(loop["per_evaluation_s"])


@pytest.mark.slow
def test_bench_perf_trials(monkeypatch, tmp_path):
    """One trial through the runner: its trace and compile take ~50 CPU seconds."""
    out = tmp_path / "perf.json"
    run_script(monkeypatch, "bench_perf.py", "--smoke", "--sections", "trials", "--out", out)
    row = read_json(out)["trials_batch_1"]
    assert row["trials"] == 1 and row["views"] >= 1 and finite(row["trials_per_s"])


def test_bench_render(monkeypatch, tmp_path):
    out = tmp_path / "render.json"
    run_script(monkeypatch, "bench_render.py", "--smoke", "--batch", 2, "--out", out)
    row = read_json(out)["320"]
    assert finite(row["one_pose"]["run_s"]) and finite(row["c_multiray_s"])


@pytest.mark.slow  # CI time: 40 s cold
def test_bench_render_scaling(monkeypatch, tmp_path):
    """bench_render.py --scaling, which runs render_scaling.py."""
    out = tmp_path / "render_scaling.json"
    run_script(monkeypatch, "bench_render.py", "--scaling", "--smoke", "--out", out)
    payload = read_json(out)
    (row,) = payload["sizes"]["320"]
    assert row["labels_equal"], "culled and unculled labels differ"
    assert finite(row["mjx_ray"]["run_s"]) and finite(row["c_multiray_s"])
    assert set(payload["one_view"]["320"]) == {"canopy_32", "paper_group1"}


@pytest.mark.slow
def test_gnbv_first_move(monkeypatch, tmp_path):
    """A GNBV trial through the runner: its trace and compile take ~45 CPU seconds."""
    out = tmp_path / "first_move.json"
    args = ("--smoke", "--trials", 1, "--groups", 1, "--restarts", 0, "--out", out)
    run_script(monkeypatch, "gnbv_first_move.py", *args)
    (row,) = read_json(out)
    assert (
        row["trials"] == 1 and row["gnbv_ik_restarts"] == 0 and sum(row["failures"].values()) == 1
    )


@pytest.mark.slow
def test_kernel_check(monkeypatch, tmp_path):
    """XLA vs the Pallas kernels (interpreted on a CPU): the map and G_sem bit-identical.
    The map after four views is compiled both ways: ~30 CPU seconds."""
    out = tmp_path / "kernel_check.json"
    run_script(monkeypatch, "kernel_check.py", "--smoke", "--out", out)
    check = read_json(out)
    assert check["identical"] == {"map": True, "gain": True}
    assert check["render"]["labels_equal"] == 1.0


@pytest.mark.slow
def test_profile_stages(monkeypatch, tmp_path):
    """Every stage compiled, GS-NBV's planning step and GNBV's reset among them: ~60 CPU
    seconds."""
    out = tmp_path / "profile.json"
    run_script(monkeypatch, "profile_stages.py", "--smoke", "--repeats", 1, "--out", out)
    profile = read_json(out)
    (run,) = profile["runs"].values()
    stages = runpy.run_path(str(BENCH / "profile_stages.py"))["STAGES"]
    assert set(run) == set(stages) and all(finite(r["run_s"]) for r in run.values())


@pytest.mark.slow
def test_scaling(monkeypatch, tmp_path):
    """Two `gsnbv bench` processes (1 and 2 forced host devices): minutes on 2 cores."""
    args = ("--cpu", "--quick", "--trials", 1, "--devices", "1,2", "--planners", "gsnbv")
    run_script(monkeypatch, "scaling.py", *args, "--groups", 1, "--out", tmp_path)
    runs = read_json(tmp_path / "scaling.json")["runs"]
    assert [r["devices"] for r in runs] == [1, 2]
    assert all(r["same_as_1_device"] for r in runs), [r["difference"] for r in runs]
    assert (tmp_path / "scaling.md").is_file()


@pytest.mark.slow
def test_suite_recheck(monkeypatch, tmp_path):
    """One hard-v1 scene's statistics (initial view, an 8-point ring oracle): ~20 CPU
    seconds, and the fast set is at its budget without it."""
    if not (ROOT / "suites" / "hard-v1" / "manifest.json").is_file():
        pytest.skip("suites/hard-v1 is not built here")
    args = ("hard-v1", "--per-stratum", 1, "--scenes", 1, "--ring-points", 8)
    run_script(monkeypatch, "suite_recheck.py", *args, "--out", tmp_path)
    (row,) = read_json(tmp_path / "recheck.json")["scenes"]
    assert row["here"]["reachable"] <= 8


def test_sweep_throughput(monkeypatch, tmp_path):
    """Over the committed sweep manifests (both manifest formats), into tmp_path."""
    out = tmp_path / "throughput.md"
    run_script(monkeypatch, "sweep_throughput.py", "--out", out)
    sweeps = [
        p
        for p in (ROOT / "results" / "sweeps").glob("*/manifest.json")
        if json.loads(p.read_text()).get("kind", "sweep") == "sweep"
    ]
    rows = [line for line in out.read_text().splitlines() if line.startswith("| ")]
    assert len(rows) == 1 + len(sweeps)  # the header and one row a sweep


def test_targets(monkeypatch, tmp_path):
    """From the committed results files, into tmp_path."""
    run_script(monkeypatch, "targets.py", "--out", tmp_path)
    rows = read_json(tmp_path / "targets.json")
    assert rows and (tmp_path / "targets.md").read_text().startswith("# Performance targets")


@pytest.mark.slow
def test_trial_memory(monkeypatch, tmp_path):
    """Trials compiled at chunks of 1 and 2 (the first loaded from the persistent cache
    after test_bench_perf_trials): ~45 CPU seconds."""
    out = tmp_path / "trial_memory.json"
    run_script(monkeypatch, "trial_memory.py", "--smoke", "--presets", "quick", "--out", out)
    payload = read_json(out)
    assert payload["sizes"] == [1, 2]
    (row,) = payload["results"].values()
    assert set(row["chunks"]) == {"1", "2"} and row["bytes_per_trial"] > 0


def test_work_counts(monkeypatch, tmp_path):
    out = tmp_path / "work.json"
    run_script(monkeypatch, "work_counts.py", "--smoke", "--out", out)
    work = read_json(out)
    assert work["preset"] == "quick" and work["map_update"]["voxel_visits"] > 0
    assert work["semantic_gain"]["targets"] >= work["semantic_gain"]["in_view"]


SHELL = sorted(BENCH.glob("*.sh"))


def cli_options() -> dict[str, set[str]]:
    """Every ``gsnbv`` command's option names."""
    import typer

    from gsnbv_jax import cli

    group = typer.main.get_command(cli.app)
    return {
        name: {o for p in command.params for o in (*p.opts, *p.secondary_opts)}
        for name, command in group.commands.items()
    }


def flags(text: str) -> list[str]:
    return re.findall(r"(?<![\w-])(--[a-z][\w-]*)", text)


@pytest.mark.parametrize("path", SHELL, ids=[p.name for p in SHELL])
def test_shell_scripts_parse_and_call_what_exists(path):
    """GPU-machine scripts: bash parses them, and what they call exists: each benchmarks/
    script with every flag they pass it, each ``gsnbv`` command with its options, each
    sweep and scene file."""
    subprocess.run(["bash", "-n", str(path)], check=True)
    text = path.read_text().replace("\\\n", " ")  # join continued lines
    for script, rest in re.findall(r"python (benchmarks/[\w.]+\.py)([^\n|;&]*)", text):
        source = (ROOT / script).read_text()
        for flag in flags(rest):
            assert f'"{flag}"' in source, f"{path.name}: {script} has no {flag}"
    calls = re.findall(r"python -m gsnbv_jax ([\w-]+)([^\n|;&]*)", text)
    options = cli_options() if calls else {}
    for command, rest in calls:
        assert command in options, f"{path.name}: gsnbv has no command {command}"
        for flag in flags(rest):
            assert flag in options[command], f"{path.name}: gsnbv {command} has no {flag}"
    for name in re.findall(r"^sweep (\w+)", text, flags=re.MULTILINE):
        assert (ROOT / "sweeps" / f"{name}.toml").is_file(), f"{path.name}: no sweeps/{name}.toml"
    for scene in re.findall(r"gsnbv_jax/scenes/[\w.]+\.xml", text):
        assert (ROOT / scene).is_file(), f"{path.name}: no {scene}"
