"""Results files are validated on read (issue 25, item 2): every CSV part, trials.csv,
views.csv, manifest, state, study definition, stored sweep file, suite manifest and
progress file goes through files/loader.py, which checks its schema. A bad file is one
line naming the file, the line or key, and the fix; a damaged parts/ chunk is dropped
with a notice and its trials run again. Every committed results folder still reads.
No test here compiles a trial (the re-run of a dropped chunk is stubbed)."""

from __future__ import annotations

import gzip
import json
import pathlib
import shutil

import pytest

from gsnbv_jax import cli
from gsnbv_jax.curation import parse, suite
from gsnbv_jax.files import loader
from gsnbv_jax.study import driver, estimate, folder, records
from gsnbv_jax.study import spec as spec_mod

ROOT = pathlib.Path(__file__).resolve().parents[2]
RESULTS = ROOT / "results"
NOT_UTF8 = b"\xff\xfe not text"


def _cli(argv, capsys) -> tuple[int, list[str], str]:
    """Run the CLI in process: (exit status, stderr lines, stdout)."""
    with pytest.raises(SystemExit) as exc:
        cli.main(argv)
    out, err = capsys.readouterr()
    assert "Traceback" not in err
    return exc.value.code, err.strip().splitlines(), out


def _one_line(err: loader.ResultsFileError, path: pathlib.Path, *said: str) -> None:
    message = str(err)
    assert "\n" not in message and str(path) in message, message
    for text in said:
        assert text in message, message


# ---------------------------------------------------------------- every column has a type


def test_every_written_column_has_a_cell_type():
    sweep = spec_mod.parse(
        "[scenes]\ngroups = [1]\n[params]\ngsnbv.ring_radius = { values = [0.2, 0.25] }\n"
    )
    written = {
        *records.TRIAL_FIELDS,
        *records.VIEW_FIELDS,
        *driver.RESULT_FIELDS,
        *driver.SUITE_FIELDS,
        "item",
        "point",
    }
    assert written <= set(records.COLUMNS)
    swept = set(driver.part_fields(sweep)) - set(records.COLUMNS)
    assert swept == {"gsnbv.ring_radius"}  # a sweep's swept value: SWEEP_TRIALS.other
    for name in records.TRIAL_DEFAULTS:  # each default names a known column
        assert name in records.COLUMNS


# ---------------------------------------------------------------- CSV files, each way

STUDY_HEADER = ",".join(records.TRIAL_FIELDS)
STUDY_ROW = "gsnbv,paper_group1,0,true,2,0.01,3,0.95,,true,0.95,1,detected,0.5,1,0.02"
SWEEP_HEADER = "item,point,planner,scene,seed,gsnbv.ring_radius," + ",".join(driver.RESULT_FIELDS)
SWEEP_ROW = (
    "0,0,gsnbv,paper_group1,0,0.2,true,true,2,0.01,3,0.5,0.95,0.95,,0.95,1,detected,0.5,1,0.02,,,"
)
VIEWS_HEADER = ",".join(records.VIEW_FIELDS)
VIEWS_ROW = "gsnbv,paper_group1,0,0,1,0.9,0.5,0.5,0.5,0.1,-0.2,0.6,1,0,0,0"

CSV_KINDS = {  # name: (file name, header, a good row, its reader)
    "study trials.csv": ("trials.csv", STUDY_HEADER, STUDY_ROW, records.read_trials),
    "sweep trials.csv": ("trials.csv", SWEEP_HEADER, SWEEP_ROW, records.read_trials),
    "views.csv": ("views.csv", VIEWS_HEADER, VIEWS_ROW, records.read_views),
}


def _cell(header: str, row: str, column: str, value: str) -> str:
    cells = row.split(",")
    cells[header.split(",").index(column)] = value
    return ",".join(cells)


# (how it is damaged, the column it touches or None, what the file then holds, the words)
CSV_DAMAGE = [
    ("a boolean 'maybe'", "success", "maybe", ("line 3, column success", "'maybe'")),
    ("a number 'abc'", "pos_err_m", "abc", ("line 3, column pos_err_m", "not a number")),
    ("an integer '1.5'", "seed", "1.5", ("line 3, column seed", "not an integer")),
    ("an unknown failure", "failure_reason", "boom", ("column failure_reason", "'boom'")),
    ("an empty planner", "planner", "", ("column planner", "is empty")),
]


