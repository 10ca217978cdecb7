"""``index.html``: one static page per folder (study, sweep, run, scene) and a page
setting two study folders side by side, from the folder's files only.

The pages are self-contained: the style is inline, there is no script, and every
image and data file is a relative link, so a folder copied anywhere (or opened from
an archive) shows the same page with no server and no network.
"""

from __future__ import annotations

import csv
import html
import json
import os
import pathlib
from collections.abc import Iterable

from gsnbv_jax.curation import scene_stats
from gsnbv_jax.files import loader, output
from gsnbv_jax.study import records, single, spec

INDEX_FILE = "index.html"
COMPARE_FILE = "index.html"

STYLE = """
body { font-family: system-ui, sans-serif; margin: 1.5em auto; max-width: 1200px;
       padding: 0 1em; color: #222; }
h1 { font-size: 1.5em; } h2 { font-size: 1.2em; border-bottom: 1px solid #ccc; }
table { border-collapse: collapse; margin: 0.5em 0 1em; font-size: 0.9em; }
th, td { border: 1px solid #bbb; padding: 0.2em 0.5em; text-align: left;
         vertical-align: top; }
th { background: #eee; }
tr.differ td { background: #fff3c4; } td.d { background: #ffd27a; font-weight: bold; }
.wide { overflow-x: auto; max-width: 100%; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
code, pre { font-family: ui-monospace, monospace; font-size: 0.85em; }
pre { background: #f6f6f6; padding: 0.5em; overflow-x: auto; white-space: pre-wrap; }
figure { display: inline-block; margin: 0.5em; vertical-align: top; }
figure img { max-width: 100%; border: 1px solid #ddd; }
figcaption { font-size: 0.85em; color: #555; }
.views figure { max-width: 48%; } .views img { max-width: 100%; }
.side { display: flex; gap: 1em; } .side > div { flex: 1; min-width: 0; }
.side img { max-width: 100%; }
.note { color: #555; font-size: 0.9em; }
"""

# The manifest's entries a reader looks for first, in this order.
MANIFEST_FIRST = (
    "command",
    "git_commit",
    "created",
    "device_kind",
    "backend",
    "device_count",
    "python",
    "jax",
    "mujoco",
    "numpy",
    "platform",
    "preset",
)


def esc(value) -> str:
    return html.escape(str(value), quote=True)


def link(path: str) -> str:
    """A relative link, its characters quoted for an attribute (no scheme, no host)."""
    return esc(pathlib.PurePosixPath(path).as_posix())


def page(title: str, body: Iterable[str]) -> str:
    return (
        "<!DOCTYPE html>\n<html lang='en'>\n<head>\n<meta charset='utf-8'>\n"
        f"<title>{esc(title)}</title>\n<style>{STYLE}</style>\n</head>\n<body>\n"
        f"<h1>{esc(title)}</h1>\n" + "\n".join(body) + "\n</body>\n</html>\n"
    )


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def table(
    header: list[str],
    rows: list[list],
    row_classes: list[str] | None = None,
    marked: set[tuple[int, int]] | None = None,
) -> str:
    """An HTML table (scrolling sideways when wide); numeric cells right-aligned, the
    (row, column) cells in ``marked`` highlighted."""
    out = [
        "<div class='wide'><table>",
        "<tr>" + "".join(f"<th>{esc(h)}</th>" for h in header) + "</tr>",
    ]
    marked = marked or set()
    for i, row in enumerate(rows):
        cls = f" class='{row_classes[i]}'" if row_classes and row_classes[i] else ""
        cells = []
        for j, c in enumerate(row):
            kinds = (["num"] if _is_number(str(c)) else []) + (["d"] if (i, j) in marked else [])
            attr = f" class='{' '.join(kinds)}'" if kinds else ""
            cells.append(f"<td{attr}>{esc(c)}</td>")
        out.append(f"<tr{cls}>{''.join(cells)}</tr>")
    out.append("</table></div>")
    return "\n".join(out)


