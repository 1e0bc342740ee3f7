"""Stereo calibration files: Kalibr, OpenCV FileStorage, ROS camera_info, JSON, DSEC.

=========  ==========================================================  ======  =========
format     layout                                                      T unit  write
=========  ==========================================================  ======  =========
kalibr     camchain YAML: ``cam0``, ``cam1`` with ``intrinsics``        m       yes
           [fu fv pu pv], ``distortion_model``, ``distortion_coeffs``,
           ``resolution``, ``cam1.T_cn_cnm1`` (4x4, cam0 -> cam1),
           ``timeshift_cam_imu`` (s)
opencv     FileStorage YAML (``%YAML:1.0`` or ``%YAML 1.2``):           mm*     yes
           ``K1 D1 K2 D2 R T`` (``!!opencv-matrix``), ``image_width``,
           ``image_height``, ``distortion_model``, ``T_units``,
           ``time_offset_us``; also writes ``R1 R2 P1 P2 Q``
ros        two camera_info YAML files (``image_width``,                 m       yes
           ``camera_matrix``, ``distortion_model`` plumb_bob |
           equidistant, ``rectification_matrix``, ``projection_matrix``);
           the extrinsics live in the rectification: ``R = R_r^T R_l``,
           ``T = R_r^T [P_r03 / fx', P_r13 / fy', 0]``
json       ``{"format": "egoev-stereo-rig", "units": "mm", "cam0":      mm      yes
           {model, K, dist, resolution}, "cam1": ..., "R", "T",
           "time_offset_us"}``
dsec       DSEC ``cam_to_cam.yaml``: event pair cam0 (left) and cam3     m       no
           (right), ``T_30 = T_32 T_21 T_10``
=========  ==========================================================  ======  =========

(*) an OpenCV file without ``T_units`` is read as mm (what this package writes); a
warning is issued when its baseline is below 2, which suggests metres.

Time offset convention (see ``rig.py``): ``t_cam0 = t_cam1 + time_offset_us``. Kalibr
stores it as ``cam1.timeshift_cam_imu - cam0.timeshift_cam_imu`` (seconds); ROS
camera_info has no place for it (a non-zero offset is dropped with a warning).

ROS paths: ``save_rig(rig, "dir/rig.yaml", "ros")`` writes ``dir/rig_left.yaml`` and
``dir/rig_right.yaml``; a path that is an existing folder (or ends with ``/``) gets
``left.yaml`` and ``right.yaml`` inside it. ``load_rig`` accepts either file of a pair,
the stem path (``dir/rig.yaml``) or the folder.

Every file is written atomically (:mod:`common.atomic`: temporary file in the same folder,
then ``os.replace``; a missing folder is created); a ROS pair is two such writes. Every error is a
:class:`CalibrationError` naming the file and the field.
"""

from __future__ import annotations

import json
import os
import warnings
from pathlib import Path

import numpy as np
import yaml

from common.atomic import atomic_write_text  # also re-exported: older callers import it from here

from .camera import Camera
from .errors import (CalibrationError, as_matrix, as_resolution, as_rotation, check_focal)
from .rig import StereoRig

__all__ = ["FORMATS", "WRITE_FORMATS", "detect_format", "load_rig", "save_rig", "load_dsec",
           "load_kalibr", "load_file_rectification", "atomic_write_text", "ros_paths"]

FORMATS = ("kalibr", "opencv", "ros", "json", "dsec")
WRITE_FORMATS = ("kalibr", "opencv", "ros", "json")
JSON_TAG = "egoev-stereo-rig"

_KALIBR_MODELS = {"radtan": "radtan", "equidistant": "equidistant", "equi": "equidistant",
                  "none": "radtan"}
_ROS_MODELS = {"plumb_bob": "radtan", "rational_polynomial": "radtan", "radtan": "radtan",
               "equidistant": "equidistant", "fisheye": "equidistant"}
_OPENCV_MODELS = {"radtan": "radtan", "plumb_bob": "radtan", "pinhole": "radtan",
                  "equidistant": "equidistant", "fisheye": "equidistant"}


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


