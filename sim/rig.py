"""The simulator's default stereo rig: a head-mounted pair like the paper's.

Two Prophesee EVK4 (Sony IMX636, 1280 x 720, 4.86 um pixels) behind 4 mm lenses: focal
length 4 mm / 4.86 um = 823 px, about 76 x 47 degrees. The right camera sits 70 mm to
the right of the left one (the paper's pair is 6-8 cm apart), toed in by half a degree
and slightly misaligned as a real mount is. Mild radtan distortion, monotone over the
whole field so that the projection never folds back into the image.

All projection goes through :class:`calibration.StereoRig` (one camera model).
"""

from __future__ import annotations

import numpy as np

from calibration import Camera, StereoRig

__all__ = ["EVK4_RESOLUTION", "default_rig", "rig_for_resolution", "parse_resolution"]

EVK4_RESOLUTION = (1280, 720)

# Intrinsics at 1280 x 720 (px) and radtan [k1, k2, p1, p2, k3].
_CAM0 = dict(fx=823.0, fy=823.6, cx=641.3, cy=357.9,
             dist=[-0.071, 0.017, 0.0004, -0.0003, 0.0])
_CAM1 = dict(fx=825.1, fy=825.4, cx=636.2, cy=362.4,
             dist=[-0.068, 0.015, -0.0002, 0.0005, 0.0])
_BASELINE_MM = 70.0
_ROT_DEG = (0.25, -0.5, 0.1)  # small rotation of camera 1 about its x, y, z axes


def _rotation(rx: float, ry: float, rz: float) -> np.ndarray:
    ax, ay, az = np.radians([rx, ry, rz])
    Rx = np.array([[1, 0, 0], [0, np.cos(ax), -np.sin(ax)], [0, np.sin(ax), np.cos(ax)]])
    Ry = np.array([[np.cos(ay), 0, np.sin(ay)], [0, 1, 0], [-np.sin(ay), 0, np.cos(ay)]])
    Rz = np.array([[np.cos(az), -np.sin(az), 0], [np.sin(az), np.cos(az), 0], [0, 0, 1]])
    return Rz @ Ry @ Rx


def default_rig() -> StereoRig:
    """The full-resolution (1280 x 720) default rig; ``X1 = R X0 + T``, T in mm."""
    cams = [Camera.from_intrinsics(c["fx"], c["fy"], c["cx"], c["cy"], c["dist"],
                                   "radtan", EVK4_RESOLUTION) for c in (_CAM0, _CAM1)]
    R = _rotation(*_ROT_DEG)
    centre1 = np.array([_BASELINE_MM, 0.4, -0.8])  # camera 1's centre in camera-0 coords
    T = -R @ centre1
    return StereoRig(cams[0], cams[1], R, T)


def rig_for_resolution(width: int, height: int, base: StereoRig | None = None) -> StereoRig:
    """``base`` (default: :func:`default_rig`) resampled to ``width`` x ``height``."""
    base = default_rig() if base is None else base
    if (width, height) == base.cam0.resolution == base.cam1.resolution:
        return base
    return base.scaled(width, height)


def parse_resolution(text: str) -> tuple[int, int]:
    """``"320x180"`` -> (320, 180)."""
    try:
        w, h = (int(v) for v in str(text).lower().split("x"))
    except ValueError:
        raise ValueError(f"resolution must look like WIDTHxHEIGHT, e.g. 320x180, got {text!r}") from None
    if w < 16 or h < 16 or w > 4096 or h > 4096:
        raise ValueError(f"resolution {w}x{h} is outside 16..4096 px per side")
    return w, h
