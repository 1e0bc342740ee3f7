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

import dataclasses
import json
import os
import re
import warnings
from pathlib import Path

import numpy as np
import yaml

from common.atomic import atomic_write_text  # also re-exported: older callers import it from here

from .camera import Camera
from .errors import (CalibrationError, as_matrix, as_resolution, as_rotation, check_focal)
from .rig import StereoRig

__all__ = ["FORMATS", "WRITE_FORMATS", "FORMAT_NAMES", "RigFile", "detect_format", "read_rig",
           "load_rig", "save_rig", "load_dsec", "load_kalibr", "load_file_rectification",
           "atomic_write_text", "ros_paths"]

FORMATS = ("kalibr", "opencv", "ros", "json", "dsec", "basalt")
WRITE_FORMATS = ("kalibr", "opencv", "ros", "json")
FORMAT_NAMES = {"kalibr": "Kalibr camchain", "opencv": "OpenCV FileStorage",
                "ros": "ROS camera_info pair", "json": "egoev JSON", "dsec": "DSEC cam_to_cam",
                "basalt": "basalt calibration JSON"}
JSON_TAG = "egoev-stereo-rig"

#: A stereo baseline below this many file units is taken for metres (no rig is 2 mm wide).
METRE_BASELINE_BELOW = 2.0

_KALIBR_MODELS = {"radtan": "radtan", "equidistant": "equidistant", "equi": "equidistant",
                  "none": "radtan", "rational_polynomial": "rational", "rational": "rational"}
_ROS_MODELS = {"plumb_bob": "radtan", "rational_polynomial": "rational", "radtan": "radtan",
               "equidistant": "equidistant", "fisheye": "equidistant"}
_OPENCV_MODELS = {"radtan": "radtan", "plumb_bob": "radtan", "pinhole": "radtan",
                  "rational": "rational", "rational_polynomial": "rational",
                  "equidistant": "equidistant", "fisheye": "equidistant"}


@dataclasses.dataclass
class RigFile:
    """What :func:`read_rig` found: the ``rig``, the ``format`` it was read as, the
    ``files`` read, and ``notes``: one line per thing the reader inferred rather than
    read (the unit of T and which rule decided it, extrinsics derived from IMU poses,
    a resolution taken from the caller, the camera pair chosen)."""

    rig: StereoRig
    format: str
    files: tuple
    notes: list


# --------------------------------------------------------------------------- helpers

def _get(d, key: str, field: str, file):
    """``d[key]`` or a CalibrationError naming ``field`` (the full dotted path of key)."""
    if not isinstance(d, dict):
        parent = field.rsplit(".", 1)[0] if "." in field else "<top level>"
        raise CalibrationError(f"expected a mapping, got {type(d).__name__}", file=file,
                               field=parent)
    if key not in d or d[key] is None:
        raise CalibrationError("missing", file=file, field=field)
    return d[key]


def _model(name, table: dict, field: str, file) -> str:
    key = str(name).strip().lower()
    if key not in table:
        raise CalibrationError(f"unsupported distortion model {name!r} (supported: "
                               f"{', '.join(sorted(table))})", file=file, field=field)
    return table[key]


def _dist(value, model: str, field: str, file) -> tuple[str, np.ndarray]:
    """(model, coefficients) of a radtan / rational family model (4, 5, 8, 12 or 14
    coefficients in OpenCV's order) or an equidistant one (4).

    8 coefficients make the rational model unless k4 = k5 = k6 = 0 (then radtan); 12 / 14
    are accepted only when the thin-prism (s1..s4) and tilt (tau_x, tau_y) terms are zero.
    """
    d = as_matrix(value, None, field, file).reshape(-1)
    if model == "equidistant":
        if d.size != 4:
            raise CalibrationError(f"equidistant takes 4 coefficients [k1, k2, k3, k4], got "
                                   f"{d.size}", file=file, field=field)
        return model, d
    if d.size in (12, 14):
        extra = d[8:]
        if np.any(extra != 0):
            names = ("s1", "s2", "s3", "s4", "tau_x", "tau_y")[:extra.size]
            bad = ", ".join(f"{n}={v:g}" for n, v in zip(names, extra) if v != 0)
            raise CalibrationError(f"unsupported distortion: {d.size} coefficients with "
                                   f"non-zero thin-prism / tilt terms ({bad}); supported: "
                                   "radtan (4, 5), rational (8), equidistant (4)", file=file,
                                   field=field)
        d = d[:8]
    if d.size == 8:
        return ("rational", d) if np.any(d[5:] != 0) else ("radtan", d[:5])
    if d.size not in (4, 5):
        raise CalibrationError(f"radtan takes 4 or 5 coefficients [k1, k2, p1, p2, k3] "
                               f"(rational 8), got {d.size}", file=file, field=field)
    return "radtan", d


