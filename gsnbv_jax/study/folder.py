"""A run's output folder: claimed for one spec, filled by atomic parts, resumable.

Every finished chunk of trials goes to ``parts/`` (trial rows and view rows, each
file written atomically) before the next chunk runs, so a killed run resumes where
it stopped; ``state.json`` says which spec the folder belongs to, and a folder of
another spec is refused unless ``force``. ``sessions.json`` keeps one record per
invocation that ran trials (compile and run times, groups).
"""

from __future__ import annotations

import pathlib
import shutil
from collections.abc import Callable

from gsnbv_jax.files import loader, output
from gsnbv_jax.files.loader import STR, Doc, ResultsFileError
from gsnbv_jax.study import records

STATE_FILE = "state.json"  # what this folder is a run of (kind, name, spec hash, preset)
LEGACY_STATE_FILE = "sweep_state.json"  # sweep folders written before the one driver
SESSIONS_FILE = "sessions.json"
PARTS = "parts"
VIEW_PART_SUFFIX = ".views.csv"


class FolderStateError(ValueError):
    """An output folder holding a different run (refused unless --force)."""


def state_of(spec) -> dict:
    return {"kind": spec.kind, "name": spec.name, "hash": spec.text_hash, "preset": spec.preset}


_CLAIM_FIX = "use --force to discard what the folder holds, or another --out"
STATE = Doc(
    "a folder's state",
    keys={"kind": STR, "name": STR, "hash": STR},
    optional={"preset": loader.optional(STR)},
    fix=_CLAIM_FIX,
)
LEGACY_STATE = Doc(  # only sweeps wrote it, with no kind
    "a sweep folder's state", keys={"name": STR, "hash": STR, "preset": STR}, fix=_CLAIM_FIX
)
SESSIONS = Doc(
    "a folder's sessions",
    keys={"sessions": loader.list_of(loader.OBJECT)},
    fix="delete it (only the recorded timings of earlier sessions are lost)",
)


def read_state(out_dir: pathlib.Path) -> dict | None:
    if (out_dir / STATE_FILE).is_file():
        return loader.load_json(out_dir / STATE_FILE, STATE)
    if (out_dir / LEGACY_STATE_FILE).is_file():
        return {"kind": "sweep", **loader.load_json(out_dir / LEGACY_STATE_FILE, LEGACY_STATE)}
    return None


def prepare_folder(spec, text: str, spec_file: str, out_dir: pathlib.Path, force: bool) -> None:
    """Claim ``out_dir`` for ``spec``; refuse a folder of another run unless ``force``.

    Call it only once every input is checked: a refused run must leave no claim.
    """
    out_dir = claim_folder(out_dir, state_of(spec), force)
    output.atomic_write_text(out_dir / spec_file, text)


# What a folder of no state.json holds, by the file each command writes.
MARKERS = (
    ("trial.json", "a `gsnbv run` trial"),
    ("scene.json", "a `gsnbv scene` record"),
    ("sweep.toml", "a sweep"),
    ("study.json", "a study"),
    ("progress.jsonl", "a scene suite"),
    ("manifest.json", "a study or a sweep"),
    ("family.json", "a scene family"),
)
KIND_NAMES = {
    "study": "a study",
    "sweep": "a sweep",
    "run": "a `gsnbv run` trial",
    "scene": "a `gsnbv scene` record",
    "family": "a scene family",
    "compare": "a `gsnbv report --compare` page",
    "suite": "a scene suite",
    "scenes": "scene files",
}


def holds(out_dir: pathlib.Path, old: dict | None) -> str:
    """What a folder holds, in words, for a refusal."""
    if old is not None:
        kind, name, preset = old.get("kind"), old.get("name"), old.get("preset")
        what = KIND_NAMES.get(kind, f"a {kind} run")
        said = [*([name] if name != kind else []), *([f"preset {preset}"] if preset else [])]
        return f"{what} ({', '.join(said)})" if said else what
    names = sorted(p.name for p in out_dir.iterdir() if not p.name.startswith("."))
    found = [(f, what) for f, what in MARKERS if f in names]
    return f"{found[0][1]} ({found[0][0]})" if found else f"{names[0]}, ..."


