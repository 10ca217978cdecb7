"""Frozen scene suites (curation.suite): the rules, the suite file's checks, the manifest."""

from __future__ import annotations

import hashlib
import json
import pathlib

import jax
import pytest

from gsnbv_jax.curation import parse, suite

ROOT = pathlib.Path(__file__).resolve().parents[2]
SUITES = ROOT / "suites"

TINY = """
name = "tiny"
version = 1
[generator]
name = "canopy"
version = "{version}"
config = {{}}
[seeds]
first = 0
max = {max_seeds}
[statistics]
preset = "quick"
ring_points = {ring_points}
ring_radius = 0.21
[rules]
initial_view_pickable = false
min_oracle_pickable = 1
[[strata]]
name = "(0, 0.10)"
lo = 0.0
hi = 0.10
count = {count}
[[strata]]
name = "[0.10, 0.30)"
lo = 0.10
hi = 0.30
count = {count}
[[strata]]
name = "[0.30, 0.60)"
lo = 0.30
hi = 0.60
count = {count}
"""


def tiny_text(count=2, max_seeds=100, ring_points=24, version=None) -> str:
    from gsnbv_jax.sim import canopy

    return TINY.format(
        count=count,
        max_seeds=max_seeds,
        ring_points=ring_points,
        version=version or canopy.GENERATOR_VERSION,
    )


def stub_stats(seed: int) -> dict:
    """Hand-made statistics: seed 3k+1 has a pickable initial view, 7k+2 no oracle view,
    others a pickable fraction cycling over 0.05, 0.2, 0.45, 0.8."""
    if seed % 3 == 1:
        return {"pickable": True}
    if seed % 7 == 2:
        return {"pickable": False, "oracle_pickable_views": 0, "oracle_pickable_fraction": 0.0}
    fraction = (0.05, 0.2, 0.45, 0.8)[seed % 4]
    return {
        "pickable": False,
        "oracle_pickable_views": max(1, int(100 * fraction)),
        "oracle_pickable_fraction": fraction,
    }


def test_strata_fill_in_seed_order_with_exact_counts():
    s = parse.parse_suite(tiny_text(count=2))
    records = suite.select(s, stub_stats)
    kept = [r for r in records if r["kept"]]
    assert [r["index"] for r in kept] == list(range(6))
    for stratum in s.strata:
        mine = [r for r in kept if r["stratum"] == stratum.name]
        assert len(mine) == 2
        assert all(stratum.holds(r["stats"]["oracle_pickable_fraction"]) for r in mine)
    # each stratum takes the first seeds that fall in it
    seeds = [r["seed"] for r in kept]
    assert seeds == sorted(seeds)
    assert suite.select(s, stub_stats) == records  # deterministic
    assert records[-1]["kept"]  # stops once every stratum is full


def test_rule_failures_are_skipped_with_reasons():
    s = parse.parse_suite(tiny_text(count=2))
    records = suite.select(s, stub_stats)
    reasons = {r["seed"]: r["reason"] for r in records if not r["kept"]}
    assert reasons[1] == "initial view pickable"
    assert "pickable reachable ring points" in reasons[2]
    assert "in no stratum" in reasons[3]  # fraction 0.8
    full = [r for r in reasons.values() if r.endswith("full")]
    assert full and all(r.startswith("stratum ") for r in full)


def test_selection_resumes_where_it_stopped():
    s = parse.parse_suite(tiny_text(count=2))
    whole = suite.select(s, stub_stats)
    calls = []
    first = suite.select(s, stub_stats, should_stop=lambda: len(calls.append(1) or calls) > 5)
    rest = suite.select(s, stub_stats, done=first)
    assert rest == whole


def test_seed_range_spent():
    s = parse.parse_suite(tiny_text(count=50, max_seeds=10))
    records = suite.select(s, stub_stats)
    assert len(records) == 10 and not suite.is_complete(s, records)