@pytest.mark.parametrize("kind", list(CSV_KINDS))
@pytest.mark.parametrize("how, column, value, said", CSV_DAMAGE)
def test_a_bad_cell_names_the_file_line_and_column(kind, how, column, value, said, tmp_path):
    name, header, row, read = CSV_KINDS[kind]
    if column not in header.split(","):
        column, value, said = "s_pick", "abc", ("line 3, column s_pick", "not a number")
    path = tmp_path / name
    path.write_text(f"{header}\n{row}\n{_cell(header, row, column, value)}\n")
    with pytest.raises(loader.ResultsFileError) as err:
        read(path)
    _one_line(err.value, path, *said, "--force")


@pytest.mark.parametrize("kind", list(CSV_KINDS))
def test_a_good_file_reads_and_its_header_is_checked(kind, tmp_path):
    name, header, row, read = CSV_KINDS[kind]
    path = tmp_path / name
    path.write_text(f"{header}\n{row}\n")
    assert read(path)[0]["planner"] == "gsnbv"
    first = header.split(",")[0 if kind != "sweep trials.csv" else 2]
    for text, said in [
        (f"{header},{first}\n{row},x\n", f"column {first!r} appears twice"),
        (header.replace(f"{first},", "", 1) + "\n", f"no column {first!r}"),
        (f"{header}\n{row},1\n", "line 2: "),
        ("", "empty (no header line)"),
    ]:
        path.write_text(text)
        with pytest.raises(loader.ResultsFileError) as err:
            read(path)
        _one_line(err.value, path, said)
    path.write_bytes(header.encode() + b"\n" + NOT_UTF8 + b"\n")
    with pytest.raises(loader.ResultsFileError) as err:
        read(path)
    _one_line(err.value, path, "line 2", "not UTF-8")
    path.unlink()
    with pytest.raises(loader.ResultsFileError) as err:
        read(path)
    _one_line(err.value, path, "missing")


def test_an_unknown_column_is_refused_in_a_study_but_is_a_swept_value_in_a_sweep(tmp_path):
    path = tmp_path / "trials.csv"
    path.write_text(f"{STUDY_HEADER},ring_radius\n{STUDY_ROW},0.2\n")
    with pytest.raises(loader.ResultsFileError) as err:
        records.read_trials(path)
    _one_line(err.value, path, "unknown column 'ring_radius'")
    path.write_text(f"{SWEEP_HEADER}\n{_cell(SWEEP_HEADER, SWEEP_ROW, 'gsnbv.ring_radius', '')}\n")
    with pytest.raises(loader.ResultsFileError) as err:  # a swept value is never empty
        records.read_trials(path)
    _one_line(err.value, path, "column gsnbv.ring_radius", "is empty")


def test_an_old_file_lacking_a_documented_column_reads(tmp_path):
    path = tmp_path / "trials.csv"
    old = ",".join(records.TRIAL_FIELDS[:9])
    path.write_text(f"{old}\n{','.join(STUDY_ROW.split(',')[:9])}\n")
    assert records.read_trials(path)[0]["success"] == "true"
    views = tmp_path / "views.csv"
    header = VIEWS_HEADER.replace("true_s_pick,", "")
    views.write_text(f"{header}\n{VIEWS_ROW.replace(',0.5,0.1', ',0.1', 1)}\n")
    assert "true_s_pick" not in records.read_views(views)[0]


# ---------------------------------------------------------------- JSON files, each way


def _manifest() -> dict:
    return {"kind": "study", "planners": ["gsnbv"], "scenes": ["paper_group1"], "preset": "quick"}


def _suite_manifest() -> dict:
    entry = {
        "file": "s-000.xml",
        "name": "s-000",
        "seed": 1,
        "sha256": "0" * 64,
        "stratum": "a",
        "oracle_best": {"s_pick": 0.9},
    }
    return {"suite": "s", "suite_sha256": "1" * 64, "scenes": [entry]}


