"""The ``gsnbv`` command line: scene, run, bench, report, replay, sweep, family, build-scenes."""

from __future__ import annotations

import dataclasses
import hashlib
import json
import os
import pathlib
import sys
import time
from importlib.metadata import version
from typing import Annotated

# MuJoCo picks its GL backend from MUJOCO_GL when it is imported, so this comes before
# any import that reaches mujoco; headless EGL unless the user chose another.
os.environ.setdefault("MUJOCO_GL", "egl")

import jax  # noqa: E402
import typer  # noqa: E402
from tqdm import tqdm  # noqa: E402

from gsnbv_jax import backend, presets, runner  # noqa: E402
from gsnbv_jax.curation import families, scene_stats  # noqa: E402
from gsnbv_jax.curation import oracle as oracle_mod  # noqa: E402
from gsnbv_jax.curation import suite as suite_mod  # noqa: E402
from gsnbv_jax.files import loader, output  # noqa: E402
from gsnbv_jax.files.output import OutputError  # noqa: E402
from gsnbv_jax.perception import components  # noqa: E402
from gsnbv_jax.planners import catalog  # noqa: E402
from gsnbv_jax.sim import canopy, paper  # noqa: E402
from gsnbv_jax.sim import scene as scene_mod  # noqa: E402
from gsnbv_jax.sim.scene import SceneError  # noqa: E402
from gsnbv_jax.study import (  # noqa: E402
    compile_cache,
    driver,
    estimate,
    folder,
    records,
    single,
    spec,
    workers,
)
from gsnbv_jax.viz import (  # noqa: E402
    figures,
    html,
    trial_figures,
)
from gsnbv_jax.viz import replay as replay_mod  # noqa: E402
from gsnbv_jax.viz import scene as scene_figures  # noqa: E402
from gsnbv_jax.viz import sweep as sweep_figures  # noqa: E402
from gsnbv_jax.viz.rgb import RgbUnavailable  # noqa: E402

# Typer vendors click; its exception base is reached through a public subclass.
SENSOR_HELP = (
    "sensing model, depth sensor and detector together: ideal (the paper's noise model), "
    "realistic or a plugin's (docs/scores.md, Sensing models)"
)
_CLICK_ERROR = next(c for c in typer.BadParameter.__mro__ if c.__name__ == "ClickException")

app = typer.Typer(
    add_completion=False,
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    help=f"{', '.join(catalog.title_of(n) for n in catalog.default_planners())} as a JAX batch "
    "evaluator.",
)


# The built-in planners in the paper's order (the registry's table): the defaults.
DEFAULT_PLANNERS = catalog.default_planners()
PROGRAM = "gsnbv"  # the command's name (pyproject's [project.scripts]), not a planner's


def _command_line() -> str:
    """The command as typed, for the manifests (``python -m gsnbv_jax`` reads as it)."""
    return " ".join([PROGRAM, *sys.argv[1:]])


class UserError(Exception):
    """Bad input: printed as one line, exit status 2."""


def _version(value: bool) -> None:
    if value:
        print(f"gsnbv_jax {version('gsnbv_jax')}")
        raise typer.Exit()


@app.callback()
def _root(
    show_version: Annotated[
        bool,
        typer.Option("--version", callback=_version, is_eager=True, help="print the version"),
    ] = False,
    cache: Annotated[
        bool,
        typer.Option(
            "--cache/--no-cache",
            help="keep compiled programs in $XDG_CACHE_HOME/gsnbv_jax (or "
            "JAX_COMPILATION_CACHE_DIR), so a second run loads instead of compiling",
        ),
    ] = True,
) -> None:
    """GS-NBV, GNBV and SC-NBVP as a JAX batch evaluator."""
    compile_cache.enable(cache)


def _scene_arg(group: int | None, scene_file: pathlib.Path | None):
    """(the loaded scene, its MJCF file) from --group or --scene."""
    if scene_file is not None and group is not None:
        raise UserError("give either --group or --scene, not both")
    if scene_file is not None:
        return scene_mod.load_scene(scene_file), scene_file
    if group not in (1, 2):
        raise UserError(f"--group must be 1 or 2, got {group}")
    return scene_mod.load_paper_scene(group), scene_mod.paper_scene_path(group)


def _scene_files(paths: list[pathlib.Path]) -> list[pathlib.Path]:
    """--scene values: files, or folders whose .xml files are taken in name order."""
    files = []
    for path in paths:
        if path.is_dir():
            found = sorted(path.glob("*.xml"))
            if not found:
                raise UserError(f"--scene {path}: a folder with no .xml file")
            files += found
        else:
            files.append(path)
    return files


def _programs_loaded(manifest: dict) -> str:
    """The note ", N programs loaded ready-compiled" where the last session loaded any (their
    trace and compile skipped: gsnbv_jax.executables)."""
    sessions = manifest.get("sessions") or [{}]
    loaded = (sessions[-1].get("compile_cache") or {}).get("programs_loaded", 0)
    return f", {loaded} programs loaded ready-compiled (no trace)" if loaded else ""


