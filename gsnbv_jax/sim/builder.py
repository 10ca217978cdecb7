"""MJCF writer for avocado trees: the paper scene (Groups 1 and 2) and seeded families.

A tree is described by a ``TreeLayout`` (plain numbers) and written as MJCF in the
scene file conventions of SPEC §1: class by geom name, fruit truth as the
``avocado`` body frame, an ``initial`` camera, ``map_box`` and ``canopy_box`` sites,
``obstacle*`` geoms for boards, every geom ``contype="0" conaffinity="0"``.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

# Scene-wide boxes of the paper scene (SPEC §1, §4).
PAPER_MAP_MIN = (-0.21, -0.61, 0.23)
PAPER_MAP_SIZE = (0.42, 0.45, 0.84)
PAPER_CANOPY_CENTER = (0.01, -0.50, 0.45)
PAPER_CANOPY_SIZE = (0.22, 0.43, 0.42)
PAPER_ROOT = (0.01, -0.50, 0.03)
PAPER_FRUIT = (0.01, -0.36, 0.559)
PAPER_CAMERA = (0.01, -0.10, 0.575)
PAPER_CAMERA_TARGET = (0.01, -0.50, 0.55)
PAPER_BOARD = {"center": (-0.10, -0.32, 0.30), "half": (0.005, 0.065, 0.30), "yaw": -0.6}


@dataclasses.dataclass(frozen=True)
class Leaf:
    center: tuple[float, float, float]
    half_length: float  # along the leaf's local x
    half_width: float  # local y
    yaw: float  # rotation about world z (rad)
    pitch: float  # tilt of the leaf's long axis out of the horizontal (rad)
    roll: float  # rotation about the long axis (rad): 0 = lying flat
    thickness: float = 0.001


@dataclasses.dataclass(frozen=True)
class Branch:
    start: tuple[float, float, float]
    end: tuple[float, float, float]
    radius: float


@dataclasses.dataclass(frozen=True)
class Board:
    center: tuple[float, float, float]
    half: tuple[float, float, float]
    yaw: float


@dataclasses.dataclass(frozen=True)
class TreeLayout:
    """Every number of one tree scene."""

    fruit_center: tuple[float, float, float] = PAPER_FRUIT
    fruit_axis_tilt: tuple[float, float] = (0.0, 0.0)  # (tilt rad, azimuth of tilt rad)
    fruit_width: float = 0.040
    fruit_height: float = 0.065
    fruit_pear: float = 1.0  # 0 = round, 1 = pear (narrow neck)
    peduncle_length: float = 0.084
    peduncle_radius: float = 0.0015
    peduncle_curve: tuple[float, float] = (0.014, 0.004)  # tip offset (x, y) in fruit frame
    trunk_top: float = 0.62
    trunk_radius: float = 0.012
    root: tuple[float, float, float] = PAPER_ROOT
    branches: tuple[Branch, ...] = ()
    leaves: tuple[Leaf, ...] = ()
    boards: tuple[Board, ...] = ()
    camera: tuple[float, float, float] = PAPER_CAMERA
    camera_target: tuple[float, float, float] = PAPER_CAMERA_TARGET
    map_min: tuple[float, float, float] = PAPER_MAP_MIN
    map_size: tuple[float, float, float] = PAPER_MAP_SIZE
    canopy_center: tuple[float, float, float] = PAPER_CANOPY_CENTER
    canopy_size: tuple[float, float, float] = PAPER_CANOPY_SIZE
    padding_geoms: int = 0  # spare geoms parked far away so a family shares one capacity


def _fmt(values) -> str:
    return " ".join(f"{float(v):.6g}" for v in values)


def _euler_to_quat(yaw: float, pitch: float, roll: float) -> tuple[float, ...]:
    """Quaternion (w, x, y, z) of R = Rz(yaw) Ry(-pitch) Rx(roll)."""

    def axis_quat(axis: int, angle: float) -> np.ndarray:
        q = np.zeros(4)
        q[0] = math.cos(angle / 2)
        q[1 + axis] = math.sin(angle / 2)
        return q

    def mul(a: np.ndarray, b: np.ndarray) -> np.ndarray:
        w1, x1, y1, z1 = a
        w2, x2, y2, z2 = b
        return np.array(
            [
                w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
                w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
                w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
            ]
        )

    q = mul(mul(axis_quat(2, yaw), axis_quat(1, -pitch)), axis_quat(0, roll))
    return tuple(q)


def _camera_xyaxes(eye, target) -> str:
    """MuJoCo camera frame (looks along -z, y up) for a look-at with world +z up."""
    eye, target = np.asarray(eye, float), np.asarray(target, float)
    forward = (target - eye) / np.linalg.norm(target - eye)
    right = np.cross(forward, [0.0, 0.0, 1.0])
    right /= np.linalg.norm(right)
    up = np.cross(right, forward)
    return _fmt(np.concatenate([right, up]))


def _fruit_geoms(layout: TreeLayout) -> list[str]:
    """Pear from two ellipsoids (body and neck) and a curved capsule peduncle, fruit frame."""
    w, h, pear = layout.fruit_width, layout.fruit_height, layout.fruit_pear
    half_w = w / 2
    # Round fruit: one ellipsoid of the full height. Pear: a wide lower body and a
    # narrower neck whose union spans the same height, centred on the frame origin.
    body_half_h = (0.5 - 0.146 * pear) * h
    body_z = -h / 2 + body_half_h
    neck_half_w = half_w * (1.0 - 0.375 * pear)
    neck_half_h = (0.5 - 0.192 * pear) * h
    neck_z = h / 2 - neck_half_h
    geoms = [
        f'<geom name="avocado_body" type="ellipsoid" size="{_fmt([half_w, half_w, body_half_h])}" '
        f'pos="0 0 {body_z:.6g}" material="avocado"/>',
        f'<geom name="avocado_neck" type="ellipsoid" '
        f'size="{_fmt([neck_half_w, neck_half_w, neck_half_h])}" pos="0 0 {neck_z:.6g}" '
        f'material="avocado"/>',
    ]
    # Peduncle: a quadratic curve from the fruit top, in 3 capsules.
    tip_x, tip_y = layout.peduncle_curve
    base = np.array([0.0, 0.0, h / 2 - 0.002])
    pts = [
        base + np.array([tip_x * s * s, tip_y * s * s, layout.peduncle_length * s])
        for s in np.linspace(0.0, 1.0, 4)
    ]
    for i in range(3):
        geoms.append(
            f'<geom name="peduncle_{i}" type="capsule" size="{layout.peduncle_radius:.6g}" '
            f'fromto="{_fmt(np.concatenate([pts[i], pts[i + 1]]))}" material="peduncle"/>'
        )
    return geoms


def fruit_axis_vector(layout: TreeLayout) -> np.ndarray:
    tilt, azim = layout.fruit_axis_tilt
    return np.array(
        [math.sin(tilt) * math.cos(azim), math.sin(tilt) * math.sin(azim), math.cos(tilt)]
    )


def _fruit_quat(layout: TreeLayout) -> tuple[float, ...]:
    axis = fruit_axis_vector(layout)
    z = np.array([0.0, 0.0, 1.0])
    cross = np.cross(z, axis)
    s = np.linalg.norm(cross)
    if s < 1e-12:
        return (1.0, 0.0, 0.0, 0.0)
    angle = math.atan2(s, float(axis @ z))
    k = cross / s
    return (math.cos(angle / 2), *(k * math.sin(angle / 2)))


def peduncle_tip_world(layout: TreeLayout) -> np.ndarray:
    """Where the peduncle ends (a branch should reach it)."""
    axis_q = _fruit_quat(layout)
    w, x, y, z = axis_q
    rot = np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )
    tip_local = np.array(
        [*layout.peduncle_curve, layout.fruit_height / 2 - 0.002 + layout.peduncle_length]
    )
    return np.asarray(layout.fruit_center) + rot @ tip_local


def _header_lines(layout: TreeLayout, name: str) -> list[str]:
    """The model's settings and materials, the world's light and ground, pot and trunk."""
    root = np.asarray(layout.root)
    return [
        f'<mujoco model="{name}">',
        '  <compiler angle="radian"/>',
        '  <visual><global offwidth="640" offheight="640"/>'
        '<headlight ambient="0.35 0.35 0.35" diffuse="0.6 0.6 0.6"/></visual>',
        '  <default><geom contype="0" conaffinity="0"/></default>',
        "  <asset>",
        '    <material name="ground" rgba="0.45 0.38 0.30 1"/>',
        '    <material name="bark" rgba="0.40 0.28 0.18 1"/>',
        '    <material name="leaf" rgba="0.18 0.45 0.16 1"/>',
        '    <material name="avocado" rgba="0.22 0.32 0.10 1"/>',
        '    <material name="peduncle" rgba="0.50 0.42 0.20 1"/>',
        '    <material name="board" rgba="0.75 0.70 0.60 1"/>',
        "  </asset>",
        "  <worldbody>",
        '    <light pos="0 0 2" dir="0 0 -1" directional="true"/>',
        '    <geom name="ground" type="plane" size="2 2 0.01" material="ground"/>',
        f'    <geom name="pot" type="box" size="0.07 0.07 {root[2] / 2:.6g}" '
        f'pos="{_fmt([root[0], root[1], root[2] / 2])}" material="bark"/>',
        f'    <geom name="trunk" type="capsule" size="{layout.trunk_radius:.6g}" '
        f'fromto="{_fmt([*root, root[0], root[1], layout.trunk_top])}" material="bark"/>',
    ]


def _canopy_lines(layout: TreeLayout) -> list[str]:
    """The branches, leaves and boards, then the invisible spare geoms padding the scene."""
    lines = []
    for i, b in enumerate(layout.branches):
        lines.append(
            f'    <geom name="branch_{i}" type="capsule" size="{b.radius:.6g}" '
            f'fromto="{_fmt([*b.start, *b.end])}" material="bark"/>'
        )
    for i, leaf in enumerate(layout.leaves):
        q = _euler_to_quat(leaf.yaw, leaf.pitch, leaf.roll)
        size = [leaf.half_length, leaf.half_width, leaf.thickness]
        lines.append(
            f'    <geom name="leaf_{i}" type="ellipsoid" size="{_fmt(size)}" '
            f'pos="{_fmt(leaf.center)}" quat="{_fmt(q)}" material="leaf"/>'
        )
    for i, board in enumerate(layout.boards):
        q = _euler_to_quat(board.yaw, 0.0, 0.0)
        suffix = "board" if i == 0 else f"board_{i}"
        lines.append(
            f'    <geom name="obstacle_{suffix}" type="box" size="{_fmt(board.half)}" '
            f'pos="{_fmt(board.center)}" quat="{_fmt(q)}" material="board"/>'
        )
    for i in range(layout.padding_geoms):
        lines.append(
            f'    <geom name="spare_{i}" type="sphere" size="0.001" '
            f'pos="{_fmt([50.0 + i, 50, -50])}" rgba="0 0 0 0"/>'
        )
    return lines


def _footer_lines(layout: TreeLayout) -> list[str]:
    """The fruit body, the map and canopy box sites and the initial camera."""
    lines = [
        f'    <body name="avocado" pos="{_fmt(layout.fruit_center)}" '
        f'quat="{_fmt(_fruit_quat(layout))}">'
    ]
    lines += [f"      {g}" for g in _fruit_geoms(layout)]
    lines.append("    </body>")
    map_half = np.asarray(layout.map_size) / 2
    map_center = np.asarray(layout.map_min) + map_half
    return lines + [
        f'    <site name="map_box" type="box" pos="{_fmt(map_center)}" size="{_fmt(map_half)}" '
        'rgba="0 0 1 0.05"/>',
        f'    <site name="canopy_box" type="box" pos="{_fmt(layout.canopy_center)}" '
        f'size="{_fmt(np.asarray(layout.canopy_size) / 2)}" rgba="1 0 0 0.05"/>',
        f'    <camera name="initial" pos="{_fmt(layout.camera)}" '
        f'xyaxes="{_camera_xyaxes(layout.camera, layout.camera_target)}" fovy="69.4"/>',
        "  </worldbody>",
        "</mujoco>",
        "",
    ]


def layout_to_mjcf(layout: TreeLayout, name: str = "avocado_tree") -> str:
    """The MJCF text of one tree scene."""
    return "\n".join([*_header_lines(layout, name), *_canopy_lines(layout), *_footer_lines(layout)])
