"""Planners as plugins: a planner registered from outside the package runs everywhere.

The plugin is a random-view planner (a random look-at pose on a sphere about the
first fruit estimate) with one traced knob of its own, ``random.radius``. It is
registered (a) with ``register()`` in this process and run through the runner, and
(b) through a real ``gsnbv_jax.planners`` entry point of an installed-looking
distribution, seen by a ``gsnbv`` subprocess.
"""

from __future__ import annotations

import importlib.util
import json
import os
import pathlib
import subprocess
import sys
import textwrap

import numpy as np
import pytest

from gsnbv_jax import config, runner, trial
from gsnbv_jax.planners import base, catalog
from gsnbv_jax.study import spec as sweep_spec

ROOT = pathlib.Path(__file__).resolve().parents[2]
MODULE = "fake_random_planner"

PLUGIN_SOURCE = textwrap.dedent('''
    """A random-view planner: the smallest third-party planner (tests/planners/test_plugins.py)."""

    import jax
    import jax.numpy as jnp

    from gsnbv_jax import geometry
    from gsnbv_jax.config import knob, params_group, setting, static_group
    from gsnbv_jax.planners import base, catalog
    from gsnbv_jax.sim.arm import solve_ik


    @params_group
    class RandomParams:
        radius: jax.Array = knob(0.25, 0.05, 0.6)  # m, the sphere about the fruit


    @static_group
    class RandomStatic:
        draws: int = setting(1, lo=1, hi=64)  # points drawn a plan: the nearest is taken


    def own(static):
        return static.group("random", RandomStatic)


    def make(ctx):
        def init(key, obs, params):
            del key, obs, params
            return jnp.zeros(())  # no state

        def plan(key, state, obs, voxel_map, params):
            del voxel_map
            k_az, k_z = jax.random.split(key)
            n = own(ctx.static).draws  # a capacity the plugin owns
            az = jax.random.uniform(k_az, (n,), minval=0.0, maxval=2 * jnp.pi)
            polar = jnp.arccos(jax.random.uniform(k_z, (n,), minval=-0.5, maxval=0.5))
            centre = obs.first_fruit.position
            drawn = geometry.sphere_points(centre, params.random.radius, az, polar)
            nearest = jnp.argmin(jnp.linalg.norm(drawn - obs.pose.position[None], axis=1))
            position = drawn[nearest]
            ik = solve_ik(
                ctx.arm,
                position,
                geometry.normalize(centre - position),
                obs.q,
                ctx.static,
                params,
                obs.scene,
            )
            info = base.PlanInfo(
                positions=position[None],
                gains=jnp.zeros(1),
                utilities=jnp.zeros(1),
                status=jnp.where(ik.reachable, base.CAND_CHOSEN, base.CAND_UNREACHABLE)[
                    None
                ].astype(jnp.int32),
            )
            result = base.PlanResult(
                pose=jax.tree.map(
                    lambda new, old: jnp.where(ik.reachable, new, old), ik.pose, obs.pose
                ),
                q=jnp.where(ik.reachable, ik.q, obs.q),
                moved=ik.reachable,
                failure=jnp.where(ik.reachable, base.OK, base.IK_FAILED).astype(jnp.int32),
                info=info,
            )
            return result, state

        return base.Planner(init=init, plan=plan, candidate_capacity=1)


    def plugin():
        """The entry point's object: registers the planner."""
        catalog.register(
            "random",
            params=RandomParams,
            shared_defaults={"pick_threshold": 0.85},
            static=RandomStatic,
            title="Random view",
            colour="tab:purple",
        )(make)
''')


def _write_plugin(folder: pathlib.Path) -> pathlib.Path:
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{MODULE}.py"
    path.write_text(PLUGIN_SOURCE)
    return path