def _device() -> str:
    return "cpu" if backend.on_cpu() else "gpu"


def _stamped(stem: str) -> pathlib.Path:
    """A new folder under the git-ignored runs/ (committed results take an explicit --out)."""
    return pathlib.Path("runs") / f"{time.strftime('%Y%m%d-%H%M%S')}-{stem}"


def _claim(out, kind: str, name: str, preset: str, force: bool, scene_file, **what):
    """``out`` claimed for one scene or run command (bench's and sweep's check): the same
    command's folder is rewritten; any other result is refused unless --force."""
    definition = {"scene_sha256": output.sha256_file(scene_file), **what}  # preset: its own key
    text = json.dumps(definition, sort_keys=True)
    state = {"kind": kind, "name": name, "hash": hashlib.sha256(text.encode()).hexdigest()}
    return folder.claim_folder(out, {**state, "preset": preset}, force)


@app.command()
def scene(
    group: Annotated[int | None, typer.Option(help="paper scene group: 1 or 2")] = None,
    scene_file: Annotated[pathlib.Path | None, typer.Option("--scene", help="an MJCF file")] = None,
    out: Annotated[
        pathlib.Path | None,
        typer.Option(help="output folder (default runs/scene-<name>[-quick])"),
    ] = None,
    quick: Annotated[bool, typer.Option(help="the quick preset (320 px)")] = False,
    oracle: Annotated[
        bool | None,
        typer.Option(
            "--oracle/--no-oracle",
            help="score every view of the true picking ring (oracle_views.csv; default: "
            "on at the quick preset, off at the paper's, where it takes minutes)",
        ),
    ] = None,
    force: Annotated[bool, typer.Option(help="discard other results in --out")] = False,
) -> None:
    """Render a scene's initial view; write stats.json, its arrays and depth/label/RGB PNGs."""
    if group is None and scene_file is None:
        group = 1
    loaded, path = _scene_arg(group, scene_file)
    preset = presets.of_flag(quick)
    oracle_on = quick if oracle is None else oracle
    stem = f"scene-{loaded.name}{'-quick' if quick else ''}"
    out_dir = _claim(out or pathlib.Path("runs") / stem, "scene", loaded.name, preset, force, path)
    _announce_scene(loaded.name, preset, oracle_on)
    bar = _OracleBar(preset)
    t0 = time.perf_counter()
    try:
        stats = scene_stats.write_scene_record(
            loaded,
            path,
            out_dir,
            preset,
            _command_line(),
            oracle_on,
            on_reachable=bar.start,
            progress=bar.update,
            ring=oracle_mod.TRUE_RING,  # a scene's oracle is on the true picking ring (SPEC §8)
        )
    finally:
        bar.close()
    took = time.perf_counter() - t0
    if oracle_on:
        estimate.record_oracle(preset, bar.views, bar.seconds())
    print(f"computed in {took:.1f} s (compile and run)", flush=True)
    for key, value in stats.items():
        if not isinstance(value, list | dict):
            print(f"{key}: {value}")
    print("drawing the images ...", flush=True)
    drawn = [*scene_figures.write_scene_figures(out_dir), html.write_index(out_dir)]
    files = ["stats.json", *(["oracle_views.csv"] if oracle_on else []), "scene.json", "scene.npz"]
    print(f"wrote {out_dir}/{', '.join(files + drawn)}")


def _announce_scene(name: str, preset: str, oracle_on: bool) -> None:
    """What ``gsnbv scene`` compiles, and the oracle's estimate where it is off."""
    what = (
        "the renderer, the perception and the ring oracle"
        if oracle_on
        else "the renderer and the perception"
    )
    print(f"compiling {what} for {name} ({preset} preset): {COMPILE_NOTE} ...", flush=True)
    ring = oracle_mod.TRUE_RING
    if not oracle_on:
        print(
            f"the ring oracle is off ({ring.points} ring views, "
            f"{estimate.oracle_estimate(preset, ring.points)}); --oracle computes it",
            flush=True,
        )


class _OracleBar:
    """The ring oracle's estimate, then a bar over its views (``gsnbv scene``)."""

    def __init__(self, preset: str):
        self.preset, self.views, self.bar, self.t0 = preset, 0, None, None

    def start(self, views: int) -> None:
        self.views, self.t0 = views, time.perf_counter()
        print(
            f"ring oracle: {views} reachable views to render and score, "
            f"{estimate.oracle_estimate(self.preset, views)} ...",
            flush=True,
        )
        self.bar = tqdm(total=views, unit="view", desc="ring oracle", dynamic_ncols=True)

    def update(self, k: int) -> None:
        if self.bar is not None:
            self.bar.update(k)

    def seconds(self) -> float:
        return time.perf_counter() - self.t0 if self.t0 is not None else 0.0

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


