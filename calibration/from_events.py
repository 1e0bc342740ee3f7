"""Calibrate a stereo event-camera rig from recordings of a blinking checkerboard.

Pipeline (each step a small function):

1. :func:`find_bursts` - a blink makes every pixel of the board fire within a few
   milliseconds, so blinks are the bins of the event-rate histogram that stand far above
   the background rate. One burst = one view.
2. :func:`match_bursts` - pair left and right bursts in time. The clock offset between
   the two streams is estimated as the shift that pairs the most bursts (ties: the
   smallest shift) and refined by the median of the paired differences; it becomes the
   rig's ``time_offset_us`` (``t_cam0 = t_cam1 + offset``).
3. :func:`reconstruct_image` - one image per burst: per-pixel sum of signed polarities
   over the burst, mapped to uint8 around mid-grey (a board that appears gives bright
   white squares and dark black ones; one that disappears, the negative - either is a
   checkerboard).
4. :func:`detect_corners` - ``cv2.findChessboardCornersSB``, then a point-symmetry
   refinement (:func:`refine_corners`) that removes SB's bias on small squares. Corner
   order is made consistent between the two views of a pair (the board's 180-degree
   ambiguity).
5. ``cv2.calibrateCamera`` per camera, then ``cv2.stereoCalibrate`` on the views seen
   by both, refining all parameters from the per-camera estimates
   (``cv2.fisheye.*`` for the equidistant model).

The report gives the RMS reprojection error (px) overall and per view, and lists the
views that failed (no board found, no partner burst).
"""

from __future__ import annotations

import dataclasses

import numpy as np

from .camera import Camera
from .errors import CalibrationError
from .rig import StereoRig

__all__ = ["Burst", "ViewResult", "CalibrationReport", "find_bursts", "match_bursts",
           "reconstruct_image", "detect_corners", "refine_corners", "calibrate_from_events",
           "parse_board"]

MIN_VIEWS = 4  # fewest detected views per camera and in both before calibrating


@dataclasses.dataclass(frozen=True)
class Burst:
    """A blink in one stream: events with ``t_start_us <= t < t_end_us``; ``t_mid_us`` is
    their median time; ``count`` how many events the window holds."""

    t_start_us: int
    t_end_us: int
    t_mid_us: float
    count: int


@dataclasses.dataclass
class ViewResult:
    """One blink seen by the rig: per side its burst (or None), whether the board was
    found, the per-camera RMS (px) of that view in the mono calibrations and its stereo
    RMS over both images; ``reason`` says why it was not used, when it was not."""

    index: int
    left: Burst | None
    right: Burst | None
    found_left: bool = False
    found_right: bool = False
    rms_left_px: float | None = None
    rms_right_px: float | None = None
    rms_stereo_px: float | None = None
    reason: str | None = None

    def to_dict(self) -> dict:
        return dataclasses.asdict(self)


@dataclasses.dataclass
class CalibrationReport:
    """Result figures of :func:`calibrate_from_events` (RMS in px)."""

    board: tuple[int, int]
    square_mm: float
    model: str
    views: list[ViewResult]
    rms_left_px: float
    rms_right_px: float
    rms_stereo_px: float
    time_offset_us: float
    used_left: int
    used_right: int
    used_stereo: int

    @property
    def failed(self) -> list[ViewResult]:
        """Views that did not enter the stereo calibration."""
        return [v for v in self.views if v.reason]

    def to_dict(self) -> dict:
        d = dataclasses.asdict(self)
        d["failed"] = [{"index": v.index, "reason": v.reason} for v in self.failed]
        return d

    def format(self) -> str:
        """A human-readable summary: overall figures, per-view table, failures."""
        lines = [f"board {self.board[0]}x{self.board[1]} inner corners, square "
                 f"{self.square_mm:g} mm, model {self.model}",
                 f"views: {len(self.views)} blinks, board found in {self.used_left} left, "
                 f"{self.used_right} right, {self.used_stereo} both",
                 f"RMS reprojection error: left {self.rms_left_px:.4f} px, right "
                 f"{self.rms_right_px:.4f} px, stereo {self.rms_stereo_px:.4f} px",
                 f"time offset (t_left = t_right + offset): {self.time_offset_us:.1f} us",
                 "view   t_left_us   t_right_us   left_rms  right_rms  stereo_rms  note"]

        def f(x):
            return f"{x:9.4f}" if x is not None else "        -"

        for v in self.views:
            tl = f"{v.left.t_mid_us:11.0f}" if v.left else "          -"
            tr = f"{v.right.t_mid_us:11.0f}" if v.right else "          -"
            lines.append(f"{v.index:4d} {tl}  {tr}  {f(v.rms_left_px)}  {f(v.rms_right_px)}"
                         f"   {f(v.rms_stereo_px)}  {v.reason or ''}")
        if self.failed:
            lines.append("failed views: " + ", ".join(f"{v.index} ({v.reason})"
                                                      for v in self.failed))
        return "\n".join(lines)


