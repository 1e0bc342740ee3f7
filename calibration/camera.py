"""One camera: pinhole intrinsics plus radtan, rational or equidistant distortion (numpy).

Conventions (the same as ``model/geometry.py``, which is the torch twin):

* Pixels follow OpenCV: pixel centres at integer coordinates, u right, v down.
  A ``width`` x ``height`` image spans ``[-0.5, width - 0.5] x [-0.5, height - 0.5]``.
* ``K = [[fx, s, cx], [0, fy, cy], [0, 0, 1]]`` (skew ``s`` allowed, usually 0).
* Normalized coordinates are ``(X / Z, Y / Z)`` in the camera frame; lengths are mm.
* ``radtan`` (OpenCV ``plumb_bob``, Kalibr ``radtan``): ``dist = [k1, k2, p1, p2, k3]``,
  4 coefficients are accepted and padded with ``k3 = 0``.
* ``rational`` (OpenCV's 8-coefficient model, ROS ``rational_polynomial``):
  ``dist = [k1, k2, p1, p2, k3, k4, k5, k6]`` in OpenCV's order; with ``r^2 = x^2 + y^2``
  the radial factor is ``(1 + k1 r^2 + k2 r^4 + k3 r^6) / (1 + k4 r^2 + k5 r^4 + k6 r^6)``,
  the tangential terms are radtan's:
  ``x_d = x f + 2 p1 x y + p2 (r^2 + 2 x^2)``, ``y_d = y f + p1 (r^2 + 2 y^2) + 2 p2 x y``.
  With k4 = k5 = k6 = 0 it is radtan.
* ``equidistant`` (OpenCV ``fisheye``, Kalibr ``equidistant``, Kannala-Brandt):
  ``dist = [k1, k2, k3, k4]``, ``theta_d = theta (1 + k1 theta^2 + ... + k4 theta^8)``.

The functions at module level are pure and vectorised over a leading ``N``.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from .errors import CalibrationError, as_matrix, as_resolution, check_focal

__all__ = ["Camera", "MODELS", "CV_PINHOLE_MODELS", "distort", "undistort", "triangulate"]

MODELS = ("radtan", "rational", "equidistant")
_N_COEFFS = {"radtan": 5, "rational": 8, "equidistant": 4}
#: Models OpenCV's ``cv2.*`` functions take (as opposed to ``cv2.fisheye.*``).
CV_PINHOLE_MODELS = ("radtan", "rational")
_NEWTON_ITERS = 30
_NEWTON_TOL = 1e-15
_RESID_TOL = 1e-14  # radtan Newton stops when |distort(xy) - xy_d| is below this


# --------------------------------------------------------------------------- distortion

def _radtan(xy: np.ndarray, d: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Distorted coords (N, 2) and the Jacobian (N, 2, 2) of radtan (``d``: 5
    coefficients) or rational (8) at undistorted normalized ``xy`` (N, 2)."""
    k1, k2, p1, p2, k3 = d[:5]
    x, y = xy[:, 0], xy[:, 1]
    r2 = x * x + y * y
    rad = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3))
    drad = k1 + r2 * (2.0 * k2 + 3.0 * k3 * r2)  # d rad / d r2
    if len(d) == 8:
        k4, k5, k6 = d[5:]
        den = 1.0 + r2 * (k4 + r2 * (k5 + r2 * k6))
        dden = k4 + r2 * (2.0 * k5 + 3.0 * k6 * r2)
        drad = (drad * den - rad * dden) / (den * den)  # quotient rule
        rad = rad / den
    xd = x * rad + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x)
    yd = y * rad + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y
    J = np.empty((len(x), 2, 2))
    J[:, 0, 0] = rad + 2.0 * x * x * drad + 2.0 * p1 * y + 6.0 * p2 * x
    J[:, 0, 1] = J[:, 1, 0] = 2.0 * x * y * drad + 2.0 * p1 * x + 2.0 * p2 * y
    J[:, 1, 1] = rad + 2.0 * y * y * drad + 6.0 * p1 * y + 2.0 * p2 * x
    return np.stack([xd, yd], -1), J