def claim_folder(
    out_dir: pathlib.Path,
    state: dict,
    force: bool,
    *,
    own: tuple[str, ...] = (),
    record: bool = True,
    flag: str = "--out",
    fix: str = "use --force to discard it, or another --out",
) -> pathlib.Path:
    """Make ``out_dir`` the folder of the run ``state`` names (kind, name, hash, preset).

    The same run's folder is kept (it resumes); any other non-empty folder is refused,
    saying what it holds, unless ``force``, which clears what runs wrote there. Every
    command that writes a results folder claims it here.

    ``state`` may name fewer keys: a folder whose state agrees on those is the same
    (``gsnbv replay`` writes into any `gsnbv run` folder). ``own``: the file patterns of
    a folder of this kind that records no state.json (``gsnbv build-scenes``' and
    ``build-suite``'s folders, a run folder from before folders were claimed): a folder
    holding only such files is the same. ``record``: write ``state`` as its state.json.
    ``flag`` and ``fix`` word the refusal.
    """
    out_dir = output.prepare_out_dir(out_dir)
    try:
        old = read_state(out_dir)
    except ResultsFileError:
        if not force:
            raise
        old = {"kind": "damaged"}  # cleared below
    files = [p for p in out_dir.iterdir() if not p.name.startswith(".")]
    same = old is not None and all(old.get(k) == v for k, v in state.items())
    if old is None and own and files:
        same = all(p.is_file() and any(p.match(g) for g in own) for p in files)
    if (old is not None or files) and not same:
        if not force:
            where = f"{flag} {out_dir}" if flag else str(out_dir)
            raise FolderStateError(f"{where}: {_refusal(out_dir, old, state, fix)}")
        clear_folder(out_dir)
    if record:
        output.write_json(out_dir / STATE_FILE, state)
        (out_dir / LEGACY_STATE_FILE).unlink(missing_ok=True)
    return out_dir


def _refusal(out_dir: pathlib.Path, old: dict | None, state: dict, fix: str) -> str:
    if old is None:
        return f"not empty: holds {holds(out_dir, None)}; {fix}"
    if old.get("kind") != state["kind"]:
        return f"holds {holds(out_dir, old)}, not {KIND_NAMES[state['kind']]}; {fix}"
    what = "preset" if old.get("hash") == state.get("hash") else f"{state['kind']} definition"
    said = ", ".join(
        [str(old.get("name")), *([f"preset {old['preset']}"] if old.get("preset") else [])]
    )
    return f"holds a run of a different {what} ({said}); {fix}"


def clear_folder(out_dir: pathlib.Path) -> None:
    """Remove what a run writes (its outputs and parts), nothing else."""
    shutil.rmtree(out_dir / PARTS, ignore_errors=True)
    shutil.rmtree(out_dir / "family", ignore_errors=True)
    for pattern in (
        "*.csv",
        "*.md",
        "*.png",
        "manifest.json",
        SESSIONS_FILE,
        STATE_FILE,
        LEGACY_STATE_FILE,
        "study.json",
        "sweep.toml",
        "family.json",
        # gsnbv run's and gsnbv scene's files, and the report page
        "trial.json",
        "run.json",
        "views.npz",
        "scene.json",
        "scene.npz",
        # a suite build's records (its scene files, as every *.xml, are kept)
        "progress.jsonl",
        "sessions.jsonl",
        "stats.json",
        "path.xml",
        "replay.gif",
        "index.html",
    ):
        for path in out_dir.glob(pattern):
            path.unlink()


def part_paths(out_dir: pathlib.Path, group: int, first_item: int) -> tuple[pathlib.Path, ...]:
    stem = f"g{group:03d}-{first_item:07d}"
    return out_dir / PARTS / f"{stem}.csv", out_dir / PARTS / f"{stem}{VIEW_PART_SUFFIX}"


