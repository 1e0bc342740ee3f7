"""Blinking-checkerboard stereo event recordings through a known rig.

The scene is a flat screen showing a checkerboard (``board`` inner corners, squares of
``square_mm``, a one-square white quiet zone) that blinks, seen by both cameras of a
:class:`calibration.StereoRig` at a sequence of board poses. Each pose holds for one
``blink_period_us`` slot:

* ``mode="flash"`` (default): the screen is uniform grey (the same grey as the
  surroundings) when off; the board appears at 1/4 of the slot and disappears at 3/4.
  Pose changes happen while it is off, so they produce no events.
* ``mode="invert"``: the board is always shown and inverts its contrast at mid-slot;
  the jump to the next pose also fires events (along the moving edges).

Images are rendered exactly through each camera's lens model (per-subpixel rays from
``Camera.unproject``, ray-plane intersection, ``supersample``^2 subpixels per pixel) and
turned into events by a contrast-threshold model: a pixel fires
``floor(|log I - ref| / C)`` events when its log intensity moves from its reference
``ref`` (per-pixel ``C`` ~ N(contrast, threshold_sigma)), spread over a latency of a
few hundred microseconds; uniform background-activity noise is added. Camera-1
timestamps carry the rig's clock offset: ``t_cam1 = t_cam0 - rig.time_offset_us``.
"""

from __future__ import annotations

import numpy as np

from calibration import Camera, StereoRig
from events import EventArray

__all__ = ["blinking_checkerboard", "board_points", "random_board_poses", "render_board"]

BLACK, WHITE, GREY = 0.05, 1.0, 0.3  # linear intensities of the screen and surroundings


def board_points(board=(9, 6), square_mm: float = 25.0) -> np.ndarray:
    """(cols*rows, 3) inner-corner coordinates in the board frame, mm, z = 0, in
    OpenCV's order (x fastest): corner (i, j) at (i * square, j * square, 0)."""
    cols, rows = board
    j, i = np.mgrid[0:rows, 0:cols]
    return np.stack([i.ravel() * square_mm, j.ravel() * square_mm, np.zeros(cols * rows)],
                    -1).astype(np.float64)


def _outline(board, square_mm: float) -> np.ndarray:
    """(4, 3) corners of the white quiet zone (board frame, mm)."""
    cols, rows = board
    lo, hx, hy = -2 * square_mm, (cols + 1) * square_mm, (rows + 1) * square_mm
    return np.array([[lo, lo, 0], [hx, lo, 0], [hx, hy, 0], [lo, hy, 0]], dtype=np.float64)


def _rotation(rx: float, ry: float, rz: float) -> np.ndarray:
    cx, sx, cy, sy, cz, sz = np.cos(rx), np.sin(rx), np.cos(ry), np.sin(ry), np.cos(rz), np.sin(rz)
    Rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    Ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    Rz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    return Rz @ Ry @ Rx


