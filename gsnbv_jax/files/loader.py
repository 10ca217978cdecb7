"""The one loader of results files: decoded, parsed and checked against a schema.

Every results file a command reads back goes through ``load`` (or ``read_text`` for a
stored TOML file, which its own parser then checks): a run's ``parts/`` chunks,
``trials.csv``, ``views.csv``, ``manifest.json``, ``state.json``, ``study.json``,
``sessions.json``, a family's ``family.json``, a suite's ``manifest.json`` and
``progress.jsonl``. A file that is missing, not UTF-8, not CSV or JSON, or off its
schema (a column or key missing, unknown or repeated, a cell or value of the wrong
type or outside its vocabulary) is one line, ``ResultsFileError``: the file, the line
or key, what is wrong and the fix. The schemas live beside the code that writes the
files (``study.records``, ``study.folder``; scene curation's in ``curation.parse``);
this module holds only the machinery and imports nothing of the project, so every
layer may use it.

A CSV schema names every column it knows with its cell type. A column missing from a
file is allowed only where the schema documents what readers do without it
(``Table.optional``: files written before the column existed); an unknown column only
where the schema says what such a column is (``Table.other``: a sweep's swept values).

A results file may also be stored gzipped beside its name (``views.csv.gz`` for
``views.csv``): the committed GPU studies are, so that the repository stays under the GPU
machine's 64 MiB transfer limit. ``read_text`` reads either; ``present`` finds either.
"""

from __future__ import annotations

import contextlib
import contextvars
import csv
import dataclasses
import gzip
import io as _text_io
import json
import pathlib
import re
from collections.abc import Callable, Iterator, Mapping
from typing import Any


class ResultsFileError(ValueError):
    """A results file that cannot be read as its schema says: one line naming the file,
    the line or key, what is wrong and the fix."""

    def __init__(self, path, where: str, problem: str, fix: str):
        self.path, self.where, self.problem, self.fix = pathlib.Path(path), where, problem, fix
        super().__init__(f"{self.fault}; {fix}")

    @property
    def fault(self) -> str:
        """The message without its fix (for a notice that says what is done instead)."""
        return f"{self.path}: {self.where + ': ' if self.where else ''}{self.problem}"


# ---------------------------------------------------------------- text


def printable(text: str) -> str:
    """``text`` with each unprintable character escaped (a newline as \\n), so that a key
    taken from a user's file keeps an error message on one line."""
    return "".join(c if c.isprintable() else repr(c)[1:-1] for c in text)


GZ = ".gz"  # a results file stored compressed: NAME.gz beside NAME


def _gzipped(path: pathlib.Path) -> pathlib.Path:
    return path.with_name(path.name + GZ)


def present(path: pathlib.Path) -> pathlib.Path | None:
    """The file that holds ``path``'s contents: itself, or NAME.gz beside it; None if neither."""
    path = pathlib.Path(path)
    for candidate in (path, _gzipped(path)):
        if candidate.is_file():
            return candidate
    return None


def first_line(path: pathlib.Path) -> bytes:
    """A file's first line (e.g. a CSV header, to choose its schema), read from NAME.gz
    when only that exists; b"" where neither can be read (``load`` then says why)."""
    found = present(path)
    if found is None:
        return b""
    try:
        with (gzip.open if found.name.endswith(GZ) else open)(found, "rb") as handle:
            return handle.readline()
    except (OSError, EOFError):
        return b""


def read_text(path: pathlib.Path, fix: str) -> str:
    """A file's text (UTF-8), read from NAME.gz when only that exists; a missing or
    undecodable file names itself and the line."""
    path = pathlib.Path(path)
    found = present(path)
    if found is None:
        raise ResultsFileError(path, "", "missing", fix)
    try:
        data = found.read_bytes()
    except OSError as err:
        raise ResultsFileError(found, "", f"cannot be read ({err.strerror or err})", fix) from None
    if found.name.endswith(GZ):  # NAME.gz beside NAME, or a .gz named itself
        try:
            data = gzip.decompress(data)
        except (OSError, EOFError) as err:
            raise ResultsFileError(found, "", f"not a gzip file ({err})", fix) from None
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as err:
        line = data[: err.start].count(b"\n") + 1
        byte = data[err.start : err.start + 1].hex()
        problem = f"not UTF-8 text (byte 0x{byte} at offset {err.start})"
        raise ResultsFileError(path, f"line {line}", problem, fix) from None


# ---------------------------------------------------------------- CSV

# Column renames ``load`` applies to CSV headers inside ``renamed_columns``; none outside.
_RENAMED: contextvars.ContextVar[dict[str, str] | None] = contextvars.ContextVar(
    "gsnbv_jax.renamed_columns", default=None
)