@pytest.mark.parametrize(
    ("change", "key"),
    [
        (("version = 1", "version = 0"), "suite.version"),
        (('name = "canopy"', 'name = "forest"'), "generator.name"),
        (("config = {}", "config = { leaves = 3 }"), "generator.config.leaves"),
        (("config = {}", 'config = { max_leaves = "many" }'), "generator.config.max_leaves"),
        (("first = 0", "first = -1"), "seeds.first"),
        (('preset = "quick"', 'preset = "fast"'), "statistics.preset"),
        (("ring_points = 24", "ring_points = 2"), "statistics.ring_points"),
        (("min_oracle_pickable = 1", "min_oracle_pickable = 0"), "rules.min_oracle_pickable"),
        (("initial_view_pickable = false", "initial_view_pickable = 0"), "rules.initial_view"),
        (("hi = 0.30", "hi = 0.05"), "strata[1].hi"),
        (("lo = 0.30", "lo = 0.20"), "strata[2].lo"),
        (("[rules]", "colour = 1\n[rules]"), "statistics.colour"),
    ],
)
def test_bad_suite_file_names_the_key(change, key):
    text = tiny_text().replace(*change, 1)
    with pytest.raises(parse.SuiteFileError) as err:
        parse.parse_suite(text)
    message = str(err.value)
    assert "\n" not in message and message.startswith(key), message


def test_unknown_top_key_and_generator_version():
    with pytest.raises(parse.SuiteFileError, match=r"^colour: unknown key"):
        parse.parse_suite("colour = 1\n" + tiny_text())
    with pytest.raises(parse.SuiteFileError, match=r"^generator.version: "):
        parse.parse_suite(tiny_text(version="canopy-0"))


def test_missing_suite_is_one_line(tmp_path):
    with pytest.raises(parse.SuiteFileError, match="no such suite file"):
        suite.load("nope", tmp_path)
    with pytest.raises(parse.SuiteFileError, match="--suite: no suite file"):
        suite.read_manifest("nope", tmp_path)


def test_built_suites_resolve_from_any_working_directory(tmp_path, monkeypatch):
    """--suites-dir first, then the package's suites (a checkout's suites/), whatever the
    working directory; a name in neither is one line naming the folder given."""
    monkeypatch.chdir(tmp_path)  # no suites/ here
    assert suite.SUITES_DIR == SUITES.resolve() == suite.PACKAGE_SUITES
    study = suite.suite_study("hard-v2", 2)
    assert len(study.files) == 2 and all(pathlib.Path(f).is_file() for f in study.files)
    mine = tmp_path / "mine"
    mine.mkdir()
    assert suite.suites_home("hard-v2", mine) == suite.PACKAGE_SUITES  # falls back
    (mine / "hard-v2.toml").write_text("")  # one of mine shadows the package's
    assert suite.suites_home("hard-v2", mine) == mine
    with pytest.raises(parse.SuiteFileError, match=f"no suite file {mine}/nope.toml"):
        suite.read_manifest("nope", mine)


def test_hard_v1_suite_file_parses():
    s, _ = suite.load("hard-v1", SUITES)
    assert s.total >= 200 and s.preset == "quick"
    assert [st.name for st in s.strata] == ["(0, 0.10)", "[0.10, 0.30)", "[0.30, 0.60)"]


def _hard_v1_manifest() -> dict:
    path = SUITES / "hard-v1" / suite.MANIFEST_FILE
    if not path.is_file():
        pytest.skip(
            "suites/hard-v1/manifest.json not generated yet (docs/suites.md gives the GPU "
            "command); this test fails, not skips, once it exists"
        )
    return json.loads(path.read_text())


def test_committed_scene_files_match_the_manifest():
    manifest = _hard_v1_manifest()
    assert manifest["scenes"], "the manifest lists no scene"
    for entry in manifest["scenes"]:
        path = SUITES / "hard-v1" / entry["file"]
        assert path.is_file(), f"{path} is missing"
        assert hashlib.sha256(path.read_bytes()).hexdigest() == entry["sha256"], path


def test_hard_v1_is_frozen():
    """A changed suite file must be a new version, not an edit of hard-v1.toml."""
    manifest = _hard_v1_manifest()
    text = (SUITES / "hard-v1.toml").read_bytes()
    assert manifest["suite_sha256"] == hashlib.sha256(text).hexdigest()


