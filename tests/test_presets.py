"""The named presets are Python objects in one module, and every reader of a preset name
refuses a bad one with the same words (presets.refusal)."""

from __future__ import annotations

import pytest

from gsnbv_jax import presets
from gsnbv_jax.curation import parse
from gsnbv_jax.planners import base, catalog
from gsnbv_jax.study import spec


def test_the_presets_set_spec_fidelity():
    # SPEC §2 and §4: 640 px and 3 mm at the paper's fidelity; quick halves and doubles.
    assert presets.static("paper").image_size == 640 and presets.static("paper").voxel_size == 0.003
    assert presets.static("quick").image_size == 320 and presets.static("quick").voxel_size == 0.006
    assert presets.static("quick", max_iterations=3).max_iterations == 3
    assert presets.NAMES == ("paper", "quick")
    assert presets.of_flag(True) == "quick" and presets.of_flag(False) == "paper"
    for name in presets.NAMES:  # a planner's preset lays its own values over these
        static = catalog.preset(name).static
        assert (static.image_size, static.voxel_size) == (
            presets.PRESETS[name].image_size,
            presets.PRESETS[name].voxel_size,
        )


@pytest.mark.parametrize("bad", ["fast", "", None, 3, "Paper"])
def test_every_reader_refuses_a_bad_name_with_the_same_words(bad):
    said = presets.refusal(bad)
    assert said == f"must be 'paper' or 'quick', got {bad!r}"
    with pytest.raises(ValueError, match="^preset: must be 'paper' or 'quick'"):
        presets.check(bad)
    with pytest.raises(ValueError, match="^preset: must be"):
        catalog.preset(bad)
    with pytest.raises(spec.SweepFileError) as err:
        spec.study_spec(("gsnbv",), spec.SceneSpec(groups=(1,)), 1, bad)
    assert said in str(err.value)
    with pytest.raises(parse.SuiteFileError) as err:
        parse._preset(bad, "generator.preset")
    assert said in str(err.value) and "generator.preset" in str(err.value)


def test_a_planner_cannot_give_values_for_a_preset_that_does_not_exist():
    with pytest.raises(ValueError, match=r"register\('x'\): static_presets: must be 'paper'"):
        base.registration("x", lambda ctx: None, static_presets={"fast": {}})