def _dist(value, model: str, field: str, file) -> np.ndarray:
    """Coefficients of a radtan (4, 5, or 8/12/14 with zero extras) or equidistant (4) model."""
    d = as_matrix(value, None, field, file).reshape(-1)
    if model == "equidistant":
        if d.size != 4:
            raise CalibrationError(f"equidistant takes 4 coefficients [k1, k2, k3, k4], got "
                                   f"{d.size}", file=file, field=field)
        return d
    if d.size in (8, 12, 14):
        if np.any(d[5:] != 0):
            raise CalibrationError(f"unsupported distortion: {d.size} coefficients with non-zero "
                                   "rational/thin-prism terms (only radtan k1 k2 p1 p2 k3 and "
                                   "equidistant are supported)", file=file, field=field)
        d = d[:5]
    if d.size not in (4, 5):
        raise CalibrationError(f"radtan takes 4 or 5 coefficients [k1, k2, p1, p2, k3], got "
                               f"{d.size}", file=file, field=field)
    return d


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


def _flow(values, fmt=repr) -> str:
    return "[" + ", ".join(fmt(float(v)) for v in np.asarray(values).ravel()) + "]"


def _read_yaml(path: Path):
    text = _read_text(path)
    try:
        return yaml.safe_load(text)
    except yaml.YAMLError as e:
        raise CalibrationError(f"not valid YAML: {e}".splitlines()[0], file=path,
                               field="<file>") from None


def _read_text(path: Path) -> str:
    try:
        return Path(path).read_text(encoding="utf-8")
    except FileNotFoundError:
        raise CalibrationError("no such file", file=path, field="<file>") from None
    except UnicodeDecodeError:
        raise CalibrationError("not a text file", file=path, field="<file>") from None


# --------------------------------------------------------------------------- detection

def detect_format(path) -> str:
    """Guess the format of a calibration file (or ROS folder / stem) from its content."""
    path = Path(path)
    if path.is_dir():
        return "ros"
    if not path.exists():
        if any(p.exists() for p in ros_paths(path)):
            return "ros"
        raise CalibrationError("no such file", file=path, field="<file>")
    text = _read_text(path)
    head = text.lstrip()
    if path.suffix.lower() == ".json" or head.startswith("{"):
        return "json"
    if head.startswith("%YAML") or "!!opencv-matrix" in text:
        return "opencv"
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as e:
        raise CalibrationError(f"not valid YAML: {e}".splitlines()[0], file=path,
                               field="<file>") from None
    if isinstance(data, dict):
        if isinstance(data.get("intrinsics"), dict) and "extrinsics" in data:
            return "dsec"
        if isinstance(data.get("cam0"), dict):
            return "kalibr"
        if "image_width" in data and "camera_matrix" in data:
            return "ros"
        if "K1" in data or "M1" in data:
            return "opencv"
    raise CalibrationError("unrecognised calibration layout (expected Kalibr camchain, OpenCV "
                           "FileStorage, ROS camera_info, JSON or DSEC cam_to_cam)", file=path,
                           field="<file>")


def load_rig(path, format: str | None = None, **options) -> StereoRig:
    """Read a stereo rig; ``format`` is detected when None (see :func:`detect_format`).

    options: ``left=``/``right=`` camera names for kalibr (default cam0/cam1) and dsec
    (default cam0/cam3). T is returned in mm whatever the file's unit.
    """
    fmt = format or detect_format(path)
    readers = {"kalibr": load_kalibr, "opencv": _load_opencv, "ros": _load_ros,
               "json": _load_json, "dsec": load_dsec}
    if fmt not in readers:
        raise CalibrationError(f"unknown format {fmt!r} (one of {', '.join(FORMATS)})",
                               file=path, field="format")
    if fmt == "ros":
        return _load_ros(os.fspath(path), **options)
    return readers[fmt](Path(path), **options)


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

