"""Scene loader conventions, the paper scene's frozen stats, and seeded families."""

from __future__ import annotations

import pathlib

import numpy as np
import pytest

from gsnbv_jax import config
from gsnbv_jax.planners import catalog
from gsnbv_jax.sim import family as scene_family
from gsnbv_jax.sim import scene
from gsnbv_jax.sim.builder import layout_to_mjcf

MINIMAL = scene.SCENES_DIR / "example_minimal.xml"


def _broken(tmp_path, old: str, new: str) -> pathlib.Path:
    path = tmp_path / "broken.xml"
    text = MINIMAL.read_text()
    assert old in text
    path.write_text(text.replace(old, new))
    return path


@pytest.mark.parametrize(
    "old,new,message",
    [
        ('<body name="avocado"', '<body name="pear"', "no body named 'avocado'"),
        ('name="avocado_body"', 'name="fruit_body"', "no fruit"),
        ('name="peduncle_0"', 'name="stem_0"', "no peduncle"),
        ('<camera name="initial"', '<camera name="start"', "no camera named 'initial'"),
        ('<site name="map_box"', '<site name="box"', "no site named 'map_box'"),
        ('type="ellipsoid" size="0.05', 'type="cylinder" size="0.05', "is a cylinder"),
    ],
)
def test_loader_names_what_is_missing(tmp_path, old, new, message):
    with pytest.raises(scene.SceneError, match=message):
        scene.load_scene(_broken(tmp_path, old, new))


def test_loader_rejects_malformed_xml(tmp_path):
    path = tmp_path / "bad.xml"
    path.write_text("<mujoco><worldbody><geom></mujoco>")
    with pytest.raises(scene.SceneError, match="not a valid MJCF"):
        scene.load_scene(path)


def test_minimal_example_loads():
    loaded = scene.load_scene(MINIMAL)
    np.testing.assert_allclose(np.asarray(loaded.scene.fruit_position), [0.01, -0.36, 0.559])


def test_paper_scene_files_are_regenerated_identically(tmp_path):
    from gsnbv_jax.sim.paper import write_paper_scenes

    for path in write_paper_scenes(tmp_path):
        committed = scene.SCENES_DIR / path.name
        assert path.read_text() == committed.read_text(), f"{path.name}: run gsnbv build-scenes"


def test_paper_truth_and_boxes(paper_scenes):
    s = paper_scenes[1].scene
    np.testing.assert_allclose(np.asarray(s.fruit_position), [0.01, -0.36, 0.559], atol=1e-6)
    np.testing.assert_allclose(np.asarray(s.canopy_min), [-0.10, -0.715, 0.24], atol=1e-6)
    np.testing.assert_allclose(np.asarray(s.canopy_max), [0.12, -0.285, 0.66], atol=1e-6)
    assert not np.asarray(s.geom_obstacle).any()
    assert np.asarray(paper_scenes[2].scene.geom_obstacle).sum() == 1


def test_family_is_seeded_distinct_and_fixed_capacity():
    a = scene_family.generate_family(7, 4)
    b = scene_family.generate_family(7, 4)
    c = scene_family.generate_family(8, 4)
    texts = [layout_to_mjcf(layout, name) for name, layout in a]
    assert texts == [layout_to_mjcf(layout, name) for name, layout in b]
    assert texts != [layout_to_mjcf(layout, name) for name, layout in c]
    assert len(set(texts)) == 4
    for (name, _), text in zip(a, texts, strict=True):
        loaded = scene.load_scene_xml(text, name)
        assert loaded.model.ngeom == scene_family.FamilyConfig().capacity
        tilt = np.degrees(np.arccos(float(loaded.scene.fruit_axis[2])))
        assert tilt <= 20.0 + 1e-3


def test_family_capacity_too_small_is_refused():
    with pytest.raises(ValueError, match="capacity must be"):
        scene_family.generate_family(0, 1, scene_family.FamilyConfig(capacity=10))


def _initial_stats(loaded, cfg):
    import jax

    from gsnbv_jax.curation import scene_stats
    from gsnbv_jax.perception import detector, scores
    from gsnbv_jax.sim import render

    params = cfg.params.replace(noise_on=0.0)
    s, pose = loaded.scene, loaded.scene.initial_pose
    depth, labels = render.render(s, pose, cfg.static, params)
    _, clear = render.render(scene_stats.without_occluders(s), pose, cfg.static, params)
    dets = detector.detect_from_labels(jax.random.key(0), labels, cfg.static, params)
    seen = scores.perceive(dets, depth, pose, cfg.static, params)
    return float(scene_stats.visible_fraction(labels, clear)), seen


@pytest.mark.parametrize("preset", ["quick", pytest.param("paper", marks=pytest.mark.slow)])
def test_paper_initial_view_meets_spec(paper_scenes, preset):
    for group in (1, 2):
        fraction, seen = _initial_stats(paper_scenes[group], catalog.preset(preset))
        assert abs(fraction - 0.28) <= 0.03  # SPEC §1: 27.98 % in the paper
        assert 0.6 <= float(seen.unoccluded) <= 0.8
        assert not bool(seen.pickable)


@pytest.mark.slow
@pytest.mark.parametrize("preset", ["quick", "paper"])
def test_paper_oracle_meets_spec(paper_scenes, preset):
    from gsnbv_jax.curation import oracle
    from gsnbv_jax.sim import arm

    cfg = catalog.preset(preset)
    views = {}
    for group in (1, 2):
        s = paper_scenes[group].scene
        result = oracle.ring_oracle(s, arm.load_arm(), cfg.static, cfg.params, oracle.TRUE_RING)
        views[group] = result.theta_deg[result.pickable]
    assert len(views[1]) >= 10 and len(views[2]) >= 5
    board_arc = (views[1] >= 128.0) & (views[1] <= 185.0)
    assert board_arc.any()  # the board takes a solution away
    assert not ((views[2] >= 128.0) & (views[2] <= 185.0)).any()


def test_rgb_of_a_padded_family_scene_shows_the_tree():
    # Spare geoms parked far away stretch MuJoCo's extent (and with it the near
    # plane); the RGB figure must still draw the fruit where our renderer sees it.
    import jax

    from gsnbv_jax.sim import builder as scene_builder
    from gsnbv_jax.sim import family as scene_family
    from gsnbv_jax.sim import render
    from gsnbv_jax.viz import rgb

    name, layout = scene_family.generate_family(0, 1)[0]
    loaded = scene.load_scene_xml(scene_builder.layout_to_mjcf(layout, name=name), name)
    static, params = config.StaticConfig(image_size=320, voxel_size=0.006), config.Params()
    pose = loaded.scene.initial_pose
    _, labels = jax.jit(render.render, static_argnums=2)(loaded.scene, pose, static, params)
    focal = float(params.focal_640) * static.focal_scale
    image = rgb.render_rgb(
        loaded.model, np.asarray(pose.position), np.asarray(pose.rotation), static.image_size, focal
    )
    fruit = image[np.asarray(labels) == 1].astype(float).mean(axis=0)
    assert fruit[1] > 50 and fruit[1] > fruit[0] > fruit[2]  # the avocado's green, lit
