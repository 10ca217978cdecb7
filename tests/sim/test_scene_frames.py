"""Scenes whose map boxes lie in different places share one compiled batch (issue 25 item 5).

The scenes are paper group 1's MJCF with its map box and everything in it (tree, fruit,
canopy box, first camera) moved by a few cm, the ground and the arm left where they are.
The grid's place is data (``Scene.map_frame``), its voxel counts static: scenes of one
shape run in one compile, each giving the bits it gives in a batch of its own; scenes of
other voxel counts are grouped apart.
"""

from __future__ import annotations

import dataclasses
import json
import pathlib

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from gsnbv_jax import cli, runner, trial
from gsnbv_jax.mapping import line_of_sight as visibility
from gsnbv_jax.mapping import march, traversal, voxel_map
from gsnbv_jax.planners import catalog
from gsnbv_jax.sim import scene as scene_mod
from gsnbv_jax.sim.stack import stacked_scenes
from gsnbv_jax.study import driver
from gsnbv_jax.study import spec as study_spec
from gsnbv_jax.types import AVOCADO, BACKGROUND, Pose

SMALL = {**dict(max_iterations=2, ik_iterations=30, ik_restarts=4), "scnbvp.pool": 16}
# Moves that keep the 6 mm grid at 71 x 76 x 141 voxels (none is a whole number of voxels
# on every axis), so the three scenes share one shape at three places.
MOVES = ((0.017, 0.023, 0.011), (-0.021, -0.013, 0.029), (-0.05, 0.02, -0.01))
# Three more of the same kind: six hand-made scenes at six places, one shape (the issue's
# acceptance: ``gsnbv bench --scene DIR`` on them runs with one compile).
MOVES6 = (*MOVES, (0.031, -0.027, 0.007), (0.0085, 0.0415, -0.0235), (-0.0125, -0.0345, 0.0195))
WIDE = "0.24 0.225 0.42"  # another map-box half-size: 80 voxels across at 6 mm


def moved_xml(dx: float, dy: float, dz: float, map_half: str | None = None) -> str:
    """Paper group 1 with everything but the ground and the light inside a body at
    (dx, dy, dz); ``map_half``: another half-size for the map box."""
    text = scene_mod.paper_scene_path(1).read_text()
    head, rest = text.split('    <geom name="pot"', 1)
    inner, tail = rest.split("  </worldbody>", 1)
    inner = '    <geom name="pot"' + inner
    if map_half is not None:
        inner = inner.replace('size="0.21 0.225 0.42"', f'size="{map_half}"', 1)
    body = f'    <body name="moved" pos="{dx} {dy} {dz}">\n{inner}    </body>\n'
    return head + body + "  </worldbody>" + tail


def write_scene(folder: pathlib.Path, name: str, *args, **kwargs) -> pathlib.Path:
    path = folder / f"{name}.xml"
    path.write_text(moved_xml(*args, **kwargs))
    return path


@pytest.fixture(scope="module")
def moved(tmp_path_factory):
    folder = tmp_path_factory.mktemp("moved")
    return [scene_mod.load_scene(write_scene(folder, f"m{i}", *m)) for i, m in enumerate(MOVES)]


def assert_same(a, b) -> None:
    """Every leaf of two (TrialResult, ViewLog) pairs equal, NaN where NaN."""
    paths = jax.tree_util.tree_flatten_with_path(a)[0]
    for (path, x), y in zip(paths, jax.tree.leaves(b), strict=True):
        np.testing.assert_array_equal(
            np.asarray(x), np.asarray(y), err_msg=jax.tree_util.keystr(path)
        )