def _cells(line: str) -> list[str]:
    return [c.strip() for c in line.strip().strip("|").split("|")]


def markdown_tables(text: str) -> list[tuple[list[str], list[list[str]]]]:
    """Every pipe table of a Markdown text as (header, rows)."""
    tables, lines = [], text.splitlines()
    i = 0
    while i < len(lines):
        if lines[i].lstrip().startswith("|") and i + 1 < len(lines):
            sep = _cells(lines[i + 1])
            if sep and all(set(c) <= set("-: ") and c for c in sep):
                header, rows = _cells(lines[i]), []
                i += 2
                while i < len(lines) and lines[i].lstrip().startswith("|"):
                    rows.append(_cells(lines[i]))
                    i += 1
                tables.append((header, rows))
                continue
        i += 1
    return tables


def markdown(text: str) -> str:
    """Our tables' Markdown as HTML: headings, pipe tables, paragraphs (no inline markup
    beyond code spans, which the tables do not use)."""
    out, lines, i = [], text.splitlines(), 0
    para: list[str] = []

    def flush():
        if para:
            out.append(f"<p class='note'>{esc(' '.join(para))}</p>")
            para.clear()

    while i < len(lines):
        line = lines[i]
        stripped = line.strip()
        if stripped.startswith("#"):
            flush()
            level = min(len(stripped) - len(stripped.lstrip("#")) + 1, 4)
            out.append(f"<h{level}>{esc(stripped.lstrip('#').strip())}</h{level}>")
            i += 1
        elif stripped.startswith("|"):
            flush()
            block = []
            while i < len(lines) and lines[i].strip().startswith("|"):
                block.append(lines[i])
                i += 1
            for header, rows in markdown_tables("\n".join(block)):
                out.append(table(header, rows))
        elif not stripped:
            flush()
            i += 1
        else:
            para.append(stripped)
            i += 1
    flush()
    return "\n".join(out)


def csv_table(path: pathlib.Path, limit: int | None = None) -> str:
    rows = list(csv.reader(loader.read_text(path, "restore the file").splitlines()))
    if not rows:
        return "<p class='note'>(empty)</p>"
    header, body = rows[0], rows[1:]
    note = ""
    if limit is not None and len(body) > limit:
        note = (
            f"<p class='note'>first {limit} of {len(body)} rows; all in "
            f"<a href='{link(path.name)}'>{esc(path.name)}</a></p>"
        )
        body = body[:limit]
    return table(header, body) + note


def _value_cell(value) -> str:
    if isinstance(value, dict | list):
        flat = json.dumps(value)
        if len(flat) <= 90:
            return f"<code>{esc(flat)}</code>"
        return f"<pre>{esc(json.dumps(value, indent=1))}</pre>"
    return esc(value)


def key_values(record: dict, first: Iterable[str] = (), notes: dict | None = None) -> str:
    """A two- (or three-) column table of a JSON record, the ``first`` keys on top."""
    keys = [k for k in first if k in record] + [k for k in record if k not in first]
    head = "<tr><th>entry</th><th>value</th>" + ("<th>what it is</th>" if notes else "") + "</tr>"
    out = ["<div class='wide'><table>", head]
    for key in keys:
        note = f"<td>{esc(notes.get(key, ''))}</td>" if notes else ""
        out.append(f"<tr><th>{esc(key)}</th><td>{_value_cell(record[key])}</td>{note}</tr>")
    out.append("</table></div>")
    return "\n".join(out)


def figure(src: str, caption: str | None = None, alt: str | None = None) -> str:
    caption = caption if caption is not None else pathlib.PurePosixPath(src).name
    return (
        f"<figure><a href='{link(src)}'><img src='{link(src)}' alt='{esc(alt or caption)}'>"
        f"</a><figcaption>{esc(caption)}</figcaption></figure>"
    )


def files_list(folder: pathlib.Path, names: Iterable[str]) -> str:
    found = (loader.present(folder / n) for n in names)
    present = [p.name for p in found if p is not None]
    if not present:
        return ""
    items = "".join(f"<li><a href='{link(n)}'>{esc(n)}</a></li>" for n in present)
    return f"<h2>Files</h2>\n<ul>{items}</ul>"