@contextlib.contextmanager
def renamed_columns(mapping: dict[str, str]) -> Iterator[None]:
    """Within it, a CSV column named ``old`` is read as ``mapping[old]``: files written
    before a rename are read under today's names (the files are not changed)."""
    token = _RENAMED.set(dict(mapping))
    try:
        yield
    finally:
        _RENAMED.reset(token)


_INT = re.compile(r"-?[0-9]+")
_FLOAT = re.compile(r"[-+]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][-+]?[0-9]+)?|[-+]?(?:inf|nan)")


@dataclasses.dataclass(frozen=True)
class Cell:
    """A CSV cell's type: bool (true/false), int, float, name (not empty), text, or one of
    ``choices``; ``empty``: "" is allowed too (a float's NaN, a value not measured)."""

    kind: str
    empty: bool = False
    choices: tuple[str, ...] = ()

    def fault(self, text: str) -> str | None:
        if text == "" and (self.empty or self.kind == "text" or "" in self.choices):
            return None
        if self.kind == "bool":
            ok = text in ("true", "false")
            return None if ok else f"{text!r} is not true or false"
        if self.kind == "int":
            return None if _INT.fullmatch(text) else f"{text!r} is not an integer"
        if self.kind == "float":
            return None if _FLOAT.fullmatch(text) else f"{text!r} is not a number"
        if self.kind == "name":
            return None if text.strip() else "is empty"
        if self.kind == "choice":
            allowed = ", ".join(repr(c) for c in self.choices)
            return None if text in self.choices else f"{text!r} is not one of {allowed}"
        return None  # text


@dataclasses.dataclass(frozen=True)
class Table:
    """A CSV file's schema. ``columns``: every known column's cell type; ``required``:
    the columns every such file has; ``optional``: the columns a file may lack, each with
    what readers do without it; ``other``: the type of a column not in ``columns``
    (None: such a column is refused); ``exact``: exactly these columns (a file written
    by this version only, e.g. a ``parts/`` chunk)."""

    what: str
    columns: Mapping[str, Cell]
    required: tuple[str, ...]
    optional: Mapping[str, str] = dataclasses.field(default_factory=dict)
    other: Cell | None = None
    exact: tuple[str, ...] | None = None
    fix: str = "restore the file, or redo the run with --force"


def _header_fault(header: list[str], table: Table) -> tuple[str, str] | None:
    """(where, problem) of a header that breaks ``table``, else None."""
    seen: set[str] = set()
    for name in header:
        if name in seen:
            return "line 1", f"column {name!r} appears twice"
        seen.add(name)
    if table.exact is not None and set(header) != set(table.exact):
        missing = [c for c in table.exact if c not in seen]
        extra = [c for c in header if c not in table.exact]
        what = f"lacks {missing}" if missing else f"has unknown columns {extra}"
        return "line 1", f"{what} (not {table.what} of this version)"
    for name in table.required:
        if name not in seen:
            return "line 1", f"no column {name!r} ({table.what} has it)"
    for name in header:
        if name not in table.columns and table.other is None:
            return "line 1", f"unknown column {name!r} (not one of {table.what}'s)"
    return None


def _rows(path: pathlib.Path, text: str, table: Table) -> tuple[list[str], list[list[str]], list]:
    """(header, rows, line numbers) of a CSV text, each row as long as the header."""
    reader = csv.reader(_text_io.StringIO(text, newline=""))
    try:
        header = next(reader, None)
        if header is None:
            raise ResultsFileError(path, "", "empty (no header line)", table.fix)
        rename = _RENAMED.get() or {}
        header = [rename.get(h, h) for h in header]
        rows, lines = [], []
        for cells in reader:
            if not cells:
                continue  # a blank line
            if len(cells) != len(header):
                problem = f"{len(cells)} cells, the header has {len(header)}"
                raise ResultsFileError(path, f"line {reader.line_num}", problem, table.fix)
            rows.append(cells)
            lines.append(reader.line_num)
    except csv.Error as err:
        where = f"line {reader.line_num}"
        raise ResultsFileError(path, where, f"not CSV ({err})", table.fix) from None
    return header, rows, lines


def load_csv(path: pathlib.Path, table: Table, fix: str | None = None) -> list[dict]:
    """A CSV file's rows (dicts of strings, in the file's column order), checked against
    ``table``; ``fix`` overrides the schema's fix in the message."""
    table = table if fix is None else dataclasses.replace(table, fix=fix)
    text = read_text(path, table.fix)
    header, rows, lines = _rows(pathlib.Path(path), text, table)
    bad = _header_fault(header, table)
    if bad is not None:
        raise ResultsFileError(path, bad[0], bad[1], table.fix)
    for j, name in enumerate(header):
        cell = table.columns.get(name, table.other)
        for value in {r[j] for r in rows}:
            problem = cell.fault(value)
            if problem is not None:
                line = next(n for r, n in zip(rows, lines, strict=True) if r[j] == value)
                raise ResultsFileError(path, f"line {line}, column {name}", problem, table.fix)
    return [dict(zip(header, r, strict=True)) for r in rows]