@app.command()
def run(
    planner: Annotated[
        str,
        typer.Option(help=f"a registered planner: {', '.join(DEFAULT_PLANNERS)} or a plugin's"),
    ] = DEFAULT_PLANNERS[0],
    group: Annotated[int | None, typer.Option(help="paper scene group: 1 or 2")] = None,
    scene_file: Annotated[pathlib.Path | None, typer.Option("--scene", help="an MJCF file")] = None,
    seed: Annotated[int, typer.Option(help="trial seed")] = 0,
    quick: Annotated[bool, typer.Option(help="the quick preset (320 px, 6 mm)")] = False,
    noise: Annotated[bool, typer.Option(help="sensor noise on (docs/scores.md)")] = True,
    sensor: Annotated[str, typer.Option(help=SENSOR_HELP)] = "ideal",
    out: Annotated[pathlib.Path | None, typer.Option(help="output folder")] = None,
    force: Annotated[bool, typer.Option(help="discard other results in --out")] = False,
) -> None:
    """Run one trial; record it (trial.json, views.csv, run.json, views.npz), then draw
    every view and a top-down map from those files (`gsnbv report DIR` redraws them)."""
    if planner not in catalog.registry():
        raise UserError(
            f"--planner must be one of {', '.join(catalog.planner_names())}, got {planner!r}"
        )
    spec.check_seed(seed, "--seed")
    if group is None and scene_file is None:
        group = 1
    loaded, path = _scene_arg(group, scene_file)
    if sensor not in components.sensing_names():
        names = ", ".join(components.sensing_names())
        raise UserError(f"--sensor must be one of {names}, got {sensor!r}")
    preset = presets.of_flag(quick)
    cfg = catalog.preset(preset, planner=planner, sensor=sensor, detector=sensor)
    if not noise:
        cfg = dataclasses.replace(cfg, params=cfg.params.replace(noise_on=0.0))
    name = f"{planner}-{loaded.name}-seed{seed}"
    what = {"planner": planner, "seed": seed, "noise": noise, "sensor": sensor}
    out_dir = _claim(out or _stamped(name), "run", name, preset, force, path, **what)
    command = _command_line()
    print(
        f"compiling {planner} for one trial on {loaded.name} ({preset} preset): {COMPILE_NOTE} ...",
        flush=True,
    )
    row, took = single.write_run(loaded, path, cfg, seed, out_dir, command, preset)
    print(
        f"compile {took['compile_s']:.1f} s, run {took['run_s']:.1f} s; drawing the views ...",
        flush=True,
    )
    trial_figures.write_run_figures(out_dir)
    html.write_index(out_dir)
    verdict = "pickable view found" if row["success"] else f"failed ({row['failure_reason']})"
    print(
        f"{planner} on {loaded.name}, seed {seed}: {verdict} after {row['iterations']} "
        f"planning iterations; final unoccluded rate {row['final_unoccluded']:.3f}; "
        f"position error {row['pos_err_m']:.3f} m; axis error {row['axis_err_deg']:.1f} deg"
    )
    print(
        f"wrote {out_dir}/trial.json, views.csv, run.json, views.npz, view_*.png, top_down.png, "
        "index.html"
    )


def _csv_list(value: str, name: str, allowed=None) -> tuple[str, ...]:
    items = tuple(v.strip() for v in value.split(",") if v.strip())
    if not items:
        raise UserError(f"{name} must name at least one value")
    if allowed is not None:
        for item in items:
            if item not in allowed:
                raise UserError(f"{name}: {item!r} is not one of {', '.join(allowed)}")
    for i, item in enumerate(items):
        if item in items[:i]:
            raise UserError(f"{name}: {item!r} is given twice ({value}); name each once")
    return items


COMPILE_NOTE = "about a minute the first time on a CPU, loaded from the compile cache afterwards"
COMPILE_HINT = "minutes on a CPU with a cold compile cache, seconds from a warm one"


class _Progress(driver.Status):
    """What a run is doing, never silent for long: a count of the programs compiling
    (its clock ticking), then a tqdm bar over the trials whose ETA counts running trials
    only, then a line for each later step (never before the inputs are checked)."""

    def __init__(self, what: str):
        self.what = what
        self.initial = None
        self.bar = None
        self.programs = None

    def compiling(self, what: str, total: int, done: int = 0) -> None:
        self.close()
        print(f"{what} ({COMPILE_HINT}) ...", flush=True)
        self.programs = tqdm(
            total=total,
            initial=done,
            desc="compiling",
            unit="program",
            bar_format="{desc}: {n}/{total} programs [{elapsed}]",
            dynamic_ncols=True,
        )
        self.programs.refresh()  # shown now, not at the first tick

    def compiled(self, key) -> None:
        if self.programs is not None:
            self.programs.update(1)

    def tick(self) -> None:
        if self.programs is not None:
            self.programs.refresh()  # the elapsed time moves while a compile runs

    def phase(self, message: str) -> None:
        self.close()
        print(message, flush=True)

    def _close_programs(self) -> None:
        if self.programs is not None:
            self.programs.close()
            self.programs = None

    def __call__(self, n: int, total: int, label: str) -> None:
        if self.initial is None:  # the trials already in the folder, before compiling
            self.initial = n
            return
        self._close_programs()
        if self.bar is None:  # created as the first trial starts: its clock counts trials
            self.bar = tqdm(
                total=total,
                initial=self.initial,
                unit="trial",
                desc=self.what,
                dynamic_ncols=True,
            )
        if label:
            self.bar.set_postfix_str(label)
        self.bar.update(n)

    def write(self, line: str) -> None:
        bar = self.bar or self.programs
        (bar.write if bar is not None else print)(line)

    def close(self) -> None:
        self._close_programs()
        if self.bar is not None:
            self.bar.close()
            self.bar = None


