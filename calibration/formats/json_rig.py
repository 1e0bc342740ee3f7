"""This toolchain's own JSON rig file."""

from __future__ import annotations

import json
from pathlib import Path

from common.atomic import atomic_write_text

from ..errors import CalibrationError, as_matrix, as_resolution, as_rotation, check_focal
from ..rig import StereoRig
from .common import JSON_TAG, _camera, _dist, _get, _model, _read_json, _rig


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