def _import_plugin(tmp_path: pathlib.Path):
    path = _write_plugin(tmp_path / "plugin")
    spec = importlib.util.spec_from_file_location(MODULE, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture
def registered(tmp_path):
    """The plugin registered with register() directly; removed again afterwards."""
    module = _import_plugin(tmp_path)
    catalog.register(
        "random",
        params=module.RandomParams,
        shared_defaults={"pick_threshold": 0.85},
        static=module.RandomStatic,
        static_presets={"quick": {"draws": 2}},
        title="Random view",
        colour="tab:purple",
    )(module.make)
    yield module
    catalog._REGISTRY.pop("random", None)


def test_register_validates_the_plugin():
    with pytest.raises(ValueError, match="identifier"):
        catalog.register("not-a-name")
    with pytest.raises(ValueError, match="shared knob's name"):
        catalog.register("near")
    with pytest.raises(ValueError, match="bogus is not a shared knob"):
        catalog.register("x", shared_defaults={"bogus": 1.0})
    with pytest.raises(TypeError, match="params_group"):
        catalog.register("x", params=dict)
    with pytest.raises(TypeError, match="knob"):

        @config.params_group
        class NoRange:  # noqa: F841
            radius: float = 0.2


def test_registered_plugin_has_its_group_and_defaults(registered):
    assert "random" in catalog.planner_names()
    params = catalog.preset("quick", planner="random").params
    assert float(params.random.radius) == pytest.approx(0.25)
    assert float(params.pick_threshold) == pytest.approx(0.85)  # its shared default
    assert float(catalog.preset("quick").params.pick_threshold) == pytest.approx(0.9)
    assert isinstance(params.gsnbv, type(catalog.default_params().gsnbv))  # every group
    with pytest.raises(ValueError, match=r"random.radius must be in \[0.05, 0.6\]"):
        config.check_params(params.replace_dotted({"random.radius": 2.0}))
    # Sweeps name it and its knob like a built-in's.
    spec = sweep_spec.parse(
        'planners = ["random", "gsnbv"]\n[params]\nrandom.radius = { values = [0.2, 0.3] }\n',
        "plugin.toml",
        preset_override="quick",
    )
    assert [p.planner for p in spec.points] == ["random", "gsnbv", "random", "gsnbv"]
    assert float(spec.params_for(spec.points[2]).random.radius) == pytest.approx(0.3)
    assert sweep_spec.owner_of("random.radius") == "random"
    with pytest.raises(sweep_spec.SweepFileError, match="params.random.radius.values"):
        sweep_spec.parse("planners = ['random']\n[params]\nrandom.radius = { values = [9.0] }\n")


def test_a_plugin_owns_its_capacities(registered):
    """Its static group is set by its preset values, dotted overrides and sweep files,
    range-checked by name, like a built-in's; other planners' configs carry it unchanged."""
    own = registered.own
    assert own(catalog.preset("paper", planner="random").static).draws == 1
    assert own(catalog.preset("quick", planner="random").static).draws == 2  # its preset
    static = catalog.preset("quick", planner="random", **{"random.draws": 4}).static
    assert own(static).draws == 4 and static.ik_restarts == 8
    with pytest.raises(ValueError, match=r"random.draws must be in \[1, 64\]"):
        catalog.preset("quick", planner="random", **{"random.draws": 0})
    with pytest.raises(ValueError, match="random.dreams: no such static field"):
        catalog.preset("quick", planner="random", **{"random.dreams": 2})
    spec = sweep_spec.parse(
        'planners = ["random"]\n[static]\nrandom.draws = { values = [1, 3] }\n',
        "plugin.toml",
        preset_override="quick",
    )
    assert [own(spec.static_for(p)).draws for p in spec.points] == [1, 3]
    assert sweep_spec.owner_of("random.draws") == "random"
    with pytest.raises(sweep_spec.SweepFileError, match=r"static.random.draws.values\[0\]"):
        sweep_spec.parse('planners = ["random"]\n[static]\nrandom.draws = { values = [99] }\n')


def test_a_plugin_owns_how_tables_and_figures_show_it(registered):
    """Its title and colour come from its registration; the paper has no numbers for it;
    a name nothing registers (an old folder's plugin) is shown as it is."""
    from gsnbv_jax.study import tables
    from gsnbv_jax.viz import style

    assert tables._title("random") == style.planner_title("random") == "Random view"
    assert style.planner_colour("random") == "tab:purple"
    assert catalog.paper_table3_of("random", 1) == {} and catalog.paper_table2_of("random") == {}
    assert catalog.paper_table3_of("gsnbv", 1)["success"] == 1.0
    assert style.planner_title("gone") == "gone" and style.planner_colour("gone", "k") == "k"


def test_unregistered_names_are_refused_naming_the_registry():
    with pytest.raises(ValueError, match="planner must be one of gnbv, gsnbv, scnbvp, got 'rnd'"):
        catalog.preset("quick", planner="rnd")
    with pytest.raises(sweep_spec.SweepFileError, match="planners: must be a non-empty list of"):
        sweep_spec.parse("planners = ['rnd']\n[params]\nnoise_on = { values = [1.0] }\n")


@pytest.mark.slow  # CI time: 44 s cold; the CLI plugin test stays
def test_registered_plugin_runs_through_the_runner(registered, paper_scenes):
    cfg = catalog.preset("quick", planner="random", max_iterations=2, ik_restarts=4)
    loaded = paper_scenes[1]
    ctx = trial.make_context(cfg.static, loaded.scene)
    items = [runner.BatchItem(seed=s, scene=0) for s in (0, 1)]
    result, log, _ = runner.run_trials(
        ctx, runner.stack([loaded.scene]), runner.stack([cfg.params]), items
    )
    iterations = np.asarray(result.iterations)
    assert iterations.shape == (2,) and np.all((iterations >= 0) & (iterations <= 2))
    assert np.all(np.isfinite(np.asarray(log.position)[np.asarray(log.taken)]))
    # The knob is traced: the planned views keep their distance from the first estimate.
    status = np.asarray(log.candidates.status)
    planned = np.asarray(log.candidates.positions)[status == base.CAND_CHOSEN]
    first = np.asarray(log.fruit_position)[:, 0]
    if len(planned):
        dist = np.linalg.norm(planned - first[np.nonzero(status == base.CAND_CHOSEN)[0]], axis=1)
        np.testing.assert_allclose(dist, 0.25, atol=1e-4)


def _fake_distribution(site: pathlib.Path) -> None:
    """A plugin module plus a dist-info with the entry point, as pip would install it."""
    _write_plugin(site)
    info = site / "fake_plugin-0.1.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: fake-plugin\nVersion: 0.1\n")
    (info / "entry_points.txt").write_text(f"[gsnbv_jax.planners]\nrandom = {MODULE}:plugin\n")


