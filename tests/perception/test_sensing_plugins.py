"""Sensors and detectors as plugins: a third of each, registered from outside the package.

The plugin is a short-sighted depth sensor (the ideal model, no return beyond 0.2 m: no
fruit has depth, so s_occ = 1) and a detector blind to peduncles (the label stand-in
with the peduncle dropped: s_dis = 0), both named ``shortsighted``. It is registered
(a) with ``register_sensor`` / ``register_detector`` in this process and sensed through
the trial's ``sense_view``, and (b) through real ``gsnbv_jax.sensors`` /
``gsnbv_jax.detectors`` entry points of an installed-looking distribution, seen by a
``gsnbv bench --sensor shortsighted`` subprocess. Unknown names are refused in one line
naming the field and the registered names, before any compile.
"""

from __future__ import annotations

import csv
import importlib.util
import json
import os
import pathlib
import subprocess
import sys
import textwrap
import types
import warnings

import jax
import numpy as np
import pytest

from gsnbv_jax import cli, config, trial
from gsnbv_jax.perception import components, detector, sense
from gsnbv_jax.planners import catalog
from gsnbv_jax.sim import render, sensor
from gsnbv_jax.study import spec as sweep_spec

ROOT = pathlib.Path(__file__).resolve().parents[2]
MODULE = "fake_sensing_plugin"
NAME = "shortsighted"

PLUGIN_SOURCE = textwrap.dedent('''
    """A short-sighted sensor and a peduncle-blind detector (test_sensing_plugins.py)."""

    import dataclasses

    import jax.numpy as jnp

    from gsnbv_jax.perception.detector import Detector, detect_from_labels
    from gsnbv_jax.sim.sensor import SensorModel, ideal_depth

    RANGE_M = 0.2  # nothing beyond it returns: the fruit has no depth


    def short_depth(key, depth, static, params):
        return jnp.where(depth > RANGE_M, jnp.inf, ideal_depth(key, depth, static, params))


    def detect_fruit_only(key, frame, static, params):
        found = detect_from_labels(key, frame, static, params)
        return dataclasses.replace(
            found,
            peduncle_mask=jnp.zeros_like(found.peduncle_mask),
            peduncle_confidence=jnp.zeros_like(found.peduncle_confidence),
            peduncle_detected=jnp.zeros_like(found.peduncle_detected),
        )


    SENSOR = SensorModel("shortsighted", short_depth, "the ideal sensor, blind beyond 0.2 m")
    DETECTOR = Detector("shortsighted", detect_fruit_only, "the label stand-in, no peduncle")
''')


def _write_plugin(folder: pathlib.Path) -> pathlib.Path:
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{MODULE}.py"
    path.write_text(PLUGIN_SOURCE)
    return path


