"""The no-detection prior (SPEC §3, "No detection yet"): where a trial whose first view
found no fruit is told to look, the same for every planner.

It is built from what the operator knows, never from the scene's true fruit pose: the
initial camera was aimed at the fruit, with an error, from a distance in a known range.
So the prior lies along the initial camera's optical axis, turned by an angle drawn
uniformly over a cone of half angle ``prior_aim_error_deg`` (area-uniform: the angle is
max * sqrt(u), in a uniformly drawn direction around the axis), at a depth drawn
uniformly in [``prior_depth_min``, ``prior_depth_max``]. The draws come from the
trial's own key, so the prior's error given the truth is exactly this model plus
whatever aim error the scene's camera already has (a suite file says which: its
``[prior]`` table and its generator's ``camera_aim_error_deg``).
"""

from __future__ import annotations

import jax
import jax.numpy as jnp
from jaxtyping import Array, Float

from gsnbv_jax.config import Params
from gsnbv_jax.types import Pose


def no_detection_prior(key: jax.Array, pose: Pose, params: Params) -> Float[Array, " 3"]:
    """The prior fruit position (world, (3,)) for a first view at ``pose`` that saw no fruit."""
    k_angle, k_turn, k_depth = jax.random.split(key, 3)
    angle = jnp.deg2rad(params.prior_aim_error_deg) * jnp.sqrt(jax.random.uniform(k_angle))
    turn = jax.random.uniform(k_turn, maxval=2.0 * jnp.pi)
    # The camera frame's x and y are perpendicular to its optical axis z.
    side, down, axis = pose.rotation[:, 0], pose.rotation[:, 1], pose.rotation[:, 2]
    direction = jnp.cos(angle) * axis + jnp.sin(angle) * (
        jnp.cos(turn) * side + jnp.sin(turn) * down
    )
    depth = params.prior_depth_min + jax.random.uniform(k_depth) * (
        params.prior_depth_max - params.prior_depth_min
    )
    return pose.position + depth * direction