def test_moved_scenes_run_in_one_compile_each_as_it_runs_alone(moved, monkeypatch):
    cfg = catalog.preset("quick", planner="gsnbv", **SMALL)
    ctx = trial.make_context(cfg.static, moved[0].scene)
    keys = {trial.frame_key(cfg.static, s.scene) for s in moved}
    assert len(keys) == 1, keys  # one grid shape, one arm base ...
    bound = trial.bind_scenes(ctx, stacked_scenes(moved))
    assert len({tuple(k) for k in np.asarray(bound.map_frame.key_min)}) == len(
        moved
    )  # ... 3 places
    compiles = []
    real = runner.compile_lowered
    monkeypatch.setattr(runner, "compile_lowered", lambda *a: compiles.append(1) or real(*a))
    params = runner.stack([cfg.params])
    items = [runner.BatchItem(0, i, 0, s.stream) for i, s in enumerate(moved)]
    batch = runner.run_trials(ctx, stacked_scenes(moved), params, items, chunk_size=2)
    assert len(compiles) == 1
    # Alone: each scene the only one of its stack (three copies of it, so that the stack
    # has the batch's shape), run by one program compiled for the first. One program serves
    # the three, which is the point: the place is data. (One compile here, not one a scene:
    # each compile of a whole trial costs a minute of CI.)
    alone = [stacked_scenes([s] * len(moved)) for s in moved]
    compiled = runner.compile_trials(ctx, alone[0], params, items, chunk_size=2)
    for i, scene in enumerate(moved):
        one = [runner.BatchItem(0, i, 0, scene.stream)]
        got = runner.run_trials(ctx, alone[i], params, one, chunk_size=2, compiled=compiled)
        assert_same(jax.tree.map(lambda a, i=i: a[i : i + 1], batch[:2]), got[:2])
    assert len(compiles) == 2
    assert np.asarray(batch[1].taken).sum() > len(moved)  # the trials went past view 0


def test_a_scene_of_another_shape_is_refused_by_the_batch(moved, tmp_path):
    cfg = catalog.preset("quick", planner="gsnbv", **SMALL)
    ctx = trial.make_context(cfg.static, moved[0].scene)
    other = scene_mod.load_scene(write_scene(tmp_path, "wide", 0.0, 0.0, 0.0, WIDE))
    stacked = stacked_scenes([*moved, other])
    trial.bind_scenes(ctx, stacked, used=[0, 1, 2])  # the others are not checked
    with pytest.raises(ValueError, match=r"scene 3: its grid is \(80, 76, 141\) voxels"):
        trial.bind_scenes(ctx, stacked, used=[0, 3])


def test_scenes_are_grouped_by_voxel_counts_and_arm_base(moved, tmp_path):
    cfg = catalog.preset("quick", planner="gsnbv")
    paper = scene_mod.load_paper_scene(1)  # 70 voxels across: its box lies on voxel walls
    wide = scene_mod.load_scene(write_scene(tmp_path, "wide", 0.0, 0.0, 0.0, WIDE))
    based = dataclasses.replace(
        moved[1], scene=dataclasses.replace(moved[1].scene, arm_base=jnp.asarray([0.0, 0.1, 0.0]))
    )
    order = [moved[0], paper, moved[1], wide, moved[2], based]
    scenes = [driver.RunScene(s, None, None) for s in order]
    groups = driver.frame_groups(cfg.static, scenes)
    assert [ids for _, ids in groups] == [[0, 2, 4], [1], [3], [5]]
    assert [f["grid"] for f, _ in groups] == [[71, 76, 141], [70, 76, 141], [80, 76, 141]] + [
        [71, 76, 141]
    ]
    assert groups[3][0]["arm_base"] == [0.0, pytest.approx(0.1), 0.0]
    labels = [driver.frame_label(f, [g for g, _ in groups]) for f, _ in groups]
    assert len(set(labels)) == 4 and labels[0].startswith("grid 71x76x141 base (")


def _segments(grid, seed: int):
    """Random segments with ends in and around a grid."""
    rng = np.random.default_rng(seed)
    lo, hi = np.asarray(grid.origin), np.asarray(grid.upper)
    pts = rng.uniform(lo - 0.05, hi + 0.05, size=(64, 3)).astype(np.float32)
    return jnp.asarray(pts[:32]), jnp.asarray(pts[32:])