def test_entry_point_plugin_runs_from_the_cli(tmp_path):
    site = tmp_path / "site"
    _fake_distribution(site)
    out = tmp_path / "run"
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), str(site)])}
    env.setdefault("JAX_PLATFORMS", "cpu")
    proc = subprocess.run(
        [sys.executable, "-m", "gsnbv_jax", "run", "--planner", "random", "--quick"]
        + ["--seed", "0", "--out", str(out)],
        cwd=tmp_path,
        env=env,
        capture_output=True,
        text=True,
        timeout=900,
    )
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert "random on paper_group1, seed 0" in proc.stdout
    record = json.loads((out / "trial.json").read_text())
    assert record["planner"] == "random"
    for name in ("views.csv", "view_00.png", "top_down.png"):
        assert (out / name).is_file(), name
    # An unknown planner is refused in one line that lists the plugin too.
    bad = subprocess.run(
        [sys.executable, "-m", "gsnbv_jax", "run", "--planner", "nope", "--quick"],
        cwd=tmp_path,
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert bad.returncode == 2
    assert "--planner must be one of gnbv, gsnbv, random, scnbvp, got 'nope'" in bad.stderr


@pytest.mark.slow
def test_entry_point_plugin_runs_in_the_study(tmp_path):
    site = tmp_path / "site"
    _fake_distribution(site)
    out = tmp_path / "bench"
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), str(site)])}
    env.setdefault("JAX_PLATFORMS", "cpu")
    proc = subprocess.run(
        [sys.executable, "-m", "gsnbv_jax", "bench", "--planners", "random", "--quick"]
        + ["--trials", "1", "--groups", "1", "--no-figures", "--out", str(out)],
        cwd=tmp_path,
        env=env,
        capture_output=True,
        text=True,
        timeout=900,
    )
    assert proc.returncode == 0, proc.stderr[-3000:]
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["planners"] == ["random"]
    # No stage breakdown for a plugin: its whole planning step is timed alone.
    assert list(manifest["stage_times"]["random"]) == ["planning_step"]
    for name in ("trials.csv", "views.csv", "table3.md", "table2.md"):
        assert (out / name).is_file(), name
    assert "Random view" in (out / "table3.md").read_text()