def full_stub_stats(seed: int) -> dict:
    """stub_stats with every field a manifest records."""
    st = stub_stats(seed)
    if "oracle_pickable_fraction" not in st:
        return {"pickable": True}
    picks = st["oracle_pickable_views"]
    return {
        "visible_fraction": 0.3,
        "unoccluded_rate": 0.5,
        "s_dis": 0.4,
        "s_pick": 0.2,
        "oracle_reachable_views": 100,
        "oracle_best_theta_deg": 12.0 if picks else None,
        "oracle_best_s_pick": 0.95 if picks else None,
        "oracle_best_position": [0.0, -0.2, 0.5],
        "oracle_best_quat": [1.0, 0.0, 0.0, 0.0],
        **st,
    }


def build_stub_suite(tmp_path, count=1, budget_stops=False) -> pathlib.Path:
    (tmp_path / "tiny.toml").write_text(tiny_text(count=count))
    s, text = suite.load("tiny", tmp_path)
    calls = []
    stop_after = 4 if budget_stops else None

    def stats_of(seed):
        calls.append(seed)
        if stop_after is not None and len(calls) > stop_after:
            raise AssertionError("the budget should have stopped the build")
        return full_stub_stats(seed)

    out = suite.build_suite(s, text, tmp_path, "test", log=lambda _: None, stats_of=stats_of)
    return out


def test_build_writes_scenes_and_manifest(tmp_path):
    out = build_stub_suite(tmp_path, count=1)
    assert out["complete"] and out["kept"] == 3
    folder, manifest = suite.read_manifest("tiny", tmp_path)
    assert [e["file"] for e in manifest["scenes"]] == [
        "tiny-000.xml",
        "tiny-001.xml",
        "tiny-002.xml",
    ]
    assert (
        manifest["suite_sha256"]
        == hashlib.sha256((tmp_path / "tiny.toml").read_bytes()).hexdigest()
    )
    assert {e["stratum"] for e in manifest["scenes"]} == {
        "(0, 0.10)",
        "[0.10, 0.30)",
        "[0.30, 0.60)",
    }
    assert manifest["skipped"] and all("reason" in r for r in manifest["skipped"])
    assert manifest["generator_version"] and manifest["git_commit"] is not None
    # Each build session names the device and commit its statistics came from.
    (session,) = manifest["sessions"]
    assert session["device"] == jax.devices()[0].device_kind and session["git_commit"]
    files, best, strata, order = suite.study_scenes("tiny", 2, tmp_path)
    assert len(files) == 2 and best == (0.95, 0.95) and order[0] == "(0, 0.10)"
    # a changed scene file is refused in one line
    (folder / "tiny-001.xml").write_text("<mujoco/>")
    with pytest.raises(parse.SuiteFileError, match="differs from its manifest"):
        suite.study_scenes("tiny", None, tmp_path)
    (folder / "tiny-001.xml").unlink()
    with pytest.raises(parse.SuiteFileError, match="tiny-001.xml missing"):
        suite.study_scenes("tiny", None, tmp_path)


def test_build_resumes_from_progress(tmp_path):
    (tmp_path / "tiny.toml").write_text(tiny_text(count=1))
    s, text = suite.load("tiny", tmp_path)
    seen = []

    def stats_of(seed):
        seen.append(seed)
        return full_stub_stats(seed)

    first = suite.build_suite(
        s, text, tmp_path, "test", log=lambda _: None, budget_s=-1.0, stats_of=stats_of
    )
    assert not first["complete"] and seen == []  # the budget was spent before any seed
    suite.build_suite(s, text, tmp_path, "test", log=lambda _: None, stats_of=stats_of)
    again = list(seen)
    whole = tmp_path / "again"
    whole.mkdir()
    (whole / "tiny.toml").write_text(tiny_text(count=1))
    s2, text2 = suite.load("tiny", whole)
    suite.build_suite(s2, text2, whole, "test", log=lambda _: None, stats_of=full_stub_stats)
    a = json.loads((tmp_path / "tiny" / "manifest.json").read_text())
    b = json.loads((whole / "tiny" / "manifest.json").read_text())
    assert a["scenes"] == b["scenes"] and a["skipped"] == b["skipped"]
    assert again == sorted(again)