def _camera(K, dist, model, resolution, file, prefix: str) -> Camera:
    try:
        return Camera(K, dist, model, resolution)
    except CalibrationError as e:
        raise e.located(file, prefix) from None


def _rig(cam0, cam1, R, T_mm, offset, file) -> StereoRig:
    try:
        return StereoRig(cam0, cam1, R, T_mm, offset)
    except CalibrationError as e:
        raise e.located(file) from None


def _transform(value, field: str, file) -> np.ndarray:
    """A 4x4 rigid transform (rotation checked, bottom row [0 0 0 1])."""
    M = as_matrix(value, (4, 4), field, file)
    if not np.allclose(M[3], [0, 0, 0, 1], atol=1e-9):
        raise CalibrationError(f"last row must be [0, 0, 0, 1], got {M[3].tolist()}", file=file,
                               field=field)
    as_rotation(M[:3, :3], field, file)
    return M


def _inverse(M: np.ndarray) -> np.ndarray:
    """Inverse of a 4x4 rigid transform (rotation transposed, not a general inverse)."""
    out = np.eye(4)
    out[:3, :3] = M[:3, :3].T
    out[:3, 3] = -M[:3, :3].T @ M[:3, 3]
    return out


def _flow(values, fmt=repr) -> str:
    return "[" + ", ".join(fmt(float(v)) for v in np.asarray(values).ravel()) + "]"


class _OpenCVLoader(yaml.SafeLoader):
    """SafeLoader that turns ``!!opencv-matrix`` nodes into float64 arrays."""


def _opencv_matrix(loader, node):
    m = loader.construct_mapping(node, deep=True)
    try:
        rows, cols, data = int(m["rows"]), int(m["cols"]), list(m["data"])
    except (KeyError, TypeError, ValueError):
        return {"__bad_matrix__": m}
    vals = []
    for v in data:
        if isinstance(v, str):
            s = v.strip().lower()
            v = {".nan": np.nan, ".inf": np.inf, "-.inf": -np.inf, "+.inf": np.inf}.get(s, v)
        vals.append(v)
    return {"__matrix__": (rows, cols, vals)}


_OpenCVLoader.add_constructor("tag:yaml.org,2002:opencv-matrix", _opencv_matrix)


def _read_text(path: Path) -> str:
    try:
        return Path(path).read_text(encoding="utf-8")
    except FileNotFoundError:
        raise CalibrationError("no such file", file=path, field="<file>") from None
    except IsADirectoryError:
        raise CalibrationError("a folder, not a calibration file", file=path,
                               field="<file>") from None
    except UnicodeDecodeError:
        raise CalibrationError("not a text file", file=path, field="<file>") from None


def _parse_yaml(text: str, path):
    """YAML of a calibration file. A first line ``%YAML:1.0`` (what OpenCV <= 4 writes, and
    Kalibr files meant for cv::FileStorage) is not valid YAML and is dropped; ``%YAML 1.2``
    needs no help. ``!!opencv-matrix`` nodes are kept as matrices."""
    lines = text.splitlines()
    if lines and lines[0].startswith("%YAML"):
        lines = lines[1:]
    try:
        return yaml.load("\n".join(lines), Loader=_OpenCVLoader)
    except yaml.YAMLError as e:
        raise CalibrationError(f"not valid YAML: {e}".splitlines()[0], file=path,
                               field="<file>") from None


def _read_yaml(path: Path):
    return _parse_yaml(_read_text(path), path)


def _parse_json(text: str, path):
    try:
        return json.loads(text)
    except json.JSONDecodeError as e:
        raise CalibrationError(f"not valid JSON: {e}", file=path, field="<file>") from None


def _read_json(path: Path):
    return _parse_json(_read_text(path), path)


# --------------------------------------------------------------------------- detection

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


# --------------------------------------------------------------------------- Kalibr / DSEC

def _index(name: str, file, where: str) -> int:
    try:
        return int(name.removeprefix("cam"))
    except ValueError:
        raise CalibrationError(f"camera names must be camN, got {name!r}", file=file,
                               field=where or "<camera>") from None


