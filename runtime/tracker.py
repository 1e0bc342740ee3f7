"""The TRACK tier: the hands moved between model frames without the network.

`ConstantVelocity` (`tracker.method: extrapolate`) carries each hand on at the smoothed
velocity of its centroid over the last model frames. `KeypointTracker` (`lk`) runs
pyramidal Lucas-Kanade of every keypoint between successive LNES images:

Each view's LNES (2, H, W) becomes one uint8 image (both polarity channels summed, scaled
to 0-255, lightly blurred so LK sees gradients rather than isolated dots). A point moves
when LK converges there, passes a forward-backward check and events lie near it; where no event lies near a point nothing
moved under it, so it stays put. The per-point quality starts at 1 on a keyframe and is
multiplied every tracked frame by ``decay``, and by half again where events are present
but LK failed or its error is large (the point is probably lost).
"""
from __future__ import annotations

import cv2
import numpy as np

from hands import JOINTS_PER_HAND


def hand_centroids(points: np.ndarray) -> np.ndarray:
    """(..., 42, D) -> (..., 2, D): each hand's mean over its finite joints (NaN if none)."""
    hands = np.asarray(points, np.float64).reshape(points.shape[:-2] + (2, JOINTS_PER_HAND, points.shape[-1]))
    ok = np.isfinite(hands).all(-1, keepdims=True)
    n = ok.sum(-2)
    total = np.where(ok, hands, 0.0).sum(-2)
    return np.where(n > 0, total / np.maximum(n, 1), np.nan)


class ConstantVelocity:
    """Each hand translated on from the last model frame at the velocity of its centroid.

    A hand's rigid translation is what moves between model frames that are at most a few
    tens of ms apart; per-joint velocities would extrapolate the model's frame-to-frame
    jitter too, which the centroid averages out over 21 joints. The velocity of each new
    model frame is blended in with a time constant (`smoothing_ms`), and a prediction goes
    at most `horizon_ms` past its model frame: beyond that the hand is held.
    Poses (42, 3) mm, camera 0; keypoints (2 views, 42, 2) px; velocities per second.
    """

    def __init__(self, smoothing_ms: float, horizon_ms: float):
        self.smoothing_ms, self.horizon_ms = float(smoothing_ms), float(horizon_ms)
        self._t = self._pose = self._uv = None
        self._v3 = np.zeros((2, 3))       # mm/s per hand
        self._v2 = np.zeros((2, 2, 2))    # px/s per view and hand

    def measure(self, t_us: int, pose: np.ndarray, uv: np.ndarray) -> None:
        """A model frame's pose and keypoints at t_us."""
        if self._t is not None and t_us > self._t:
            dt_s = (t_us - self._t) / 1e6
            a = 1.0 - np.exp(-dt_s * 1e3 / self.smoothing_ms)
            for v, now, before in ((self._v3, pose, self._pose), (self._v2, uv, self._uv)):
                step = (hand_centroids(now) - hand_centroids(before)) / dt_s
                v *= 1.0 - a
                v += a * np.where(np.isfinite(step), step, 0.0)
        self._t, self._pose, self._uv = int(t_us), np.array(pose, np.float64), np.array(uv, np.float64)

    def predict(self, t_us: int) -> tuple[np.ndarray, np.ndarray]:
        """(pose (42, 3) mm, keypoints (2, 42, 2) px) extrapolated to t_us."""
        el = min(max((t_us - self._t) / 1e6, 0.0), self.horizon_ms / 1e3)
        pose = self._pose + np.repeat(self._v3 * el, JOINTS_PER_HAND, axis=0)
        uv = self._uv + np.repeat(self._v2 * el, JOINTS_PER_HAND, axis=1)
        return pose, uv


def tracking_image(lnes_view: np.ndarray) -> np.ndarray:
    """(2, H, W) float32 LNES in [0, 1] -> (H, W) uint8, blurred."""
    img = np.clip((lnes_view[0] + lnes_view[1]) * 127.5, 0, 255).astype(np.uint8)
    return cv2.GaussianBlur(img, (3, 3), 0)