@pytest.mark.parametrize("move", [MOVES[0], (0.0, 0.0, 0.0)], ids=["moved", "paper"])
def test_a_placed_grid_gives_the_static_grids_bits(move, tmp_path):
    """A frame's map update, its semantic targets and gain, and GNBV's march (value and
    gradient) on a grid placed by data give the bits of the same grid as constants, each
    jitted under vmap as in a trial: the place as data changes what is compiled only."""
    loaded = scene_mod.load_scene(write_scene(tmp_path, "s", *move))
    cfg = catalog.preset("quick")
    static, params, scene = cfg.static, cfg.params, loaded.scene
    spec = traversal.grid_spec(scene.map_min, scene.map_max, static.voxel_size)
    frame = jax.tree.map(lambda a: jnp.asarray(a)[None], traversal.map_frame(spec))
    starts, ends = _segments(spec, 0)
    pose = scene.initial_pose
    size = static.image_size
    depth = jnp.full((size, size), 0.26, jnp.float32).at[:, : size // 4].set(jnp.inf)
    cls = jnp.where(jnp.arange(size)[None, :] > size // 2, AVOCADO, BACKGROUND)
    cls = jnp.broadcast_to(cls, (size, size)).astype(jnp.int32)
    conf = jnp.full((size, size), 0.8, jnp.float32)

    def work(grid):
        walked = jax.vmap(lambda s, e: traversal.ray_linear_indices(grid, s, e, 64))(starts, ends)
        vmap_ = voxel_map.init_map(grid, scene.fruit_position, params)
        vmap_ = voxel_map.update_map(vmap_, depth, cls, conf, pose, static, params, grid)
        occupied = voxel_map.occupied(vmap_)
        targets = visibility.semantic_targets(vmap_, grid, static, capacity=64)
        away = Pose(pose.position + jnp.asarray([0.0, -0.05, 0.02]), pose.rotation)
        gain = visibility.semantic_gain(targets, occupied, grid, away, static, params)
        fields = march.march_fields(vmap_)
        loss, grad = jax.value_and_grad(
            lambda p: march.march_loss(
                fields, grid, p, scene.fruit_position, static, params, 20.0, 0.5, 8, 128
            )  # fmt: skip
        )(away.position)
        return walked, vmap_, targets, gain, loss, grad

    constant = jax.jit(jax.vmap(lambda _: work(spec)))(jnp.zeros(1))
    placed = jax.jit(jax.vmap(lambda f: work(traversal.place(spec, f))))(frame)
    assert_same(constant, placed)
    assert int(constant[2].count[0]) > 0 and float(constant[3][0]) > 0  # the gain saw targets


def _count_compiles(monkeypatch) -> list[int]:
    compiles: list[int] = []
    real = runner.compile_lowered
    monkeypatch.setattr(runner, "compile_lowered", lambda *a: compiles.append(1) or real(*a))
    return compiles


@pytest.mark.slow  # CI time: 63 s cold; the runner-level one-compile test stays
def test_bench_on_a_folder_of_six_moved_scenes_runs_with_one_compile(tmp_path, monkeypatch):
    folder = tmp_path / "scenes"
    folder.mkdir()
    for i, move in enumerate(MOVES6):
        write_scene(folder, f"moved{i}", *move)
    out = tmp_path / "bench"
    compiles = _count_compiles(monkeypatch)
    argv = ["bench", "--quick", "--trials", "1", "--planners", "gsnbv", "--scene", str(folder)]
    cli.main([*argv, "--no-stages", "--no-figures", "--out", str(out)])
    assert len(compiles) == 1
    manifest = json.loads((out / "manifest.json").read_text())
    names = [f"moved{i}" for i in range(len(MOVES6))]
    assert manifest["scenes"] == names and manifest["compiles"] == 1
    assert manifest["scene_groups"] == [
        {"voxel_size": 0.006, "grid": [71, 76, 141], "arm_base": [0.0, 0.0, 0.0], "scenes": names}
    ]
    boxes = {tuple(np.asarray(scene_mod.load_scene(f).scene.map_min)) for f in folder.glob("*")}
    assert len(boxes) == len(MOVES6)  # six places
    rows = (out / "trials.csv").read_text().splitlines()[1:]
    assert len(rows) == len(MOVES6)


def test_bench_refuses_a_folder_with_a_bad_scene_before_any_compile_or_write(
    tmp_path, monkeypatch, capsys
):
    folder = tmp_path / "scenes"
    folder.mkdir()
    for i, move in enumerate(MOVES6[:2]):
        write_scene(folder, f"moved{i}", *move)
    (folder / "z_empty.xml").write_text("<mujoco><worldbody></worldbody></mujoco>")
    out = tmp_path / "bench"
    compiles = _count_compiles(monkeypatch)
    with pytest.raises(SystemExit) as exc:
        cli.main(["bench", "--quick", "--trials", "1", "--scene", str(folder), "--out", str(out)])
    err = capsys.readouterr().err.strip().splitlines()
    assert exc.value.code == 2 and len(err) == 1, err
    assert str(folder / "z_empty.xml") in err[0] and "no fruit" in err[0], err
    assert not compiles and not out.exists()


def test_a_run_groups_its_scenes_by_shape_and_names_the_groups(tmp_path):
    folder = tmp_path / "scenes"
    folder.mkdir()
    files = [write_scene(folder, "a", *MOVES[0]), write_scene(folder, "b", 0.0, 0.0, 0.0, WIDE)]
    files.append(write_scene(folder, "c", *MOVES[1]))
    scenes_spec = study_spec.SceneSpec(files=tuple(str(f) for f in files))
    spec, _ = study_spec.study_spec(("gsnbv",), scenes_spec, 2, "quick")
    scenes = driver.load_scenes(spec, tmp_path / "out", print)
    items = driver.items_of(spec, len(scenes))
    groups = driver.make_groups(spec, scenes, items)
    assert [g.label for g in groups] == ["gsnbv [grid 71x76x141]", "gsnbv [grid 80x76x141]"]
    assert [g.scene_ids for g in groups] == [[0, 2], [1]]
    assert [sorted({b.scene for b in g.batch}) for g in groups] == [[0, 2], [1]]
    assert sum(len(g.batch) for g in groups) == len(items) == 6
    assert [g.ctx.plan.grid.dims for g in groups] == [(71, 76, 141), (80, 76, 141)]
    assert [(g["grid"], g["scenes"]) for g in driver.scene_groups_of(spec, scenes)] == [
        ([71, 76, 141], ["a", "c"]),
        ([80, 76, 141], ["b"]),
    ]


def test_the_pallas_walks_on_a_placed_grid_read_only_its_static_shape():
    """The walk kernels (interpreted here; Triton on a GPU) under jit and vmap over two
    places: the place enters only the walks' set-up outside the kernel (XLA), the kernel
    reads the grid's static dims alone (a traced origin captured by a pallas_call kernel
    would fail to trace), and each place gives the XLA walks' bits on its constant grid."""
    from gsnbv_jax.mapping import walks as walk_ops
    from gsnbv_jax.mapping import walks_pallas

    shape = dict(dims=(20, 17, 23), voxel_size=0.006)
    specs = [
        traversal.GridSpec(origin=o, **shape) for o in ((-0.06, -0.03, 0.0), (0.012, -0.09, 0.03))
    ]
    frames = jax.tree.map(lambda *a: jnp.asarray(np.stack(a)), *map(traversal.map_frame, specs))
    steps = walk_ops.los_max_steps(specs[0])
    rng = np.random.default_rng(4)
    lo, hi = np.asarray(specs[0].origin) - 0.03, np.asarray(specs[1].upper) + 0.03
    starts, ends = (jnp.asarray(rng.uniform(lo, hi, (2, 200, 3)).astype(np.float32)) for _ in "se")
    occupied = jnp.asarray(rng.uniform(size=(2, specs[0].num_voxels)) < 0.02)

    def kernels(grid, s, e, occ):
        walks = traversal.start_walks(grid, s, e)
        missed = walks_pallas.mark_missed(grid, walks, steps, interpret=True)
        return missed, walks_pallas.segments_clear(occ, grid, walks, steps, interpret=True)

    placed = jax.jit(jax.vmap(lambda f, s, e, o: kernels(traversal.place(specs[0], f), s, e, o)))(
        frames, starts, ends, occupied
    )
    for i, spec in enumerate(specs):
        index = jax.vmap(lambda s, e, g=spec: traversal.ray_linear_indices(g, s, e, steps))(
            starts[i], ends[i]
        )
        missed = np.zeros(spec.num_voxels + 1, bool)
        missed[np.asarray(index).reshape(-1)] = True
        clear = jax.vmap(
            lambda s, e, g=spec, o=occupied[i]: walk_ops.segment_clear(o, g, s, e, steps)
        )(starts[i], ends[i])
        np.testing.assert_array_equal(np.asarray(placed[0][i]), missed[:-1])
        np.testing.assert_array_equal(np.asarray(placed[1][i]), np.asarray(clear))
        assert 100 < int(missed.sum()) and not bool(np.all(clear))