@pytest.fixture
def plugin(tmp_path):
    """The plugin module, imported from outside the package and registered; removed after."""
    path = _write_plugin(tmp_path / "plugin")
    spec = importlib.util.spec_from_file_location(MODULE, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    assert components.register_sensor(module.SENSOR) is module.SENSOR
    components.register_detector(module.DETECTOR)
    yield module
    components.SENSORS.remove(NAME)
    components.DETECTORS.remove(NAME)


def test_a_registered_sensor_and_detector_are_chosen_by_name(plugin):
    """Every way a config names them accepts the plugin's names; the trial's context
    holds the plugin's detector; ``--sensor`` takes a name both kinds register."""
    static = catalog.preset("quick", sensor=NAME, detector=NAME).static
    assert (static.sensor, static.detector) == (NAME, NAME)
    assert components.SENSORS.resolve(NAME) is plugin.SENSOR
    assert NAME in components.sensing_names()
    text = f"[static]\nsensor = '{NAME}'\ndetector = '{NAME}'\n"
    parsed = sweep_spec.parse(text + "[params]\nnoise_on = { values = [1.0] }\n", "t")
    assert parsed.static_for(parsed.points[0]).sensor == NAME
    scenes = sweep_spec.SceneSpec(groups=(1,))
    study, _ = sweep_spec.study_spec(("gsnbv",), scenes, 1, "quick", sensor=NAME)
    assert study.static_for(study.points[0]).detector == NAME
    # A sensor alone is a valid [static] sensor, but --sensor also picks the detector.
    components.register_sensor(sensor.SensorModel("sensor_only", plugin.short_depth))
    try:
        assert catalog.preset("quick", sensor="sensor_only").static.sensor == "sensor_only"
        assert "sensor_only" not in components.sensing_names()
        with pytest.raises(sweep_spec.SweepFileError, match="--sensor: must be one of"):
            sweep_spec.study_spec(("gsnbv",), scenes, 1, "quick", sensor="sensor_only")
    finally:
        components.SENSORS.remove("sensor_only")


def test_the_trial_senses_through_the_plugins(plugin, paper_scenes):
    """``sense_view`` with the plugin's names measures and detects by the plugin's code:
    the ideal depth cut at 0.2 m, the ideal fruit mask, no peduncle; so s_dis = 0 and
    s_occ = 1 (the fruit has no depth), where the ideal models discover the fruit."""
    scene = paper_scenes[1].scene
    pose = scene.initial_pose
    cfg = catalog.preset("quick", sensor=NAME, detector=NAME)
    ideal = catalog.preset("quick")
    ctx = trial.make_context(cfg.static, scene)
    assert ctx.detector is plugin.DETECTOR
    view = jax.jit(sense.sense_view, static_argnums=(1, 2))
    key = jax.random.key(5)
    got = view(key, cfg.static, ctx.detector, scene, pose, cfg.params)
    want = view(key, ideal.static, detector.label_detector, scene, pose, ideal.params)
    true_depth, _ = render.render(scene, pose, ideal.static, ideal.params)
    expected = np.where(np.asarray(true_depth) > 0.2, np.inf, np.asarray(want.depth))
    np.testing.assert_array_equal(np.asarray(got.depth), expected)
    np.testing.assert_array_equal(got.detections.fruit_mask, want.detections.fruit_mask)
    assert not bool(got.detections.peduncle_detected) and bool(want.detections.peduncle_detected)
    assert float(got.seen.s_dis) == 0.0 and float(want.seen.s_dis) == 1.0
    assert float(got.seen.s_occ) == 1.0 and float(want.seen.s_occ) < 1.0


def test_unknown_names_are_refused_naming_the_field_and_the_registered_names(paper_scenes):
    sensors, detectors = "ideal, realistic", "ideal, labels, realistic"
    with pytest.raises(ValueError, match=f"^sensor must be one of {sensors}, got 'lidar'$"):
        catalog.preset("quick", sensor="lidar")
    with pytest.raises(ValueError, match=f"^detector must be one of {detectors}, got 'yolo'$"):
        catalog.preset("quick", detector="yolo")
    for field, value, names in (("sensor", "lidar", sensors), ("detector", "yolo", detectors)):
        text = f"[static]\n{field} = '{value}'\n[params]\nnoise_on = {{ values = [1.0] }}\n"
        with pytest.raises(sweep_spec.SweepFileError) as err:
            sweep_spec.parse(text, "t")
        assert f"static.{field}: {field} must be one of {names}, got '{value}'" in str(err.value)
    scenes = sweep_spec.SceneSpec(groups=(1,))
    with pytest.raises(
        sweep_spec.SweepFileError, match="--sensor: must be one of ideal, realistic"
    ):
        sweep_spec.study_spec(("gsnbv",), scenes, 1, "quick", sensor="lidar")
    # A config made by hand is not checked until its names are resolved: there, the same line.
    scene = paper_scenes[1].scene
    with pytest.raises(ValueError, match=f"^detector must be one of {detectors}, got 'yolo'$"):
        trial.make_context(config.StaticConfig(image_size=320, detector="yolo"), scene)
    stale = config.StaticConfig(image_size=320, sensor="lidar")
    with pytest.raises(ValueError, match=f"^sensor must be one of {sensors}, got 'lidar'$"):
        sense.sense_view(
            jax.random.key(0), stale, detector.label_detector, scene, scene.initial_pose,
            catalog.preset("quick").params,
        )  # fmt: skip


@pytest.mark.parametrize("command", ["run", "bench"])
def test_the_cli_refuses_an_unknown_sensor_in_one_line(command, tmp_path, capsys):
    out = tmp_path / "out"
    with pytest.raises(SystemExit) as exc:
        cli.main([command, "--sensor", "lidar", "--quick", "--out", str(out)])
    err = capsys.readouterr().err.strip().splitlines()
    assert exc.value.code == 2 and len(err) == 1, err
    assert "--sensor" in err[0] and "must be one of ideal, realistic, got 'lidar'" in err[0]
    assert not out.exists()


def test_register_validates_the_component():
    with pytest.raises(ValueError, match="sensor name must be an identifier, got 'a b'"):
        components.register_sensor(sensor.SensorModel("a b", sensor.ideal_depth))
    with pytest.raises(ValueError, match="sensor 'ideal' is built in"):
        components.register_sensor(sensor.SensorModel("ideal", sensor.ideal_depth))
    with pytest.raises(ValueError, match="detector 'realistic' is built in"):
        components.register_detector(detector.Detector("realistic", detector.detect_from_labels))
    with pytest.raises(TypeError, match="a detector registers as a Detector"):
        components.register_detector(sensor.IDEAL)
    with pytest.raises(ValueError, match="built in"):
        components.DETECTORS.remove("ideal")
    assert components.SENSORS.names() == ("ideal", "realistic")  # nothing left behind


def test_entry_points_register_a_component_a_callable_or_a_module(monkeypatch):
    """A ``gsnbv_jax.sensors`` entry point may name the component itself, a callable that
    registers it, or a module that does on import; one that fails warns and is skipped."""
    registry = components.Registry("sensor", sensor.SensorModel, (sensor.IDEAL,), "g")
    second = sensor.SensorModel("second", sensor.ideal_depth)

    def broken():
        raise RuntimeError("no such camera")

    objects = {
        "first": sensor.SensorModel("first", sensor.ideal_depth),
        "second": lambda: registry.register(second),
        "module": types.ModuleType("registers_on_import"),
        "broken": broken,
    }
    points = [
        types.SimpleNamespace(name=n, value=f"plugin:{n}", load=lambda o=o: o)
        for n, o in objects.items()
    ]
    monkeypatch.setattr(components.importlib.metadata, "entry_points", lambda group: points)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        assert registry.names() == ("first", "ideal", "second")
    assert [str(w.message) for w in caught] == [
        "sensor plugin broken (plugin:broken) failed to load: RuntimeError('no such camera')"
    ]
    assert registry.resolve("second") is second


def _fake_distribution(site: pathlib.Path) -> None:
    """The plugin module plus a dist-info with both entry points, as pip would install it."""
    _write_plugin(site)
    info = site / "fake_sensing-0.1.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: fake-sensing\nVersion: 0.1\n")
    (info / "entry_points.txt").write_text(
        f"[gsnbv_jax.sensors]\n{NAME} = {MODULE}:SENSOR\n"
        f"[gsnbv_jax.detectors]\n{NAME} = {MODULE}:DETECTOR\n"
    )