def _draw_figures(
    kind: str, out_dir: pathlib.Path, run_spec, scenes: dict, seed: int | None = None
) -> list[str]:
    """The figures of a run folder, from its files; recorded in its manifest."""
    if kind == "study":
        drawn = figures.write_study_figures(out_dir, scenes, seed)
    else:
        drawn = sweep_figures.write_sweep_figures(run_spec, out_dir)
    manifest = loader.load_json(out_dir / "manifest.json", records.MANIFEST)
    manifest["figures"] = drawn
    output.write_json(out_dir / "manifest.json", manifest)
    return [*drawn, html.write_index(out_dir)]


def _run(run_spec, text: str, out_dir: pathlib.Path, force: bool, chunk: int, stages: bool):
    progress = _Progress(run_spec.name)
    try:
        return driver.run(
            run_spec,
            text,
            out_dir,
            _command_line(),
            force=force,
            chunk_size=chunk,
            time_stages=stages,
            progress=progress,
            log=progress.write,
            status=progress,
        )
    finally:
        progress.close()


# bench's longer options as types of their own, so that its signature fits on a screen.
_BenchPlanners = Annotated[str, typer.Option(help="comma-separated planners")]
_DEFAULT_PLANNER_LIST = ",".join(DEFAULT_PLANNERS)
_BenchSceneFiles = Annotated[
    list[pathlib.Path] | None,
    typer.Option(
        "--scene",
        help="MJCF files instead of the paper groups (repeat --scene, or name a folder "
        "of .xml files)",
    ),
]
_BenchSuite = Annotated[
    str | None,
    typer.Option(help="a built scene suite (suites/<name>/, docs/suites.md) instead"),
]
_BenchSceneCount = Annotated[
    int | None,
    typer.Option("--scenes", help="with --suite: its first N scenes (manifest order)"),
]
_BenchTrack = Annotated[
    str | None,
    typer.Option(help="with --suite: only the scenes of this track (docs/suites.md)"),
]
_BenchSuitesDir = Annotated[
    pathlib.Path,
    typer.Option(help="where suites are looked for first (then the package's suites/)"),
]
_BenchOut = Annotated[
    pathlib.Path | None,
    typer.Option(help="output folder (default runs/<time>-paper[-quick]-<cpu|gpu>)"),
]
_BenchVariant = Annotated[
    str,
    typer.Option(
        help="paper: the paper's text; authors: every flag of the authors' code on; "
        f"{', '.join(list(catalog.variants())[2:])}: a planner's own part of them "
        "(docs/planners.md)"
    ),
]
_BenchFigures = Annotated[
    bool,
    typer.Option(
        "--figures/--no-figures",
        help="draw the figures (off: tables only; `gsnbv report DIR` draws them later)",
    ),
]
_BenchDistributed = Annotated[
    bool, typer.Option(help="join a multi-process run through jax.distributed")
]


def _check_bench_flags(chunk: int, n_scenes, suite, scene_file, track) -> None:
    if chunk < 0:
        raise UserError(f"--chunk must be >= 0 (0 = automatic), got {chunk}")
    if n_scenes is not None and suite is None:
        raise UserError("--scenes needs --suite")
    if suite is not None and scene_file:
        raise UserError("give either --suite or --scene, not both")
    if track is not None and suite is None:
        raise UserError("--track needs --suite")


def _bench_scenes(groups: str, scene_file, suite, n_scenes, track, suites_dir, preset: str):
    """(the study's scenes, the shared knobs its suite sets): a built suite's scenes, the
    --scene files, or the paper groups."""
    if suite is not None:
        on = suite_mod.suite_study(suite, n_scenes, suites_dir, preset, track)
        scenes = spec.SceneSpec(
            files=on.files,
            oracle_s_pick=on.oracle_s_pick,
            strata=on.strata,
            suite=suite,
            strata_order=on.strata_order,
            tracks=on.tracks if any(on.tracks) else (),
            track_order=on.track_order if any(on.tracks) else (),
            oracle_preset=on.oracle_preset,
        )
        return scenes, on.params
    if scene_file:
        return spec.SceneSpec(files=tuple(str(f) for f in _scene_files(scene_file))), {}
    return spec.SceneSpec(
        groups=tuple(int(g) for g in _csv_list(groups, "--groups", ("1", "2")))
    ), {}