def _chain(cams: dict, left: str, right: str, file, where: str) -> np.ndarray:
    """4x4 transform (m) from camera ``left`` to ``right`` through the ``T_cn_cnm1`` chain."""
    i, j = _index(left, file, where), _index(right, file, where)
    if j <= i:
        raise CalibrationError(f"{right} must come after {left} in the chain", file=file,
                               field=where or right)
    M = np.eye(4)
    for n in range(i + 1, j + 1):
        field = f"{where}.cam{n}.T_cn_cnm1" if where else f"cam{n}.T_cn_cnm1"
        node = _get(cams, f"cam{n}", field.rsplit(".", 1)[0], file)
        M = _transform(_get(node, "T_cn_cnm1", field, file), field, file) @ M
    return M


def _imu_pose(node, name: str, file):
    """(T mapping camera coords into the IMU frame, the key it came from) or None."""
    if not isinstance(node, dict):
        return None
    if node.get("T_cam_imu") is not None:
        return _inverse(_transform(node["T_cam_imu"], f"{name}.T_cam_imu", file)), "T_cam_imu"
    if node.get("T_imu_cam") is not None:
        return _transform(node["T_imu_cam"], f"{name}.T_imu_cam", file), "T_imu_cam"
    return None


def _kalibr_extrinsics(data: dict, left: str, right: str, file, notes) -> np.ndarray:
    """4x4 left -> right (m): the ``T_cn_cnm1`` chain when every link has one, else the two
    cameras' IMU poses, ``T_right_left = inv(T_imu_right) T_imu_left``."""
    i, j = _index(left, file, ""), _index(right, file, "")
    links = [data.get(f"cam{n}") for n in range(min(i, j) + 1, max(i, j) + 1)]
    has_chain = j > i and all(isinstance(c, dict) and c.get("T_cn_cnm1") is not None
                              for c in links)
    poses = [_imu_pose(data.get(n), n, file) for n in (left, right)]
    if has_chain:
        M = _chain(data, left, right, file, "")
        if all(poses):
            via = _inverse(poses[1][0]) @ poses[0][0]
            gap = float(np.linalg.norm(via[:3, 3] - M[:3, 3])) * 1000.0
            notes.append(f"extrinsics from the T_cn_cnm1 chain; the two cameras' "
                         f"{poses[0][1]} give a translation {gap:.3f} mm away")
        return M
    if all(poses):
        notes.append(f"extrinsics derived from {left}.{poses[0][1]} and {right}.{poses[1][1]} "
                     f"(the file has no T_cn_cnm1 from {left} to {right})")
        return _inverse(poses[1][0]) @ poses[0][0]
    missing = f"cam{j}.T_cn_cnm1" if j > i else f"{right}.T_cn_cnm1"
    raise CalibrationError(f"missing, and {left} / {right} lack T_cam_imu or T_imu_cam to "
                           "derive the extrinsics from", file=file, field=missing)


def _kalibr_camera(node, name: str, file, intrinsics_key: str = "intrinsics") -> Camera:
    p = name
    model_name = node.get("camera_model", "pinhole") if isinstance(node, dict) else None
    if model_name is not None and str(model_name).lower() != "pinhole":
        raise CalibrationError(f"unsupported camera model {model_name!r} (pinhole only)",
                               file=file, field=f"{p}.camera_model")
    intr = as_matrix(_get(node, intrinsics_key, f"{p}.{intrinsics_key}", file), (4,),
                     f"{p}.{intrinsics_key}", file)
    if intr[0] <= 0 or intr[1] <= 0:
        raise CalibrationError(f"focal lengths must be positive, got fu={intr[0]:g}, "
                               f"fv={intr[1]:g}", file=file, field=f"{p}.{intrinsics_key}")
    model = _model(_get(node, "distortion_model", f"{p}.distortion_model", file),
                   _KALIBR_MODELS, f"{p}.distortion_model", file)
    raw = node.get("distortion_coeffs")
    if raw is None and str(node.get("distortion_model")).lower() == "none":
        raw = [0.0] * 4
    model, dist = _dist(_get({"d": raw}, "d", f"{p}.distortion_coeffs", file), model,
                        f"{p}.distortion_coeffs", file)
    res = as_resolution(_get(node, "resolution", f"{p}.resolution", file), f"{p}.resolution",
                        file)
    K = [[intr[0], 0.0, intr[2]], [0.0, intr[1], intr[3]], [0.0, 0.0, 1.0]]
    return _camera(K, dist, model, res, file, p)


def _timeshift(node, field: str, file) -> float:
    v = node.get("timeshift_cam_imu", 0.0) if isinstance(node, dict) else 0.0
    return float(as_matrix(0.0 if v is None else v, (), field, file))