def random_board_poses(rig: StereoRig, board=(9, 6), square_mm: float = 25.0, n: int = 15,
                       seed: int = 0, max_tilt_deg: float = 50.0, fill=(0.45, 0.8),
                       margin_px: float = 4.0) -> list[tuple[np.ndarray, np.ndarray]]:
    """``n`` board poses ``(R, t)`` (board frame -> camera 0, t in mm) fully visible in both
    cameras, with tilts up to ``max_tilt_deg`` and the board spanning ``fill`` of cam0's width.

    Rejection sampling; tilt directions are spread evenly around the circle so that the
    set constrains the focal lengths.
    """
    rng = np.random.default_rng(seed)
    cols, rows = board
    centre = np.array([(cols - 1) * square_mm / 2, (rows - 1) * square_mm / 2, 0.0])
    out_pts = _outline(board, square_mm)
    width_mm = (cols + 3) * square_mm
    cam0, cam1 = rig.cameras
    poses = []
    for k in range(n):
        for _ in range(2000):
            phi = 2 * np.pi * (k + rng.uniform(-0.3, 0.3)) / max(n, 1)
            tilt = np.radians(rng.uniform(0.15, 1.0) * max_tilt_deg) if k % 5 else 0.0
            R = _rotation(tilt * np.cos(phi), tilt * np.sin(phi), np.radians(rng.uniform(-20, 20)))
            z = cam0.fx * width_mm / (rng.uniform(*fill) * cam0.width)
            u = rng.uniform(0.3, 0.7) * cam0.width
            v = rng.uniform(0.3, 0.7) * cam0.height
            ray = np.append(cam0.undistort_points([[u, v]])[0], 1.0)
            t = ray * z - R @ centre
            P0 = out_pts @ R.T + t
            uv = rig.project(P0)
            ok = np.isfinite(uv).all()
            for cam, uvc in zip((cam0, cam1), uv):
                ok = ok and (uvc[:, 0].min() >= margin_px and uvc[:, 1].min() >= margin_px
                             and uvc[:, 0].max() <= cam.width - 1 - margin_px
                             and uvc[:, 1].max() <= cam.height - 1 - margin_px)
            if ok:
                poses.append((R, t))
                break
        else:
            raise ValueError(f"could not place pose {k} of the board in both views; use a "
                             "smaller board or wider lenses")
    return poses


_RAY_CACHE: dict = {}  # a few cameras' subpixel rays: repeated simulations skip the undistortion


def _subpixel_rays(cam: Camera, supersample: int) -> np.ndarray:
    """(H, W, s*s, 3) rays (z = 1) of the subpixel centres of every pixel (cached, read-only)."""
    key = (cam.K.tobytes(), cam.dist.tobytes(), cam.model, cam.resolution, supersample)
    if key not in _RAY_CACHE:
        if len(_RAY_CACHE) >= 4:
            _RAY_CACHE.pop(next(iter(_RAY_CACHE)))
        rays = _compute_rays(cam, supersample)
        rays.flags.writeable = False
        _RAY_CACHE[key] = rays
    return _RAY_CACHE[key]


def _compute_rays(cam: Camera, supersample: int) -> np.ndarray:
    s = supersample
    off = (np.arange(s) + 0.5) / s - 0.5
    w, h = cam.resolution
    ys, xs = np.meshgrid(np.arange(h, dtype=np.float64), np.arange(w, dtype=np.float64),
                         indexing="ij")
    u = (xs[:, :, None, None] + off[None, None, None, :]).repeat(s, 2)
    v = (ys[:, :, None, None] + off[None, None, :, None]).repeat(s, 3)
    xy = cam.undistort_points(np.stack([u.ravel(), v.ravel()], -1))
    rays = np.concatenate([xy, np.ones((len(xy), 1))], -1)
    return rays.reshape(h, w, s * s, 3)


def _board_roi(cam: Camera, R: np.ndarray, t: np.ndarray, board, square_mm: float,
               pad: int = 3) -> tuple[slice, slice]:
    """Rows and columns of the image that can see the quiet zone (its projected outline,
    sampled densely so that distortion-bent edges are covered, plus ``pad`` px)."""
    c = _outline(board, square_mm)
    s = np.linspace(0.0, 1.0, 33)[:, None]
    pts = np.concatenate([c[k] + s * (c[(k + 1) % 4] - c[k]) for k in range(4)])
    uv = cam.project(pts @ R.T + t)
    if not np.isfinite(uv).all():
        return slice(0, cam.height), slice(0, cam.width)
    x0, y0 = np.floor(uv.min(0)).astype(int) - pad
    x1, y1 = np.ceil(uv.max(0)).astype(int) + pad + 1
    return (slice(max(y0, 0), min(y1, cam.height)), slice(max(x0, 0), min(x1, cam.width)))