def event_density(counts_integral: np.ndarray, uv: np.ndarray, radius: int) -> np.ndarray:
    """Events in the (2r+1)^2 box around each point. counts_integral: (H+1, W+1) from
    cv2.integral of a per-pixel event-presence image; uv (N, 2) px -> (N,) counts."""
    h, w = counts_integral.shape[0] - 1, counts_integral.shape[1] - 1
    uv = np.nan_to_num(uv, nan=-1.0)
    x = np.clip(np.round(uv[:, 0]).astype(np.int64), 0, w - 1)
    y = np.clip(np.round(uv[:, 1]).astype(np.int64), 0, h - 1)
    x0, x1 = np.clip(x - radius, 0, w), np.clip(x + radius + 1, 0, w)
    y0, y1 = np.clip(y - radius, 0, h), np.clip(y + radius + 1, 0, h)
    ii = counts_integral
    return ii[y1, x1] - ii[y0, x1] - ii[y1, x0] + ii[y0, x0]


class KeypointTracker:
    """Keypoints of both views carried from frame to frame by LK.

    cfg: the `tracker` section (window_px, levels, max_error (forward-backward px), max_step_px, density_radius_px,
    density_events, decay). State: the previous images (2, H, W) uint8, points (2, J, 2)
    px and quality (2, J) in [0, 1].
    """

    def __init__(self, cfg: dict):
        self.cfg = cfg
        self.images = self.points = self.quality = None
        w = int(cfg["window_px"])
        self._lk = dict(winSize=(w, w), maxLevel=int(cfg["levels"]),
                        criteria=(cv2.TERM_CRITERIA_EPS | cv2.TERM_CRITERIA_COUNT, 10, 0.03))

    @property
    def ready(self) -> bool:
        return self.points is not None

    def reset(self, images: np.ndarray, points: np.ndarray) -> None:
        """Start again from `points` (2, J, 2) px on `images` (2, H, W) uint8."""
        self.images = images
        self.points = np.asarray(points, np.float32).copy()
        self.quality = np.ones(self.points.shape[:2], np.float32)

    def step_image(self, images: np.ndarray) -> None:
        """A frame on which the points were not tracked (a keyframe will reset them)."""
        self.images = images

    def track(self, images: np.ndarray, lnes: np.ndarray, live=(True, True)) -> tuple[np.ndarray, np.ndarray]:
        """Track into `images` (2, H, W) uint8 (their LNES (2, 2, H, W) gives the event
        density). Views not `live` keep their points and lose quality by `decay` only.
        Returns points (2, J, 2) px and quality (2, J)."""
        cfg = self.cfg
        h, w = images.shape[1:]
        new_pts, new_q = self.points.copy(), self.quality * np.float32(cfg["decay"])
        for v in range(2):
            if not live[v]:
                continue
            p0 = self.points[v].reshape(-1, 1, 2)
            p1, status, _ = cv2.calcOpticalFlowPyrLK(self.images[v], images[v], p0, None, **self._lk)
            back, status_b, _ = cv2.calcOpticalFlowPyrLK(images[v], self.images[v], p1, None, **self._lk)
            # Forward-backward check: on sparse event images LK often converges on the
            # wrong edge; a point that does not come back to where it started is not moved.
            err = np.linalg.norm((back - p0).reshape(-1, 2), axis=1)
            step = np.linalg.norm((p1 - p0).reshape(-1, 2), axis=1)
            p1 = p1.reshape(-1, 2)
            status = (status.reshape(-1) == 1) & (status_b.reshape(-1) == 1) & (step <= float(cfg["max_step_px"]))
            present = (lnes[v].max(0) > 0).astype(np.uint8)
            density = event_density(cv2.integral(present), self.points[v], int(cfg["density_radius_px"]))
            d = np.minimum(1.0, density / float(cfg["density_events"]))
            inside = (p1[:, 0] >= 0) & (p1[:, 0] <= w - 1) & (p1[:, 1] >= 0) & (p1[:, 1] <= h - 1)
            good = status & inside & np.isfinite(p1).all(1)
            fit = np.where(good, np.clip(1.0 - err / float(cfg["max_error"]), 0.0, 1.0), 0.0)
            move = good & (density > 0)
            new_pts[v] = np.where(move[:, None], p1, self.points[v])
            new_q[v] *= (1.0 - 0.5 * (1.0 - fit) * d).astype(np.float32)
        self.images, self.points, self.quality = images, new_pts, new_q
        return new_pts, new_q