def _chain(cams: dict, left: str, right: str, file, where: str) -> np.ndarray:
    """4x4 transform (m) from camera ``left`` to ``right`` through the ``T_cn_cnm1`` chain."""
    try:
        i, j = int(left.removeprefix("cam")), int(right.removeprefix("cam"))
    except ValueError:
        raise CalibrationError(f"camera names must be camN, got {left!r}, {right!r}", file=file,
                               field=where) from None
    if j <= i:
        raise CalibrationError(f"{right} must come after {left} in the chain", file=file,
                               field=where)
    M = np.eye(4)
    for n in range(i + 1, j + 1):
        field = f"{where}.cam{n}.T_cn_cnm1" if where else f"cam{n}.T_cn_cnm1"
        node = _get(cams, f"cam{n}", field.rsplit(".", 1)[0], file)
        M = _transform(_get(node, "T_cn_cnm1", field, file), field, file) @ M
    return M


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
    dist = _dist(_get({"d": raw}, "d", f"{p}.distortion_coeffs", file), model,
                 f"{p}.distortion_coeffs", file)
    res = as_resolution(_get(node, "resolution", f"{p}.resolution", file), f"{p}.resolution",
                        file)
    K = [[intr[0], 0.0, intr[2]], [0.0, intr[1], intr[3]], [0.0, 0.0, 1.0]]
    return _camera(K, dist, model, res, file, p)


def _timeshift(node, field: str, file) -> float:
    v = node.get("timeshift_cam_imu", 0.0) if isinstance(node, dict) else 0.0
    return float(as_matrix(0.0 if v is None else v, (), field, file))


def load_kalibr(path, left: str = "cam0", right: str = "cam1") -> StereoRig:
    """Kalibr camchain: cameras ``left`` and ``right`` (T chained through ``T_cn_cnm1``)."""
    path = Path(path)
    data = _read_yaml(path)
    if not isinstance(data, dict):
        raise CalibrationError("expected a mapping of cam0, cam1, ...", file=path,
                               field="<top level>")
    n0, n1 = _get(data, left, left, path), _get(data, right, right, path)
    cam0, cam1 = _kalibr_camera(n0, left, path), _kalibr_camera(n1, right, path)
    M = _chain(data, left, right, path, "")
    s0 = _timeshift(n0, f"{left}.timeshift_cam_imu", path)
    s1 = _timeshift(n1, f"{right}.timeshift_cam_imu", path)
    return _rig(cam0, cam1, M[:3, :3], M[:3, 3] * 1000.0, (s1 - s0) * 1e6, path)


def load_dsec(path, left: str = "cam0", right: str = "cam3") -> StereoRig:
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


def _first(data: dict, keys, field: str, file):
    for k in keys:
        if isinstance(data, dict) and data.get(k) is not None:
            return k, data[k]
    raise CalibrationError("missing" + (f" (also tried {', '.join(keys[1:])})"
                                        if len(keys) > 1 else ""), file=file, field=keys[0])


