"""OpenCV FileStorage: stereoCalibrate's one file, or an intrinsics + extrinsics pair."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from common.atomic import atomic_write_text

from ..errors import CalibrationError, as_matrix, as_resolution, as_rotation, check_focal
from ..rig import StereoRig
from .common import METRE_BASELINE_BELOW, _OPENCV_MODELS, _camera, _dist, _get, _model, _read_yaml, _rig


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
