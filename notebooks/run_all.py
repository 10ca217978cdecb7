"""Execute the notebooks top to bottom with nbclient and save their outputs in place.

    .venv/bin/python notebooks/run_all.py          # QUICK mode (GSNBV_QUICK=1), as committed
    .venv/bin/python notebooks/run_all.py --full   # paper preset, full counts (long on a CPU)
    .venv/bin/python notebooks/run_all.py --no-save 03_batch_and_jax.ipynb   # check one
    .venv/bin/python notebooks/run_all.py --warm   # reuse the compile cache (faster, but the
                                                   # saved timings are then cache loads)

Each notebook runs in a fresh ``python3`` kernel of this interpreter, with the
notebooks folder as its working directory. Two lanes run at once (``--jobs``): XLA
compiles on one core, so on a 2-core machine two kernels finish in about half the
time; within a lane notebooks run in order, so 04 finds the trial program 03
compiled in the persistent compilation cache. By default that cache starts empty (a
fresh temporary folder), so the saved outputs' compile times are real compiles, as a
clean checkout pays them; ``--warm`` uses ``.jax_cache/`` (or
``$JAX_COMPILATION_CACHE_DIR``) instead, and the timings then say "loaded from the
compile cache".
"""

from __future__ import annotations

import argparse
import asyncio
import os
import pathlib
import sys
import tempfile
import time

HERE = pathlib.Path(__file__).resolve().parent
NOTEBOOKS = (
    "01_scene_and_view.ipynb",
    "02_one_trial.ipynb",
    "03_batch_and_jax.ipynb",
    "04_sweeps.ipynb",
)
# Lanes of about equal length (QUICK, 2 cores: 02 ~95 s; 01 + 03 + 04 ~100 s); a lane's
# notebooks run in order, so 04 reuses the trial program 03 compiled.
LANES = (
    ("02_one_trial.ipynb",),
    ("01_scene_and_view.ipynb", "03_batch_and_jax.ipynb", "04_sweeps.ipynb"),
)
CELL_TIMEOUT_S = 1800


def _lanes(names: list[str], jobs: int) -> list[list[str]]:
    """Split ``names`` into at most ``jobs`` ordered lanes, keeping LANES' pairing."""
    if jobs <= 1:
        return [names]
    lanes = [[n for n in lane if n in names] for lane in LANES]
    rest = [n for n in names if not any(n in lane for lane in LANES)]
    lanes = [lane for lane in lanes if lane] + [[n] for n in rest]
    while len(lanes) > jobs:  # fold the shortest lanes together
        lanes.sort(key=len)
        lanes = [lanes[0] + lanes[1], *lanes[2:]]
    return lanes


async def _execute_one(path: pathlib.Path, save: bool, timeout: int) -> tuple[object, float]:
    import nbformat
    from nbclient import NotebookClient

    nb = nbformat.read(path, as_version=4)
    client = NotebookClient(
        nb,
        kernel_name="python3",
        timeout=timeout,
        resources={"metadata": {"path": str(path.parent)}},
    )
    t0 = time.perf_counter()
    try:
        await client.async_execute()
    finally:
        seconds = time.perf_counter() - t0
        if save:
            nbformat.write(nb, path)
    return nb, seconds


async def _execute(
    paths: list[pathlib.Path], save: bool, jobs: int, timeout: int, log
) -> dict[str, Outcome]:
    results: dict[str, Outcome] = {}

    async def lane(names: list[str]) -> None:
        for name in names:
            path = next(p for p in paths if p.name == name)
            log(f"start {name}")
            try:
                nb, seconds = await _execute_one(path, save, timeout)
            except Exception as err:  # noqa: BLE001 - reported per notebook, others go on
                results[name] = (None, err)
                log(f"FAILED {name}: {type(err).__name__}: {str(err)[-2000:]}")
                continue
            results[name] = (nb, seconds)
            log(f"done {name} in {seconds:.1f} s")

    await asyncio.gather(*(lane(names) for names in _lanes([p.name for p in paths], jobs)))
    return results


Outcome = tuple[object, "float | BaseException"]  # (notebook, seconds) or (None, the error)


def run(
    names=NOTEBOOKS,
    quick: bool = True,
    save: bool = True,
    jobs: int = 2,
    timeout: int = CELL_TIMEOUT_S,
    log=print,
    cold: bool = True,
) -> dict[str, Outcome]:
    """Execute notebooks (names in this folder); returns {name: (notebook, seconds or error)}.

    ``cold``: every kernel gets one fresh, empty compilation cache."""
    paths = [HERE / n for n in names]
    for path in paths:
        if not path.is_file():
            raise FileNotFoundError(f"no notebook {path}")
    os.environ["GSNBV_QUICK"] = "1" if quick else "0"  # inherited by every kernel
    if cold:
        os.environ["JAX_COMPILATION_CACHE_DIR"] = tempfile.mkdtemp(prefix="gsnbv-notebooks-xla-")
    return asyncio.run(_execute(paths, save, jobs, timeout, log))


def main() -> int:
    ap = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument("names", nargs="*", default=list(NOTEBOOKS), help="notebooks to run")
    ap.add_argument("--full", action="store_true", help="paper preset and full counts")
    ap.add_argument("--no-save", action="store_true", help="execute without writing outputs")
    ap.add_argument("--jobs", type=int, default=2, help="notebooks run at once (default 2)")
    ap.add_argument(
        "--warm", action="store_true", help="use the persistent compile cache (timings: loads)"
    )
    args = ap.parse_args()
    t0 = time.perf_counter()
    results = run(
        [pathlib.Path(n).name for n in args.names],
        quick=not args.full,
        save=not args.no_save,
        jobs=args.jobs,
        cold=not args.warm,
    )
    failed = [n for n, (_, r) in results.items() if isinstance(r, BaseException)]
    summary = f"{len(results) - len(failed)} of {len(results)} notebooks ran in "
    summary += f"{time.perf_counter() - t0:.1f} s"
    print(summary + (f"; failed: {', '.join(failed)}" if failed else ""))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