def _load_opencv(path: Path) -> StereoRig:
    text = _read_text(path)
    lines = text.splitlines()
    if lines and lines[0].startswith("%YAML"):
        lines = lines[1:]  # %YAML:1.0 (OpenCV <= 4) is not valid YAML; %YAML 1.2 needs no help
    try:
        data = yaml.load("\n".join(lines), Loader=_OpenCVLoader)
    except yaml.YAMLError as e:
        raise CalibrationError(f"not valid YAML: {e}".splitlines()[0], file=path,
                               field="<file>") from None
    if not isinstance(data, dict):
        raise CalibrationError("expected a mapping", file=path, field="<top level>")

    def size(suffix: str):
        for wk, hk in ((f"image_width{suffix}", f"image_height{suffix}"),
                       (f"width{suffix}", f"height{suffix}")):
            if wk in data or hk in data:
                w = _get(data, wk, wk, path)
                h = _get(data, hk, hk, path)
                return as_resolution([w, h], f"{wk}/{hk}", path)
        for k in (f"image_size{suffix}", f"imageSize{suffix}"):
            if k in data:
                return as_resolution(_cv_matrix(data[k], k, path).ravel(), k, path)
        return None

    res0 = size("")
    if res0 is None:
        res0 = size("1")
    if res0 is None:
        raise CalibrationError("missing (also tried width/height, image_size, imageSize)",
                               file=path, field="image_width/image_height")
    res1 = size("2") or res0
    cams = []
    for i, res in ((1, res0), (2, res1)):
        mk = f"distortion_model{i}" if f"distortion_model{i}" in data else "distortion_model"
        model = _model(data.get(mk, "radtan"), _OPENCV_MODELS, mk, path)
        kk, K = _first(data, (f"K{i}", f"M{i}", f"cameraMatrix{i}"), f"K{i}", path)
        K = check_focal(_cv_matrix(K, kk, path, (3, 3)), kk, path)
        dk, D = _first(data, (f"D{i}", f"distCoeffs{i}"), f"D{i}", path)
        D = _dist(_cv_matrix(D, dk, path).ravel(), model, dk, path)
        cams.append(_camera(K, D, model, res, path, kk))
    R = as_rotation(_cv_matrix(_get(data, "R", "R", path), "R", path, (3, 3)), "R", path)
    T = _cv_matrix(_get(data, "T", "T", path), "T", path, (3,))
    units = str(data.get("T_units", "mm")).strip().lower()
    scale = {"mm": 1.0, "m": 1000.0, "cm": 10.0}.get(units)
    if scale is None:
        raise CalibrationError(f"unknown unit {units!r} (mm, cm or m)", file=path,
                               field="T_units")
    if "T_units" not in data and 0 < np.linalg.norm(T) < 2.0:
        warnings.warn(f"{path}: T has no T_units and a baseline of {np.linalg.norm(T):.4g}; "
                      "read as mm, add 'T_units: m' if it is metres", stacklevel=3)
    off = float(as_matrix(data.get("time_offset_us", 0.0), (), "time_offset_us", path))
    return _rig(cams[0], cams[1], R, T * scale, off, path)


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

def ros_paths(path) -> tuple[Path, Path]:
    """(left, right) camera_info paths for a ROS pair addressed by ``path`` (see module doc)."""
    folder = os.fspath(path).endswith(("/", os.sep))
    path = Path(path)
    if path.is_dir() or folder:
        return path / "left.yaml", path / "right.yaml"
    stem, suffix = path.stem, path.suffix or ".yaml"
    if stem in ("left", "right"):  # a file of a folder pair
        return path.with_name(f"left{suffix}"), path.with_name(f"right{suffix}")
    for tag in ("_left", "_right"):
        if stem.endswith(tag):
            stem = stem[: -len(tag)]
            break
    return path.with_name(f"{stem}_left{suffix}"), path.with_name(f"{stem}_right{suffix}")


def _ros_matrix(node, field: str, file, shape) -> np.ndarray:
    if isinstance(node, dict):
        data = _get(node, "data", f"{field}.data", file)
        return as_matrix(data, shape, f"{field}.data", file)
    return as_matrix(node, shape, field, file)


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
    draw = dnode.get("data") if isinstance(dnode, dict) else dnode
    if draw is None:
        raise CalibrationError("missing", file=path, field="distortion_coefficients.data")
    D = _dist(draw, model, "distortion_coefficients.data", path)
    R = as_rotation(_ros_matrix(_get(data, "rectification_matrix", "rectification_matrix", path),
                                "rectification_matrix", path, (3, 3)),
                    "rectification_matrix.data", path)
    P = _ros_matrix(_get(data, "projection_matrix", "projection_matrix", path),
                    "projection_matrix", path, (3, 4))
    if P[0, 0] <= 0 or P[1, 1] <= 0:
        raise CalibrationError(f"focal lengths must be positive, got {P[0, 0]:g}, {P[1, 1]:g}",
                               file=path, field="projection_matrix.data")
    return _camera(K, D, model, res, path, "camera_matrix"), R, P