def _bench_report(study, out_dir: pathlib.Path, outcome: dict, suite, draw: bool) -> None:
    """Draw the figures (``draw``) and print the tables, the timings and what was written."""
    manifest = outcome["manifest"]
    loaded = {s.loaded.name: s.loaded for s in driver.load_scenes(study, out_dir, print)}
    if draw:
        print("drawing the figures ...", flush=True)
    drawn = _draw_figures("study", out_dir, study, loaded) if draw else []
    print((out_dir / "table3.md").read_text())
    if outcome["ran"] == 0:
        print(f"nothing left to do: all {manifest['trials']} trials are in {out_dir}")
    print(
        f"{manifest['trials']} trials on {manifest['device_kind']}: "
        f"compile {manifest['compile_wall_s']:.1f} s (traced and compiled in parallel threads; "
        f"{manifest['compile_s']:.1f} s of XLA compile summed), "
        f"batched run {manifest['run_s']:.1f} s, wall {manifest['wall_s']:.1f} s; "
        f"compile cache {manifest.get('compile_cache_state') or 'unrecorded'}"
        + _programs_loaded(manifest)
    )
    if suite is not None:
        print((out_dir / "suite_table.md").read_text())
    print(
        f"wrote {out_dir}/manifest.json, trials.csv, views.csv, table3.md, table2.md, "
        "detection.md"
        + (", suite_table.md" if suite is not None else "")
        + "".join(f", {f}" for f in drawn)
    )


@app.command()
def bench(
    quick: Annotated[bool, typer.Option(help="the quick preset (320 px, 6 mm voxels)")] = False,
    trials: Annotated[int, typer.Option(help="seeded trials per planner and scene")] = 10,
    planners: _BenchPlanners = _DEFAULT_PLANNER_LIST,
    groups: Annotated[str, typer.Option(help="comma-separated paper groups")] = "1,2",
    scene_file: _BenchSceneFiles = None,
    suite: _BenchSuite = None,
    n_scenes: _BenchSceneCount = None,
    track: _BenchTrack = None,
    suites_dir: _BenchSuitesDir = suite_mod.SUITES_DIR,
    out: _BenchOut = None,
    force: Annotated[bool, typer.Option(help="discard another run's results in --out")] = False,
    chunk: Annotated[int, typer.Option(help="trials per compiled call (0 = automatic)")] = 0,
    noise: Annotated[bool, typer.Option(help="sensor noise on (docs/scores.md)")] = True,
    variant: _BenchVariant = "paper",
    sensor: Annotated[str, typer.Option(help=SENSOR_HELP)] = "ideal",
    stages: Annotated[bool, typer.Option(help="time Table II's sub-processes")] = True,
    draw: _BenchFigures = True,
    distributed: _BenchDistributed = False,
    coordinator: Annotated[str, typer.Option(help="host:port of process 0")] = "127.0.0.1:12355",
    num_processes: Annotated[int, typer.Option(help="processes in the run")] = 1,
    process_id: Annotated[int, typer.Option(help="this process, 0 .. num-processes - 1")] = 0,
) -> None:
    """The paper's study: planners x groups x seeded trials, batched; tables and figures."""
    if distributed:
        runner.init_distributed(coordinator, num_processes, process_id)
    names = _csv_list(planners, "--planners", catalog.planner_names())
    _check_bench_flags(chunk, n_scenes, suite, scene_file, track)
    preset = presets.of_flag(quick)
    scenes, suite_params = _bench_scenes(
        groups, scene_file, suite, n_scenes, track, suites_dir, preset
    )
    variants = catalog.variants()
    if variant not in variants:
        raise UserError(f"--variant must be one of {', '.join(variants)}, got {variant!r}")
    study, text = spec.study_spec(
        names,
        scenes,
        trials,
        preset,
        noise,
        static=variants[variant],
        sensor=sensor,
        params=suite_params,
    )
    stem = f"suite-{suite}" if suite is not None else "paper"
    out_dir = out or _stamped(f"{stem}-{'quick-' if quick else ''}{_device()}")
    outcome = _run(study, text, out_dir, force, chunk, stages)
    if jax.process_index() != 0:
        return
    _bench_report(study, out_dir, outcome, suite, draw)