STUDY_DEF = {
    "kind": "study",
    "planners": ["gsnbv"],
    "scenes": {"groups": [1], "files": []},
    "trials": 1,
    "first_seed": 0,
    "preset": "quick",
    "noise": True,
}
JSON_KINDS = {  # name: (file name, a good document, its reader, a key to drop, a bad value)
    "manifest": ("manifest.json", _manifest(), lambda p: loader.load_json(p, records.MANIFEST)),
    "state": (
        "state.json",
        {"kind": "study", "name": "study", "hash": "0" * 64, "preset": "quick"},
        lambda p: folder.read_state(p.parent),
    ),
    "study": ("study.json", STUDY_DEF, lambda p: loader.load_json(p, records.STUDY)),
    "sessions": ("sessions.json", {"sessions": []}, lambda p: folder.read_sessions(p.parent)),
    "family": (
        "family.json",
        {"seed": 0, "scenes": [{"name": "t0", "best_s_pick": 0.9}]},
        lambda p: parse.read_family(p.parent),
    ),
    "suite manifest": (
        "manifest.json",
        _suite_manifest(),
        lambda p: parse.read_built_manifest(p, "s"),
    ),
}
DROP = {  # the key each kind's test removes, and one it spoils
    "manifest": ("scenes", ("preset", "fast")),
    "state": ("hash", ("name", 3)),
    "study": ("noise", ("trials", "ten")),
    "sessions": ("sessions", ("sessions", [1])),
    "family": ("scenes", ("scenes", [{"best_s_pick": 0.9}])),
    "suite manifest": ("scenes", ("suite_sha256", None)),
}


@pytest.mark.parametrize("kind", list(JSON_KINDS))
def test_each_json_file_is_checked_key_by_key(kind, tmp_path):
    name, good, read = JSON_KINDS[kind]
    path = tmp_path / name
    path.write_text(json.dumps(good))
    read(path)  # a good file reads
    missing, (key, bad) = DROP[kind]
    cases = [
        (json.dumps({k: v for k, v in good.items() if k != missing}), f"key {missing}: missing"),
        (json.dumps({**good, key: bad}), f"key {key}"),
        (json.dumps(good)[:-1], "not JSON"),
        ("[1, 2]", "must be an object"),
    ]
    for text, said in cases:
        path.write_text(text)
        with pytest.raises(loader.ResultsFileError) as err:
            read(path)
        _one_line(err.value, path, said)
    path.write_bytes(NOT_UTF8)
    with pytest.raises(loader.ResultsFileError) as err:
        read(path)
    _one_line(err.value, path, "line 1", "not UTF-8")


def test_a_suite_manifest_without_scenes_is_one_line_not_a_key_error(tmp_path, capsys):
    suites = tmp_path / "suites"
    (suites / "hard-v1").mkdir(parents=True)
    shutil.copy(ROOT / "suites" / "hard-v1.toml", suites / "hard-v1.toml")
    manifest = json.loads((ROOT / "suites" / "hard-v1" / "manifest.json").read_text())
    del manifest["scenes"]
    (suites / "hard-v1" / "manifest.json").write_text(json.dumps(manifest))
    out = tmp_path / "o"
    argv = ["bench", "--suite", "hard-v1", "--suites-dir", str(suites), "--out", str(out)]
    code, lines, _ = _cli(argv, capsys)
    assert code == 2 and len(lines) == 1, lines
    assert "manifest.json: key scenes: missing" in lines[0]
    assert "gsnbv build-suite hard-v1" in lines[0] and not out.exists()


def test_progress_jsonl_is_checked_line_by_line(tmp_path):
    s = parse.parse_suite((ROOT / "suites" / "hard-v1.toml").read_text())
    path = tmp_path / suite.PROGRESS_FILE
    header = json.dumps({"suite": s.name, "suite_sha256": s.text_sha256})
    record = {"seed": 10000, "kept": False, "stats": {}, "reason": "initial view pickable"}
    path.write_text(f"{header}\n{json.dumps(record)}\n")
    assert parse.read_progress(path, s) == [record]
    for text, said in [
        (f"{header}\n{json.dumps({**record, 'kept': 'no'})}\n", "line 2, key kept"),
        (f"{header}\n{json.dumps(record)[:-3]}\n", "line 2: not JSON"),
        (f'{{"suite": "{s.name}"}}\n', "line 1, key suite_sha256: missing"),
    ]:
        path.write_text(text)
        with pytest.raises(loader.ResultsFileError) as err:
            parse.read_progress(path, s)
        _one_line(err.value, path, said, "gsnbv build-suite hard-v1")
    path.write_bytes(header.encode() + b"\n" + NOT_UTF8)
    with pytest.raises(loader.ResultsFileError) as err:
        parse.read_progress(path, s)
    _one_line(err.value, path, "line 2", "not UTF-8")


