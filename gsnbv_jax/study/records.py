"""Trial arrays -> rows of DESIGN.md's results schema (trials.csv / trial.json, views.csv)."""

from __future__ import annotations

import numpy as np

from gsnbv_jax.files import loader
from gsnbv_jax.files.loader import STR, Cell, Doc, Table
from gsnbv_jax.files.output import csv_text as csv_text  # re-exported: records.csv_text
from gsnbv_jax.files.output import read_csv as read_csv  # no schema: points.csv and such
from gsnbv_jax.planners.base import FAILURE_NAMES
from gsnbv_jax.trial import VIEW0_STATES

TRIAL_FIELDS = (
    "planner",
    "scene",
    "seed",
    "success",
    "iterations",
    "pos_err_m",
    "axis_err_deg",
    "final_unoccluded",
    "failure_reason",
    # Beyond DESIGN.md's first schema (docs/scores.md, "True and believed success").
    "believed_success",
    "best_true_s_pick",
    "first_true_pickable_view",
    "view0_state",
    "view0_visible_fraction",
    "view0_true_s_dis",
    "prior_error_m",
)
VIEW_FIELDS = (
    "planner",
    "scene",
    "seed",
    "view",
    "s_dis",
    "s_occ",
    "unoccluded_rate",
    "s_pick",
    "true_s_pick",
    "cam_x",
    "cam_y",
    "cam_z",
    "cam_qw",
    "cam_qx",
    "cam_qy",
    "cam_qz",
)


# ---------------------------------------------------------------- schemas (files/loader.py)

_NUMBER = Cell("float", empty=True)  # "" is NaN: not measured
# Every column a trials, views or parts file may have, with its cell type: DESIGN.md's
# schema, the columns beyond it, study.driver's result, suite and part columns.
COLUMNS = {
    **dict.fromkeys(("item", "point", "seed", "view", "iterations"), Cell("int")),
    **dict.fromkeys(("planner", "scene"), Cell("name")),
    **dict.fromkeys(("success", "believed_success"), Cell("bool")),
    "failure_reason": Cell("choice", choices=FAILURE_NAMES),
    "view0_state": Cell("choice", choices=VIEW0_STATES),
    "first_true_pickable_view": Cell("int"),
    "extra_iterations": Cell("int", empty=True),  # empty: no oracle, or never truly pickable
    **dict.fromkeys(("track", "stratum"), Cell("text")),
    **dict.fromkeys(
        (
            "pos_err_m",
            "axis_err_deg",
            "final_unoccluded",
            "initial_unoccluded",
            "final_s_pick",
            "best_true_s_pick",
            "view0_visible_fraction",
            "view0_true_s_dis",
            "prior_error_m",
            "oracle_s_pick",
            "regret_s_pick",
            *VIEW_FIELDS[4:],
        ),
        _NUMBER,
    ),
}
_OLD = "written before the column existed"
# Columns an older trials.csv lacks, and what readers do without them (docs/scores.md).
TRIAL_DEFAULTS = {
    "believed_success": f"{_OLD}: success is the planner's own verdict, shown alone",
    "best_true_s_pick": f"{_OLD}: regret is taken from final_s_pick",
    "first_true_pickable_view": f"{_OLD}: extra_iterations from iterations",
    **dict.fromkeys(
        ("view0_state", "view0_visible_fraction", "view0_true_s_dis", "prior_error_m"),
        f"{_OLD}: no view-0 or prior breakdown",
    ),
    "track": "a suite without tracks, or not a suite study",
    "stratum": "not a suite study",
    **dict.fromkeys(
        ("final_s_pick", "oracle_s_pick", "regret_s_pick", "extra_iterations"),
        "not a suite study: no regret",
    ),
    "initial_unoccluded": "a study's trials.csv: Fig. 8 reads it from views.csv",
}
TRIALS = Table(
    "a study's trials.csv",
    COLUMNS,
    required=TRIAL_FIELDS[:9],  # DESIGN.md's first schema
    optional=TRIAL_DEFAULTS,
)
# A sweep's trials.csv (its columns are study.driver.part_fields): a column not named in
# COLUMNS is a swept value, which is never empty.
SWEEP_TRIALS = Table(
    "a sweep's trials.csv",
    COLUMNS,
    required=("item", "point", *TRIAL_FIELDS[:9]),
    optional=TRIAL_DEFAULTS,
    other=Cell("name"),
)
VIEWS = Table(
    "a views.csv",
    COLUMNS,
    required=tuple(f for f in VIEW_FIELDS if f != "true_s_pick"),
    optional={"true_s_pick": f"{_OLD}: views are scored as the planner believed them"},
)


def trials_table(header_has_item: bool) -> Table:
    return SWEEP_TRIALS if header_has_item else TRIALS


def read_trials(path) -> list[dict]:
    """A study's or a sweep's trials.csv, checked (a sweep's has the item column)."""
    first = loader.first_line(path)  # b"" where unreadable: the loader says what is wrong
    return loader.load_csv(path, trials_table(b"item" in first.split(b",")))


def read_views(path) -> list[dict]:
    return loader.load_csv(path, VIEWS)