def test_interrupted_build_records_its_session_and_resumes(tmp_path):
    (tmp_path / "tiny.toml").write_text(tiny_text(count=1))
    s, text = suite.load("tiny", tmp_path)

    def interrupted(seed):
        if seed == s.first_seed + 2:
            raise KeyboardInterrupt  # Ctrl-C while the third seed is computed
        return full_stub_stats(seed)

    with pytest.raises(KeyboardInterrupt):
        suite.build_suite(s, text, tmp_path, "test", log=lambda _: None, stats_of=interrupted)
    folder = tmp_path / "tiny"
    sessions = [json.loads(line) for line in (folder / "sessions.jsonl").read_text().splitlines()]
    assert [x["seeds_drawn"] for x in sessions] == [2] and sessions[0]["device"]
    out = suite.build_suite(s, text, tmp_path, "test", log=lambda _: None, stats_of=full_stub_stats)
    assert out["complete"]
    manifest = json.loads((folder / "manifest.json").read_text())
    assert len(manifest["sessions"]) == 2 and manifest["seeds_drawn"] == sum(
        x["seeds_drawn"] for x in manifest["sessions"]
    )


def test_bench_suite_bad_input_is_one_line(tmp_path, capsys):
    from gsnbv_jax import cli

    build_stub_suite(tmp_path, count=1)
    cases = [
        (["--suite", "nope"], "--suite: no suite file"),
        (["--suite", "tiny", "--scenes", "9"], "--scenes must be in [1, 3]"),
        (["--scenes", "2"], "--scenes needs --suite"),
    ]
    for extra, message in cases:
        with pytest.raises(SystemExit) as err:
            cli.main(
                [
                    "bench",
                    "--quick",
                    "--suites-dir",
                    str(tmp_path),
                    "--out",
                    str(tmp_path / "o"),
                    *extra,
                ]
            )
        assert err.value.code == 2
        line = capsys.readouterr().err.strip()
        assert "\n" not in line and message in line, line
    (tmp_path / "tiny" / "tiny-002.xml").unlink()
    with pytest.raises(SystemExit):
        cli.main(["bench", "--quick", "--suites-dir", str(tmp_path), "--suite", "tiny"])
    assert "tiny-002.xml missing" in capsys.readouterr().err
    assert not (tmp_path / "o").exists()  # nothing claimed, nothing compiled


@pytest.mark.slow
def test_bench_on_a_tiny_suite(tmp_path):
    """The suite study's whole path on the CPU (compiles three planners: 8 minutes on the
    shared 2 cores). The stub statistics are made up, so the scenes may well be easy."""
    from gsnbv_jax import cli

    build_stub_suite(tmp_path, count=1)
    out = tmp_path / "study"
    cli.main(
        [
            "bench",
            "--quick",
            "--suites-dir",
            str(tmp_path),
            "--suite",
            "tiny",
            "--scenes",
            "2",
            "--trials",
            "1",
            "--no-stages",
            "--out",
            str(out),
        ]
    )
    rows = (out / "trials.csv").read_text().splitlines()
    assert "stratum" in rows[0] and "regret_s_pick" in rows[0] and len(rows) == 1 + 3 * 2
    assert "| all |" in (out / "suite_table.md").read_text()
    assert (out / "fig_suite.png").is_file()


@pytest.mark.slow
def test_tiny_real_generation(tmp_path):
    """A real build (initial views, culled ring oracle at 24 ring points, quick preset):
    several minutes on 2 shared CPU cores, so slow. The statistics recorded are those
    canopy_stats computes, and the kept scenes follow the rules."""
    (tmp_path / "tiny.toml").write_text(tiny_text(count=1, max_seeds=40, ring_points=24))
    s, text = suite.load("tiny", tmp_path)
    suite.build_suite(s, text, tmp_path, "test", log=print)
    records = [
        json.loads(line)
        for line in (tmp_path / "tiny" / suite.PROGRESS_FILE).read_text().splitlines()[1:]
    ]
    for r in records:
        st = r["stats"]
        if r["kept"]:
            assert not st["pickable"] and st["oracle_pickable_views"] >= 1
            assert suite.stratum_of(st["oracle_pickable_fraction"], s).name == r["stratum"]
            assert st["oracle_reachable_views"] <= 24
        else:
            assert r["reason"]