@app.command()
def report(
    folders: Annotated[
        list[pathlib.Path],
        typer.Argument(
            help="folders written by gsnbv run, scene, bench or sweep, each redrawn "
            "(two study folders with --compare)"
        ),
    ],
    compare: Annotated[
        bool, typer.Option(help="set two study folders side by side in one page")
    ] = False,
    out: Annotated[
        pathlib.Path | None,
        typer.Option(help="--compare: the page's folder (default runs/compare-<A>-<B>)"),
    ] = None,
    seed: Annotated[
        int | None,
        typer.Option(help="a study's Fig. 6 shows this seed's trials (default: each first)"),
    ] = None,
    force: Annotated[bool, typer.Option(help="--compare: discard other results in --out")] = False,
) -> None:
    """Re-make each folder's tables, figures and index.html from its files alone (e.g.
    after a GPU run): a run folder (trial.json), a scene folder (scene.json), a study or
    sweep folder (manifest.json). With --compare A B: one page with both studies side by
    side."""
    for given in folders:
        if not given.is_dir():
            raise UserError(f"{given}: no such folder")
    if compare:
        if len(folders) != 2:
            raise UserError(f"--compare takes two study folders, got {len(folders)}")
        a, b = folders
        out_dir = out or pathlib.Path("runs") / f"compare-{a.name}-{b.name}"
        pair = f"{a.resolve()}\n{b.resolve()}"
        state = {"kind": "compare", "name": f"{a.name} vs {b.name}", "preset": None}
        state["hash"] = hashlib.sha256(pair.encode()).hexdigest()
        page = html.write_compare(a, b, folder.claim_folder(out_dir, state, force))
        print(f"wrote {page}")
        return
    if out is not None:
        raise UserError("--out is for --compare (a folder's report is written into it)")
    for given in folders:  # every folder's kind known before the first is redrawn
        _report_kind(given)
    for given in folders:
        _report(given, seed)


def _report_kind(out_dir: pathlib.Path) -> str:
    """What ``_report`` redraws in ``out_dir``: by the file that says what wrote it."""
    for name, kind in (
        (single.TRIAL_FILE, "run"),
        (scene_stats.SCENE_FILE, "scene"),
        ("manifest.json", "study or sweep"),
    ):
        if (out_dir / name).is_file():
            return kind
    raise UserError(
        f"{out_dir}: no trial.json, scene.json or manifest.json "
        "(not a run, scene, study or sweep folder)"
    )


def _report(out_dir: pathlib.Path, seed: int | None = None) -> None:
    kind = _report_kind(out_dir)
    if kind in ("run", "scene"):
        draw = (
            trial_figures.write_run_figures if kind == "run" else scene_figures.write_scene_figures
        )
        written = [*draw(out_dir), html.write_index(out_dir)]
        print(f"wrote {out_dir}/{', '.join(written)}")
        return
    # A folder written before the knobs moved into planner groups names them the old way:
    # read through the alias table (spec.aliases), its files left as they are.
    with spec.old_names_read() as mapped:
        manifest = driver.report(out_dir)
        kind = manifest.get("kind", "sweep" if (out_dir / "sweep.toml").is_file() else "study")
        if kind == "study":
            scenes = {name: _scene_of(name, manifest) for name in manifest.get("scenes", [])}
            drawn = _draw_figures("study", out_dir, None, scenes, seed)
            made = ("table3.md", "table2.md", "detection.md", "suite_table.md")
            tables = ", ".join(n for n in made if (out_dir / n).is_file())
        else:
            drawn = _draw_figures("sweep", out_dir, driver.sweep_spec_of(out_dir, manifest), {})
            tables = "points.csv, summary.md"
    if mapped:
        names = ", ".join(f"{old} as {new}" for old, new in mapped)
        print(f"note: {out_dir} names knobs by their old flat names; read {names}")
    print(f"wrote {out_dir}/{tables}" + "".join(f", {f}" for f in drawn))


# What `gsnbv run`, its report and its replay write into a run folder.
RUN_FILES = (
    single.TRIAL_FILE,
    single.RUN_FILE,
    single.VIEWS_CSV,
    single.VIEWS_NPZ,
    "view_*.png",
    "top_down.png",
    html.INDEX_FILE,
    replay_mod.PATH_FILE,
    replay_mod.GIF_FILE,
)


@app.command()
def replay(
    run_dir: Annotated[pathlib.Path, typer.Argument(help="a folder written by gsnbv run")],
    viewer: Annotated[
        bool,
        typer.Option(
            "--viewer/--no-viewer",
            help="open MuJoCo's viewer when a display exists (DISPLAY set); "
            "off: write the files only",
        ),
    ] = True,
) -> None:
    """Play a recorded trial back: path.xml (the scene, the arm, a marker and a keyframe
    per view) and replay.gif (each view beside the path so far); with a display, MuJoCo's
    viewer with the arm at each view's joints (arrow keys step through the views)."""
    if not run_dir.is_dir():
        raise UserError(f"{run_dir}: no such folder")
    # Any `gsnbv run` folder, this one's files added to it (its state.json kept).
    folder.claim_folder(
        run_dir,
        {"kind": "run"},
        False,
        own=RUN_FILES,
        record=False,
        flag="",
        fix="give a folder written by `gsnbv run`",
    )
    if not (run_dir / single.TRIAL_FILE).is_file():
        raise UserError(f"{run_dir}: no trial.json (not a `gsnbv run` folder)")
    written = replay_mod.write_replay(run_dir)
    print(f"wrote {run_dir}/{', '.join(written)}")
    if viewer and os.environ.get("DISPLAY"):
        replay_mod.show(run_dir)
    elif viewer:
        print("no display (DISPLAY unset): files only; open path.xml in MuJoCo's simulate")