def part_table(fields: tuple[str, ...] | None, views: bool) -> Table:
    """A ``parts/`` chunk's schema: exactly this version's ``fields`` (None: any columns
    of a chunk, each of its type), its trials or its views."""
    required = ("item", *VIEW_FIELDS) if views else ("item", "point", *TRIAL_FIELDS[:9])
    what = "a parts/ views chunk" if views else "a parts/ trials chunk"
    other = None if views else Cell("name")
    return Table(what, COLUMNS, required, other=other, exact=fields)


STORED_SWEEP_FIX = "restore it: it is the copy of the sweep file the folder was run from"
_NAMES = loader.list_of(STR)
# A study's or a sweep's manifest.json: the keys every one has (older ones: no kind,
# trials or suite; readers then take the kind from the folder's files and the trial
# count from trials.csv).
MANIFEST = Doc(
    "a study's or sweep's manifest",
    keys={"planners": _NAMES, "scenes": _NAMES, "preset": loader.one_of("quick", "paper")},
    optional={
        "kind": loader.one_of("study", "sweep"),
        "name": STR,
        "trials": loader.INT,
        "points": loader.INT,
        "image_size": loader.INT,
        "max_iterations": loader.INT,
        "voxel_size": loader.NUMBER,
        "pick_threshold": loader.NUMBER,
        "figures": _NAMES,
        "seeds": loader.list_of(loader.INT),
        "sessions": loader.list_of(loader.OBJECT),
        "fixed_static": loader.optional(loader.OBJECT),
        "fixed_params": loader.optional(loader.OBJECT),
        "stage_times": loader.OBJECT,
        "compile_cache_state": loader.optional(
            loader.one_of("cold", "warm", "partly warm", "off", "unused")
        ),
        "batch": loader.OBJECT,
        "scene_files": loader.OBJECT,
        "suite": loader.optional(
            Doc(
                "a suite study's suite entry",
                keys={"name": STR},
                optional={
                    "strata": _NAMES,
                    "tracks": _NAMES,
                    "oracle_preset": loader.optional(STR),
                },
            )
        ),
        **dict.fromkeys(("compile_s", "run_s", "wall_s", "compile_wall_s"), loader.NUMBER),
    },
)
# study.json: the study's definition (spec.study_spec), whose hash state.json records.
STUDY = Doc(
    "a study's definition (study.json)",
    keys={
        "kind": loader.one_of("study"),
        "planners": _NAMES,
        "scenes": Doc("study.json's scenes", keys={"groups": loader.LIST, "files": _NAMES}),
        "trials": loader.INT,
        "first_seed": loader.INT,
        "preset": loader.one_of("quick", "paper"),
        "noise": loader.BOOL,
    },
    optional={"suite": STR, "params": loader.OBJECT, "static": loader.OBJECT},
    fix="restore it, or redo the study with --force",
)


def trial_row(result, planner: str, scene: str, seed: int, index=()) -> dict:
    """One trial's row; ``index`` selects it from a batched result."""
    pick = lambda a: np.asarray(a)[index]  # noqa: E731
    success = bool(pick(result.success))
    return {
        "planner": planner,
        "scene": scene,
        "seed": int(seed),
        "success": success,
        "iterations": int(pick(result.iterations)),
        # Pose errors are reported for successful trials (SPEC §8); kept for all here.
        "pos_err_m": float(pick(result.position_error)),
        "axis_err_deg": float(pick(result.axis_error_deg)),
        "final_unoccluded": float(pick(result.final_unoccluded)),
        "failure_reason": FAILURE_NAMES[int(pick(result.failure))] if not success else "",
        "believed_success": bool(pick(result.believed_success)),
        "best_true_s_pick": float(pick(result.best_true_s_pick)),
        "first_true_pickable_view": int(pick(result.first_true_pickable)),
        "view0_state": VIEW0_STATES[int(pick(result.view0_state))],
        "view0_visible_fraction": float(pick(result.view0_visible_fraction)),
        "view0_true_s_dis": float(pick(result.view0_true_s_dis)),
        "prior_error_m": float(pick(result.prior_error_m)),
    }


def view_rows(log, planner: str, scene: str, seed: int, index=()) -> list[dict]:
    """One row per view actually taken (no padding rows after the end)."""
    pick = lambda a: np.asarray(a)[index]  # noqa: E731
    taken = pick(log.taken)
    rows = []
    for k in np.flatnonzero(taken):
        pos, quat = pick(log.position)[k], pick(log.quat)[k]
        rows.append(
            {
                "planner": planner,
                "scene": scene,
                "seed": int(seed),
                "view": int(k),
                "s_dis": float(pick(log.s_dis)[k]),
                "s_occ": float(pick(log.s_occ)[k]),
                "unoccluded_rate": float(pick(log.unoccluded)[k]),
                "s_pick": float(pick(log.s_pick)[k]),
                "true_s_pick": float(pick(log.true_s_pick)[k]),
                "cam_x": float(pos[0]),
                "cam_y": float(pos[1]),
                "cam_z": float(pos[2]),
                "cam_qw": float(quat[0]),
                "cam_qx": float(quat[1]),
                "cam_qy": float(quat[2]),
                "cam_qz": float(quat[3]),
            }
        )
    return rows