def load_kalibr(path, left: str = "cam0", right: str = "cam1", *, notes=None) -> StereoRig:
    """Kalibr camchain: cameras ``left`` and ``right``. Extrinsics from the ``T_cn_cnm1``
    chain, else from both cameras' ``T_cam_imu`` / ``T_imu_cam`` (``notes`` says which)."""
    path = Path(path)
    notes = [] if notes is None else notes
    data = _read_yaml(path)
    if not isinstance(data, dict):
        raise CalibrationError("expected a mapping of cam0, cam1, ...", file=path,
                               field="<top level>")
    n0, n1 = _get(data, left, left, path), _get(data, right, right, path)
    cam0, cam1 = _kalibr_camera(n0, left, path), _kalibr_camera(n1, right, path)
    M = _kalibr_extrinsics(data, left, right, path, notes)
    s0 = _timeshift(n0, f"{left}.timeshift_cam_imu", path)
    s1 = _timeshift(n1, f"{right}.timeshift_cam_imu", path)
    return _rig(cam0, cam1, M[:3, :3], M[:3, 3] * 1000.0, (s1 - s0) * 1e6, path)


def load_dsec(path, left: str = "cam0", right: str = "cam3", *, notes=None) -> StereoRig:
    """DSEC ``cam_to_cam.yaml``: the event stereo pair cam0 (left) and cam3 (right).

    ``intrinsics.camN.camera_matrix`` is [fx, fy, cx, cy]; ``T_cn_cnm1`` maps camera n-1
    into camera n in metres, so ``T_30 = T_32 T_21 T_10``; T is returned in mm.
    """
    path = Path(path)
    data = _read_yaml(path)
    intr = _get(data, "intrinsics", "intrinsics", path)
    cams = []
    for name in (left, right):
        node = _get(intr, name, f"intrinsics.{name}", path)
        cams.append(_kalibr_camera(node, f"intrinsics.{name}", path, "camera_matrix"))
    M = _chain(intr, left, right, path, "intrinsics")
    if notes is not None and (left, right) != ("cam0", "cam1"):
        notes.append(f"cameras {left} and {right} (T chained through the T_cn_cnm1 between)")
    return _rig(cams[0], cams[1], M[:3, :3], M[:3, 3] * 1000.0, 0.0, path)


def _save_kalibr(rig: StereoRig, path: Path) -> list[Path]:
    lines = []
    for i, cam in enumerate(rig.cameras):
        name = f"cam{i}"
        if cam.K[0, 1] != 0:
            raise CalibrationError("Kalibr intrinsics have no skew term; K[0,1] = "
                                   f"{cam.K[0, 1]:g}. Write opencv or json instead",
                                   file=path, field=f"{name}.intrinsics")
        d = cam.dist
        if cam.model == "rational":
            raise CalibrationError("Kalibr has no rational (8-coefficient) distortion model; "
                                   "write opencv, ros or json instead", file=path,
                                   field=f"{name}.distortion_model")
        if cam.model == "radtan":
            if d[4] != 0:
                raise CalibrationError(f"Kalibr radtan has 4 coefficients but k3 = {d[4]:g}; "
                                       "write opencv or json instead (or calibrate with k3 "
                                       "fixed to 0)", file=path, field=f"{name}.distortion_coeffs")
            d = d[:4]
        lines.append(f"{name}:")
        if i == 1:
            M = np.eye(4)
            M[:3, :3], M[:3, 3] = rig.R, rig.T / 1000.0
            lines.append("  T_cn_cnm1:")
            lines += [f"  - {_flow(row)}" for row in M]
        lines += [
            "  camera_model: pinhole",
            f"  intrinsics: {_flow([cam.fx, cam.fy, cam.cx, cam.cy])}",
            f"  distortion_model: {cam.model}",
            f"  distortion_coeffs: {_flow(d)}",
            f"  resolution: [{cam.width}, {cam.height}]",
            f"  timeshift_cam_imu: {repr(rig.time_offset_us * 1e-6 if i else 0.0)}",
        ]
    text = ("# Kalibr camchain written by egoev calibration. T_cn_cnm1 maps cam0 coordinates "
            "into cam1 (metres);\n# cam1.timeshift_cam_imu - cam0.timeshift_cam_imu = "
            "time offset (s), t_cam0 = t_cam1 + offset.\n" + "\n".join(lines) + "\n")
    return [atomic_write_text(path, text)]


# --------------------------------------------------------------------------- OpenCV

