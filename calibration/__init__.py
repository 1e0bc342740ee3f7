"""Stereo calibration for numpy code: camera models, the stereo rig, file formats, and
calibrating a rig from event recordings of a blinking checkerboard.

Conventions match ``model/geometry.py``: OpenCV pixel centres, radtan
``[k1, k2, p1, p2, k3]`` (or rational ``[k1, k2, p1, p2, k3, k4, k5, k6]``, equidistant
``[k1..k4]``; the torch model takes radtan only), ``X1 = R X0 + T`` with T in mm,
``t_cam0 = t_cam1 + time_offset_us``. Imports numpy, OpenCV, PyYAML and ``events``;
never torch.
"""

from .camera import MODELS, Camera, triangulate
from .errors import ROTATION_TOL, CalibrationError
from .formats import (FORMATS, WRITE_FORMATS, RigFile, detect_format, load_dsec, load_rig,
                      read_rig, save_rig)
from .rig import Rectification, StereoRig, remap_events, rotation_angle_deg, vertical_disparity

__all__ = [
    "Camera", "StereoRig", "Rectification", "CalibrationError", "MODELS", "ROTATION_TOL",
    "triangulate", "remap_events", "rotation_angle_deg", "vertical_disparity",
    "FORMATS", "WRITE_FORMATS", "detect_format", "load_rig", "read_rig", "RigFile", "save_rig",
    "load_dsec",
    "calibrate_from_events", "CalibrationReport",
]


def __getattr__(name):
    # from_events pulls in tqdm and the events readers; load it on first use only.
    if name in ("calibrate_from_events", "CalibrationReport"):
        from . import from_events

        return getattr(from_events, name)
    raise AttributeError(f"module 'calibration' has no attribute {name!r}")
