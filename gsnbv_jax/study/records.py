"""Trial arrays -> rows of DESIGN.md's results schema (trials.csv / trial.json, views.csv)."""

from __future__ import annotations

import numpy as np

from gsnbv_jax.planners.base import FAILURE_NAMES
from gsnbv_jax.study.io import csv_text as csv_text  # re-exported: records.csv_text
from gsnbv_jax.study.io import read_csv as read_csv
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