def _cv_matrix(node, field: str, file, shape=None) -> np.ndarray:
    if isinstance(node, dict) and "__matrix__" in node:
        rows, cols, vals = node["__matrix__"]
        if len(vals) != rows * cols:
            raise CalibrationError(f"matrix declares {rows}x{cols} but holds {len(vals)} values",
                                   file=file, field=field)
        a = as_matrix(vals, (rows * cols,), field, file).reshape(rows, cols)
    elif isinstance(node, dict) and "__bad_matrix__" in node:
        raise CalibrationError("malformed !!opencv-matrix (needs rows, cols, data)", file=file,
                               field=field)
    else:
        a = as_matrix(node, None, field, file)
    if shape is not None:
        a = as_matrix(a, shape, field, file)
    return a


class _Merged:
    """The keys of one OpenCV file or of an intrinsics + extrinsics pair, each remembering
    the file it came from (errors name that file). A key in both files must agree."""

    def __init__(self, paths):
        self.data, self.origin = {}, {}
        for path in paths:
            d = _read_yaml(path)
            if not isinstance(d, dict):
                raise CalibrationError("expected a mapping", file=path, field="<top level>")
            for k, v in d.items():
                if k in self.data and not _same_value(self.data[k], v, k, path):
                    raise CalibrationError(f"differs from {self.origin[k]}'s {k}", file=path,
                                           field=k)
                self.data.setdefault(k, v)
                self.origin.setdefault(k, path)
        self.first = paths[0]

    def file(self, key: str):
        return self.origin.get(key, self.first)

    def __contains__(self, key):
        return key in self.data and self.data[key] is not None

    def get(self, key, default=None):
        return self.data.get(key, default)


def _same_value(a, b, key, path) -> bool:
    try:
        x, y = _cv_matrix(a, key, path), _cv_matrix(b, key, path)
    except CalibrationError:
        return a == b
    return x.shape == y.shape and bool(np.allclose(x, y, rtol=1e-12, atol=0.0))


def _first(data: _Merged, keys):
    """The first of ``keys`` the file has, and its value; else an error naming ``keys[0]``."""
    field = keys[0]
    for k in keys:
        if k in data:
            return k, data.get(k)
    hint = ""
    if field in ("R", "T") and any(k in data for k in ("K1", "M1", "cameraMatrix1")):
        hint = ("; this looks like an intrinsics-only file: pass its extrinsics file too "
                "(calibration check INTRINSICS EXTRINSICS)")
        sibling = _extrinsics_sibling(data.first)
        if sibling is not None:
            hint += f", e.g. {sibling}"
    raise CalibrationError("missing" + (f" (also tried {', '.join(keys[1:])})"
                                        if len(keys) > 1 else "") + hint,
                           file=data.first, field=keys[0])


def _extrinsics_sibling(path: Path):
    name = path.name
    for a, b in (("intrinsics", "extrinsics"), ("Intrinsics", "Extrinsics"), ("intr", "extr")):
        if a in name:
            cand = path.with_name(name.replace(a, b))
            if cand.exists():
                return cand
    return None


def _opencv_size(data: _Merged, suffix: str):
    for wk, hk in ((f"image_width{suffix}", f"image_height{suffix}"),
                   (f"width{suffix}", f"height{suffix}")):
        if wk in data.data or hk in data.data:
            w = _get(data.data, wk, wk, data.file(wk))
            h = _get(data.data, hk, hk, data.file(hk))
            return as_resolution([w, h], f"{wk}/{hk}", data.file(wk))
    for k in (f"image_size{suffix}", f"imageSize{suffix}"):
        if k in data:
            return as_resolution(_cv_matrix(data.get(k), k, data.file(k)).ravel(), k, data.file(k))
    return None


def _file_baseline(data: _Merged):
    """(baseline, key) the file's own rectification states, in T's unit, or None:
    ``-P2[0,3] / P2[0,0]`` (``P2[1,3] / P2[1,1]`` for a vertical pair), else ``1 / Q[3,2]``
    (stereoRectify sets Q[3,2] = -1 / Tx)."""
    if "P2" in data:
        P = _cv_matrix(data.get("P2"), "P2", data.file("P2"), (3, 4))
        i = 0 if abs(P[0, 3]) >= abs(P[1, 3]) else 1
        if P[i, i] > 0:
            return abs(P[i, 3] / P[i, i]), f"P2[{i},3] / P2[{i},{i}]"
    if "Q" in data:
        Q = _cv_matrix(data.get("Q"), "Q", data.file("Q"), (4, 4))
        if Q[3, 2] != 0:
            return abs(1.0 / Q[3, 2]), "1 / Q[3,2]"
    return None


