"""``index.html`` pages (``viz.html``): made from small hand-written folders (no study
runs), then opened in a real headless Chromium, which must load every image and log
nothing to its console. The browser tests skip, saying why, only when no Chromium is
installed (``apt-get install -y chromium``; ``.ci/run`` installs it where it can)."""

from __future__ import annotations

import json
import pathlib
import re
import shutil
import subprocess

import numpy as np
import pytest

from gsnbv_jax import cli
from gsnbv_jax.curation import scene_stats
from gsnbv_jax.files import output
from gsnbv_jax.study import records
from gsnbv_jax.viz import html

CHROMIUM = next(
    (p for p in map(shutil.which, ("chromium", "chromium-browser", "google-chrome")) if p), None
)
needs_chromium = pytest.mark.skipif(
    CHROMIUM is None,
    reason="no chromium on PATH (apt-get install -y chromium): the page is not opened",
)

TABLE3 = """# Table III: planner performance

| scene | planner | trials | success (95 % CI) | paper | planning iterations | paper |
|---|---|---|---|---|---|---|
| paper_group1 | GS-NBV | 10 | 100 % (72–100) | 100 % | 1.0 | 1.5 |
| paper_group1 | GNBV | 10 | {gnbv} | 60 % | 3.1 | 2.7 |

Iterations are means over successful trials; the interval is a 95 % Wilson interval.
"""
TABLE2 = """# Table II: times

| planner | stage | s |
|---|---|---|
| GS-NBV | sampling | 0.03 |
"""


def _png(path: pathlib.Path, value: int = 120) -> None:
    img = np.full((24, 32, 3), value, np.uint8)
    img[4:20, 4:28] = (200, 40, 40)
    output.write_png(path, img)


def _manifest(**extra) -> dict:
    return {
        "command": "gsnbv bench --quick",
        "git_commit": "0123456789abcdef0123456789abcdef01234567",
        "device_kind": "cpu",
        "python": "3.12.1",
        "jax": "0.0",
        "mujoco": "0.0",
        "numpy": "0.0",
        # a study's or sweep's manifest has these (records.MANIFEST, checked on read)
        "planners": ["gsnbv"],
        "scenes": ["paper_group1"],
        "preset": "quick",
        **extra,
    }


def make_study(folder: pathlib.Path, gnbv: str = "90 % (60–98)") -> pathlib.Path:
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "table3.md").write_text(TABLE3.format(gnbv=gnbv))
    (folder / "table2.md").write_text(TABLE2)
    (folder / "trials.csv").write_text("planner,scene,seed,success\ngsnbv,paper_group1,0,1\n")
    _png(folder / "fig_unoccluded.png")
    _png(folder / "fig_views.png", 60)
    figures = ["fig_unoccluded.png", "fig_views.png"]
    output.write_json(folder / "manifest.json", _manifest(kind="study", figures=figures))
    return folder


def make_sweep(folder: pathlib.Path) -> pathlib.Path:
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "sweep.toml").write_text('name = "ring_radius"\n')
    (folder / "summary.md").write_text(
        "# Sweep ring_radius\n\n| planner | ring_radius | success |\n|---|---|---|\n"
        "| GS-NBV | 0.24 | 100 % |\n"
    )
    (folder / "points.csv").write_text(
        "point,planner,ring_radius,success_rate\n0,gsnbv,0.24,1\n1,gsnbv,0.26,0.9\n"
    )
    _png(folder / "fig_ring_radius.png")
    output.write_json(folder / "manifest.json", _manifest(figures=["fig_ring_radius.png"]))
    return folder


def make_run(folder: pathlib.Path) -> pathlib.Path:
    folder.mkdir(parents=True, exist_ok=True)
    output.write_json(folder / "trial.json", {"planner": "gsnbv", "seed": 0, "success": 1})
    output.write_json(
        folder / "run.json",
        _manifest(planner="gsnbv", scene="paper_group1", seed=0, command="gsnbv run"),
    )
    views = [
        {"planner": "gsnbv", "scene": "paper_group1", "seed": 0, "view": k, "s_pick": s_pick}
        | {"s_dis": 1.0, "s_occ": s_pick, "unoccluded_rate": s_pick, "true_s_pick": s_pick}
        | dict.fromkeys(records.VIEW_FIELDS[-7:], 0.0)
        for k, s_pick in enumerate((0.69, 0.97))
    ]
    (folder / "views.csv").write_text(records.csv_text(views, records.VIEW_FIELDS))
    for name in ("view_00.png", "view_01.png", "top_down.png"):
        _png(folder / name)
    return folder