def _load_ros(path) -> StereoRig:
    lp, rp = ros_paths(path)
    for p in (lp, rp):
        if not p.exists():
            raise CalibrationError(f"ROS pair needs both {lp.name} and {rp.name}", file=p,
                                   field="<file>")
    cam0, R0, _ = _load_ros_one(lp)
    cam1, R1, P1 = _load_ros_one(rp)
    t_rect = np.array([P1[0, 3] / P1[0, 0], P1[1, 3] / P1[1, 1], P1[2, 3]])
    R = R1.T @ R0
    T = R1.T @ t_rect * 1000.0
    return _rig(cam0, cam1, R, T, 0.0, rp)


def _ros_text(cam: Camera, name: str, R: np.ndarray, P: np.ndarray) -> str:
    dm = "plumb_bob" if cam.model == "radtan" else "equidistant"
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
    lp, rp = ros_paths(path)
    if os.fspath(path).endswith(("/", os.sep)):
        lp.parent.mkdir(parents=True, exist_ok=True)
    return [atomic_write_text(lp, _ros_text(rig.cam0, "left", rect.R0, P0)),
            atomic_write_text(rp, _ros_text(rig.cam1, "right", rect.R1, P1))]


# --------------------------------------------------------------------------- JSON

def _load_json(path: Path) -> StereoRig:
    text = _read_text(path)
    try:
        data = json.loads(text)
    except json.JSONDecodeError as e:
        raise CalibrationError(f"not valid JSON: {e}", file=path, field="<file>") from None
    if not isinstance(data, dict):
        raise CalibrationError("expected an object", file=path, field="<top level>")
    cams = []
    for name in ("cam0", "cam1"):
        node = _get(data, name, name, path)
        model = _model(_get(node, "model", f"{name}.model", path), {m: m for m in
                                                                    ("radtan", "equidistant")},
                       f"{name}.model", path)
        K = check_focal(as_matrix(_get(node, "K", f"{name}.K", path), (3, 3), f"{name}.K", path),
                        f"{name}.K", path)
        D = _dist(_get(node, "dist", f"{name}.dist", path), model, f"{name}.dist", path)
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


# --------------------------------------------------------------------------- stored rectification

def load_file_rectification(path, rig: StereoRig, format: str | None = None):
    """The rectification a file ships with, as a :class:`Rectification` of ``rig``, or None.

    DSEC: ``extrinsics.R_rect0`` / ``R_rect3`` and ``intrinsics.camRect0`` / ``camRect3``;
    ROS: each file's ``rectification_matrix`` and ``projection_matrix``; OpenCV:
    ``R1 R2 P1 P2`` when present. Kalibr and JSON hold none. Projection translations
    are returned in mm.
    """
    from .rig import Rectification

    path = Path(path)
    fmt = format or detect_format(path)
    if fmt == "dsec":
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
        size = rig.cam0.resolution
    elif fmt == "ros":
        lp, rp = ros_paths(path)
        _, R0, P0 = _load_ros_one(lp)
        _, R1, P1 = _load_ros_one(rp)
        P0, P1 = np.array(P0), np.array(P1)
        P0[:, 3] *= 1000.0
        P1[:, 3] *= 1000.0
        Ps, size = [P0, P1], rig.cam0.resolution
    elif fmt == "opencv":
        lines = _read_text(path).splitlines()
        if lines and lines[0].startswith("%YAML"):
            lines = lines[1:]
        data = yaml.load("\n".join(lines), Loader=_OpenCVLoader)
        if not all(k in data for k in ("R1", "R2", "P1", "P2")):
            return None
        R0 = as_rotation(_cv_matrix(data["R1"], "R1", path, (3, 3)), "R1", path)
        R1 = as_rotation(_cv_matrix(data["R2"], "R2", path, (3, 3)), "R2", path)
        Ps = [_cv_matrix(data[k], k, path, (3, 4)) for k in ("P1", "P2")]
        size = rig.cam0.resolution
    else:
        return None
    return Rectification(rig, R0, R1, Ps[0], Ps[1], np.full((4, 4), np.nan), tuple(size),
                         (0, 0, size[0], size[1]), (0, 0, size[0], size[1]))