def test_a_damaged_state_json_is_refused_and_force_clears_it(tmp_path):
    (tmp_path / folder.STATE_FILE).write_text("{not json")
    state = {"kind": "run", "name": "r", "hash": "1" * 64, "preset": "quick"}
    with pytest.raises(loader.ResultsFileError) as err:
        folder.claim_folder(tmp_path, state, force=False)
    _one_line(err.value, tmp_path / folder.STATE_FILE, "not JSON", "--force")
    folder.claim_folder(tmp_path, state, force=True)
    assert folder.read_state(tmp_path) == state


# ---------------------------------------------------------------- stored TOML, input files


def test_a_stored_sweep_file_is_named_when_it_is_damaged(tmp_path, capsys):
    given = RESULTS / "sweeps" / "fruit_axis-quick-cpu"
    out = tmp_path / "f"
    shutil.copytree(given, out)
    for data, said in [
        (NOT_UTF8, "not UTF-8"),
        (b'name = "x"\ntrials = "ten"\n', "trials: must be an integer"),
    ]:
        (out / "sweep.toml").write_bytes(data)
        code, lines, _ = _cli(["report", str(out)], capsys)
        assert code == 2 and len(lines) == 1, lines
        assert f"{out / 'sweep.toml'}" in lines[0] and said in lines[0], lines
        assert "copy of the sweep file" in lines[0]


@pytest.mark.parametrize("kind", ["sweep", "suite"])
def test_a_non_utf8_input_file_names_itself(kind, tmp_path, capsys):
    path = tmp_path / "bad.toml"
    path.write_bytes(b'name = "bad"\n' + NOT_UTF8 + b"\n")
    argv = ["sweep", str(path), "--dry-run"] if kind == "sweep" else ["build-suite", str(path)]
    code, lines, _ = _cli(argv + ["--out", str(tmp_path / "o")], capsys)
    assert code == 2 and len(lines) == 1, lines
    assert str(path) in lines[0] and "line 2" in lines[0] and "not UTF-8" in lines[0], lines
    assert not (tmp_path / "o").exists()


def test_a_non_utf8_manifest_names_itself(tmp_path, capsys):
    out = tmp_path / "s"
    shutil.copytree(RESULTS / "paper-quick-cpu", out)
    (out / "manifest.json").write_bytes(b'{"kind": "study", ' + NOT_UTF8 + b"}")
    code, lines, _ = _cli(["report", str(out)], capsys)
    assert code == 2 and len(lines) == 1, lines
    assert str(out / "manifest.json") in lines[0] and "not UTF-8" in lines[0]


# ---------------------------------------------------------------- parts/ chunks

BENCH = ["bench", "--quick", "--trials", "3", "--groups", "1", "--planners", "gsnbv"]
BENCH += ["--no-stages", "--no-figures"]


def _good_rows(spec, scenes, todo):
    fields = driver.part_fields(spec)
    trials, views = [], []
    for it in todo:
        name = scenes[it.scene].loaded.name
        planner = spec.points[it.point].planner
        row = dict(zip(STUDY_HEADER.split(","), STUDY_ROW.split(","), strict=True))
        row.update(item=it.id, point=it.point, planner=planner, scene=name, seed=it.seed)
        row.update(initial_unoccluded=0.5, final_s_pick=0.95)
        trials.append({k: row.get(k, "") for k in fields})
        view = dict(zip(VIEWS_HEADER.split(","), VIEWS_ROW.split(","), strict=True))
        views.append({**view, "item": it.id, "planner": planner, "scene": name, "seed": it.seed})
    return trials, views


def _stub_run(interrupt: bool = False):
    """``run._run_todo`` without a compile: writes good rows, a chunk of two trials at a
    time; ``interrupt``: then a Ctrl-C, before trials.csv is made (the parts stay)."""

    def run_todo(spec, scenes, todo, out_dir, *args):
        fields, view_fields = driver.part_fields(spec), ("item", *records.VIEW_FIELDS)
        for start in range(0, len(todo), 2):
            trials, views = _good_rows(spec, scenes, todo[start : start + 2])
            folder.write_part(out_dir, 0, trials, fields, views, view_fields)
        if interrupt:
            raise KeyboardInterrupt

    return run_todo