def make_scene(folder: pathlib.Path) -> pathlib.Path:
    folder.mkdir(parents=True, exist_ok=True)
    output.write_json(folder / "scene.json", _manifest(scene="paper_group1", command="gsnbv scene"))
    stats = {"scene": "paper_group1", "visible_fraction": 0.28, "pickable": False}
    output.write_json(folder / "stats.json", {**stats, "fields": scene_stats.FIELDS})
    (folder / "oracle_views.csv").write_text(
        "theta_deg,reachable,s_pick,unoccluded,pickable\n0,1,0.98,0.98,1\n"
    )
    for name in ("overlay.png", "rgb.png", "labels.png", "depth_preview.png"):
        _png(folder / name)
    return folder


PROBE = """<script>
window.__errors = [];
window.addEventListener("error", e => window.__errors.push(String(e.message || e.type)), true);
window.addEventListener("load", () => {
  for (const im of document.images)
    im.setAttribute("data-probe", im.complete && im.naturalWidth > 0 ? "ok" : "broken");
  document.body.setAttribute("data-probe-errors", String(window.__errors.length));
  document.body.setAttribute("data-probe-done", "1");
});
</script>"""


def open_in_chromium(page: pathlib.Path, tmp_path: pathlib.Path) -> dict:
    """Load ``page`` (through a copy beside it with a probe script) in headless Chromium:
    {"images": n, "broken": [srcs], "errors": n, "console": [lines], "done": bool}."""
    text = page.read_text()
    probe = page.with_name(f".probe-{page.name}")
    probe.write_text(text.replace("<head>", "<head>" + PROBE, 1))
    try:
        proc = subprocess.run(
            [
                CHROMIUM,
                "--headless",
                "--no-sandbox",
                "--disable-gpu",
                "--disable-quic",
                "--no-first-run",
                "--disable-background-networking",
                "--disable-component-update",
                "--disable-sync",
                f"--user-data-dir={tmp_path / 'chromium-profile'}",
                "--enable-logging=stderr",
                "--v=0",
                "--virtual-time-budget=5000",
                "--dump-dom",
                probe.resolve().as_uri(),
            ],
            capture_output=True,
            text=True,
            timeout=120,
        )
    finally:
        probe.unlink()
    dom = proc.stdout
    imgs = re.findall(r"<img\b[^>]*>", dom)
    broken = [
        re.search(r"src=\"([^\"]*)\"", t).group(1) for t in imgs if 'data-probe="ok"' not in t
    ]
    errors = re.search(r'data-probe-errors="(\d+)"', dom)
    return {
        "images": len(imgs),
        "broken": broken,
        "errors": int(errors.group(1)) if errors else -1,
        "console": [line for line in proc.stderr.splitlines() if ":CONSOLE" in line],
        "done": 'data-probe-done="1"' in dom,
    }


def assert_static(page: pathlib.Path) -> str:
    """No script, no external style sheet, every link relative."""
    text = page.read_text()
    assert "<script" not in text.lower()
    assert "<link" not in text.lower()
    for target in re.findall(r"(?:src|href)='([^']*)'", text):
        assert not re.match(r"^[a-z]+:|^//|^/", target), target
    return text


MAKERS = {"study": make_study, "sweep": make_sweep, "run": make_run, "scene": make_scene}
EXPECTED_IMAGES = {"study": 2, "sweep": 1, "run": 3, "scene": 4}


@pytest.mark.parametrize("kind", sorted(MAKERS))
def test_index_page_of_each_folder_kind_is_static_and_complete(kind, tmp_path):
    folder = MAKERS[kind](tmp_path / kind)
    html.write_index(folder)
    text = assert_static(folder / "index.html")
    assert text.count("<img ") == EXPECTED_IMAGES[kind]
    if kind == "study":
        assert "Table III" in text and "<td>GS-NBV</td>" in text and "0123456789abcdef" in text
    if kind == "sweep":
        assert "points.csv" in text and "<td class='num'>0.26</td>" in text
    if kind == "run":
        assert "view 1: s_pick 0.97" in text
    if kind == "scene":
        assert "share of the fruit" in text and "oracle_views.csv" in text


@needs_chromium
@pytest.mark.parametrize("kind", sorted(MAKERS))
def test_index_page_loads_every_image_in_chromium(kind, tmp_path):
    folder = MAKERS[kind](tmp_path / kind)
    html.write_index(folder)
    seen = open_in_chromium(folder / "index.html", tmp_path)
    assert seen["done"], "the page never finished loading"
    assert seen["images"] == EXPECTED_IMAGES[kind]
    assert seen["broken"] == []
    assert seen["errors"] == 0 and seen["console"] == []


@needs_chromium
def test_chromium_probe_sees_a_broken_image(tmp_path):
    folder = make_run(tmp_path / "run")
    html.write_index(folder)
    (folder / "view_01.png").unlink()
    assert open_in_chromium(folder / "index.html", tmp_path)["broken"] == ["view_01.png"]