def write_part(
    out_dir: pathlib.Path,
    group: int,
    trial_rows: list[dict],
    trial_fields,
    view_rows: list[dict],
    view_fields,
) -> None:
    """One finished chunk: views first, so a trial part always has its views."""
    (out_dir / PARTS).mkdir(exist_ok=True)
    trials_path, views_path = part_paths(out_dir, group, int(trial_rows[0]["item"]))
    output.atomic_write_text(views_path, records.csv_text(view_rows, view_fields))
    output.atomic_write_text(trials_path, records.csv_text(trial_rows, trial_fields))


def chunk_fix(path: pathlib.Path) -> str:
    """How to mend a damaged chunk by hand: re-run it."""
    stem = path.name.removesuffix(".csv")
    return (
        f"delete parts/{stem}.csv and parts/{stem}{VIEW_PART_SUFFIX}, then run the same "
        "command again (that chunk is re-run)"
    )


RowCheck = Callable[[dict], str | None]  # what is wrong with a trial row (None: fine)


def read_chunk(
    path: pathlib.Path, fields=None, view_fields=None, check: RowCheck | None = None
) -> tuple[list[dict], list[dict]]:
    """One chunk's trial rows and view rows, each file checked against its schema
    (``fields``: exactly these columns), each row by ``check``; every view row belongs to
    one of the chunk's trials."""
    fix = chunk_fix(path)
    rows = loader.load_csv(path, records.part_table(fields, views=False), fix)
    view_path = path.with_name(path.name.removesuffix(".csv") + VIEW_PART_SUFFIX)
    views = loader.load_csv(view_path, records.part_table(view_fields, views=True), fix)
    items: set[str] = set()
    for row in rows:
        if row["item"] in items:
            raise ResultsFileError(path, f"item {row['item']}", "appears twice", fix)
        items.add(row["item"])
        problem = check(row) if check is not None else None
        if problem is not None:
            raise ResultsFileError(path, f"item {row['item']}", problem, fix)
    stray = next((v["item"] for v in views if v["item"] not in items), None)
    if stray is not None:
        problem = f"a view of item {stray}, which {path.name} has no trial of"
        raise ResultsFileError(view_path, "", problem, fix)
    return rows, views


def read_parts(
    out_dir: pathlib.Path,
    fields=None,
    view_fields=None,
    check: RowCheck | None = None,
    on_damaged: Callable[[pathlib.Path, ResultsFileError], None] | None = None,
) -> tuple[dict[int, dict], dict[int, list[dict]]]:
    """Trial rows and view rows already written, by item id (finished chunks only), each
    chunk checked (``read_chunk``). A damaged chunk raises its one line, or, given
    ``on_damaged``, is handed to it and left out (its trials count as not run)."""
    trials: dict[int, dict] = {}
    views: dict[int, list[dict]] = {}
    for path in sorted((out_dir / PARTS).glob("*.csv")):
        if path.name.endswith(VIEW_PART_SUFFIX):
            continue
        try:
            rows, view_rows = read_chunk(path, fields, view_fields, check)
        except ResultsFileError as err:
            if on_damaged is None:
                raise
            on_damaged(path, err)
            continue
        for row in rows:
            trials[int(row["item"])] = row
        for row in view_rows:
            views.setdefault(int(row["item"]), []).append(row)
    return trials, views


def drop_chunk(path: pathlib.Path) -> None:
    """Remove a chunk's two files, its trials first: a views file alone is left out, as
    after a kill between ``write_part``'s two writes."""
    path.unlink(missing_ok=True)
    path.with_name(path.name.removesuffix(".csv") + VIEW_PART_SUFFIX).unlink(missing_ok=True)


def read_sessions(out_dir: pathlib.Path) -> list[dict]:
    path = out_dir / SESSIONS_FILE
    return loader.load_json(path, SESSIONS)["sessions"] if path.is_file() else []


def append_session(out_dir: pathlib.Path, session: dict) -> None:
    output.write_json(out_dir / SESSIONS_FILE, {"sessions": [*read_sessions(out_dir), session]})


def remove_parts(out_dir: pathlib.Path) -> None:
    shutil.rmtree(out_dir / PARTS, ignore_errors=True)