def _scene_of(name: str, manifest: dict):
    """A study's scene by the path its manifest records (older manifests: by name)."""
    recorded = manifest.get("scene_files", {}).get(name)
    if recorded is not None:
        path = pathlib.Path(recorded["path"])
        # A path recorded relative to where the study ran, or on another machine: the
        # same file (same sha256) among the shipped scenes or the built suites will do.
        suite = (manifest.get("suite") or {}).get("name")
        for candidate in (
            path,
            scene_mod.SCENES_DIR / path.name,
            *([suite_mod.SUITES_DIR / suite / path.name] if suite else []),
        ):
            if candidate.is_file() and output.sha256_file(candidate) == recorded.get("sha256"):
                return scene_mod.load_scene(candidate)
        raise OutputError(
            f"scene {name}: {path} not found (or changed since the study; sha256 "
            f"{recorded.get('sha256', '?')[:12]}...)"
        )
    if name.startswith("paper_group"):
        return scene_mod.load_paper_scene(int(name[-1]))
    return scene_mod.load_scene(scene_mod.SCENES_DIR / f"{name}.xml")


@app.command()
def family(
    seed: Annotated[int, typer.Option(help="family seed")] = 0,
    count: Annotated[int, typer.Option(help="trees to generate")] = 10,
    quick: Annotated[bool, typer.Option(help="judge solvability at the quick preset")] = False,
    out: Annotated[pathlib.Path | None, typer.Option(help="output folder")] = None,
    force: Annotated[bool, typer.Option(help="discard other results in --out")] = False,
) -> None:
    """Generate a seeded scene family; keep the trees with an oracle view (docs/scenes.md)."""
    spec.check_seed(seed, "--seed")
    if not 1 <= count <= 100_000:
        raise UserError(f"--count must be in [1, 100000], got {count}")
    preset = presets.of_flag(quick)
    definition = json.dumps({"seed": seed, "count": count}, sort_keys=True)
    state = {"kind": "family", "name": f"family{seed}", "preset": preset}
    state["hash"] = hashlib.sha256(definition.encode()).hexdigest()
    out_dir = folder.claim_folder(out or pathlib.Path("runs") / f"family{seed}", state, force)
    meta = families.write_family(
        seed,
        count,
        preset,
        out_dir,
        lambda line: print(line, flush=True),
        until_kept=False,
    )
    kept = meta["scenes"]
    print(f"kept {len(kept)} of {count}; wrote {out_dir}/family.json and {len(kept)} MJCF files")


@app.command()
def sweep(
    file: Annotated[pathlib.Path, typer.Argument(help="a sweep file (TOML), e.g. sweeps/*.toml")],
    out: Annotated[
        pathlib.Path | None,
        typer.Option(help="output folder (default runs/sweeps/<name>[-quick]-<cpu|gpu>)"),
    ] = None,
    quick: Annotated[bool, typer.Option(help="the quick preset, whatever the file says")] = False,
    force: Annotated[
        bool, typer.Option(help="discard a different sweep's results in --out")
    ] = False,
    chunk: Annotated[int, typer.Option(help="trials per compiled call (0 = automatic)")] = 0,
    dry_run: Annotated[
        bool,
        typer.Option(
            help="print the points, trials, compiles and a time estimate; run and write nothing"
        ),
    ] = False,
) -> None:
    """Run a sweep file: points x scenes x seeds, batched, resumable (run again to continue)."""
    if chunk < 0:
        raise UserError(f"--chunk must be >= 0 (0 = automatic), got {chunk}")
    sweep_spec, text = spec.load(file, "quick" if quick else None)
    out_dir = out or pathlib.Path("runs") / "sweeps" / (
        f"{sweep_spec.name}{'-quick' if sweep_spec.preset == 'quick' else ''}-{_device()}"
    )
    if dry_run:
        print("\n".join(estimate.describe(sweep_spec, out_dir)))
        return
    outcome = _run(sweep_spec, text, out_dir, force, chunk, stages=False)
    manifest = outcome["manifest"]
    if outcome["ran"] == 0:
        print(
            f"nothing left to do: all {manifest['trials']} trials of {sweep_spec.name} are in "
            f"{out_dir}"
        )
        return
    print("drawing the figures ...", flush=True)
    drawn = _draw_figures("sweep", out_dir, sweep_spec, {})
    print((out_dir / "summary.md").read_text())
    print(
        f"{outcome['ran']} trials run ({manifest['trials']} in all, {manifest['points']} "
        f"points, {manifest['compiles']} compiles) on {manifest['device_kind']}: compile "
        f"{manifest['compile_s']:.1f} s, batched run {manifest['run_s']:.1f} s"
    )
    print(
        f"wrote {out_dir}/manifest.json, trials.csv, views.csv, points.csv, summary.md"
        + "".join(f", {f}" for f in drawn)
    )


