"""Stereo calibration files: Kalibr, OpenCV FileStorage, ROS camera_info, JSON, DSEC, basalt.

=========  ==========================================================  ======  =========
format     layout                                                      T unit  write
=========  ==========================================================  ======  =========
kalibr     camchain YAML (a ``%YAML:1.0`` first line allowed): ``cam0``, m       yes
           ``cam1``, ... with ``intrinsics`` [fu fv pu pv],
           ``distortion_model``, ``distortion_coeffs``, ``resolution``;
           extrinsics from ``T_cn_cnm1`` (camN-1 -> camN), else from
           each camera's ``T_cam_imu`` (IMU -> cam) or ``T_imu_cam``
           (cam -> IMU); ``timeshift_cam_imu`` (s)
opencv     FileStorage YAML (``%YAML:1.0`` or ``%YAML 1.2``), one file     *       yes
           or an intrinsics + extrinsics pair: ``K1 D1 K2 D2 R T``
           (``M1``/``cameraMatrix1`` too), ``image_width`` /
           ``image_height`` (else the caller's ``resolution``),
           ``distortion_model``, ``T_units``, ``time_offset_us``; also
           writes ``R1 R2 P1 P2 Q``
ros        two camera_info YAML files (``image_width``,                 m       yes
           ``camera_matrix``, ``distortion_model`` plumb_bob |
           rational_polynomial | equidistant | fisheye,
           ``rectification_matrix``, ``projection_matrix``);
           the extrinsics live in the rectification: ``R = R_r^T R_l``,
           ``T = R_r^T [P_r03 / fx', P_r13 / fy', 0]``
json       ``{"format": "egoev-stereo-rig", "units": "mm", "cam0":      mm      yes
           {model, K, dist, resolution}, "cam1": ..., "R", "T",
           "time_offset_us"}``
dsec       DSEC ``cam_to_cam.yaml``: event pair cam0 (left) and cam3     m       no
           (right), ``T_30 = T_32 T_21 T_10``
basalt     basalt calibration JSON (TUM-VIE): ``value0.intrinsics[i]``   m       no
           (``camera_type`` kb4 = equidistant, pinhole, pinhole-radtan8
           = rational), ``resolution[i]``, ``T_imu_cam[i]`` (px py pz,
           qx qy qz qw: cam -> IMU); the pair by index (``cameras=``)
=========  ==========================================================  ======  =========

(*) OpenCV's T is in whatever unit the calibration target was measured in. The unit is
``T_units`` when the file has it, else the board's square size when the file (or its
pair) records one (T shares its unit), else plausibility: a ``|T|`` below 2 is metres
(no stereo rig has a baseline under 2 mm), else mm. The file's own ``P2`` / ``Q`` restate
the baseline in T's unit; they are compared with T (a disagreement is reported) but they
cannot name the unit. :func:`read_rig` says in ``notes`` which rule decided.

Distortion: radtan 4 / 5 coefficients, OpenCV's rational 8 (``[k1 k2 p1 p2 k3 k4 k5 k6]``;
8 with k4 = k5 = k6 = 0 is radtan), equidistant 4. The 12 / 14-coefficient models (thin
prism, tilted sensor) are refused unless their extra terms are zero.

Time offset convention (see ``rig.py``): ``t_cam0 = t_cam1 + time_offset_us``. Kalibr
stores it as ``cam1.timeshift_cam_imu - cam0.timeshift_cam_imu`` (seconds); ROS
camera_info has no place for it (a non-zero offset is dropped with a warning).

ROS paths: ``save_rig(rig, "dir/rig.yaml", "ros")`` writes ``dir/rig_left.yaml`` and
``dir/rig_right.yaml``; a path that is an existing folder (or ends with ``/``) gets
``left.yaml`` and ``right.yaml`` inside it. ``load_rig`` accepts either file of a pair
(any name with ``left`` / ``right`` as a word in it, e.g. ``..._left_ros.yaml``), the stem
path (``dir/rig.yaml``) or a folder holding one such pair.

Every file is written atomically (:mod:`common.atomic`: temporary file in the same folder,
then ``os.replace``; a missing folder is created); a ROS pair is two such writes. Every error
is a :class:`CalibrationError` naming the file, the field and the format it was read as.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from common.atomic import atomic_write_text  # noqa: F401  (re-exported: older callers import it from here)

from ..errors import CalibrationError, as_matrix, as_resolution, as_rotation
from ..rig import StereoRig
from .basalt import _load_basalt
from .common import (FORMAT_NAMES, FORMATS, JSON_TAG, WRITE_FORMATS, RigFile, _get, _parse_json, _parse_yaml,
                     _read_text, _read_yaml)
from .json_rig import _load_json, _save_json
from .kalibr import _save_kalibr, load_dsec, load_kalibr
from .opencv import _Merged, _cv_matrix, _load_opencv, _save_opencv
from .ros import _load_ros, _load_ros_one, _save_ros, ros_paths


__all__ = ["FORMATS", "WRITE_FORMATS", "FORMAT_NAMES", "RigFile", "detect_format", "read_rig",
           "load_rig", "save_rig", "load_dsec", "load_kalibr", "load_file_rectification",
           "atomic_write_text", "ros_paths"]


def _kind_of(data) -> str | None:
    """Format of a parsed YAML / JSON document, or None."""
    if not isinstance(data, dict):
        return None
    root = data.get("value0")
    if isinstance(root, dict) and "intrinsics" in root and "T_imu_cam" in root:
        return "basalt"
    if data.get("format") == JSON_TAG:
        return "json"
    if isinstance(data.get("intrinsics"), dict) and "extrinsics" in data:
        return "dsec"
    if isinstance(data.get("cam0"), dict):
        cam0 = data["cam0"]
        return "json" if "K" in cam0 and "R" in data else "kalibr"
    if "image_width" in data and "camera_matrix" in data:
        return "ros"
    if any(k in data for k in ("K1", "M1", "cameraMatrix1")) or ("R" in data and "T" in data):
        return "opencv"
    return None


def detect_format(path) -> str:
    """Guess the format of a calibration file (or ROS folder / stem, or a pair of files)
    from its content."""
    if isinstance(path, (list, tuple)):
        kinds = {detect_format(p) for p in path}
        if len(kinds) != 1:
            raise CalibrationError("the two files are of different formats "
                                   f"({', '.join(sorted(kinds))})", file=path[1], field="<file>")
        return kinds.pop()
    path = Path(path)
    if path.is_dir():
        return "ros"
    if not path.exists():
        if any(p.exists() for p in ros_paths(path)):
            return "ros"
        raise CalibrationError("no such file", file=path, field="<file>")
    text = _read_text(path)
    if path.suffix.lower() == ".json" or text.lstrip().startswith("{"):
        kind = _kind_of(_parse_json(text, path))
        if kind in ("json", "basalt"):
            return kind
    else:
        kind = _kind_of(_parse_yaml(text, path))
        if kind is not None:
            return kind
    raise CalibrationError("unrecognised calibration layout (expected a Kalibr camchain, OpenCV "
                           "FileStorage, ROS camera_info, egoev JSON, basalt JSON or DSEC "
                           "cam_to_cam)", file=path, field="<file>")


def read_rig(path, format: str | None = None, *, resolution=None, cameras=None,
             left: str | None = None, right: str | None = None) -> RigFile:
    """Read a stereo rig and say what was inferred (:class:`RigFile`).

    path: a file, a ROS stem / folder, or a pair ``(file, file)`` (an OpenCV intrinsics +
    extrinsics pair, or ROS left + right). format: detected when None.
    resolution: ``(width, height)`` px for files that hold no image size (OpenCV stereo
    output); a file that has one must agree. cameras: ``(i, j)``, the pair to take from a
    file of more than two cameras (Kalibr camI / camJ, DSEC, basalt by index); ``left`` /
    ``right`` name Kalibr / DSEC cameras directly. T is returned in mm whatever the file's
    unit. Errors name the file, the field and the format tried.
    """
    fmt = format or detect_format(path)
    if fmt not in FORMATS:
        raise CalibrationError(f"unknown format {fmt!r} (one of {', '.join(FORMATS)})",
                               file=path, field="format")
    res = None if resolution is None else as_resolution(resolution, "--resolution")
    if cameras is not None:
        cameras = _camera_pair(cameras)
        if fmt in ("kalibr", "dsec"):
            left, right = f"cam{cameras[0]}", f"cam{cameras[1]}"
    notes: list[str] = []
    paths = tuple(Path(p) for p in path) if isinstance(path, (list, tuple)) else (Path(path),)
    try:
        if len(paths) == 2 and fmt not in ("opencv", "ros"):
            raise CalibrationError(f"a pair of files is read for OpenCV (intrinsics + "
                                   f"extrinsics) and ROS (left + right), not {fmt}",
                                   file=paths[1], field="<file>")
        if fmt == "kalibr":
            rig = load_kalibr(paths[0], left or "cam0", right or "cam1", notes=notes)
        elif fmt == "dsec":
            rig = load_dsec(paths[0], left or "cam0", right or "cam3", notes=notes)
        elif fmt == "opencv":
            rig = _load_opencv(paths, res, notes)
        elif fmt == "ros":
            rig = _load_ros(paths if len(paths) == 2 else os.fspath(path), notes)
            paths = paths if len(paths) == 2 else tuple(ros_paths(path))  # both files were read
        elif fmt == "json":
            rig = _load_json(paths[0])
        else:
            rig = _load_basalt(paths[0], cameras, notes)
        if res is not None:
            for name, cam in (("cam0", rig.cam0), ("cam1", rig.cam1)):
                if cam.resolution != res:
                    raise CalibrationError(f"the file says {cam.width}x{cam.height}, "
                                           f"--resolution says {res[0]}x{res[1]}",
                                           file=paths[0], field=f"{name}.resolution")
    except CalibrationError as e:
        raise e.read_as(FORMAT_NAMES[fmt]) from None
    return RigFile(rig, fmt, paths, notes)


def _camera_pair(cameras) -> tuple[int, int]:
    if isinstance(cameras, str):
        cameras = cameras.split(",")
    try:
        i, j = (int(c) for c in cameras)
    except (TypeError, ValueError):
        raise CalibrationError(f"expected two camera indices I,J, got {cameras!r}",
                               field="--cameras") from None
    if i < 0 or j < 0 or i == j:
        raise CalibrationError(f"expected two different camera indices >= 0, got {i},{j}",
                               field="--cameras")
    return i, j


def load_rig(path, format: str | None = None, **options) -> StereoRig:
    """Read a stereo rig (see :func:`read_rig`, whose keyword options it takes)."""
    return read_rig(path, format, **options).rig


def save_rig(rig: StereoRig, path, format: str = "kalibr") -> list[Path]:
    """Write ``rig`` as ``format`` (kalibr | opencv | ros | json); returns the files written."""
    writers = {"kalibr": _save_kalibr, "opencv": _save_opencv, "ros": _save_ros,
               "json": _save_json}
    if format not in writers:
        raise CalibrationError(f"cannot write format {format!r} (one of "
                               f"{', '.join(WRITE_FORMATS)})", file=path, field="format")
    if format == "ros":
        return _save_ros(rig, os.fspath(path))  # keeps a trailing "/" (= folder) visible
    return writers[format](rig, Path(path))




# --------------------------------------------------------------------------- stored rectification

def load_file_rectification(path, rig: StereoRig, format: str | None = None):
    """The rectification a file ships with, as a :class:`Rectification` of ``rig``, or None.

    DSEC: ``extrinsics.R_rect0`` / ``R_rect3`` and ``intrinsics.camRect0`` / ``camRect3``;
    ROS: each file's ``rectification_matrix`` and ``projection_matrix``; OpenCV:
    ``R1 R2 P1 P2`` when present (in either file of a pair), with P translations scaled by
    the unit :func:`read_rig` chose for T. Kalibr, JSON and basalt hold none. Projection
    translations are returned in mm.
    """
    from ..rig import Rectification

    fmt = format or detect_format(path)
    paths = tuple(Path(p) for p in path) if isinstance(path, (list, tuple)) else (Path(path),)
    if fmt == "dsec":
        path = paths[0]
        data = _read_yaml(path)
        ext = _get(data, "extrinsics", "extrinsics", path)
        intr = _get(data, "intrinsics", "intrinsics", path)
        if "R_rect0" not in ext or "R_rect3" not in ext:
            return None
        R0 = as_rotation(ext["R_rect0"], "extrinsics.R_rect0", path)
        R1 = as_rotation(ext["R_rect3"], "extrinsics.R_rect3", path)
        Ps = []
        for name, Rr, T in (("camRect0", R0, np.zeros(3)), ("camRect3", R1, rig.T)):
            node = _get(intr, name, f"intrinsics.{name}", path)
            f = as_matrix(_get(node, "camera_matrix", f"intrinsics.{name}.camera_matrix", path),
                          (4,), f"intrinsics.{name}.camera_matrix", path)
            K = np.array([[f[0], 0, f[2]], [0, f[1], f[3]], [0, 0, 1.0]])
            Ps.append(np.column_stack([K, K @ (Rr @ T)]))
    elif fmt == "ros":
        lp, rp = paths if len(paths) == 2 else ros_paths(path)
        _, R0, P0 = _load_ros_one(lp)
        _, R1, P1 = _load_ros_one(rp)
        P0, P1 = np.array(P0), np.array(P1)
        P0[:, 3] *= 1000.0
        P1[:, 3] *= 1000.0
        Ps = [P0, P1]
    elif fmt == "opencv":
        data = _Merged(paths)
        if not all(k in data for k in ("R1", "R2", "P1", "P2")):
            return None
        R0 = as_rotation(_cv_matrix(data.get("R1"), "R1", data.file("R1"), (3, 3)), "R1",
                         data.file("R1"))
        R1 = as_rotation(_cv_matrix(data.get("R2"), "R2", data.file("R2"), (3, 3)), "R2",
                         data.file("R2"))
        Ps = [np.array(_cv_matrix(data.get(k), k, data.file(k), (3, 4))) for k in ("P1", "P2")]
        T_file = _cv_matrix(data.get("T"), "T", data.file("T"), (3,))
        norm = float(np.linalg.norm(T_file))
        scale = rig.baseline_mm / norm if norm > 0 else 1.0  # the file's unit -> mm
        for P in Ps:
            P[:, 3] *= scale
    else:
        return None
    size = rig.cam0.resolution
    return Rectification(rig, R0, R1, Ps[0], Ps[1], np.full((4, 4), np.nan), tuple(size),
                         (0, 0, size[0], size[1]), (0, 0, size[0], size[1]))
