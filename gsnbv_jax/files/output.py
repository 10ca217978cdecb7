"""Results files: atomic writes, images, manifests (DESIGN.md "Results")."""

from __future__ import annotations

import csv
import hashlib
import importlib.metadata
import io as _bytes_io
import json
import math
import os
import pathlib
import platform
import subprocess
import sys
import tempfile
from typing import Any

import cv2
import jax
import mujoco
import numpy as np

from gsnbv_jax import backend
from gsnbv_jax.files import loader


def _file_mode() -> int:
    umask = os.umask(0)
    os.umask(umask)
    return 0o666 & ~umask


FILE_MODE = _file_mode()  # what open() would give a new file: 0644 under the usual umask


class OutputError(ValueError):
    """An output folder that cannot be written."""


def prepare_out_dir(path: str | os.PathLike) -> pathlib.Path:
    """Create ``path`` (and parents) and check it is writable, before any compute."""
    out = pathlib.Path(path)
    try:
        out.mkdir(parents=True, exist_ok=True)
        probe = tempfile.NamedTemporaryFile(dir=out, prefix=".probe-", delete=True)
        probe.close()
    except OSError as err:
        raise OutputError(f"--out {out}: cannot write there ({err.strerror or err})") from None
    return out


def atomic_write_bytes(path: pathlib.Path, data: bytes) -> None:
    """Write to a temporary name and rename, so a killed run leaves no half file."""
    path = pathlib.Path(path)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(data)
        os.chmod(tmp, FILE_MODE)  # mkstemp makes 0600; results are for everyone to read
        os.replace(tmp, path)
    except BaseException:
        pathlib.Path(tmp).unlink(missing_ok=True)
        raise


def atomic_write_text(path: pathlib.Path, text: str) -> None:
    atomic_write_bytes(path, text.encode())


def _jsonable(value: Any) -> Any:
    if isinstance(value, dict):
        return {str(k): _jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_jsonable(v) for v in value]
    if isinstance(value, (np.generic, np.ndarray)) or hasattr(value, "__array__"):
        arr = np.asarray(value)
        return arr.item() if arr.ndim == 0 else arr.tolist()
    return value


def write_json(path: pathlib.Path, payload: dict) -> None:
    atomic_write_text(path, json.dumps(_jsonable(payload), indent=2, sort_keys=False) + "\n")


def sha256_file(path: pathlib.Path) -> str:
    """Hex sha256 of a file's bytes (a record names the exact scene it ran on)."""
    return hashlib.sha256(pathlib.Path(path).read_bytes()).hexdigest()


def write_png(path: pathlib.Path, image: np.ndarray) -> None:
    """PNG from an RGB (H, W, 3) or grey (H, W) uint8/uint16 image."""
    img = np.asarray(image)
    if img.ndim == 3:
        img = img[..., ::-1]  # OpenCV writes BGR
    ok, buf = cv2.imencode(".png", img)
    if not ok:
        raise OutputError(f"could not encode {path}")
    atomic_write_bytes(path, buf.tobytes())


def git_commit() -> str:
    """The checkout's commit (+ "-dirty"), or $GSNBV_GIT_COMMIT where there is no git
    history (the GPU machine receives a bare copy of the working tree)."""
    if os.environ.get("GSNBV_GIT_COMMIT"):
        return os.environ["GSNBV_GIT_COMMIT"]
    try:
        here = pathlib.Path(__file__).resolve().parent
        out = subprocess.run(
            ["git", "rev-parse", "HEAD"], cwd=here, capture_output=True, text=True, timeout=10
        )
        dirty = subprocess.run(
            ["git", "status", "--porcelain", "--untracked-files=no"],
            cwd=here,
            capture_output=True,
            text=True,
            timeout=10,
        )
        commit = out.stdout.strip()
        if out.returncode != 0 or len(commit) != 40:
            return "unknown"
        return commit + ("-dirty" if dirty.stdout.strip() else "")
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def package_versions(names) -> dict[str, str | None]:
    """Installed versions of the named distributions (None where absent)."""
    out: dict[str, str | None] = {}
    for name in names:
        try:
            out[name] = importlib.metadata.version(name)
        except importlib.metadata.PackageNotFoundError:
            out[name] = None
    return out


_VECTOR_ISAS = ("avx512f", "avx2", "avx", "sse4_2")  # best first


def host_cpu() -> dict[str, str]:
    """The host CPU's model and its widest vector instruction set. XLA compiles a CPU
    program for the host it runs on, so two hosts may differ in a result's last digits;
    a manifest names the host so such a difference can be told apart from a change."""
    fields: dict[str, str] = {}
    try:
        for line in pathlib.Path("/proc/cpuinfo").read_text().splitlines():
            name, _, value = line.partition(":")
            fields.setdefault(name.strip(), value.strip())  # the first processor's
    except OSError:  # not Linux
        pass
    flags = set(fields.get("flags", "").split())
    return {
        "cpu_model": fields.get("model name") or platform.processor(),
        "cpu_vector_isa": next((isa for isa in _VECTOR_ISAS if isa in flags), ""),
    }


def environment() -> dict[str, Any]:
    """Versions, the device and the host CPU, for manifests and benchmark files."""
    devices = jax.devices()
    return {
        "python": sys.version.split()[0],
        "platform": platform.platform(),
        "jax": jax.__version__,
        "mujoco": mujoco.__version__,
        "numpy": np.__version__,
        "backend": backend.platform(),
        "device_kind": devices[0].device_kind,
        "device_count": len(devices),
        "cpu_count": os.cpu_count(),
        **host_cpu(),
        "git_commit": git_commit(),
    }


def manifest(command: list[str] | str, **fields: Any) -> dict[str, Any]:
    return {
        "command": command if isinstance(command, str) else " ".join(command),
        "git_commit": git_commit(),
        **environment(),
        **fields,
    }


def write_npz(path: pathlib.Path, arrays: dict[str, np.ndarray]) -> None:
    """np.savez_compressed, written atomically."""
    buf = _bytes_io.BytesIO()
    np.savez_compressed(buf, **arrays)
    atomic_write_bytes(path, buf.getvalue())


# CSV cells: lowercase true/false, floats to 6 significant digits, NaN as empty.
def _cell(v):
    if isinstance(v, (bool, np.bool_)):
        return "true" if v else "false"
    if isinstance(v, (float, np.floating)):
        return "" if math.isnan(float(v)) else f"{float(v):.6g}"
    return v


def csv_text(rows: list[dict], fields: tuple[str, ...]) -> str:
    buf = _bytes_io.StringIO()
    writer = csv.DictWriter(buf, fieldnames=list(fields), extrasaction="raise", lineterminator="\n")
    writer.writeheader()
    for row in rows:
        writer.writerow({k: _cell(row.get(k, "")) for k in fields})
    return buf.getvalue()


# Reading is the loader's (files/loader.py): every results file is checked on read.
renamed_columns = loader.renamed_columns


def read_json(path: pathlib.Path) -> Any:
    """A JSON file's value (no schema); a missing or malformed file is one line naming it."""
    return loader.load_json(path)


def read_csv(path: pathlib.Path) -> list[dict]:
    """A CSV file's rows (no schema: a derived file such as points.csv); a results file
    with a schema is read through ``loader.load_csv``."""
    return loader.read_csv(path)