_SQUARE_KEYS = (("square_size_mm", "mm"), ("square_size_m", "m"), ("square_size", None),
                ("squareSize", None), ("square_length", None))


def _square_unit(data: _Merged):
    """(unit, text) from the board's square size, which shares T's unit (OpenCV's object
    points are squares), or None. A square of 2 or more units is mm (no board has 2 m
    squares), 0.5 or less is metres (no board has 0.5 mm squares); between, undecided."""
    for key, unit in _SQUARE_KEYS:
        if key in data:
            v = float(as_matrix(data.get(key), (), key, data.file(key)))
            if unit is None:
                unit = "mm" if v >= 2.0 else "m" if 0 < v <= 0.5 else None
            if unit is not None:
                return unit, f"the board's {key} {v:g} ({data.file(key).name}) is in {unit}"
    return None


def _opencv_units(data: _Merged, T: np.ndarray, notes) -> float:
    """Scale T's file unit -> mm, and a note of the rule that decided (module docstring)."""
    norm = float(np.linalg.norm(T))
    stated = _file_baseline(data)
    agree = ""
    if stated is not None:
        value, key = stated
        if norm > 0 and abs(value - norm) <= 1e-3 * norm:
            agree = (f"; {key} states the same baseline ({value:.6g}): the file's "
                     "rectification agrees with T but carries no unit of its own")
        else:
            agree = (f"; {key} states a baseline of {value:.6g} against |T| = {norm:.6g}: "
                     "the file's rectification does not belong to this T")
    if "T_units" in data:
        units = str(data.get("T_units")).strip().lower()
        scale = {"mm": 1.0, "m": 1000.0, "cm": 10.0}.get(units)
        if scale is None:
            raise CalibrationError(f"unknown unit {units!r} (mm, cm or m)",
                                   file=data.file("T_units"), field="T_units")
        if units != "mm":
            notes.append(f"T in {units} (T_units){agree}")
        return scale
    square = _square_unit(data)
    if square is not None:
        unit, why = square
        notes.append(f"T in {unit} (no T_units; {why}){agree}")
        return 1000.0 if unit == "m" else 1.0
    if 0 < norm < METRE_BASELINE_BELOW:
        notes.append(f"T in m (no T_units; by plausibility: |T| = {norm:.6g} means a baseline "
                     f"of {norm * 1000:.4g} mm if metres, {norm:.3g} mm if mm){agree}")
        return 1000.0
    notes.append(f"T in mm (no T_units; by plausibility: |T| = {norm:.6g} means a baseline "
                 f"of {norm:.4g} mm if mm, {norm:.4g} m if metres){agree}")
    return 1.0


def _load_opencv(paths, resolution, notes) -> StereoRig:
    data = _Merged(paths)
    res0 = _opencv_size(data, "") or _opencv_size(data, "1")
    if res0 is None:
        if resolution is None:
            raise CalibrationError("missing (also tried width/height, image_size, imageSize): "
                                   "the file holds no image size; pass --resolution WxH "
                                   "(resolution=)", file=data.first,
                                   field="image_width/image_height")
        res0 = resolution
        notes.append(f"image size {res0[0]}x{res0[1]} from --resolution (the file has none)")
    res1 = _opencv_size(data, "2") or res0
    cams = []
    for i, res in ((1, res0), (2, res1)):
        mk = f"distortion_model{i}" if f"distortion_model{i}" in data else "distortion_model"
        model = _model(data.get(mk, "radtan"), _OPENCV_MODELS, mk, data.file(mk))
        kk, K = _first(data, (f"K{i}", f"M{i}", f"cameraMatrix{i}"))
        K = check_focal(_cv_matrix(K, kk, data.file(kk), (3, 3)), kk, data.file(kk))
        dk, D = _first(data, (f"D{i}", f"distCoeffs{i}"))
        model, D = _dist(_cv_matrix(D, dk, data.file(dk)).ravel(), model, dk, data.file(dk))
        cams.append(_camera(K, D, model, res, data.file(kk), kk))
    _, R = _first(data, ("R",))
    R = as_rotation(_cv_matrix(R, "R", data.file("R"), (3, 3)), "R", data.file("R"))
    _, T = _first(data, ("T",))
    T = _cv_matrix(T, "T", data.file("T"), (3,))
    scale = _opencv_units(data, T, notes)
    off = float(as_matrix(data.get("time_offset_us", 0.0), (), "time_offset_us",
                          data.file("time_offset_us")))
    return _rig(cams[0], cams[1], R, T * scale, off, data.first)