def _gsnbv(tmp_path: pathlib.Path, *args: str, timeout: int = 300):
    """``gsnbv ARGS`` in a subprocess that sees the plugin only as an installed package."""
    site = tmp_path / "site"
    if not site.exists():
        _fake_distribution(site)
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), str(site)])}
    env.setdefault("JAX_PLATFORMS", "cpu")
    return subprocess.run(
        [sys.executable, "-m", "gsnbv_jax", *args],
        cwd=tmp_path,
        env=env,
        capture_output=True,
        text=True,
        timeout=timeout,
    )


def test_entry_points_reach_the_cli(tmp_path):
    """The entry points are loaded by the CLI: an unknown --sensor is refused naming the
    plugin's too (before any compile)."""
    bad = _gsnbv(tmp_path, "bench", "--planners", "gsnbv", "--quick", "--sensor", "nope")
    assert bad.returncode == 2
    assert f"--sensor: must be one of ideal, realistic, {NAME}, got 'nope'" in bad.stderr


@pytest.mark.slow  # CI time: about 3 min on 2 busy cores (a cold compile of the trial)
def test_entry_point_sensing_runs_the_study_from_the_cli(tmp_path):
    """``gsnbv bench --sensor shortsighted`` at the quick preset (320 px), one trial:
    the manifest names both plugins and the trial was sensed by them (s_dis = 0 on every
    view: no peduncle; s_occ = 1 on the first: its fruit lies beyond 0.2 m)."""
    out = tmp_path / "bench"
    proc = _gsnbv(
        tmp_path,
        *("bench", "--planners", "gsnbv", "--quick", "--sensor", NAME, "--trials", "1"),
        *("--groups", "1", "--no-stages", "--no-figures", "--out", str(out)),
        timeout=900,
    )
    assert proc.returncode == 0, proc.stderr[-3000:]
    manifest = json.loads((out / "manifest.json").read_text())
    assert (manifest["sensor"], manifest["detector"]) == (NAME, NAME)
    with (out / "views.csv").open() as f:
        views = list(csv.DictReader(f))
    assert views and {float(v["s_dis"]) for v in views} == {0.0}
    assert float(views[0]["s_occ"]) == 1.0