def render_board(rays: np.ndarray, R: np.ndarray, t: np.ndarray, board, square_mm: float,
                 state: int) -> np.ndarray:
    """Linear intensity (H, W) of the screen in ``state`` (0 off / grey, +1 board,
    -1 inverted board) at pose ``(R, t)`` (board -> this camera, mm).

    rays: (H, W, S, 3) subpixel rays (z = 1) of the pixels to render; each pixel is the
    mean of its S subpixels (box-filter anti-aliasing)."""
    h, w, S, _ = rays.shape
    if state == 0:
        return np.full((h, w), GREY)
    # A board point (bx, by) sits at bx r1 + by r2 + t, so a ray (x, y, 1) meets the board
    # at [bx, by, 1] ~ M^-1 (x, y, 1) with M = [r1 r2 t] (a homography; q2 > 0 in front).
    Minv = np.linalg.inv(np.column_stack([R[:, 0], R[:, 1], t]))
    rx, ry = rays[..., 0].ravel(), rays[..., 1].ravel()
    q2 = Minv[2, 0] * rx + Minv[2, 1] * ry + Minv[2, 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = 1.0 / q2
        bx = (Minv[0, 0] * rx + Minv[0, 1] * ry + Minv[0, 2]) * inv
        by = (Minv[1, 0] * rx + Minv[1, 1] * ry + Minv[1, 2]) * inv
    cols, rows = board
    s = float(square_mm)
    valid = q2 > 0
    quiet = valid & (bx >= -2 * s) & (bx < (cols + 1) * s) & (by >= -2 * s) & (by < (rows + 1) * s)
    inside = quiet & (bx >= -s) & (bx < cols * s) & (by >= -s) & (by < rows * s)
    fi = np.floor(bx[inside] / s).astype(np.int64) + np.floor(by[inside] / s).astype(np.int64)
    val = np.where(quiet, WHITE, GREY)
    # square (i, j) (corner indices, -1..cols) is black when i + j is even, for state +1
    val[np.flatnonzero(inside)[(fi % 2 == 0) == (state > 0)]] = BLACK
    return val.reshape(h, w, S).mean(-1)


def _noise(rng, t0: int, t1: int, rate_hz: float, w: int, h: int):
    """Uniform background activity in ``[t0, t1)`` us: (t, x, y, p), sorted by t."""
    n = rng.poisson(rate_hz * w * h * max(t1 - t0, 0) * 1e-6)
    return (np.sort(rng.integers(t0, max(t1, t0 + 1), n)), rng.integers(0, w, n).astype(np.uint16),
            rng.integers(0, h, n).astype(np.uint16), rng.integers(0, 2, n).astype(np.int8))


def _sorted_chunk(chunk):
    """Sort (t, x, y, p) by t; a stable radix sort on 16-bit offsets when the span allows."""
    t = chunk[0]
    if not len(t):
        return chunk
    rel = t - t.min()
    key = rel.astype(np.uint16) if rel.max() < 1 << 16 else rel
    order = np.argsort(key, kind="stable")
    return [a[order] for a in chunk]


def _events_for_change(ref: np.ndarray, log_new: np.ndarray, C_on: np.ndarray,
                       C_off: np.ndarray, t0: float, rng, latency_us: float):
    """Contrast-threshold events of one step change; updates ``ref`` in place.

    Returns (t, x, y, p) arrays (unsorted)."""
    d = log_new - ref
    n_on = np.where(d > 0, np.floor(d / C_on), 0).astype(np.int64)
    n_off = np.where(d < 0, np.floor(-d / C_off), 0).astype(np.int64)
    ref += n_on * C_on - n_off * C_off
    n = n_on + n_off
    idx = np.flatnonzero(n)
    if not len(idx):
        return (np.zeros(0, np.int64), np.zeros(0, np.uint16), np.zeros(0, np.uint16),
                np.zeros(0, np.int8))
    counts = n.ravel()[idx]
    pix = np.repeat(idx, counts)
    k = np.arange(len(pix)) - np.repeat(np.cumsum(counts) - counts, counts)  # event index per pixel
    first = rng.exponential(latency_us, len(idx)) + 0.3 * latency_us
    step = rng.uniform(0.1, 0.3, len(idx)) * latency_us
    t = t0 + np.repeat(first, counts) + k * np.repeat(step, counts)
    pol = (np.repeat(n_on.ravel()[idx], counts) > 0).astype(np.int8)
    h, w = ref.shape
    return (np.rint(t).astype(np.int64), (pix % w).astype(np.uint16),
            (pix // w).astype(np.uint16), pol)


def blinking_checkerboard(rig: StereoRig, board=(9, 6), square_mm: float = 25.0, poses=None,
                          blink_period_us: int = 100_000, seed: int = 0, *, n_poses: int = 15,
                          mode: str = "flash", contrast: float = 0.2,
                          threshold_sigma: float = 0.02, noise_hz: float = 0.5,
                          latency_us: float = 300.0, supersample: int = 3,
                          t_start_us: int = 100_000) -> tuple[EventArray, EventArray]:
    """Simulate a stereo recording of a blinking checkerboard (see the module docstring).

    rig: the true rig (each camera's resolution is its sensor's); board: inner corners
    (cols, rows); poses: list of ``(R, t)`` board -> camera 0 (mm), default
    :func:`random_board_poses` with ``n_poses``; blink_period_us: one slot per pose;
    contrast: mean log-intensity threshold C; noise_hz: background events per pixel and
    second. Returns ``(left, right)`` EventArrays (left = cam0, right = cam1).
    """
    if mode not in ("flash", "invert"):
        raise ValueError(f"mode must be 'flash' or 'invert', got {mode!r}")
    rng = np.random.default_rng(seed)
    if poses is None:
        poses = random_board_poses(rig, board, square_mm, n_poses, seed)
    P = int(blink_period_us)
    if mode == "flash":
        changes = [(k * P + P // 4, k, 1) for k in range(len(poses))]
        changes += [(k * P + 3 * P // 4, k, 0) for k in range(len(poses))]
    else:
        changes = [(k * P, k, 1) for k in range(len(poses))]
        changes += [(k * P + P // 2, k, -1) for k in range(len(poses))]
    changes.sort()
    duration = len(poses) * P
    out = []
    for view, cam in enumerate(rig.cameras):
        w, h = cam.resolution
        rays = _subpixel_rays(cam, supersample)
        C_on = np.clip(rng.normal(contrast, threshold_sigma, (h, w)), 0.3 * contrast, None)
        C_off = np.clip(rng.normal(contrast, threshold_sigma, (h, w)), 0.3 * contrast, None)
        ref = np.full((h, w), np.log(GREY)) + rng.uniform(-1, 1, (h, w)) * C_on * 0.5
        bounds = [t_start_us + c[0] for c in changes] + [t_start_us + duration]
        parts = [_noise(rng, t_start_us, bounds[0], noise_hz, w, h)]
        for c, (t_change, k, state) in enumerate(changes):
            R, t = poses[k]
            if view == 1:
                R, t = rig.R @ R, rig.R @ t + rig.T
            img = np.full((h, w), GREY)
            if state:
                rs, cs = _board_roi(cam, R, t, board, square_mm)
                img[rs, cs] = render_board(rays[rs, cs], R, t, board, square_mm, state)
            ev = _events_for_change(ref, np.log(img), C_on, C_off, t_start_us + t_change, rng,
                                    latency_us)
            noise = _noise(rng, bounds[c], bounds[c + 1], noise_hz, w, h)
            parts.append(_sorted_chunk([np.concatenate([a, b]) for a, b in zip(ev, noise)]))
        t, x, y, p = (np.concatenate([part[i] for part in parts]) for i in range(4))
        if view == 1:
            t -= int(round(rig.time_offset_us))
        if len(t) > 1 and np.any(t[1:] < t[:-1]):  # a latency tail ran into the next change
            order = np.argsort(t, kind="stable")
            t, x, y, p = t[order], x[order], y[order], p[order]
        out.append(EventArray.from_arrays(t, x, y, p, w, h))
    return out[0], out[1]