def _save_opencv(rig: StereoRig, path: Path) -> list[Path]:
    import cv2

    fs = cv2.FileStorage(str(path.with_suffix(".yaml")),
                         cv2.FILE_STORAGE_WRITE | cv2.FILE_STORAGE_MEMORY
                         | cv2.FILE_STORAGE_FORMAT_YAML)
    c0, c1 = rig.cameras
    fs.write("image_width", c0.width)
    fs.write("image_height", c0.height)
    if c1.resolution != c0.resolution:
        fs.write("image_width2", c1.width)
        fs.write("image_height2", c1.height)
    if c0.model == c1.model:
        fs.write("distortion_model", c0.model)
    else:
        fs.write("distortion_model1", c0.model)
        fs.write("distortion_model2", c1.model)
    fs.write("K1", np.array(c0.K))
    fs.write("D1", c0.cv_dist.reshape(1, -1))
    fs.write("K2", np.array(c1.K))
    fs.write("D2", c1.cv_dist.reshape(1, -1))
    fs.write("R", np.array(rig.R))
    fs.write("T", np.array(rig.T).reshape(3, 1))
    fs.write("T_units", "mm")
    fs.write("time_offset_us", float(rig.time_offset_us))
    try:
        rect = rig.rectify()
    except CalibrationError:
        rect = None
    if rect is not None:
        for k, v in (("R1", rect.R0), ("R2", rect.R1), ("P1", rect.P0), ("P2", rect.P1),
                     ("Q", rect.Q)):
            fs.write(k, np.asarray(v, dtype=np.float64))
    text = fs.releaseAndGetString()
    return [atomic_write_text(path, text)]


# --------------------------------------------------------------------------- ROS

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


# --------------------------------------------------------------------------- JSON

def _load_json(path: Path) -> StereoRig:
    data = _read_json(path)
    if not isinstance(data, dict):
        raise CalibrationError("expected an object", file=path, field="<top level>")
    cams = []
    for name in ("cam0", "cam1"):
        node = _get(data, name, name, path)
        model = _model(_get(node, "model", f"{name}.model", path), {m: m for m in
                       ("radtan", "rational", "equidistant")}, f"{name}.model", path)
        K = check_focal(as_matrix(_get(node, "K", f"{name}.K", path), (3, 3), f"{name}.K", path),
                        f"{name}.K", path)
        D = _get(node, "dist", f"{name}.dist", path)
        if model != "rational":
            model, D = _dist(D, model, f"{name}.dist", path)
        res = as_resolution(_get(node, "resolution", f"{name}.resolution", path),
                            f"{name}.resolution", path)
        cams.append(_camera(K, D, model, res, path, name))
    R = as_rotation(_get(data, "R", "R", path), "R", path)
    T = as_matrix(_get(data, "T", "T", path), (3,), "T", path)
    units = data.get("units", "mm")
    scale = {"mm": 1.0, "m": 1000.0}.get(units)
    if scale is None:
        raise CalibrationError(f"unknown unit {units!r} (mm or m)", file=path, field="units")
    off = float(as_matrix(data.get("time_offset_us", 0.0), (), "time_offset_us", path))
    return _rig(cams[0], cams[1], R, T * scale, off, path)


def _save_json(rig: StereoRig, path: Path) -> list[Path]:
    d = {"format": JSON_TAG, "version": 1,
         "convention": "X1 = R X0 + T (camera 0 -> camera 1), T in mm; "
                       "t_cam0 = t_cam1 + time_offset_us; OpenCV pixel centres",
         **rig.to_dict()}
    return [atomic_write_text(path, json.dumps(d, indent=2) + "\n")]


# --------------------------------------------------------------------------- basalt

#: basalt camera_type -> (model, the intrinsics keys of its coefficients, in our order).
_BASALT_TYPES = {
    "kb4": ("equidistant", ("k1", "k2", "k3", "k4")),
    "pinhole": ("radtan", ()),
    "pinhole-radtan8": ("rational", ("k1", "k2", "p1", "p2", "k3", "k4", "k5", "k6")),
}


