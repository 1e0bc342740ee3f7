"""ROS camera_info pairs (left + right), by stem, either file, or a folder."""

from __future__ import annotations

import os
import re
import warnings
from pathlib import Path

import numpy as np

from common.atomic import atomic_write_text

from ..camera import Camera
from ..errors import CalibrationError, as_matrix, as_resolution, as_rotation, check_focal
from ..rig import StereoRig
from .common import _ROS_MODELS, _camera, _dist, _flow, _get, _model, _read_yaml, _rig
from .opencv import _cv_matrix


_SIDE = re.compile(r"(?<![A-Za-z])(left|right)(?![A-Za-z])", re.IGNORECASE)
_OTHER = {"left": "right", "right": "left", "Left": "Right", "Right": "Left", "LEFT": "RIGHT",
          "RIGHT": "LEFT"}


def _folder_pair(folder: Path) -> tuple[Path, Path]:
    """The camera_info pair in a folder: left.yaml / right.yaml, else the one file whose
    name has the word left and the one with right (``..._left_ros.yaml``)."""
    plain = folder / "left.yaml", folder / "right.yaml"
    if folder.is_dir() and not all(p.exists() for p in plain):
        found = {"left": [], "right": []}
        for p in sorted(folder.iterdir()):
            m = list(_SIDE.finditer(p.stem))
            if p.suffix.lower() in (".yaml", ".yml") and m:
                found[m[-1].group(1).lower()].append(p)
        if len(found["left"]) == 1 and len(found["right"]) == 1:
            return found["left"][0], found["right"][0]
    return plain


def ros_paths(path) -> tuple[Path, Path]:
    """(left, right) camera_info paths for a ROS pair addressed by ``path`` (see module doc):
    a folder, a stem, or either file of a pair whose names differ only in the word
    ``left`` / ``right`` (``rig_left.yaml``, ``cam-left_ros.yaml``, ``left.yaml``)."""
    folder = os.fspath(path).endswith(("/", os.sep))
    path = Path(path)
    if path.is_dir() or folder:
        return _folder_pair(path)
    stem, suffix = path.stem, path.suffix or ".yaml"
    sides = list(_SIDE.finditer(stem))
    if sides:
        m = sides[-1]
        word = m.group(1)
        other = _OTHER.get(word, "right" if word.lower() == "left" else "left")
        a, b = stem[:m.start()], stem[m.end():]
        mine, theirs = path.with_name(stem + suffix), path.with_name(a + other + b + suffix)
        return (mine, theirs) if word.lower() == "left" else (theirs, mine)
    return path.with_name(f"{stem}_left{suffix}"), path.with_name(f"{stem}_right{suffix}")


def _ros_matrix(node, field: str, file, shape) -> np.ndarray:
    if isinstance(node, dict) and "__matrix__" not in node:
        data = _get(node, "data", f"{field}.data", file)
        return as_matrix(data, shape, f"{field}.data", file)
    return _cv_matrix(node, field, file, shape)


def _load_ros_one(path: Path):
    data = _read_yaml(path)
    if not isinstance(data, dict):
        raise CalibrationError("expected a camera_info mapping", file=path, field="<top level>")
    w = _get(data, "image_width", "image_width", path)
    h = _get(data, "image_height", "image_height", path)
    res = as_resolution([w, h], "image_width/image_height", path)
    K = check_focal(_ros_matrix(_get(data, "camera_matrix", "camera_matrix", path),
                                "camera_matrix", path, (3, 3)), "camera_matrix", path)
    model = _model(_get(data, "distortion_model", "distortion_model", path), _ROS_MODELS,
                   "distortion_model", path)
    dnode = _get(data, "distortion_coefficients", "distortion_coefficients", path)
    draw = dnode.get("data") if isinstance(dnode, dict) and "__matrix__" not in dnode else dnode
    if draw is None:
        raise CalibrationError("missing", file=path, field="distortion_coefficients.data")
    if isinstance(draw, dict):
        draw = _cv_matrix(draw, "distortion_coefficients", path).ravel()
    model, D = _dist(draw, model, "distortion_coefficients.data", path)
    R = as_rotation(_ros_matrix(_get(data, "rectification_matrix", "rectification_matrix", path),
                                "rectification_matrix", path, (3, 3)),
                    "rectification_matrix.data", path)
    P = _ros_matrix(_get(data, "projection_matrix", "projection_matrix", path),
                    "projection_matrix", path, (3, 4))
    if P[0, 0] <= 0 or P[1, 1] <= 0:
        raise CalibrationError(f"focal lengths must be positive, got {P[0, 0]:g}, {P[1, 1]:g}",
                               file=path, field="projection_matrix.data")
    return _camera(K, D, model, res, path, "camera_matrix"), R, P


def _load_ros(path, notes=None) -> StereoRig:
    lp, rp = (Path(path[0]), Path(path[1])) if isinstance(path, tuple) else ros_paths(path)
    for p in (lp, rp):
        if not p.exists():
            raise CalibrationError(f"ROS pair needs both {lp.name} and {rp.name}", file=p,
                                   field="<file>")
    cam0, R0, _ = _load_ros_one(lp)
    cam1, R1, P1 = _load_ros_one(rp)
    t_rect = np.array([P1[0, 3] / P1[0, 0], P1[1, 3] / P1[1, 1], P1[2, 3]])
    R = R1.T @ R0
    T = R1.T @ t_rect * 1000.0
    if notes is not None:
        notes.append(f"pair {lp.name} (cam0) + {rp.name} (cam1); extrinsics from their "
                     "rectification and projection matrices (ROS: P translation in metres)")
    return _rig(cam0, cam1, R, T, 0.0, rp)


def _ros_text(cam: Camera, name: str, R: np.ndarray, P: np.ndarray) -> str:
    dm = {"radtan": "plumb_bob", "rational": "rational_polynomial",
          "equidistant": "equidistant"}[cam.model]
    d = cam.cv_dist

    def mat(key, a):
        a = np.asarray(a, dtype=np.float64)
        return (f"{key}:\n  rows: {a.shape[0]}\n  cols: {a.shape[1]}\n  data: {_flow(a)}")

    return "\n".join([
        f"image_width: {cam.width}", f"image_height: {cam.height}", f"camera_name: {name}",
        mat("camera_matrix", cam.K), f"distortion_model: {dm}",
        mat("distortion_coefficients", d.reshape(1, -1)), mat("rectification_matrix", R),
        mat("projection_matrix", P)]) + "\n"


def _save_ros(rig: StereoRig, path) -> list[Path]:
    if rig.time_offset_us:
        warnings.warn(f"{path}: ROS camera_info has no time offset field; dropping "
                      f"time_offset_us={rig.time_offset_us:g}", stacklevel=3)
    rect = rig.rectify()
    P0, P1 = np.array(rect.P0), np.array(rect.P1)
    P0[:, 3] /= 1000.0  # ROS projection matrices carry the baseline in metres
    P1[:, 3] /= 1000.0
    if os.fspath(path).endswith(("/", os.sep)):
        Path(path).mkdir(parents=True, exist_ok=True)
        lp, rp = Path(path) / "left.yaml", Path(path) / "right.yaml"
    else:
        lp, rp = ros_paths(path)
    return [atomic_write_text(lp, _ros_text(rig.cam0, "left", rect.R0, P0)),
            atomic_write_text(rp, _ros_text(rig.cam1, "right", rect.R1, P1))]
