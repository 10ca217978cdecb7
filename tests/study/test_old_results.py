"""Committed results stay readable: ``gsnbv report`` redraws every folder under
results/sweeps/ from its files. Folders written before the planners' knobs moved into
groups name them the old flat way; those are read through the alias table (the knobs'
``was=`` metadata, spec.aliases), their sweep.toml left as it is, and the report says so."""

from __future__ import annotations

import pathlib
import shutil

import pytest

from gsnbv_jax import cli
from gsnbv_jax.files import output
from gsnbv_jax.study import spec as sweep_spec

SWEEPS = pathlib.Path(__file__).resolve().parents[2] / "results" / "sweeps"
FOLDERS = sorted(p.name for p in SWEEPS.iterdir() if (p / "manifest.json").is_file())
# What a redraw must reproduce of each points.csv row (other columns may grow).
KEPT = ("point", "planner", "scene", "trials", "success_rate")


def test_the_old_names_are_the_knobs_was_metadata():
    table = sweep_spec.aliases()
    assert table["ring_radius"] == "gsnbv.ring_radius"
    assert table["gnbv_learning_rate"] == "gnbv.learning_rate"
    assert table["scnbvp_lambda"] == "scnbvp.motion_lambda"
    # Static fields too: a planner's moved into its group, one shared field renamed.
    assert table["ring_points"] == "gsnbv.ring_points"
    assert table["scnbvp_roi_lattice"] == "scnbvp.roi_lattice"
    assert table["gnbv_undiscovered_pickable"] == "undiscovered_pickable"
    assert all("." not in old for old in table)
    assert all("." in new for old, new in table.items() if old != "gnbv_undiscovered_pickable")


def _close(a: str, b: str) -> bool:
    try:
        return abs(float(a) - float(b)) <= 1e-6 + 1e-5 * abs(float(b))
    except ValueError:
        return a == b


@pytest.mark.parametrize("name", FOLDERS)
def test_report_redraws_each_committed_sweep_folder(name, tmp_path, capsys):
    given, out = SWEEPS / name, tmp_path / name
    shutil.copytree(given, out)
    cli.main(["report", str(out)])  # returns: no SystemExit, no refusal
    printed = capsys.readouterr().out
    assert (out / "sweep.toml").read_bytes() == (given / "sweep.toml").read_bytes()
    mapped = dict(sweep_spec.old_names((given / "sweep.toml").read_text()))
    swept = [mapped.get(k, k) for k in output.read_csv(given / "points.csv")[0] if k not in KEPT]
    swept = [k for k in swept if k in output.read_csv(out / "points.csv")[0]]
    assert swept, "the swept columns are in the redrawn points.csv"
    before = [
        {mapped.get(k, k): v for k, v in r.items()} for r in output.read_csv(given / "points.csv")
    ]
    after = output.read_csv(out / "points.csv")
    assert [[r[k] for k in KEPT] for r in after] == [[r[k] for k in KEPT] for r in before]
    # A summary redrawn from trials.csv averages its 6-digit values, the first write the
    # unrounded ones: they part by the rounding of a trial's value (a mean near zero, as
    # a regret can be, keeps that absolute error), no further.
    for got, want in zip(after, before, strict=True):
        for k in swept:
            assert _close(got[k], want[k]), (k, got[k], want[k])
    assert (out / "summary.md").stat().st_size > 0
    for new in (n for n in mapped.values() if n in swept):  # a swept value, today's name
        assert all(row[new] != "" for row in output.read_csv(out / "trials.csv"))
    noted = "old flat names" in printed, "old flat names" in (out / "index.html").read_text()
    assert noted == (bool(mapped), bool(mapped))


def test_a_new_sweep_file_with_an_old_name_is_still_refused(tmp_path, capsys):
    path = tmp_path / "old.toml"
    path.write_text("[scenes]\ngroups = [1]\n[params]\nring_radius = { values = [0.2, 0.3] }\n")
    with pytest.raises(SystemExit) as exc:
        cli.main(["sweep", str(path), "--dry-run"])
    err = capsys.readouterr().err
    assert exc.value.code == 2 and "params.ring_radius: renamed; use gsnbv.ring_radius" in err


def test_report_redraws_several_folders_and_checks_each_first(tmp_path, capsys):
    """`gsnbv report A B` redraws both; a folder that is none of the kinds is refused
    before any is redrawn."""
    names = FOLDERS[:2]
    outs = [tmp_path / n for n in names]
    for name, out in zip(names, outs, strict=True):
        shutil.copytree(SWEEPS / name, out)
        (out / "points.csv").unlink()
    with pytest.raises(SystemExit) as exc:
        cli.main(["report", *map(str, outs), str(tmp_path)])
    assert (
        exc.value.code == 2 and "not a run, scene, study or sweep folder" in capsys.readouterr().err
    )
    assert not any((out / "points.csv").exists() for out in outs)
    cli.main(["report", *map(str, outs)])
    assert all((out / "points.csv").is_file() for out in outs)