def test_compare_marks_the_rows_that_differ(tmp_path):
    a = make_study(tmp_path / "a")
    b = make_study(tmp_path / "b", gnbv="80 % (49–94)")
    header, rows, classes, marked = html.compare_rows(a, b)
    assert header[:2] == ["scene", "planner"]
    assert [r[1] for r in rows] == ["GS-NBV", "GNBV"] and classes == ["", "differ"]
    column = header.index("success (95 % CI) (A)")
    assert marked == {(1, column), (1, column + 1)}
    assert rows[1][column : column + 2] == ["90 % (60–98)", "80 % (49–94)"]


def test_report_compare_writes_one_page_for_two_studies(tmp_path, capsys):
    a = make_study(tmp_path / "a")
    b = make_study(tmp_path / "b", gnbv="80 % (49–94)")
    out = tmp_path / "cmp"
    cli.main(["report", str(a), str(b), "--compare", "--out", str(out)])
    text = assert_static(out / "index.html")
    assert "1 of 2 rows differ" in text and text.count("class='differ'") == 1
    assert "../a/fig_views.png" in text and "../b/fig_views.png" in text
    assert "wrote" in capsys.readouterr().out


@needs_chromium
def test_compare_page_loads_both_studies_figures_in_chromium(tmp_path):
    a = make_study(tmp_path / "a")
    b = make_study(tmp_path / "b", gnbv="80 % (49–94)")
    page = html.write_compare(a, b, tmp_path / "cmp")
    seen = open_in_chromium(page, tmp_path)
    assert seen["done"] and seen["images"] == 4 and seen["broken"] == []
    assert seen["errors"] == 0 and seen["console"] == []


def test_markdown_tables_read_our_tables():
    tables = html.markdown_tables(TABLE3.format(gnbv="x"))
    assert len(tables) == 1
    header, rows = tables[0]
    assert header[:3] == ["scene", "planner", "trials"] and len(rows) == 2
    assert json.dumps(rows[1][3]) == '"x"'


def test_a_study_page_is_titled_by_its_folder_not_its_spec_name(tmp_path):
    # Every study's spec is named "study": the page read "Study study".
    folder = make_study(tmp_path / "paper-quick-cpu")
    output.write_json(folder / "manifest.json", _manifest(kind="study", name="study"))
    html.write_index(folder)
    assert "<title>Study paper-quick-cpu</title>" in (folder / "index.html").read_text()
    suite = {"name": "hard-v1", "strata": []}
    output.write_json(folder / "manifest.json", _manifest(kind="study", name="study", suite=suite))
    html.write_index(folder)
    assert "<h1>Study paper-quick-cpu (suite hard-v1)</h1>" in (folder / "index.html").read_text()


WIDTH_PROBE = """<script>
window.addEventListener("load", () => {
  const page = document.documentElement, box = document.querySelector("div.wide");
  document.body.setAttribute("data-page", page.scrollWidth + " " + page.clientWidth);
  document.body.setAttribute("data-box", box.scrollWidth + " " + box.clientWidth);
});
</script>"""


def _widths_at_1280(page: pathlib.Path, tmp_path: pathlib.Path) -> dict[str, list[int]]:
    """(scroll width, client width) of the page and of its first table's wrapper."""
    probe = page.with_name(f".width-{page.name}")
    probe.write_text(page.read_text().replace("<head>", "<head>" + WIDTH_PROBE, 1))
    try:
        dom = subprocess.run(
            [
                CHROMIUM,
                "--headless",
                "--no-sandbox",
                "--disable-gpu",
                "--no-first-run",
                f"--user-data-dir={tmp_path / 'chromium-width'}",
                "--window-size=1280,900",
                "--virtual-time-budget=3000",
                "--dump-dom",
                probe.resolve().as_uri(),
            ],
            capture_output=True,
            text=True,
            timeout=120,
        ).stdout
    finally:
        probe.unlink()
    found = {k: re.search(rf'data-{k}="(\d+) (\d+)"', dom) for k in ("page", "box")}
    return {k: [int(g) for g in m.groups()] for k, m in found.items() if m}


@needs_chromium
def test_a_wide_table_scrolls_inside_the_page_at_1280_px(tmp_path):
    folder = make_sweep(tmp_path / "sweep")
    columns = [f"gsnbv.knob_number_{i}" for i in range(40)]
    (folder / "summary.md").write_text(
        "| "
        + " | ".join(columns)
        + " |\n|"
        + "---|" * 40
        + "\n| "
        + " | ".join(["0.5"] * 40)
        + " |\n"
    )
    html.write_index(folder)
    widths = _widths_at_1280(folder / "index.html", tmp_path)
    page, box = widths["page"], widths["box"]
    assert page[0] <= page[1], f"the page scrolls sideways: {page}"
    assert box[0] > box[1], f"the wide table does not scroll in its box: {box}"