def _pngs(folder: pathlib.Path, first: Iterable[str] = ()) -> list[str]:
    names = [n for n in first if (folder / n).is_file()]
    return names + sorted(p.name for p in folder.glob("*.png") if p.name not in names)


def _md_section(folder: pathlib.Path, name: str) -> str:
    path = folder / name
    return markdown(path.read_text()) if path.is_file() else ""


def study_page(folder: pathlib.Path, manifest: dict) -> str:
    """A study or a sweep folder."""
    kind = manifest.get("kind", "sweep" if (folder / "sweep.toml").is_file() else "study")
    body = []
    if kind == "study":
        body += [
            _md_section(folder, name)
            for name in ("table3.md", "suite_table.md", "detection.md", "table2.md")
        ]
    else:
        body += [_old_names_note(folder), _md_section(folder, "summary.md")]
        if (folder / "points.csv").is_file():
            body += ["<h2>Points (points.csv)</h2>", csv_table(folder / "points.csv", limit=500)]
    figures = _pngs(folder, manifest.get("figures", []))
    if figures:
        body += ["<h2>Figures</h2>", "".join(figure(n) for n in figures)]
    body += ["<h2>Manifest</h2>", key_values(manifest, MANIFEST_FIRST)]
    body.append(
        files_list(
            folder,
            (
                "manifest.json",
                "trials.csv",
                "views.csv",
                "points.csv",
                "table3.md",
                "suite_table.md",
                "detection.md",
                "table2.md",
                "summary.md",
                "sweep.toml",
                "state.json",
                "sessions.json",
            ),
        )
    )
    return page(_study_title(folder, manifest, kind), body)


def _study_title(folder: pathlib.Path, manifest: dict, kind: str) -> str:
    # Every study's spec is named "study": its folder names it (and its suite, if any).
    if kind != "study":
        return f"Sweep {manifest.get('name') or folder.resolve().name}"
    suite = (manifest.get("suite") or {}).get("name")
    return f"Study {folder.resolve().name}" + (f" (suite {suite})" if suite else "")


def _old_names_note(folder: pathlib.Path) -> str:
    """Says which old flat knob names a stored sweep file uses and how they were read."""
    path = folder / "sweep.toml"
    text = loader.read_text(path, records.STORED_SWEEP_FIX) if path.is_file() else ""
    mapped = spec.old_names(text)
    if not mapped:
        return ""
    names = ", ".join(f"{old} as {new}" for old, new in mapped)
    return (
        "<p class='note'>sweep.toml names knobs by their old flat names, read through the "
        f"alias table (each knob's former name): {esc(names)}; the file is kept as it "
        "was.</p>"
    )


def run_page(folder: pathlib.Path) -> str:
    meta = output.read_json(folder / single.RUN_FILE)
    row = output.read_json(folder / single.TRIAL_FILE)
    views = records.read_views(folder / single.VIEWS_CSV)
    body = ["<h2>Trial (trial.json)</h2>", key_values(row)]
    if (folder / "top_down.png").is_file():
        body += ["<h2>From above</h2>", figure("top_down.png")]
    if (folder / "replay.gif").is_file():
        body.append(figure("replay.gif", "replay.gif: every view beside the path so far"))
    body.append("<h2>Views</h2>")
    if views:
        header = list(views[0])
        body.append(table(header, [[v.get(h, "") for h in header] for v in views]))
    shown = []
    for v in views:
        name = f"view_{int(v['view']):02d}.png"
        if (folder / name).is_file():
            unoccluded = v.get("unoccluded_rate", v.get("unoccluded", ""))
            caption = (
                f"view {v['view']}: s_pick {_short(v.get('s_pick', ''))}, unoccluded "
                f"{_short(unoccluded)} (contour C green, ring R magenta)"
            )
            shown.append(figure(name, caption))
    body.append(f"<div class='views'>{''.join(shown)}</div>")
    body += ["<h2>Run record (run.json)</h2>", key_values(meta, MANIFEST_FIRST)]
    body.append(
        files_list(folder, (single.TRIAL_FILE, single.RUN_FILE, single.VIEWS_CSV, "path.xml"))
    )
    title = f"Run: {meta.get('planner')} on {meta.get('scene')}, seed {meta.get('seed')}"
    return page(title, body)


