"""Files that may be stored gzipped beside their name: ``NAME.gz`` holds ``NAME``.

The committed GPU studies' ``views.csv`` and the frozen suites' scene files are stored
this way (``gzip -n -9``, so the bytes do not depend on when a file was packed): the GPU
machine takes a working tree of at most 64 MiB. A reader asks for ``NAME`` and gets its
contents from whichever of the two exists; the sha256 a manifest records is always that
of the contents, so packing a file changes no record. This module holds only that rule;
``study.loader`` (results files) and ``sim.scene`` (scene files) say what a missing or
broken file means to their users.
"""

from __future__ import annotations

import gzip
import pathlib

GZ = ".gz"


def gzipped(path: pathlib.Path) -> pathlib.Path:
    """Where ``path`` is stored when it is stored compressed: NAME.gz beside it."""
    path = pathlib.Path(path)
    return path.with_name(path.name + GZ)


def present(path: pathlib.Path) -> pathlib.Path | None:
    """The file that holds ``path``'s contents: itself, or NAME.gz beside it; None if neither."""
    path = pathlib.Path(path)
    for candidate in (path, gzipped(path)):
        if candidate.is_file():
            return candidate
    return None


def read_bytes(path: pathlib.Path) -> bytes:
    """``path``'s contents, decompressed from NAME.gz when only that exists.

    Raises FileNotFoundError when neither exists, and gzip.BadGzipFile (an OSError) or
    EOFError for a NAME.gz that is not a whole gzip file."""
    path = pathlib.Path(path)
    try:
        return path.read_bytes()
    except FileNotFoundError:
        if not gzipped(path).is_file():
            raise
    return gzip.decompress(gzipped(path).read_bytes())


def logical(path: pathlib.Path) -> pathlib.Path:
    """The name a stored file is read by: NAME for NAME.gz, the path itself otherwise."""
    path = pathlib.Path(path)
    return path.with_name(path.name.removesuffix(GZ)) if path.name.endswith(GZ) else path


def files_in(folder: pathlib.Path, pattern: str) -> list[pathlib.Path]:
    """The files of ``folder`` matching ``pattern`` (e.g. ``*.xml``), each by its logical
    name whether it is stored plain or as NAME.gz, once each, in name order."""
    folder = pathlib.Path(folder)
    found = {*folder.glob(pattern), *(logical(p) for p in folder.glob(pattern + GZ))}
    return sorted(found)