def _interrupted_bench(tmp_path, monkeypatch, capsys) -> pathlib.Path:
    """A bench folder with two finished chunks (items 0-1 and 2) and no trials.csv."""
    out = tmp_path / "bench"
    monkeypatch.setattr(driver, "_run_todo", _stub_run(interrupt=True))
    code, _, _ = _cli([*BENCH, "--out", str(out)], capsys)
    assert code == 130 and not (out / "trials.csv").exists()
    assert len(list((out / folder.PARTS).glob("*.views.csv"))) == 2
    return out


def _damage(out: pathlib.Path, how: str) -> pathlib.Path:
    chunk = out / folder.PARTS / "g000-0000000.csv"  # items 0 and 1
    views = chunk.with_name(chunk.name.removesuffix(".csv") + folder.VIEW_PART_SUFFIX)
    text = chunk.read_text()
    if how in ("maybe", "abc"):
        column = "success" if how == "maybe" else "pos_err_m"
        header, first, second = text.splitlines()
        chunk.write_text(f"{header}\n{first}\n{_cell(header, second, column, how)}\n")
    elif how == "no views":
        views.unlink()
        return views
    elif how == "not UTF-8":
        chunk.write_bytes(text.encode() + NOT_UTF8)
    elif how == "another run's item":
        header, first, second = text.splitlines()
        chunk.write_text(f"{header}\n{first}\n{_cell(header, second, 'seed', '7')}\n")
    return chunk


DAMAGES = ["maybe", "abc", "no views", "not UTF-8", "another run's item"]


@pytest.mark.parametrize("how", DAMAGES)
def test_a_damaged_chunk_is_dropped_with_a_notice_and_rerun(how, tmp_path, monkeypatch, capsys):
    out = _interrupted_bench(tmp_path, monkeypatch, capsys)
    damaged = _damage(out, how)
    monkeypatch.setattr(driver, "_run_todo", _stub_run())
    cli.main([*BENCH, "--out", str(out)])  # returns: no SystemExit
    printed, err = capsys.readouterr()
    notices = [line for line in printed.splitlines() if line.startswith("notice:")]
    assert len(notices) == 1 and str(damaged) in notices[0], printed
    assert "dropped and its trials run again" in notices[0] and "Traceback" not in err
    rows = records.read_trials(out / "trials.csv")
    assert [r["seed"] for r in rows] == ["0", "1", "2"]
    assert all(r["success"] == "true" for r in rows)  # Table III: 100 %, not 67 %
    assert "maybe" not in (out / "trials.csv").read_text()
    assert "abc" not in (out / "trials.csv").read_text()


@pytest.mark.parametrize("how", DAMAGES)
def test_a_damaged_chunk_is_one_line_where_it_cannot_be_rerun(how, tmp_path, monkeypatch, capsys):
    out = _interrupted_bench(tmp_path, monkeypatch, capsys)
    damaged = _damage(out, how)
    spec, _ = spec_mod.study_spec(("gsnbv",), spec_mod.SceneSpec(groups=(1,)), 3, "quick")
    scenes = driver.load_scenes(spec, out, print)
    items = driver.items_of(spec, len(scenes))
    with pytest.raises(loader.ResultsFileError) as err:  # assemble's read, after a run
        driver.read_parts(spec, out, items, scenes)
    _one_line(err.value, damaged, "delete parts/g000-0000000.csv", "run the same command")
    assert not (out / "trials.csv").exists()


def test_a_dry_run_counts_a_damaged_chunk_as_not_run(tmp_path, monkeypatch, capsys):
    out = _interrupted_bench(tmp_path, monkeypatch, capsys)
    assert estimate._done(out) == 3
    _damage(out, "maybe")
    assert estimate._done(out) == 1


def test_a_gzipped_results_file_reads_as_the_plain_one(tmp_path):
    """views.csv.gz beside a missing views.csv (how the committed GPU studies are stored)
    reads to the same rows; a damaged .gz names itself."""
    name, header, row, read = CSV_KINDS["views.csv"]
    plain = tmp_path / "plain" / name
    plain.parent.mkdir()
    plain.write_text(f"{header}\n{row}\n")
    packed = tmp_path / "packed" / name
    packed.parent.mkdir()
    packed.with_name(name + ".gz").write_bytes(gzip.compress(plain.read_bytes(), mtime=0))
    assert loader.present(packed) == packed.with_name(name + ".gz")
    assert loader.present(plain) == plain and loader.present(tmp_path / name) is None
    assert read(packed) == read(plain)
    packed.with_name(name + ".gz").write_bytes(b"not gzip")
    with pytest.raises(loader.ResultsFileError) as err:
        read(packed)
    _one_line(err.value, packed.with_name(name + ".gz"), "not a gzip file")