@app.command("build-scenes")
def build_scenes(
    out: Annotated[
        pathlib.Path | None,
        typer.Option(help="folder for the MJCF files (default: where the loader reads them)"),
    ] = None,
    force: Annotated[bool, typer.Option(help="discard other results in --out")] = False,
) -> None:
    """Regenerate the shipped paper scenes (frozen layouts) and the dense paper scenes
    (their recorded canopy seed)."""
    # A folder of scene files (the shipped one) is this command's; it records no state.
    folder_out = folder.claim_folder(
        out or scene_mod.SCENES_DIR,
        {"kind": "scenes", "name": "paper scenes"},
        force,
        own=("*.xml", "paper_dense.json"),
        record=False,
    )
    for path in paper.write_paper_scenes(folder_out) + canopy.write_dense_paper_scenes(folder_out):
        print(f"wrote {path.resolve()}")


@app.command("build-suite")
def build_suite(
    name: Annotated[str, typer.Argument(help="a suite file's name (suites/<name>.toml) or path")],
    out: Annotated[
        pathlib.Path, typer.Option(help="folder that gets <name>/ (the scenes, manifest.json)")
    ] = suite_mod.SUITES_DIR,
    suites_dir: Annotated[
        pathlib.Path, typer.Option(help="where suite files live")
    ] = suite_mod.SUITES_DIR,
    budget: Annotated[
        float,
        typer.Option(help="stop after this many seconds (0: no limit); run again to resume"),
    ] = 0.0,
    force: Annotated[bool, typer.Option(help="discard other results in --out/<name>")] = False,
) -> None:
    """Generate a frozen scene suite from its suite file: seeds drawn in order, kept by scene
    statistics into strata (docs/suites.md); resumable (progress.jsonl)."""
    the_suite, text = suite_mod.load(name, suites_dir)
    if budget < 0:
        raise UserError(f"--budget must be >= 0, got {budget}")
    # A suite's folder (scenes, manifest, progress) records no state: its files say
    # which suite file built it (build_suite checks their sha256).
    folder.claim_folder(
        out / the_suite.name,
        {"kind": "suite", "name": the_suite.name, "preset": the_suite.preset},
        force,
        own=("*.xml", suite_mod.MANIFEST_FILE, suite_mod.PROGRESS_FILE, "sessions.jsonl"),
        record=False,
        flag="--out/<name>",
    )
    outcome = suite_mod.build_suite(
        the_suite,
        text,
        out,
        _command_line(),
        log=lambda line: print(line, flush=True),
        budget_s=budget or None,
    )
    where = outcome["folder"]
    if outcome["complete"]:
        print(f"{the_suite.name}: {outcome['kept']} scenes; wrote {where}/manifest.json")
    elif (where / suite_mod.MANIFEST_FILE).is_file():
        print(f"{the_suite.name}: seed range spent with {outcome['kept']} scenes; see {where}")
    else:
        print(
            f"{the_suite.name}: {outcome['kept']} of {the_suite.total} scenes after "
            f"{outcome['drawn']} seeds; run the same command to continue"
        )


INTERRUPTED = 130  # the shell's status for a process ended by SIGINT


def _exit(status: int) -> None:
    """Exit; at once (``os._exit``) where compiles were left running in threads: joining
    them, as the interpreter's exit does, would wait out the compile (``workers``)."""
    if workers.abandoned():
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(status)
    sys.exit(status)


def _interrupted() -> None:
    # Finished parts are on disk (each written atomically); the same command resumes.
    print(
        "gsnbv: interrupted (finished parts are kept; run the same command to resume)",
        file=sys.stderr,
    )
    _exit(INTERRUPTED)


def main(argv: list[str] | None = None) -> None:
    try:
        # Outside standalone mode typer turns Ctrl-C into a returned 130, not a raise.
        status = app(args=argv, standalone_mode=False)
    except _CLICK_ERROR as err:
        ctx = getattr(err, "ctx", None)
        if type(err).__name__ == "NoArgsIsHelpError" and ctx is not None:
            print(ctx.get_help())
            sys.exit(0)
        print(f"gsnbv: error: {err.format_message()}", file=sys.stderr)
        _exit(2)
    except (typer.Abort, KeyboardInterrupt):
        _interrupted()
    except (UserError, SceneError, OutputError, folder.FolderStateError, ValueError) as err:
        print(f"gsnbv: error: {err}", file=sys.stderr)  # SweepFileError is a ValueError
        _exit(2)
    except RgbUnavailable as err:  # raised while drawing: the results are already written
        print(
            f"gsnbv: error: figures not drawn: {err}; the results files are written, and "
            "`gsnbv report DIR` draws the figures where MuJoCo can render",
            file=sys.stderr,
        )
        _exit(2)
    if status == INTERRUPTED:
        _interrupted()
    if isinstance(status, int) and status:
        _exit(status)
