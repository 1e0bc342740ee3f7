"""What every calibration format shares: the format names, what a read returns, and the
helpers that check fields and name the file and key at fault."""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import numpy as np
import yaml


from ..camera import Camera
from ..errors import CalibrationError, as_matrix, as_rotation
from ..rig import StereoRig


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