def _quaternion_pose(node, field: str, file) -> np.ndarray:
    """4x4 from basalt's ``{px, py, pz, qx, qy, qz, qw}`` (Hamilton quaternion, metres)."""
    vals = {}
    for k in ("px", "py", "pz", "qx", "qy", "qz", "qw"):
        vals[k] = float(as_matrix(_get(node, k, f"{field}.{k}", file), (), f"{field}.{k}", file))
    q = np.array([vals["qw"], vals["qx"], vals["qy"], vals["qz"]])
    n = float(np.linalg.norm(q))
    if abs(n - 1.0) > 1e-3:
        raise CalibrationError(f"quaternion norm {n:.6g} is not 1", file=file, field=field)
    w, x, y, z = q / n
    M = np.eye(4)
    M[:3, :3] = [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                 [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                 [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]]
    M[:3, 3] = [vals["px"], vals["py"], vals["pz"]]
    return M


def _basalt_camera(intr, res, k: int, file) -> Camera:
    field = f"value0.intrinsics[{k}]"
    kind = str(_get(intr, "camera_type", f"{field}.camera_type", file)).strip().lower()
    if kind not in _BASALT_TYPES:
        raise CalibrationError(f"unsupported camera type {kind!r} (supported: "
                               f"{', '.join(_BASALT_TYPES)}; double sphere, EUCM, FOV and BAL "
                               "are not)", file=file, field=f"{field}.camera_type")
    model, keys = _BASALT_TYPES[kind]
    p = _get(intr, "intrinsics", f"{field}.intrinsics", file)
    num = {k2: float(as_matrix(_get(p, k2, f"{field}.intrinsics.{k2}", file), (),
                               f"{field}.intrinsics.{k2}", file))
           for k2 in ("fx", "fy", "cx", "cy") + keys}
    dist = [num[k2] for k2 in keys] if keys else None
    size = as_resolution(res, f"value0.resolution[{k}]", file)
    return _camera([[num["fx"], 0.0, num["cx"]], [0.0, num["fy"], num["cy"]], [0, 0, 1.0]],
                   dist, model, size, file, f"{field}.intrinsics")


def _load_basalt(path: Path, cameras, notes) -> StereoRig:
    data = _read_json(path)
    root = _get(data, "value0", "value0", path)
    intr = _get(root, "intrinsics", "value0.intrinsics", path)
    poses = _get(root, "T_imu_cam", "value0.T_imu_cam", path)
    res = _get(root, "resolution", "value0.resolution", path)
    for key, v in (("intrinsics", intr), ("T_imu_cam", poses), ("resolution", res)):
        if not isinstance(v, list) or len(v) != len(intr):
            raise CalibrationError(f"expected a list of {len(intr)} entries (one per camera)",
                                   file=path, field=f"value0.{key}")
    n = len(intr)
    if cameras is None:
        if n != 2:
            listing = ", ".join(f"{k}: {r[0]}x{r[1]} {c.get('camera_type')}"
                                for k, (c, r) in enumerate(zip(intr, res)))
            raise CalibrationError(f"{n} cameras ({listing}); choose the stereo pair with "
                                   "--cameras I,J (cameras=(i, j))", file=path,
                                   field="value0.intrinsics")
        cameras = (0, 1)
    i, j = cameras
    if max(i, j) >= n:
        raise CalibrationError(f"camera {max(i, j)} asked for, the file has {n} (0..{n - 1})",
                               file=path, field="--cameras")
    cam0, cam1 = _basalt_camera(intr[i], res[i], i, path), _basalt_camera(intr[j], res[j], j, path)
    Ti = _quaternion_pose(poses[i], f"value0.T_imu_cam[{i}]", path)
    Tj = _quaternion_pose(poses[j], f"value0.T_imu_cam[{j}]", path)
    M = _inverse(Tj) @ Ti
    notes.append(f"cameras {i} and {j} of {n}; extrinsics inv(T_imu_cam[{j}]) T_imu_cam[{i}]; "
                 "time offset 0 (basalt's cam_time_offset_ns is one offset for all cameras)")
    kinds = {str(intr[k].get("camera_type")) for k in (i, j)}
    if "kb4" in kinds:
        notes.append("kb4 (Kannala-Brandt) read as equidistant: the same model as OpenCV's "
                     "fisheye")
    return _rig(cam0, cam1, M[:3, :3], M[:3, 3] * 1000.0, 0.0, path)


# --------------------------------------------------------------------------- stored rectification

def load_file_rectification(path, rig: StereoRig, format: str | None = None):
    """The rectification a file ships with, as a :class:`Rectification` of ``rig``, or None.

    DSEC: ``extrinsics.R_rect0`` / ``R_rect3`` and ``intrinsics.camRect0`` / ``camRect3``;
    ROS: each file's ``rectification_matrix`` and ``projection_matrix``; OpenCV:
    ``R1 R2 P1 P2`` when present (in either file of a pair), with P translations scaled by
    the unit :func:`read_rig` chose for T. Kalibr, JSON and basalt hold none. Projection
    translations are returned in mm.
    """
    from .rig import Rectification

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
