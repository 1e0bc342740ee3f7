"""A stereo pair: two cameras, the rigid transform between them, and their clock offset.

Conventions:

* Camera 0 is the reference frame. ``R (3, 3)`` and ``T (3,)`` map camera-0 coordinates
  into camera 1: ``X1 = R @ X0 + T``. **T is in millimetres** inside this package; file
  formats that store metres (Kalibr, ROS, DSEC) are converted on read and write.
* ``time_offset_us`` puts camera-1 event timestamps on camera 0's clock:
  ``t_cam0 = t_cam1 + time_offset_us``.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from .camera import CV_PINHOLE_MODELS, Camera, ideal_pixels, triangulate
from .errors import CalibrationError, as_matrix, as_rotation

__all__ = ["StereoRig", "Rectification", "rotation_angle_deg", "remap_events",
           "vertical_disparity"]


def rotation_angle_deg(R: np.ndarray) -> float:
    """Angle of the rotation ``R`` (3, 3) in degrees, in [0, 180]."""
    c = (np.trace(R) - 1.0) / 2.0
    return float(np.degrees(np.arccos(np.clip(c, -1.0, 1.0))))


def _skew(t: np.ndarray) -> np.ndarray:
    return np.array([[0.0, -t[2], t[1]], [t[2], 0.0, -t[0]], [-t[1], t[0], 0.0]])


class StereoRig:
    """Two cameras and the pose of camera 1 relative to camera 0.

    cam0, cam1: :class:`Camera`; R: (3, 3) rotation (checked orthonormal within
    ``errors.ROTATION_TOL``); T: (3,) mm; ``X1 = R X0 + T``; time_offset_us: float,
    ``t_cam0 = t_cam1 + time_offset_us``.
    """

    __slots__ = ("cam0", "cam1", "R", "T", "time_offset_us")

    def __init__(self, cam0: Camera, cam1: Camera, R, T, time_offset_us: float = 0.0):
        for name, cam in (("cam0", cam0), ("cam1", cam1)):
            if not isinstance(cam, Camera):
                raise TypeError(f"{name} must be a calibration.Camera, got {type(cam).__name__}")
        R = as_rotation(R, "R")
        T = as_matrix(T, (3,), "T")
        off = as_matrix(time_offset_us, (), "time_offset_us")
        for a in (R, T):
            a.flags.writeable = False
        for k, v in zip(self.__slots__, (cam0, cam1, R, T, float(off))):
            object.__setattr__(self, k, v)

    def __setattr__(self, name, value):
        raise AttributeError("StereoRig is immutable; build a new one")

    def __repr__(self) -> str:
        return (f"StereoRig(cam0={self.cam0!r}, cam1={self.cam1!r}, "
                f"baseline={self.baseline_mm:.3f} mm, rotation={self.rotation_deg:.4f} deg, "
                f"T={np.round(self.T, 4).tolist()} mm, time_offset_us={self.time_offset_us:g})")

    def __eq__(self, other) -> bool:
        return (isinstance(other, StereoRig) and self.cam0 == other.cam0
                and self.cam1 == other.cam1 and np.array_equal(self.R, other.R)
                and np.array_equal(self.T, other.T) and self.time_offset_us == other.time_offset_us)

    __hash__ = None

    @property
    def cameras(self) -> tuple[Camera, Camera]:
        return self.cam0, self.cam1

    @property
    def baseline_mm(self) -> float:
        """Distance between the two optical centres, mm (``|T|``)."""
        return float(np.linalg.norm(self.T))

    @property
    def rotation_deg(self) -> float:
        """Angle of the rotation between the two cameras, degrees."""
        return rotation_angle_deg(self.R)

    @property
    def centre1_mm(self) -> np.ndarray:
        """(3,) optical centre of camera 1 in camera-0 coordinates, mm: ``-R^T T``."""
        return -self.R.T @ self.T

    # -- geometry ---------------------------------------------------------------------

    def to_cam1(self, points: np.ndarray) -> np.ndarray:
        """(N, 3) mm camera-0 frame -> (N, 3) mm camera-1 frame."""
        return np.asarray(points, dtype=np.float64).reshape(-1, 3) @ self.R.T + self.T

    def project(self, points: np.ndarray) -> np.ndarray:
        """(N, 3) mm camera-0 frame -> (2, N, 2) px (view 0, view 1)."""
        P = np.asarray(points, dtype=np.float64).reshape(-1, 3)
        return np.stack([self.cam0.project(P), self.cam1.project(self.to_cam1(P))])

    def triangulate(self, uv: np.ndarray, conf: np.ndarray | None = None) -> np.ndarray:
        """(2, N, 2) px and confidences (2, N) or None -> (N, 3) mm camera-0 frame.

        Confidence-weighted DLT (see :func:`calibration.triangulate`)."""
        return triangulate(uv, self.cameras, [None, (self.R, self.T)], conf)

    def reprojection_error(self, points: np.ndarray, uv: np.ndarray) -> np.ndarray:
        """Euclidean reprojection error (2, N) px of (N, 3) mm points against (2, N, 2) px."""
        return np.linalg.norm(self.project(points) - np.asarray(uv, dtype=np.float64), axis=-1)

    def essential_matrix(self) -> np.ndarray:
        """(3, 3) ``E = [T]x R``: ``x1^T E x0 = 0`` for undistorted normalized homogeneous x."""
        return _skew(self.T) @ self.R

    def fundamental_matrix(self) -> np.ndarray:
        """(3, 3) ``F = K1^-T E K0^-1`` for undistorted (ideal pinhole) pixels."""
        return np.linalg.inv(self.cam1.K).T @ self.essential_matrix() @ np.linalg.inv(self.cam0.K)

    def epipolar_error(self, uv: np.ndarray) -> np.ndarray:
        """Symmetric epipolar distance (N,) px of correspondences uv (2, N, 2) raw px.

        Both points are undistorted to ideal pixels (same K, no distortion); the result
        is the mean of each point's distance to the epipolar line of the other.
        """
        uv = np.asarray(uv, dtype=np.float64)
        p0 = ideal_pixels(self.cam0, uv[0], self.cam0.K)
        p1 = ideal_pixels(self.cam1, uv[1], self.cam1.K)
        h0 = np.concatenate([p0, np.ones((len(p0), 1))], -1)
        h1 = np.concatenate([p1, np.ones((len(p1), 1))], -1)
        F = self.fundamental_matrix()
        l1 = h0 @ F.T  # lines in image 1
        l0 = h1 @ F  # lines in image 0
        num = np.abs(np.sum(h1 * l1, -1))
        d1 = num / np.hypot(l1[:, 0], l1[:, 1])
        d0 = num / np.hypot(l0[:, 0], l0[:, 1])
        return 0.5 * (d0 + d1)

    # -- variants ---------------------------------------------------------------------

    def scaled(self, width: int, height: int) -> "StereoRig":
        """Both cameras resampled to ``width`` x ``height`` (see :meth:`Camera.scaled`)."""
        return StereoRig(self.cam0.scaled(width, height), self.cam1.scaled(width, height),
                         self.R, self.T, self.time_offset_us)

    def replace(self, **changes) -> "StereoRig":
        """A copy with some of ``cam0, cam1, R, T, time_offset_us`` replaced."""
        kw = {k: getattr(self, k) for k in self.__slots__}
        kw.update(changes)
        return StereoRig(**kw)

    def to_torch_inputs(self, dtype=np.float32) -> dict[str, np.ndarray]:
        """The model's rig inputs without the batch axis.

        Returns ``{"K": (2, 3, 3), "dist": (2, 5), "R": (3, 3), "T": (3,) mm}`` numpy arrays
        of ``dtype`` (``model.geometry`` takes ``(B, ...)`` of these). The torch model
        implements radtan only: an equidistant camera raises CalibrationError.
        """
        for name, cam in (("cam0", self.cam0), ("cam1", self.cam1)):
            if cam.model != "radtan":
                raise CalibrationError(
                    f"the torch model handles radtan distortion only, this camera is "
                    f"{cam.model}; recalibrate with radtan or undistort the events first",
                    field=f"{name}.model")
        return {"K": np.stack([self.cam0.K, self.cam1.K]).astype(dtype),
                "dist": np.stack([self.cam0.dist, self.cam1.dist]).astype(dtype),
                "R": np.array(self.R, dtype=dtype), "T": np.array(self.T, dtype=dtype)}

    def check_events(self, left, right, file=None) -> None:
        """Raise CalibrationError when the event sensors' sizes differ from the cameras'."""
        self.cam0.check_events(left, file, "cam0.resolution")
        self.cam1.check_events(right, file, "cam1.resolution")

    def to_dict(self) -> dict:
        """Plain-JSON form (T in mm)."""
        return {"cam0": self.cam0.to_dict(), "cam1": self.cam1.to_dict(), "R": self.R.tolist(),
                "T": self.T.tolist(), "units": "mm", "time_offset_us": self.time_offset_us}

    # -- rectification ----------------------------------------------------------------

    def rectify(self, alpha: float = 0.0, size: tuple[int, int] | None = None,
                zero_disparity: bool = True) -> "Rectification":
        """Rectifying rotations and projections by ``cv2.stereoRectify``.

        alpha: 0 keeps only valid pixels, 1 keeps all source pixels (OpenCV's meaning;
        equidistant uses ``cv2.fisheye.stereoRectify`` and its ``balance`` = alpha).
        size: rectified image size (default cam0's resolution). Both cameras must share a
        model; stereoRectify assumes both images have cam0's size.
        """
        import cv2

        if self.cam0.model != self.cam1.model:
            raise CalibrationError("rectification needs both cameras in the same distortion "
                                   f"model ({self.cam0.model} vs {self.cam1.model})",
                                   field="cam1.model")
        img = tuple(self.cam0.resolution)
        new = tuple(size or img)
        flags = cv2.CALIB_ZERO_DISPARITY if zero_disparity else 0
        R, T = np.array(self.R), np.array(self.T).reshape(3, 1)
        K0, K1 = np.array(self.cam0.K), np.array(self.cam1.K)
        d0, d1 = self.cam0.cv_dist, self.cam1.cv_dist
        if self.cam0.model in CV_PINHOLE_MODELS:
            R0, R1, P0, P1, Q, roi0, roi1 = cv2.stereoRectify(K0, d0, K1, d1, img, R, T,
                                                              flags=flags, alpha=alpha,
                                                              newImageSize=new)
        else:
            R0, R1, P0, P1, Q = cv2.fisheye.stereoRectify(
                K0, d0.reshape(4, 1), K1, d1.reshape(4, 1), img, R, T, flags,
                newImageSize=new, balance=float(alpha))
            roi0 = roi1 = (0, 0, new[0], new[1])
        return Rectification(self, R0, R1, P0, P1, Q, new, tuple(roi0), tuple(roi1))


@dataclasses.dataclass(frozen=True)
class Rectification:
    """Output of :meth:`StereoRig.rectify`: ``R0, R1`` (3, 3) rotate each camera's frame
    into its rectified frame, ``P0, P1`` (3, 4) project rectified-camera-0 points (mm)
    into the rectified images, ``Q`` (4, 4) maps (u, v, disparity, 1) to 3D (mm)."""

    rig: StereoRig
    R0: np.ndarray
    R1: np.ndarray
    P0: np.ndarray
    P1: np.ndarray
    Q: np.ndarray
    size: tuple[int, int]
    roi0: tuple[int, int, int, int]
    roi1: tuple[int, int, int, int]

    def _view(self, view: int) -> tuple[Camera, np.ndarray, np.ndarray]:
        if view not in (0, 1):
            raise ValueError(f"view must be 0 or 1, got {view}")
        return (self.rig.cam0, self.R0, self.P0) if view == 0 else (self.rig.cam1, self.R1,
                                                                     self.P1)

    def rectify_points(self, view: int, uv: np.ndarray) -> np.ndarray:
        """(N, 2) raw px of ``view`` -> (N, 2) px in its rectified image."""
        cam, R, P = self._view(view)
        return ideal_pixels(cam, uv, P, R)

    def event_map(self, view: int) -> np.ndarray:
        """(H, W, 2) float32 lookup raw px -> rectified px for events of ``view``
        (apply with :func:`remap_events`)."""
        cam, R, P = self._view(view)
        return cam.undistort_map(P[:, :3], R)

    def image_maps(self, view: int) -> tuple[np.ndarray, np.ndarray]:
        """``cv2.remap`` maps (rectified px -> raw px) of ``view``, each (H', W') float32."""
        cam, R, P = self._view(view)
        return cam.image_maps(P[:, :3], R, self.size)


def remap_events(events, lut: np.ndarray, width: int | None = None,
                 height: int | None = None):
    """Move every event through a (H, W, 2) lookup (e.g. :meth:`Rectification.event_map`).

    Coordinates are rounded to the nearest pixel; events landing outside the
    ``width`` x ``height`` output (default: the input size) or on NaN entries are dropped.
    Returns a new EventArray (times and polarities kept, order kept).
    """
    from events import EventArray

    lut = np.asarray(lut)
    if lut.shape[:2] != (events.height, events.width) or lut.shape[2:] != (2,):
        raise CalibrationError(f"lookup is {lut.shape}, events are {events.width}x"
                               f"{events.height}", field="resolution")
    w = events.width if width is None else int(width)
    h = events.height if height is None else int(height)
    uv = lut[events.y.astype(np.intp), events.x.astype(np.intp)]
    with np.errstate(invalid="ignore"):
        x = np.rint(uv[:, 0])
        y = np.rint(uv[:, 1])
        keep = (x >= 0) & (x < w) & (y >= 0) & (y < h)
    return EventArray.from_arrays(events.t[keep], x[keep].astype(np.int64),
                                  y[keep].astype(np.int64), events.p[keep], w, h)


def vertical_disparity(rig: StereoRig, rect: Rectification | None = None,
                       depth_baselines=(5.0, 10.0, 20.0, 50.0), grid: int = 16) -> dict:
    """Vertical disparity (px) of exact correspondences before and after rectification.

    A ``grid`` x ``grid`` lattice of camera-0 pixels is lifted to depths of
    ``depth_baselines`` x baseline, projected into camera 1, and the points visible in
    both are compared: ``raw`` on undistorted (ideal) pixels with the cameras' own K,
    ``rectified`` through ``rect`` (default ``rig.rectify()``). Returns
    ``{"raw_rms_px", "raw_max_px", "rms_px", "max_px", "points"}``; for a consistent
    calibration the rectified figures are ~0 (they measure what is left after
    rectification: numerical error, or an inconsistent rectification passed in).
    """
    rect = rect or rig.rectify()
    w, h = rig.cam0.resolution
    us, vs = np.meshgrid(np.linspace(0, w - 1, grid), np.linspace(0, h - 1, grid))
    uv0 = np.stack([us.ravel(), vs.ravel()], -1)
    xy = rig.cam0.undistort_points(uv0)
    base = max(rig.baseline_mm, 1e-9)
    pts, obs0 = [], []
    for k in depth_baselines:
        z = k * base
        pts.append(np.concatenate([xy * z, np.full((len(xy), 1), z)], -1))
        obs0.append(uv0)
    P = np.concatenate(pts)
    uv = rig.project(P)
    w1, h1 = rig.cam1.resolution
    ok = (np.isfinite(uv).all((0, 2)) & (uv[1, :, 0] >= -0.5) & (uv[1, :, 0] <= w1 - 0.5)
          & (uv[1, :, 1] >= -0.5) & (uv[1, :, 1] <= h1 - 0.5))
    uv = uv[:, ok]
    raw0 = ideal_pixels(rig.cam0, uv[0], rig.cam0.K)
    raw1 = ideal_pixels(rig.cam1, uv[1], rig.cam1.K)
    r0, r1 = rect.rectify_points(0, uv[0]), rect.rectify_points(1, uv[1])
    dv_raw = raw0[:, 1] - raw1[:, 1]
    dv = r0[:, 1] - r1[:, 1]
    good = np.isfinite(dv) & np.isfinite(dv_raw)
    dv, dv_raw = dv[good], dv_raw[good]
    if not len(dv):
        nan = float("nan")
        return {"raw_rms_px": nan, "raw_max_px": nan, "rms_px": nan, "max_px": nan, "points": 0}
    return {"raw_rms_px": float(np.sqrt(np.mean(dv_raw ** 2))),
            "raw_max_px": float(np.abs(dv_raw).max()),
            "rms_px": float(np.sqrt(np.mean(dv ** 2))), "max_px": float(np.abs(dv).max()),
            "points": int(len(dv))}
