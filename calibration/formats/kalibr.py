"""Kalibr camchains (camera and camera-IMU chains) and DSEC's cam_to_cam.yaml."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from common.atomic import atomic_write_text

from ..camera import Camera
from ..errors import CalibrationError, as_matrix, as_resolution
from ..rig import StereoRig
from .common import _KALIBR_MODELS, _camera, _dist, _flow, _get, _inverse, _model, _read_yaml, _rig, _transform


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
