"""What a run would do and roughly how long it would take, without running it.

``gsnbv sweep FILE --dry-run`` prints the points, the trials (points x scenes x seeds),
the compiles (one per group of points sharing their static values, ``SweepSpec.group_key``)
and a time estimate, and writes nothing. The estimate comes from the rates that earlier
runs on the same device recorded (``rates.json`` beside the compile cache, written by
``record`` after every run): each planner and preset's last compile time and run time
per trial. The compile figure is the slowest compile seen (a cold one); a compile the
persistent cache already holds is a load of seconds.
"""

from __future__ import annotations

import dataclasses
import json
import pathlib

import jax

from gsnbv_jax import backend
from gsnbv_jax.curation.parse import read_family
from gsnbv_jax.files import loader, output
from gsnbv_jax.study import compile_cache, folder, records
from gsnbv_jax.study.spec import SweepSpec, value_label

RATES_FILE = "rates.json"


def device_kind() -> str:
    return jax.devices()[0].device_kind


def _key(device: str, preset: str, planner: str) -> str:
    return f"{device} | {preset} | {planner}"


def read_rates() -> dict:
    path = compile_cache.cache_dir() / RATES_FILE
    if not path.is_file():
        return {}
    try:
        return json.loads(path.read_text())
    except (OSError, json.JSONDecodeError):
        return {}  # a damaged rates file only loses the estimate


def _write_rates(rates: dict) -> None:
    path = compile_cache.cache_dir()
    path.mkdir(parents=True, exist_ok=True)
    output.write_json(path / RATES_FILE, rates)


def record(preset: str, groups: list[dict]) -> None:
    """Store each group's compile time (the slowest seen) and its latest run time a trial
    (a session's group records)."""
    rates = read_rates()
    device = device_kind()
    for g in groups:
        if not g.get("trials"):
            continue
        key = _key(device, preset, g["planner"])
        # The slowest compile seen: a cache load (seconds) must not hide a cold compile.
        cold = max(float(g["compile_s"]), rates.get(key, {}).get("compile_s", 0.0))
        rates[key] = {
            "compile_s": round(cold, 2),
            "run_s_per_trial": float(g["run_s"]) / int(g["trials"]),
            "trials": int(g["trials"]),
        }
    _write_rates(rates)


ORACLE = "ring oracle"  # its rates' key (no planner's name has a space)
# Measured (issue 25): the paper preset's ring oracle of ``gsnbv scene`` on 2 CPU cores,
# about 13 minutes for the 440 views (the arm reaches most), compile included.
CPU_PAPER_ORACLE_S_PER_VIEW = 1.8


def record_oracle(preset: str, views: int, seconds: float) -> None:
    """Store a ring oracle's time a view (compile included) for ``oracle_estimate``."""
    if views <= 0:
        return
    rates = read_rates()
    rates[_key(device_kind(), preset, ORACLE)] = {"s_per_view": seconds / views, "views": views}
    _write_rates(rates)


def oracle_estimate(preset: str, views: int) -> str:
    """How long ``views`` ring oracle views should take here, in words: from the rate an
    earlier oracle recorded on this device, else the measured 2-core CPU figure at the
    paper preset, else no figure (the progress bar's ETA tells after its first batch)."""
    device = device_kind()
    rate = read_rates().get(_key(device, preset, ORACLE), {}).get("s_per_view")
    where = f"from an earlier oracle on {device}"
    if rate is None and preset == "paper" and backend.on_cpu():
        rate, where = CPU_PAPER_ORACLE_S_PER_VIEW, "as measured on 2 CPU cores"
    if rate is None:
        return f"no earlier oracle on {device} at preset {preset} to estimate from"
    seconds = rate * views
    minutes = seconds / 60
    took = f"{seconds:.0f} s" if seconds < 90 else f"{minutes:.{1 if minutes < 10 else 0}f} min"
    return f"about {took} ({rate:.2f} s a view, {where})"


@dataclasses.dataclass(frozen=True)
class Plan:
    trials: int
    done: int  # trials already in the output folder (a resumed run skips them)
    compiles: int
    compile_s: float | None  # None: no rate recorded on this device for some group
    run_s: float | None
    missing: tuple[str, ...]  # planners without a recorded rate


def n_scenes(spec: SweepSpec) -> int:
    fam = spec.scenes.family
    count = len(spec.scenes.groups) + len(spec.scenes.files)
    if fam is None:
        return count
    if fam.directory:
        meta = pathlib.Path(fam.directory) / "family.json"
        if meta.is_file():
            return count + len(read_family(meta.parent)["scenes"])
    return count + fam.count  # generated at run time; a family may keep fewer


def _done(out_dir: pathlib.Path) -> int:
    """Trials already in ``out_dir``: its parts, or its trials.csv once assembled."""
    if (out_dir / folder.PARTS).is_dir():
        # a damaged chunk counts as not run: the run drops it and runs its trials again
        return len(folder.read_parts(out_dir, on_damaged=lambda path, err: None)[0])
    if loader.present(out_dir / "trials.csv"):
        return len(records.read_trials(out_dir / "trials.csv"))
    return 0


def plan(spec: SweepSpec, out_dir: pathlib.Path) -> Plan:
    scenes = n_scenes(spec)
    per_point = scenes * spec.trials
    total = per_point * len(spec.points)
    done = _done(out_dir)
    groups: dict[tuple, list] = {}
    for point in spec.points:
        groups.setdefault(spec.group_key(point), []).append(point)
    rates, device = read_rates(), device_kind()
    compile_s = run_s = 0.0
    missing = []
    for key, points in groups.items():
        rate = rates.get(_key(device, spec.preset, key[0]))
        if rate is None:
            missing.append(key[0])
            continue
        compile_s = max(compile_s, rate["compile_s"])  # groups compile in parallel
        run_s += rate["run_s_per_trial"] * per_point * len(points)
    left = (total - done) / total if total else 0.0
    known = not missing
    return Plan(
        trials=total,
        done=done,
        compiles=len(groups),
        compile_s=compile_s if known else None,
        run_s=run_s * left if known else None,
        missing=tuple(sorted(set(missing))),
    )


def describe(spec: SweepSpec, out_dir: pathlib.Path) -> list[str]:
    """The dry run's lines: the points, the counts and the estimate."""
    p = plan(spec, out_dir)
    axes = [a.name for a in spec.axes]
    lines = [
        f"sweep {spec.name}: preset {spec.preset}, {len(spec.points)} points x "
        f"{n_scenes(spec)} scenes x {spec.trials} seeds = {p.trials} trials, "
        f"{p.compiles} compile{'s' if p.compiles != 1 else ''}",
        "  point  planner  " + "  ".join(axes),
    ]
    for point in spec.points:
        values = dict(point.values)
        cells = "  ".join(str(value_label(values[a])) for a in axes if a in values)
        lines.append(f"  {point.index:>5}  {point.planner:<7}  {cells}")
    if p.done:
        lines.append(f"already in {out_dir}: {p.done} of {p.trials} trials (a run resumes)")
    device = device_kind()
    if p.compile_s is None:
        lines.append(
            f"no estimate: no earlier run of {', '.join(p.missing)} at preset {spec.preset} "
            f"recorded on this device ({device}); any bench or sweep records one"
        )
    else:
        total = p.compile_s + p.run_s
        lines.append(
            f"estimate on {device} from earlier runs here: compile up to {p.compile_s:.0f} s "
            f"(the slowest compile seen; seconds where the compile cache holds it), run "
            f"{p.run_s:.0f} s; about {total / 60:.1f} min in all"
        )
    lines.append("dry run: nothing was run or written")
    return lines