def scene_page(folder: pathlib.Path) -> str:
    meta = output.read_json(folder / scene_stats.SCENE_FILE)
    stats_path = folder / scene_stats.STATS_FILE
    stats = output.read_json(stats_path) if stats_path.is_file() else {}
    notes = stats.pop("fields", None) or scene_stats.FIELDS
    body = ["<h2>Statistics (stats.json)</h2>", key_values(stats, notes=notes)]
    images = _pngs(folder, ("overlay.png", "rgb.png", "labels.png", "depth_preview.png"))
    captions = {
        "overlay.png": "contour C green, ring R magenta, occluding ring pixels orange, "
        "estimated fruit axis cyan",
        "labels.png": "avocado red, peduncle yellow, background geoms grey (one shade per "
        "geom), no return black",
        "depth.png": "z-depth, uint16 millimetres (0 = no return)",
    }
    body += ["<h2>Images</h2>", "".join(figure(n, f"{n}: {captions.get(n, '')}") for n in images)]
    oracle_csv = folder / scene_stats.ORACLE_FILE
    if oracle_csv.is_file():
        body += [
            f"<h2>Oracle views on the true ring ({scene_stats.ORACLE_FILE})</h2>",
            csv_table(oracle_csv, limit=400),
        ]
    body += ["<h2>Scene record (scene.json)</h2>", key_values(meta, MANIFEST_FIRST)]
    body.append(files_list(folder, (scene_stats.STATS_FILE, scene_stats.SCENE_FILE)))
    return page(f"Scene {meta.get('scene')}", body)


def _short(text) -> str:
    """A number to 3 decimals (anything else as it is)."""
    try:
        return f"{float(text):.3f}"
    except (TypeError, ValueError):
        return str(text)


def folder_page(folder: pathlib.Path) -> str:
    """The page of any folder kind ``gsnbv report`` reads."""
    if (folder / single.TRIAL_FILE).is_file():
        return run_page(folder)
    if (folder / scene_stats.SCENE_FILE).is_file():
        return scene_page(folder)
    if (folder / "manifest.json").is_file():
        return study_page(folder, loader.load_json(folder / "manifest.json", records.MANIFEST))
    raise output.OutputError(f"{folder}: not a run, scene, study or sweep folder")


def write_index(folder: pathlib.Path) -> str:
    """Write ``folder/index.html``; returns its name."""
    folder = pathlib.Path(folder)
    output.atomic_write_text(folder / INDEX_FILE, folder_page(folder))
    return INDEX_FILE


# Table III's columns that name a row (the rest are compared).
KEY_COLUMNS = ("scene", "planner")


def _table3(folder: pathlib.Path) -> tuple[list[str], list[list[str]]]:
    path = folder / "table3.md"
    if not path.is_file():
        raise output.OutputError(f"{folder}: no table3.md (not a study folder?)")
    tables = markdown_tables(path.read_text())
    if not tables:
        raise output.OutputError(f"{path}: no table in it")
    return tables[0]