def parse_board(text: str) -> tuple[int, int]:
    """``"9x6"`` -> (9, 6): inner corners per row (columns) x per column (rows)."""
    try:
        cols, rows = (int(p) for p in str(text).lower().replace("*", "x").split("x"))
    except ValueError:
        raise ValueError(f"board must look like 9x6 (inner corners), got {text!r}") from None
    if cols < 2 or rows < 2:
        raise ValueError(f"board needs at least 2x2 inner corners, got {text!r}")
    return cols, rows


# --------------------------------------------------------------------------- bursts

def find_bursts(events, bin_us: int = 1000, rel_threshold: float = 0.05,
                min_events: int = 500, gap_bins: int = 2) -> list[Burst]:
    """Blinks of one stream from its event-rate histogram.

    Bins of ``bin_us`` count events; a bin is hot when its count exceeds both the
    background (median) by 8 Poisson sigmas and ``rel_threshold`` of the way from the
    median to the 99.5th percentile. Hot runs separated by at most ``gap_bins`` bins are
    merged; each run, widened by ``gap_bins`` bins on either side, is one burst unless it
    holds fewer than ``min_events`` events. Returns bursts in time order.
    """
    if len(events) == 0:
        return []
    t = events.t
    t0 = int(t[0])
    counts = np.bincount((t - t0) // bin_us)
    base = float(np.median(counts))
    high = float(np.percentile(counts, 99.5))
    thr = max(base + 8.0 * np.sqrt(base + 1.0), base + rel_threshold * (high - base))
    hot = np.flatnonzero(counts > thr)
    if not len(hot):
        return []
    splits = np.flatnonzero(np.diff(hot) > gap_bins + 1) + 1
    bursts = []
    for run in np.split(hot, splits):
        b0 = max(int(run[0]) - gap_bins, 0)
        b1 = int(run[-1]) + gap_bins + 1
        lo, hi = t0 + b0 * bin_us, t0 + b1 * bin_us
        i0, i1 = np.searchsorted(t, (lo, hi))
        if i1 - i0 < min_events:
            continue
        bursts.append(Burst(lo, hi, float(np.median(t[i0:i1])), int(i1 - i0)))
    return bursts


def match_bursts(left: list[Burst], right: list[Burst], time_offset_us: float | None = None,
                 tol_us: float | None = None) -> tuple[list[tuple[int | None, int | None]],
                                                         float]:
    """Pair left and right bursts; returns ``(pairs, offset)``.

    ``pairs`` holds ``(i, j)`` indices in time order, with None for a burst without a
    partner; ``offset`` (us) satisfies ``t_left ~ t_right + offset``. When
    ``time_offset_us`` is None it is estimated (the shift pairing the most bursts within
    ``tol_us``, ties to the smallest |shift|, then the median paired difference).
    ``tol_us`` defaults to a quarter of the smallest gap between bursts of one stream.
    """
    tl = np.array([b.t_mid_us for b in left], dtype=np.float64)
    tr = np.array([b.t_mid_us for b in right], dtype=np.float64)
    if tol_us is None:
        gaps = np.concatenate([np.diff(tl), np.diff(tr)])
        tol_us = 0.25 * float(gaps.min()) if len(gaps) else 10_000.0
    if time_offset_us is None:
        if len(tl) and len(tr):
            cand = (tl[:, None] - tr[None, :]).ravel()
            score = [np.sum(np.abs(tl[:, None] - tr[None, :] - c).min(1) <= tol_us)
                     for c in cand]
            score = np.asarray(score)
            best = cand[score == score.max()]
            offset = float(best[np.argmin(np.abs(best))])
            d = tl[:, None] - tr[None, :] - offset
            j = np.abs(d).argmin(1)
            ok = np.abs(d[np.arange(len(tl)), j]) <= tol_us
            offset += float(np.median(d[np.arange(len(tl)), j][ok]))
        else:
            offset = 0.0
    else:
        offset = float(time_offset_us)
    pairs, used_r = [], set()
    for i, t in enumerate(tl):
        j = int(np.abs(tr + offset - t).argmin()) if len(tr) else -1
        if j >= 0 and abs(tr[j] + offset - t) <= tol_us and j not in used_r:
            pairs.append((i, j))
            used_r.add(j)
        else:
            pairs.append((i, None))
    pairs += [(None, j) for j in range(len(tr)) if j not in used_r]

    def key(p):
        i, j = p
        return tl[i] if i is not None else tr[j] + offset

    return sorted(pairs, key=key), offset


# --------------------------------------------------------------------------- images

def reconstruct_image(events, burst: Burst) -> np.ndarray:
    """(H, W) uint8 image of one blink: 128 + 127 * (ON - OFF count) / s, clipped, where
    s is the 99th percentile of |ON - OFF| over the pixels that fired."""
    w = events.window(burst.t_start_us, burst.t_end_us)
    flat = w.y.astype(np.intp) * events.width + w.x.astype(np.intp)
    S = np.bincount(flat, weights=w.signed_polarity().astype(np.float64),
                    minlength=events.width * events.height).reshape(events.height, events.width)
    nz = np.abs(S[S != 0])
    scale = float(np.percentile(nz, 99)) if len(nz) else 1.0
    return np.clip(np.rint(128.0 + 127.0 * S / max(scale, 1.0)), 0, 255).astype(np.uint8)


def _active_box(image: np.ndarray, pad: int = 6, level: int = 32,
                min_count: int = 3) -> tuple[slice, slice] | None:
    """Rows and columns holding the blink: pixels further than ``level`` from mid-grey,
    rows / columns with at least ``min_count`` of them, widened by ``pad``; None if empty."""
    m = np.abs(image.astype(np.int16) - 128) > level
    r = np.flatnonzero(m.sum(1) >= min_count)
    c = np.flatnonzero(m.sum(0) >= min_count)
    if not len(r) or not len(c):
        return None
    h, w = image.shape
    return (slice(max(int(r[0]) - pad, 0), min(int(r[-1]) + pad + 1, h)),
            slice(max(int(c[0]) - pad, 0), min(int(c[-1]) + pad + 1, w)))


def detect_corners(image: np.ndarray, board: tuple[int, int], crop: bool = True,
                   refine: bool = True) -> np.ndarray | None:
    """(cols*rows, 2) float32 inner corners (px) by ``cv2.findChessboardCornersSB``, or None,
    then (``refine``) :func:`refine_corners`.

    Images under 800 px are upsampled 2x (bicubic; SB wants squares of 10+ px) and
    histogram-equalized; with ``crop`` (for :func:`reconstruct_image` output, mid-grey
    where nothing fired) SB runs on the blink's bounding box only, which is faster and,
    because the equalization is done on the whole image first, equally accurate.
    Coordinates are mapped back with the pixel-centre convention
    ``u = (u2 + 0.5) / 2 - 0.5``.
    """
    import cv2

    up = 2 if max(image.shape) < 800 else 1
    big = cv2.resize(image, None, fx=up, fy=up, interpolation=cv2.INTER_CUBIC) if up > 1 \
        else image
    big = cv2.equalizeHist(big)
    box = _active_box(image) if crop else None
    tries = []
    if box is not None:
        rs = slice(box[0].start * up, box[0].stop * up)
        cs = slice(box[1].start * up, box[1].stop * up)
        tries = [(big[rs, cs], (cs.start, rs.start), 0),
                 (big[rs, cs], (cs.start, rs.start), cv2.CALIB_CB_EXHAUSTIVE)]
    tries.append((big, (0, 0), cv2.CALIB_CB_EXHAUSTIVE))
    for img, (x0, y0), extra in tries:
        ok, corners = cv2.findChessboardCornersSB(img, tuple(board),
                                                  flags=cv2.CALIB_CB_ACCURACY | extra)
        if ok and corners is not None:
            c = corners.reshape(-1, 2).astype(np.float64) + (x0, y0)
            c = (c + 0.5) / up - 0.5
            return refine_corners(image, c, board) if refine else c.astype(np.float32)
    return None


def _neighbour_spacing(corners: np.ndarray, board: tuple[int, int]) -> np.ndarray:
    """(N,) distance from each corner to its nearest 4-neighbour in the grid, px."""
    cols, rows = board
    c = corners.reshape(rows, cols, 2)
    d = np.full((rows, cols), np.inf)
    for a, b in (((slice(None), slice(1, None)), (slice(None), slice(None, -1))),
                 ((slice(1, None), slice(None)), (slice(None, -1), slice(None)))):
        dist = np.linalg.norm(c[a] - c[b], axis=-1)
        d[a] = np.minimum(d[a], dist)
        d[b] = np.minimum(d[b], dist)
    return d.ravel()


def refine_corners(image: np.ndarray, corners: np.ndarray, board: tuple[int, int],
                   blur_sigma: float = 0.7, iterations: int = 10) -> np.ndarray:
    """Point-symmetry refinement of checkerboard corners (N, 2) px -> (N, 2) px.

    An X-corner is the centre of a 180-degree point symmetry of the image around it, and
    that survives any point-symmetric blur and any monotone intensity response (the log
    response and count quantization of events included). Each corner moves to
    ``argmin_p sum_d w(d) (I(p + d) - I(p - d))^2`` (Gauss-Newton, bicubic sampling) over
    offsets ``|d| <= 0.4`` x its distance to the nearest grid neighbour (1.5-8 px).
    Corners the solver would move by more than 1 px keep their input position.

    Why: ``findChessboardCornersSB`` is biased on small squares (~10 px): on the simulated
    320x240 rigs its corners gave focal lengths +0.4-0.8 % too long even on noise-free
    renders; after this refinement the error is < 0.1 %.
    """
    import cv2

    img = image.astype(np.float32)
    if blur_sigma > 0:
        img = cv2.GaussianBlur(img, (0, 0), blur_sigma)
    gx = cv2.Sobel(img, cv2.CV_32F, 1, 0, ksize=1, scale=0.5)
    gy = cv2.Sobel(img, cv2.CV_32F, 0, 1, ksize=1, scale=0.5)
    p0 = corners.reshape(-1, 2).astype(np.float64)
    p = p0.copy()
    rad = np.clip(0.4 * _neighbour_spacing(p0, board), 1.5, 8.0)[:, None]
    g = np.linspace(-1.0, 1.0, 9)
    ox, oy = (a.ravel() for a in np.meshgrid(g, g))
    half = (oy > 0) | ((oy == 0) & (ox > 0))  # each +-d pair once
    ox, oy = ox[half], oy[half]
    w = np.exp(-(ox ** 2 + oy ** 2) / 0.5)

    def sample(im, x, y):
        return cv2.remap(im, x.astype(np.float32), y.astype(np.float32), cv2.INTER_CUBIC,
                         borderMode=cv2.BORDER_REPLICATE).astype(np.float64)

    for _ in range(iterations):
        dx, dy = rad * ox, rad * oy
        ax, ay, bx, by = p[:, :1] + dx, p[:, 1:] + dy, p[:, :1] - dx, p[:, 1:] - dy
        r = sample(img, ax, ay) - sample(img, bx, by)
        jx = sample(gx, ax, ay) - sample(gx, bx, by)
        jy = sample(gy, ax, ay) - sample(gy, bx, by)
        a11, a12, a22 = (w * jx * jx).sum(1), (w * jx * jy).sum(1), (w * jy * jy).sum(1)
        b1, b2 = (w * jx * r).sum(1), (w * jy * r).sum(1)
        det = a11 * a22 - a12 * a12
        det = np.where(det > 1e-9 * (a11 + a22) ** 2 + 1e-12, det, np.inf)
        step = np.clip(np.stack([(a22 * b1 - a12 * b2) / det, (a11 * b2 - a12 * b1) / det], 1),
                       -0.5, 0.5)
        p -= step
        if np.abs(step).max() < 1e-4:
            break
    moved = np.linalg.norm(p - p0, axis=1) > 1.0
    p[moved] = p0[moved]
    return p.astype(np.float32)


def _consistent(c0: np.ndarray, c1: np.ndarray) -> np.ndarray:
    """``c1`` reordered (reversed = the board turned 180 degrees) when its corner order
    runs against ``c0``'s (compares the first-to-last-corner directions)."""
    d0, d1 = c0[-1] - c0[0], c1[-1] - c1[0]
    return c1[::-1].copy() if float(d0 @ d1) < 0 else c1


# --------------------------------------------------------------------------- calibration

def _object_points(board, square_mm: float) -> np.ndarray:
    cols, rows = board
    j, i = np.mgrid[0:rows, 0:cols]
    return np.stack([i.ravel() * square_mm, j.ravel() * square_mm, np.zeros(cols * rows)],
                    -1).astype(np.float32)


def _calibrate_mono(obj, img, size, model: str, fix_k3: bool, init: Camera | None):
    """(rms, K, dist, per-view rms) of one camera."""
    import cv2

    if model == "radtan":
        flags = cv2.CALIB_FIX_K3 if fix_k3 else 0
        K0 = D0 = None
        if init is not None:
            flags |= cv2.CALIB_USE_INTRINSIC_GUESS
            K0, D0 = np.array(init.K), init.cv_dist.reshape(1, -1)
        crit = (cv2.TERM_CRITERIA_COUNT + cv2.TERM_CRITERIA_EPS, 100, 1e-12)
        rms, K, D, _, _, _, _, per_view = cv2.calibrateCameraExtended(
            obj, img, size, K0, D0, flags=flags, criteria=crit)
        return float(rms), K, D.ravel()[:5], per_view.ravel()
    flags = cv2.fisheye.CALIB_RECOMPUTE_EXTRINSIC | cv2.fisheye.CALIB_FIX_SKEW
    K0, D0 = np.eye(3), np.zeros((4, 1))
    if init is not None:
        flags |= cv2.fisheye.CALIB_USE_INTRINSIC_GUESS
        K0, D0 = np.array(init.K), init.cv_dist.reshape(4, 1)
    crit = (cv2.TERM_CRITERIA_COUNT + cv2.TERM_CRITERIA_EPS, 100, 1e-12)
    o = [p.reshape(-1, 1, 3).astype(np.float64) for p in obj]
    im = [p.reshape(-1, 1, 2).astype(np.float64) for p in img]
    rms, K, D, rvecs, tvecs = cv2.fisheye.calibrate(o, im, size, K0, D0, flags=flags,
                                                    criteria=crit)
    cam = Camera(K, D.ravel(), "equidistant", size)
    per_view = [_view_rms(cam, p, r, t, q) for p, r, t, q in zip(obj, rvecs, tvecs, img)]
    return float(rms), K, D.ravel(), np.asarray(per_view)


def _view_rms(cam: Camera, obj, rvec, tvec, img) -> float:
    import cv2

    R = cv2.Rodrigues(np.asarray(rvec, dtype=np.float64))[0]
    uv = cam.project(obj.astype(np.float64) @ R.T + np.asarray(tvec, dtype=np.float64).ravel())
    return float(np.sqrt(np.mean(np.sum((uv - img) ** 2, -1))))


def _calibrate_stereo(obj, img0, img1, cam0: Camera, cam1: Camera, fix_k3: bool):
    """(rms, cam0, cam1, R, T mm, per-view stereo rms) refining everything jointly."""
    import cv2

    crit = (cv2.TERM_CRITERIA_COUNT + cv2.TERM_CRITERIA_EPS, 200, 1e-12)
    size0 = cam0.resolution
    if cam0.model == "radtan":
        flags = cv2.CALIB_USE_INTRINSIC_GUESS | (cv2.CALIB_FIX_K3 if fix_k3 else 0)
        out = cv2.stereoCalibrateExtended(
            obj, img0, img1, np.array(cam0.K), cam0.cv_dist.reshape(1, -1), np.array(cam1.K),
            cam1.cv_dist.reshape(1, -1), size0, np.eye(3), np.zeros((3, 1)), flags=flags,
            criteria=crit)
        rms, K0, D0, K1, D1, R, T = out[:7]
        rvecs, tvecs = out[9], out[10]
    else:
        flags = cv2.fisheye.CALIB_USE_INTRINSIC_GUESS | cv2.fisheye.CALIB_FIX_SKEW
        o = [p.reshape(-1, 1, 3).astype(np.float64) for p in obj]
        a = [p.reshape(-1, 1, 2).astype(np.float64) for p in img0]
        b = [p.reshape(-1, 1, 2).astype(np.float64) for p in img1]
        rms, K0, D0, K1, D1, R, T, rvecs, tvecs = cv2.fisheye.stereoCalibrate(
            o, a, b, np.array(cam0.K), cam0.cv_dist.reshape(4, 1), np.array(cam1.K),
            cam1.cv_dist.reshape(4, 1), size0, flags=flags, criteria=crit)
    c0 = Camera(K0, np.ravel(D0)[:5] if cam0.model == "radtan" else np.ravel(D0), cam0.model,
                cam0.resolution)
    c1 = Camera(K1, np.ravel(D1)[:5] if cam1.model == "radtan" else np.ravel(D1), cam1.model,
                cam1.resolution)
    R, T = np.asarray(R, dtype=np.float64), np.asarray(T, dtype=np.float64).ravel()
    per_view = []
    for p, rv, tv, q0, q1 in zip(obj, rvecs, tvecs, img0, img1):
        Rb = cv2.Rodrigues(np.asarray(rv, dtype=np.float64))[0]
        X0 = p.astype(np.float64) @ Rb.T + np.asarray(tv, dtype=np.float64).ravel()
        e0 = np.sum((c0.project(X0) - q0) ** 2, -1)
        e1 = np.sum((c1.project(X0 @ R.T + T) - q1) ** 2, -1)
        per_view.append(float(np.sqrt(np.mean(np.concatenate([e0, e1])))))
    return float(rms), c0, c1, R, T, per_view


def calibrate_from_events(left, right, board=(9, 6), square_mm: float = 25.0, *,
                          model: str = "radtan", fix_k3: bool = True,
                          time_offset_us: float | None = None, initial: StereoRig | None = None,
                          bin_us: int = 1000, progress: bool = False
                          ) -> tuple[StereoRig, CalibrationReport]:
    """Calibrate both cameras and their pose from blinking-checkerboard recordings.

    left, right: EventArray of camera 0 and camera 1; board: inner corners (cols, rows);
    square_mm: square side (sets T's unit: mm); model: ``"radtan"`` (k3 fixed to 0 unless
    ``fix_k3=False``, which Kalibr files cannot hold) or ``"equidistant"``;
    time_offset_us: known clock offset (``t_left = t_right + offset``), estimated when
    None; initial: a rig whose intrinsics seed the solver (its resolutions must match the
    events); progress: show a tqdm bar over the views.
    Returns ``(rig, report)``; raises CalibrationError when too few views are usable.
    """
    if model not in ("radtan", "equidistant"):
        raise CalibrationError(f"unsupported distortion model {model!r} (radtan or "
                               "equidistant)", field="model")
    board = tuple(int(b) for b in board)
    if initial is not None:
        # The solver starts from the initial cameras' coefficients: they must be the model's.
        if any(c.model != model for c in initial.cameras):
            raise CalibrationError(f"an initial rig of {initial.cam0.model} / "
                                   f"{initial.cam1.model} cameras cannot seed a {model} "
                                   "calibration", field="initial")
        initial.check_events(left, right)
    bl = find_bursts(left, bin_us)
    br = find_bursts(right, bin_us)
    for side, b in (("left", bl), ("right", br)):
        if len(b) < MIN_VIEWS:
            raise CalibrationError(f"{len(b)} blinks found in the {side} events, need "
                                   f"{MIN_VIEWS} (is the board blinking?)", field=f"{side}.views")
    pairs, offset = match_bursts(bl, br, time_offset_us)
    views: list[ViewResult] = []
    corners: list[tuple[np.ndarray | None, np.ndarray | None]] = []
    it = pairs
    if progress:
        from tqdm import tqdm

        it = tqdm(pairs, desc="blinks", unit="view")
    for k, (i, j) in enumerate(it):
        v = ViewResult(k, bl[i] if i is not None else None, br[j] if j is not None else None)
        c0 = detect_corners(reconstruct_image(left, v.left), board) if v.left else None
        c1 = detect_corners(reconstruct_image(right, v.right), board) if v.right else None
        v.found_left, v.found_right = c0 is not None, c1 is not None
        if c0 is not None and c1 is not None:
            c1 = _consistent(c0, c1)
        reasons = []
        for side, burst, c in (("left", v.left, c0), ("right", v.right, c1)):
            if burst is None:
                reasons.append(f"{side}: no blink at this time")
            elif c is None:
                reasons.append(f"{side}: board not found")
        v.reason = "; ".join(reasons) or None
        views.append(v)
        corners.append((c0, c1))

    objp = _object_points(board, square_mm)
    mono = []
    for side, events, idx, init in (("left", left, 0, initial.cam0 if initial else None),
                                    ("right", right, 1, initial.cam1 if initial else None)):
        sel = [k for k, c in enumerate(corners) if c[idx] is not None]
        if len(sel) < MIN_VIEWS:
            raise CalibrationError(f"the board was found in {len(sel)} {side} views, need "
                                   f"{MIN_VIEWS} ({len(views)} blinks detected)",
                                   field=f"{side}.views")
        size = (events.width, events.height)
        rms, K, D, per_view = _calibrate_mono([objp] * len(sel), [corners[k][idx] for k in sel],
                                              size, model, fix_k3, init)
        for k, e in zip(sel, per_view):
            setattr(views[k], f"rms_{side}_px", float(e))
        mono.append((rms, Camera(K, D, model, size), len(sel)))
    both = [k for k, c in enumerate(corners) if c[0] is not None and c[1] is not None]
    if len(both) < MIN_VIEWS:
        raise CalibrationError(f"the board was found in both cameras in {len(both)} views, "
                               f"need {MIN_VIEWS}", field="views")
    rms, c0, c1, R, T, per_view = _calibrate_stereo(
        [objp] * len(both), [corners[k][0] for k in both], [corners[k][1] for k in both],
        mono[0][1], mono[1][1], fix_k3)
    for k, e in zip(both, per_view):
        views[k].rms_stereo_px = e
    rig = StereoRig(c0, c1, R, T, offset)
    report = CalibrationReport(board, float(square_mm), model, views, mono[0][0], mono[1][0],
                               rms, offset, mono[0][2], mono[1][2], len(both))
    return rig, report
