"""basalt / TUM-VIE calibration.json: many cameras, the pair chosen by index."""

from __future__ import annotations

from pathlib import Path

import numpy as np


from ..camera import Camera
from ..errors import CalibrationError, as_matrix, as_resolution
from ..rig import StereoRig
from .common import _camera, _get, _inverse, _read_json, _rig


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