def test_a_gzipped_sweep_trials_file_keeps_the_sweep_schema(tmp_path):
    """A sweep's trials.csv carries its swept values as columns: packed as trials.csv.gz
    it is still read as a sweep's (the header is read through the .gz), not a study's."""
    plain = RESULTS / "sweeps" / "detector-quick-cpu" / "trials.csv"
    packed = tmp_path / "trials.csv"
    packed.with_name("trials.csv.gz").write_bytes(gzip.compress(plain.read_bytes(), mtime=0))
    assert loader.first_line(packed) == plain.read_bytes().splitlines(keepends=True)[0]
    assert records.read_trials(packed) == records.read_trials(plain)
    assert loader.first_line(tmp_path / "none.csv") == b""
    # Named by its own .gz name, it reads the same (it was "not UTF-8 text").
    assert records.read_trials(packed.with_name("trials.csv.gz")) == records.read_trials(plain)


# ---------------------------------------------------------------- every committed folder

COMMITTED = sorted(p.parent for p in RESULTS.rglob("manifest.json"))


@pytest.mark.parametrize("where", COMMITTED, ids=lambda p: str(p.relative_to(RESULTS)))
def test_every_committed_results_folder_reads_through_the_loader(where):
    manifest = loader.load_json(where / "manifest.json", records.MANIFEST)
    trials = records.read_trials(where / "trials.csv")
    assert manifest.get("trials", len(trials)) == len(trials)
    if loader.present(where / "views.csv"):
        assert records.read_views(where / "views.csv")
    state = folder.read_state(where)
    assert state is None or state["kind"] in ("study", "sweep")
    if (where / "study.json").is_file():
        loader.load_json(where / "study.json", records.STUDY)
    folder.read_sessions(where)
    if (where / "sweep.toml").is_file():
        with spec_mod.old_names_read():
            driver.sweep_spec_of(where, manifest)
    if (where / "family" / parse.FAMILY_FILE).is_file():
        parse.read_family(where / "family")


@pytest.mark.parametrize("name", ["hard-v1", "hard-v2"])
def test_the_committed_suites_read_through_the_loader(name):
    built = ROOT / "suites" / name
    s, _ = suite.load(name, ROOT / "suites")
    assert len(parse.read_built_manifest(built / suite.MANIFEST_FILE, name)["scenes"]) == s.total
    assert parse.read_progress(built / suite.PROGRESS_FILE, s)
    parse.read_sessions(built / "sessions.jsonl")


STUDIES = [p for p in COMMITTED if "sweeps" not in p.relative_to(RESULTS).parts]


# Sweep folders are redrawn in the CI line (tests/study/test_old_results.py); a study folder's
# redraw draws its figures (a minute each for the large suites on 2 cores): `slow`.
@pytest.mark.slow
@pytest.mark.parametrize("where", STUDIES, ids=lambda p: str(p.relative_to(RESULTS)))
def test_report_redraws_every_committed_study_folder(where, tmp_path, capsys):
    out = tmp_path / where.name
    shutil.copytree(where, out)
    before = {p.name: p.read_bytes() for p in out.iterdir() if p.name.endswith((".csv", ".gz"))}
    manifest = json.loads((out / "manifest.json").read_text())
    cli.main(["report", str(out)])  # returns: no SystemExit, no refusal
    assert "wrote" in capsys.readouterr().out
    assert (out / "index.html").stat().st_size > 0
    # A redraw writes tables and figures: the trials stay as run, and the manifest keeps
    # every entry it had but the list of figures, which now names those drawn.
    for name in ("trials.csv", "views.csv", "views.csv.gz"):
        if name in before:
            assert (out / name).read_bytes() == before[name], name
    redrawn = json.loads((out / "manifest.json").read_text())
    kept = {k: v for k, v in manifest.items() if k != "figures"}
    assert {k: redrawn.get(k) for k in kept} == kept
    assert set(redrawn) - set(manifest) <= {"figures"} and redrawn.get("figures")