def read_csv(path: pathlib.Path, fix: str = "restore the file") -> list[dict]:
    """Any CSV file's rows, decoded and parsed but without a schema (a derived file such
    as points.csv)."""
    table = Table("a CSV file", {}, (), other=Cell("text"), fix=fix)
    return load_csv(path, table)


# ---------------------------------------------------------------- JSON

Check = Callable[[Any], str | None]  # None: the value is fine; else what is wrong


def _show(value: Any) -> str:
    text = json.dumps(value, default=str)
    return text if len(text) <= 40 else text[:37] + "..."


def of_type(*types: type, name: str) -> Check:
    def check(value: Any) -> str | None:
        ok = isinstance(value, types) and not (isinstance(value, bool) and bool not in types)
        return None if ok else f"must be {name}, got {_show(value)}"

    return check


STR = of_type(str, name="a string")
INT = of_type(int, name="an integer")
NUMBER = of_type(int, float, name="a number")
BOOL = of_type(bool, name="true or false")
OBJECT = of_type(dict, name="an object")
LIST = of_type(list, name="a list")


def optional(check: Check) -> Check:
    """``check``, or null."""
    return lambda value: None if value is None else check(value)


def one_of(*choices: Any) -> Check:
    def check(value: Any) -> str | None:
        allowed = ", ".join(json.dumps(c) for c in choices)
        return None if value in choices else f"must be one of {allowed}, got {_show(value)}"

    return check


def list_of(item: Check) -> Check:
    def check(value: Any) -> str | None:
        if not isinstance(value, list):
            return f"must be a list, got {_show(value)}"
        for i, entry in enumerate(value):
            problem = item(entry)
            if problem is not None:
                return f"[{i}]{'' if problem.startswith(('[', '.')) else ': '}{problem}"
        return None

    return check


@dataclasses.dataclass(frozen=True)
class Doc:
    """A JSON object's schema: ``keys`` it must have and ``optional`` ones it may have,
    each with its check; other keys are allowed (a manifest grows)."""

    what: str
    keys: Mapping[str, Check]
    optional: Mapping[str, Check] = dataclasses.field(default_factory=dict)
    fix: str = "restore the file, or redo the run with --force"

    def __call__(self, value: Any) -> str | None:
        """What is wrong with ``value``, its key first (".scenes[2].file: ..."), or None."""
        if not isinstance(value, dict):
            return f"must be an object ({self.what}), got {_show(value)}"
        for key in self.keys:
            if key not in value:
                return f".{key}: missing ({self.what} has it)"
        for key, check in {**self.keys, **self.optional}.items():
            problem = check(value[key]) if key in value else None
            if problem is not None:
                return f".{key}{'' if problem.startswith(('[', '.')) else ': '}{problem}"
        return None


def _fault(path, problem: str, fix: str, line: int | None = None) -> ResultsFileError:
    """A Doc's problem (".key: what") as an error naming the key (and the line)."""
    at = f"line {line}, " if line is not None else ""
    if problem.startswith((".", "[")):
        key, _, what = problem.partition(": ")
        return ResultsFileError(path, f"{at}key {key.lstrip('.')}", what, fix)
    return ResultsFileError(path, at.removesuffix(", "), problem, fix)


def _parse_json(path, text: str, fix: str, line: int | None = None) -> Any:
    try:
        return json.loads(text)
    except json.JSONDecodeError as err:
        at = f"line {line if line is not None else err.lineno}"
        raise ResultsFileError(path, at, f"not JSON ({err.msg})", fix) from None


def load_json(path: pathlib.Path, doc: Doc | None = None, fix: str | None = None) -> Any:
    """A JSON file's value, checked against ``doc`` (None: any JSON)."""
    fix = fix or (doc.fix if doc is not None else "restore the file")
    value = _parse_json(path, read_text(path, fix), fix)
    problem = doc(value) if doc is not None else None
    if problem is not None:
        raise _fault(path, problem, fix)
    return value


def load_jsonl(
    path: pathlib.Path, record: Doc, header: Doc | None = None, fix: str | None = None
) -> list[Any]:
    """A JSON-lines file's records (each line one JSON object), the first checked against
    ``header`` where one is given, every other against ``record``; blank lines skipped."""
    fix = fix or record.fix
    out = []
    for n, line in enumerate(read_text(path, fix).splitlines(), start=1):
        if not line.strip():
            continue
        value = _parse_json(path, line, fix, n)
        check = header if header is not None and not out else record
        problem = check(value)
        if problem is not None:
            raise _fault(path, problem, fix, n)
        out.append(value)
    return out