def compare_rows(a: pathlib.Path, b: pathlib.Path):
    """Table III of two studies joined on (scene, planner): (header, rows, classes,
    marked), each row the key then A's and B's values of every other column; a row is
    ``differ`` when any value differs or one study lacks it, and ``marked`` holds the
    (row, column) cells of each differing pair."""
    (head_a, rows_a), (head_b, rows_b) = _table3(a), _table3(b)
    keys_a = [h for h in head_a if h in KEY_COLUMNS]
    values = [h for h in head_a if h not in KEY_COLUMNS]
    values += [h for h in head_b if h not in KEY_COLUMNS and h not in values]

    def by_key(header, rows):
        out = {}
        for r in rows:
            cell = dict(zip(header, r, strict=False))
            out[tuple(cell.get(k, "") for k in keys_a)] = (header, r)
        return out

    ia, ib = by_key(head_a, rows_a), by_key(head_b, rows_b)
    header = [*keys_a]
    cols_a = [j for j, h in enumerate(head_a) if h not in KEY_COLUMNS]
    cols_b = [j for j, h in enumerate(head_b) if h not in KEY_COLUMNS]
    for j in cols_a:
        header += [f"{head_a[j]} (A)", f"{head_a[j]} (B)"]
    rows, classes, marked = [], [], set()
    for key in list(ia) + [k for k in ib if k not in ia]:
        ra = ia.get(key, (head_a, None))[1]
        rb = ib.get(key, (head_b, None))[1]
        row = list(key)
        differ = ra is None or rb is None
        for n, j in enumerate(cols_a):
            va = ra[j] if ra is not None and j < len(ra) else "—"
            jb = cols_b[n] if n < len(cols_b) else None
            vb = rb[jb] if rb is not None and jb is not None and jb < len(rb) else "—"
            if va != vb:
                differ = True
                marked |= {(len(rows), len(row)), (len(rows), len(row) + 1)}
            row += [va, vb]
        rows.append(row)
        classes.append("differ" if differ else "")
    return header, rows, classes, marked


def _rel(target: pathlib.Path, start: pathlib.Path) -> str:
    return pathlib.PurePath(os.path.relpath(target.resolve(), start.resolve())).as_posix()


def compare_page(a: pathlib.Path, b: pathlib.Path, out_dir: pathlib.Path) -> str:
    header, rows, classes, marked = compare_rows(a, b)
    n_differ = sum(1 for c in classes if c)
    body = [
        f"<p>A: <a href='{link(_rel(a / INDEX_FILE, out_dir))}'>{esc(a)}</a><br>"
        f"B: <a href='{link(_rel(b / INDEX_FILE, out_dir))}'>{esc(b)}</a></p>",
        "<h2>Table III, A beside B</h2>",
        f"<p class='note'>{n_differ} of {len(rows)} rows differ (marked); rows are matched "
        "on scene and planner; the values that differ are highlighted.</p>",
        table(header, rows, classes, marked),
    ]
    manifests = [loader.load_json(f / "manifest.json", records.MANIFEST) for f in (a, b)]
    body.append("<h2>Manifests</h2>")
    body.append(
        "<div class='side'>"
        + "".join(
            f"<div><h3>{label}</h3>{key_values(m, MANIFEST_FIRST)}</div>"
            for label, m in zip(("A", "B"), manifests, strict=True)
        )
        + "</div>"
    )
    names = [n for n in _pngs(a, manifests[0].get("figures", [])) if (b / n).is_file()]
    names += [n for n in _pngs(b, manifests[1].get("figures", [])) if n not in names]
    if names:
        body.append("<h2>Figures</h2>")
    for name in names:
        cells = []
        for label, folder in (("A", a), ("B", b)):
            if (folder / name).is_file():
                cells.append(
                    f"<div>{figure(_rel(folder / name, out_dir), f'{label}: {name}')}</div>"
                )
            else:
                cells.append(f"<div><p class='note'>{label}: no {esc(name)}</p></div>")
        body.append(f"<div class='side'>{''.join(cells)}</div>")
    return page(f"Compare {a.resolve().name} with {b.resolve().name}", body)


def write_compare(a: pathlib.Path, b: pathlib.Path, out_dir: pathlib.Path) -> pathlib.Path:
    """Write ``out_dir/index.html`` setting studies ``a`` and ``b`` side by side."""
    a, b, out_dir = pathlib.Path(a), pathlib.Path(b), pathlib.Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / COMPARE_FILE
    output.atomic_write_text(path, compare_page(a, b, out_dir))
    return path