def _theta_d(theta: np.ndarray, d: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Equidistant ``theta_d(theta)`` and its derivative, elementwise."""
    t2 = theta * theta
    k1, k2, k3, k4 = d
    poly = 1.0 + t2 * (k1 + t2 * (k2 + t2 * (k3 + t2 * k4)))
    dpoly = 1.0 + t2 * (3.0 * k1 + t2 * (5.0 * k2 + t2 * (7.0 * k3 + t2 * 9.0 * k4)))
    return theta * poly, dpoly


def _radtan_seed(xy_d: np.ndarray, dist: np.ndarray) -> np.ndarray:
    """Starting point for Newton: OpenCV's fixed-point iteration (5 steps, in C++), which
    is already within ~1e-6 for lenses of moderate distortion, so that Newton usually
    needs two steps; falls back to ``xy_d`` where it did not give a finite result."""
    if len(xy_d) < 256:
        return xy_d.copy()
    import cv2

    seed = cv2.undistortPoints(xy_d.reshape(-1, 1, 2), np.eye(3), dist)[:, 0].astype(np.float64)
    bad = ~np.isfinite(seed).all(-1) | (np.abs(seed - xy_d).max(-1) > 1.0)
    seed[bad] = xy_d[bad]
    return seed


def distort(xy: np.ndarray, dist: np.ndarray, model: str) -> np.ndarray:
    """Undistorted normalized coords (N, 2) -> distorted normalized coords (N, 2).

    For ``equidistant`` the input is ``(X / Z, Y / Z)`` of a point in front of the camera.
    """
    xy = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
    if model in CV_PINHOLE_MODELS:
        return _radtan(xy, dist)[0]
    r = np.hypot(xy[:, 0], xy[:, 1])
    td, _ = _theta_d(np.arctan(r), dist)
    scale = np.where(r > 1e-12, td / np.where(r > 1e-12, r, 1.0), 1.0)
    return xy * scale[:, None]


def undistort(xy_d: np.ndarray, dist: np.ndarray, model: str) -> np.ndarray:
    """Distorted normalized coords (N, 2) -> undistorted normalized coords (N, 2).

    radtan / rational: Newton on the 2x2 system from ``xy_d`` (quadratic convergence; it
    lands on the root OpenCV's fixed-point iteration converges to, to ~1e-15). equidistant:
    Newton on
    ``theta_d(theta) = |xy_d|``, then ``tan(theta) / theta_d`` scaling (valid for
    theta < 90 deg). Points where the iteration diverges (outside the lens model's
    invertible region) come back as NaN.
    """
    xy_d = np.asarray(xy_d, dtype=np.float64).reshape(-1, 2)
    if model in CV_PINHOLE_MODELS:
        xy = _radtan_seed(xy_d, dist)
        active = np.arange(len(xy))
        for _ in range(_NEWTON_ITERS):
            f, J = _radtan(xy[active], dist)
            r = f - xy_d[active]
            todo = np.abs(r).max(-1) > _RESID_TOL
            if not todo.any():
                active = active[:0]
                break
            active, r, J = active[todo], r[todo], J[todo]
            det = J[:, 0, 0] * J[:, 1, 1] - J[:, 0, 1] * J[:, 1, 0]
            det = np.where(np.abs(det) > 1e-300, det, 1e-300)
            xy[active, 0] -= (J[:, 1, 1] * r[:, 0] - J[:, 0, 1] * r[:, 1]) / det
            xy[active, 1] -= (J[:, 0, 0] * r[:, 1] - J[:, 1, 0] * r[:, 0]) / det
        if len(active):  # not converged: accept if close, else NaN
            resid = np.abs(_radtan(xy[active], dist)[0] - xy_d[active]).max(-1)
            xy[active[~(resid < 1e-9)]] = np.nan
        return xy
    td = np.hypot(xy_d[:, 0], xy_d[:, 1])
    theta = td.copy()
    for _ in range(_NEWTON_ITERS):
        f, df = _theta_d(theta, dist)
        step = (f - td) / np.where(np.abs(df) > 1e-300, df, 1e-300)
        theta = theta - step
        if not np.abs(step).max(initial=0.0) > _NEWTON_TOL:
            break
    ok = (np.abs(_theta_d(theta, dist)[0] - td) < 1e-9) & (theta >= 0) & (theta < np.pi / 2)
    scale = np.where(td > 1e-12, np.tan(np.where(ok, theta, 0.0)) / np.where(td > 1e-12, td, 1.0),
                     1.0)
    out = xy_d * scale[:, None]
    out[~ok] = np.nan
    return out


# --------------------------------------------------------------------------- camera

def _normalize_dist(dist, model: str, field: str = "dist") -> np.ndarray:
    if model not in MODELS:
        raise CalibrationError(f"unsupported distortion model {model!r} (supported: "
                               f"{', '.join(MODELS)})", field="model")
    d = np.asarray(dist if dist is not None else [], dtype=np.float64).reshape(-1)
    n = _N_COEFFS[model]
    if model == "radtan" and d.size == 4:
        d = np.append(d, 0.0)
    if d.size == 0:
        d = np.zeros(n)
    if d.size != n:
        want = {"radtan": "4 or 5", "rational": "8", "equidistant": "4"}[model]
        raise CalibrationError(f"{model} takes {want} coefficients, got {d.size}", field=field)
    return as_matrix(d, (n,), field)


class Camera:
    """Pinhole camera with radtan, rational or equidistant distortion.

    K: (3, 3); dist: (n,) (radtan 4 or 5 -> stored as 5, rational 8, equidistant 4); model:
    ``"radtan"``, ``"rational"`` or ``"equidistant"``; resolution: (width, height) px.
    Arrays are copied and read-only.
    Invalid values raise :class:`CalibrationError` naming the field.
    """

    __slots__ = ("K", "dist", "model", "resolution")

    def __init__(self, K, dist=None, model: str = "radtan", resolution=(640, 480)):
        K = check_focal(as_matrix(K, (3, 3), "K"), "K")
        d = _normalize_dist(dist, model)
        res = as_resolution(resolution, "resolution")
        for a in (K, d):
            a.flags.writeable = False
        object.__setattr__(self, "K", K)
        object.__setattr__(self, "dist", d)
        object.__setattr__(self, "model", model)
        object.__setattr__(self, "resolution", res)

    def __setattr__(self, name, value):
        raise AttributeError("Camera is immutable; build a new one")

    def __repr__(self) -> str:
        return (f"Camera(fx={self.fx:.3f}, fy={self.fy:.3f}, cx={self.cx:.3f}, cy={self.cy:.3f}, "
                f"model={self.model!r}, dist={np.round(self.dist, 6).tolist()}, "
                f"resolution={self.resolution})")

    def __eq__(self, other) -> bool:
        return (isinstance(other, Camera) and self.model == other.model
                and self.resolution == other.resolution and np.array_equal(self.K, other.K)
                and np.array_equal(self.dist, other.dist))

    __hash__ = None

    @classmethod
    def from_intrinsics(cls, fx, fy, cx, cy, dist=None, model="radtan", resolution=(640, 480),
                        skew: float = 0.0) -> "Camera":
        """Build from ``fx, fy, cx, cy`` (px)."""
        return cls([[fx, skew, cx], [0.0, fy, cy], [0.0, 0.0, 1.0]], dist, model, resolution)

    # -- intrinsics ---------------------------------------------------------------------

    fx = property(lambda self: float(self.K[0, 0]), doc="focal length in x, px")
    fy = property(lambda self: float(self.K[1, 1]), doc="focal length in y, px")
    cx = property(lambda self: float(self.K[0, 2]), doc="principal point x, px")
    cy = property(lambda self: float(self.K[1, 2]), doc="principal point y, px")
    width = property(lambda self: self.resolution[0], doc="image width, px")
    height = property(lambda self: self.resolution[1], doc="image height, px")

    @property
    def cv_dist(self) -> np.ndarray:
        """Coefficients as OpenCV takes them: radtan (5,) and rational (8,) for ``cv2.*``,
        equidistant (4,) for ``cv2.fisheye.*``."""
        return np.array(self.dist)

    # -- pixels <-> normalized ----------------------------------------------------------

    def normalized_to_pixel(self, xy: np.ndarray) -> np.ndarray:
        """(N, 2) distorted normalized coords -> (N, 2) px."""
        xy = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
        K = self.K
        return np.stack([K[0, 0] * xy[:, 0] + K[0, 1] * xy[:, 1] + K[0, 2],
                         K[1, 1] * xy[:, 1] + K[1, 2]], -1)

    def pixel_to_normalized(self, uv: np.ndarray) -> np.ndarray:
        """(N, 2) px -> (N, 2) distorted normalized coords (inverse of ``normalized_to_pixel``)."""
        uv = np.asarray(uv, dtype=np.float64).reshape(-1, 2)
        K = self.K
        y = (uv[:, 1] - K[1, 2]) / K[1, 1]
        x = (uv[:, 0] - K[0, 2] - K[0, 1] * y) / K[0, 0]
        return np.stack([x, y], -1)

    def project(self, points: np.ndarray) -> np.ndarray:
        """(N, 3) mm in this camera's frame -> (N, 2) px.

        Points with ``Z <= 0`` (on or behind the camera centre) project to NaN.
        Equal to ``cv2.projectPoints`` (radtan, rational) / ``cv2.fisheye.projectPoints``
        (equidistant).
        """
        P = np.asarray(points, dtype=np.float64).reshape(-1, 3)
        z = P[:, 2]
        front = z > 0
        xy = P[:, :2] / np.where(front, z, 1.0)[:, None]
        uv = self.normalized_to_pixel(distort(xy, self.dist, self.model))
        uv[~front] = np.nan
        return uv

    def undistort_points(self, uv: np.ndarray) -> np.ndarray:
        """(N, 2) px -> (N, 2) undistorted normalized coords ``(X / Z, Y / Z)``.

        Iterated to convergence; equals ``cv2.undistortPointsIter`` with a converged criteria
        (radtan, rational) and ``cv2.fisheye.undistortPoints`` (equidistant). NaN where it
        diverges.
        """
        return undistort(self.pixel_to_normalized(uv), self.dist, self.model)

    def unproject(self, uv: np.ndarray) -> np.ndarray:
        """(N, 2) px -> (N, 3) unit rays in the camera frame (NaN where undistortion fails)."""
        xy = self.undistort_points(uv)
        rays = np.concatenate([xy, np.ones((len(xy), 1))], -1)
        return rays / np.linalg.norm(rays, axis=-1, keepdims=True)

    def undistort_map(self, new_K: np.ndarray | None = None,
                      R: np.ndarray | None = None) -> np.ndarray:
        """Per-pixel lookup for event coordinates: (H, W, 2) float32, raw px -> ideal px.

        Entry ``[y, x]`` is where raw pixel ``(x, y)`` lands in the undistorted (and, with
        ``R``, rotated: rectified) pinhole image of camera matrix ``new_K`` (default ``K``).
        This is the forward map events need (each event moves); ``cv2.remap`` needs the
        inverse map, see :meth:`image_maps`. NaN where undistortion fails.
        """
        w, h = self.resolution
        xs, ys = np.meshgrid(np.arange(w, dtype=np.float64), np.arange(h, dtype=np.float64))
        uv = np.stack([xs.ravel(), ys.ravel()], -1)
        out = ideal_pixels(self, uv, self.K if new_K is None else new_K, R)
        return out.reshape(h, w, 2).astype(np.float32)

    def image_maps(self, new_K: np.ndarray | None = None, R: np.ndarray | None = None,
                   size: tuple[int, int] | None = None) -> tuple[np.ndarray, np.ndarray]:
        """``cv2.remap`` maps (map_x, map_y), each (H', W') float32, ideal px -> raw px.

        Wraps ``cv2.initUndistortRectifyMap`` (``cv2.fisheye.*`` for equidistant).
        """
        import cv2

        size = tuple(size or self.resolution)
        P = self.K if new_K is None else np.asarray(new_K, dtype=np.float64)
        Rm = np.eye(3) if R is None else np.asarray(R, dtype=np.float64)
        if self.model in CV_PINHOLE_MODELS:
            return cv2.initUndistortRectifyMap(self.K, self.cv_dist, Rm, P, size, cv2.CV_32FC1)
        return cv2.fisheye.initUndistortRectifyMap(self.K, self.cv_dist, Rm, P, size,
                                                   cv2.CV_32FC1)

    # -- derived ------------------------------------------------------------------------

    def scaled(self, width: int, height: int) -> "Camera":
        """The same lens resampled to ``width`` x ``height`` px: K scaled, dist unchanged.

        With pixel centres at integers, ``u' = (u + 0.5) * sx - 0.5``, so
        ``fx' = fx sx``, ``s' = s sx``, ``cx' = (cx + 0.5) sx - 0.5`` (likewise y).
        """
        w, h = as_resolution((width, height), "resolution")
        sx, sy = w / self.width, h / self.height
        K = np.array(self.K)
        K[0, :] *= sx
        K[1, :] *= sy
        K[0, 2] += 0.5 * sx - 0.5
        K[1, 2] += 0.5 * sy - 0.5
        K[2] = [0.0, 0.0, 1.0]
        return Camera(K, self.dist, self.model, (w, h))

    def fov_deg(self) -> dict[str, float]:
        """Field of view in degrees through the image centre lines and the diagonal.

        Angles between the rays of opposite image edges (outer pixel edges, ``-0.5`` and
        ``W - 0.5``) through the principal point; NaN where undistortion fails there.
        """
        w, h = self.resolution
        pts = np.array([[-0.5, self.cy], [w - 0.5, self.cy], [self.cx, -0.5], [self.cx, h - 0.5],
                        [-0.5, -0.5], [w - 0.5, h - 0.5]])
        rays = self.unproject(pts)

        def angle(a, b):
            return float(np.degrees(np.arccos(np.clip(a @ b, -1.0, 1.0))))

        return {"horizontal": angle(rays[0], rays[1]), "vertical": angle(rays[2], rays[3]),
                "diagonal": angle(rays[4], rays[5])}

    def check_events(self, events, file=None, field: str = "resolution") -> None:
        """Raise CalibrationError when an EventArray's sensor size differs from ``resolution``."""
        size = (int(events.width), int(events.height))
        if size != self.resolution:
            raise CalibrationError(f"calibration is {self.width}x{self.height} but the events "
                                   f"are {size[0]}x{size[1]}", file=file, field=field)

    def to_dict(self) -> dict:
        """Plain-JSON form: ``{"model", "K", "dist", "resolution"}``."""
        return {"model": self.model, "K": self.K.tolist(), "dist": self.dist.tolist(),
                "resolution": list(self.resolution)}


def ideal_pixels(cam: Camera, uv: np.ndarray, new_K: np.ndarray,
                 R: np.ndarray | None = None) -> np.ndarray:
    """(N, 2) raw px of ``cam`` -> (N, 2) px in a distortion-free camera ``new_K`` (3x3 or
    3x4, only its left 3x3 is used) rotated by ``R`` (a rectifying rotation), as
    ``cv2.undistortPoints(uv, K, D, R=R, P=new_K)``."""
    xy = cam.undistort_points(uv)
    ray = np.concatenate([xy, np.ones((len(xy), 1))], -1)
    if R is not None:
        ray = ray @ np.asarray(R, dtype=np.float64).T
    P = np.asarray(new_K, dtype=np.float64)[:, :3]
    p = ray @ P.T
    with np.errstate(divide="ignore", invalid="ignore"):
        return p[:, :2] / p[:, 2:3]


# --------------------------------------------------------------------------- triangulation

def triangulate(uvs, cameras: Sequence[Camera], poses=None, weights=None) -> np.ndarray:
    """Confidence-weighted linear triangulation from V >= 2 views.

    uvs: (V, N, 2) px; cameras: V cameras; poses: V pairs ``(R (3, 3), T (3,) mm)`` mapping
    the reference frame into view v (``X_v = R X + T``; ``None`` for an entry or for the
    whole list means identity); weights: (V, N) >= 0 or None (all ones).
    Each view adds the DLT rows ``x r3 - r1``, ``y r3 - r2`` (undistorted normalized
    ``x, y``; ``r_i`` rows of R) weighted by w to the 3x3 normal equations, the same
    inhomogeneous least squares as ``model.geometry.triangulate_weighted``.
    Returns (N, 3) mm in the reference frame; NaN where fewer than two views carry
    weight or the rays are parallel (the system is singular).
    """
    uvs = np.asarray(uvs, dtype=np.float64)
    V = len(cameras)
    if uvs.ndim != 3 or uvs.shape[0] != V or uvs.shape[2] != 2:
        raise ValueError(f"uvs must be (V={V}, N, 2), got {uvs.shape}")
    if V < 2:
        raise ValueError("triangulate needs at least two views")
    N = uvs.shape[1]
    w = np.ones((V, N)) if weights is None else np.asarray(weights, dtype=np.float64)
    if w.shape != (V, N):
        raise ValueError(f"weights must be (V={V}, N={N}), got {w.shape}")
    if poses is None:
        poses = [None] * V
    if len(poses) != V:
        raise ValueError(f"poses must have {V} entries, got {len(poses)}")
    M = np.zeros((N, 3, 3))
    rhs = np.zeros((N, 3))
    for cam, uv, wv, pose in zip(cameras, uvs, w, poses):
        R, T = (np.eye(3), np.zeros(3)) if pose is None else (
            np.asarray(pose[0], dtype=np.float64), np.asarray(pose[1], dtype=np.float64).reshape(3))
        xy = cam.undistort_points(uv)
        wv = np.where(np.isfinite(xy).all(-1), wv, 0.0)
        xy = np.nan_to_num(xy)
        x, y = xy[:, :1], xy[:, 1:]
        ax, ay = x * R[2] - R[0], y * R[2] - R[1]
        bx, by = T[0] - x[:, 0] * T[2], T[1] - y[:, 0] * T[2]
        M += wv[:, None, None] * (ax[:, :, None] * ax[:, None, :] + ay[:, :, None] * ay[:, None, :])
        rhs += wv[:, None] * (ax * bx[:, None] + ay * by[:, None])
    tr = np.trace(M, axis1=1, axis2=2)
    det = np.linalg.det(M)
    ok = (tr > 0) & (det > 1e-12 * (tr / 3.0) ** 3)
    out = np.full((N, 3), np.nan)
    if ok.any():
        out[ok] = np.linalg.solve(M[ok], rhs[ok][..., None])[..., 0]
    return out
