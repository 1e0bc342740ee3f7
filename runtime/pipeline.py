"""The per-frame pipeline: LNES, the three tiers, the scheduler, gestures.

Tiers, cheapest first (each frame reports the highest that ran):
    TRACK     no model. `tracker.method: extrapolate` moves each hand on from the last
              model frame at its smoothed velocity; `hold` keeps the last model pose and
              2D points; `lk` moves every keypoint by LK in both views and the pose by the
              change of the triangulated tracked points. Confidence decays per frame.
    KEYFRAME  the backbone on both views: 2D keypoints, confidences, features, gate state;
              3D = DLT triangulation plus the per-joint correction of the last REFINE.
    REFINE    the backbone and the refiner graph (KeypointBEV): 3D from the model.
The ALWAYS-FULL mode runs backbone + refiner every frame (the reference behaviour).

Scheduler (keyframe mode). Every frame the events near each hand since the last frame
are counted (:func:`hand_activity`) and their activity added up since the last REFINE
(`_add_activity`); the hand speed may also be estimated from the events
(:func:`swept_speed`, smoothed over frames) and integrated into the travel since the last
REFINE. Either is computed only when a threshold uses it (the speed is NaN otherwise).
No model tier runs before `min_history_ms` of events (a half-filled LNES window gives a
poor first pose, and a held pose lives on). Once `model_interval_ms` has passed since the
last model tier (the backbone's trained cadence), REFINE runs when the activity exceeds
`refine_activity`, the smoothed speed `refine_speed_mm_s`, the travel
`refine_displacement_mm`, or `max_refine_interval_ms` passed, or the classifier's last
top-2 margin is under `refine_gesture_margin`; KEYFRAME runs when tracking confidence is low (LK) or
`max_keyframe_interval_ms` passed, and is promoted to REFINE when its 2D confidence is
below `refine_confidence_min`.

A view that has been silent for `load.silent_us` is degraded: the tracker and the 3D
update use the live view only (monocular: each joint keeps its previous depth along the
live camera's new ray), and no model tier runs until both views speak again.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import cv2
import numpy as np

from bundle import Bundle, Engine

from .config import RuntimeConfig
from .gestures import GestureRunner
from .tracker import ConstantVelocity, KeypointTracker, tracking_image

TRACK, KEYFRAME, REFINE = "TRACK", "KEYFRAME", "REFINE"
TIERS = (TRACK, KEYFRAME, REFINE)


# The model places the joints of a hand partly out of view up to a few image heights outside
# it; a joint triangulated or refined close to a camera's plane projects through the lens
# model far past its field of view, where the distortion polynomial gives pixels of 1e20
# and more (their squares overflow float32 in the classifier's features). Between the two:
VIEW_MARGIN_IMAGES = 10


def beyond_view(uv: np.ndarray, width: int, height: int, margin: float = VIEW_MARGIN_IMAGES) -> np.ndarray:
    """(2, J, 2) px in a width x height image -> (J,) bool: the joints that are not finite in
    a view or lie more than `margin` image widths or heights outside it."""
    u, v = np.asarray(uv, np.float64)[..., 0], np.asarray(uv, np.float64)[..., 1]
    with np.errstate(invalid="ignore"):
        inside = (u > -margin * width) & (u < (1 + margin) * width) & (v > -margin * height) & (v < (1 + margin) * height)
    return ~inside.all(0)


@dataclass
class FrameResult:
    """One output frame. Pixel arrays are at model resolution (see `to_sensor_px`)."""

    t_us: int
    joints_3d: np.ndarray            # (42, 3) mm, camera-0 frame
    keypoints_2d: np.ndarray         # (2, 42, 2) px, model resolution, both views
    confidence: np.ndarray           # (2, 42) in [0, 1]
    tier: str
    latency_ms: float
    degraded: bool = False
    live: tuple = (True, True)
    dropped: tuple = (0, 0)
    speed_mm_s: float = 0.0
    gestures: list = field(default_factory=list)   # GestureEvent
    probs: np.ndarray | None = None
    model: dict = field(default_factory=dict)      # raw graph outputs of this frame (model tiers)
    reason: str = ""                               # why the scheduler chose `tier`, with the figures it compared
    late: bool = False                             # a model tier skipped: the frame was behind the stream
    arrival_latency_ms: float | None = None        # live sources: from its data's arrival to publication


def to_sensor_px(uv: np.ndarray, model_wh: tuple[int, int], sensor_wh: tuple[int, int]) -> np.ndarray:
    """Model px -> sensor px with pixel centres at integers: u = (u' + 0.5) sx - 0.5."""
    sx, sy = sensor_wh[0] / model_wh[0], sensor_wh[1] / model_wh[1]
    out = np.array(uv, dtype=np.float64)
    out[..., 0] = (out[..., 0] + 0.5) * sx - 0.5
    out[..., 1] = (out[..., 1] + 0.5) * sy - 0.5
    return out


def presence_integrals(views, t_end_us: int, dt_us: int, image: np.ndarray, integral: np.ndarray) -> np.ndarray:
    """cv2.integral of each view's event-presence image (1 where an event of
    [t_end - dt, t_end) lies): what the LNES would mark, without building it.

    image (2, H, W) uint8 and integral (2, H+1, W+1) int32 are filled in place and the
    integral returned: they are reused frame after frame, as allocating them anew costs
    more than filling them."""
    height, width = image.shape[1:]
    for v, ev in enumerate(views):
        win = ev.window(t_end_us - dt_us, t_end_us)
        image[v].fill(0)
        image[v].reshape(-1)[win.y.astype(np.intp) * width + win.x] = 1  # flat: ~4x faster than [y, x]
        cv2.integral(image[v], integral[v], cv2.CV_32S)
    return integral


def swept_speed(present_integral: np.ndarray, uv: np.ndarray, pose: np.ndarray, rig, window_s: float,
                margin_px: int, gain: float) -> np.ndarray:
    """Per hand, mm/s, from where the events of the window lie (no model, no LK).

    present_integral: (2, H+1, W+1) cv2.integral of each view's event-presence image
    (1 where the LNES has an event); uv (2, 42, 2) px the current keypoints; pose (42, 3)
    mm camera 0. Per view and hand: event pixels in the keypoint box (+ margin) less the
    background density times the box area, over the keypoint box perimeter = px swept by
    the hand's outline during the window; x gain x depth / focal length / window = mm/s.
    The two views are averaged; (2,) with NaN for a hand not in view."""
    h, w = present_integral.shape[1] - 1, present_integral.shape[2] - 1
    # Python scalars and few numpy calls: this runs every frame, and numpy's per-call
    # overhead, not arithmetic, is what it costs.
    pose = np.asarray(pose, np.float64)
    depth = np.stack([pose[:, 2], rig.to_cam1(pose)[:, 2]]).tolist()   # (view, 42) mm
    pts = np.asarray(uv, np.float64).reshape(2, 2, 21, 2)
    ok = np.isfinite(pts).all(-1, keepdims=True)
    lo, hi = np.where(ok, pts, np.inf).min(2).tolist(), np.where(ok, pts, -np.inf).max(2).tolist()
    focal = (float(rig.cam0.K[0, 0]), float(rig.cam1.K[0, 0]))
    total = [float(present_integral[v, h, w]) for v in range(2)]
    out = np.full(2, np.nan)
    for hand in range(2):
        vals = []
        for v in range(2):
            (ux0, uy0), (ux1, uy1) = lo[v][hand], hi[v][hand]
            z = sorted(d for d in depth[v][21 * hand:21 * hand + 21] if math.isfinite(d) and d > 0)
            if not z or not math.isfinite(ux0):
                continue
            zv = 0.5 * (z[(len(z) - 1) // 2] + z[len(z) // 2])
            x0, y0 = min(max(math.floor(ux0 - margin_px), 0), w), min(max(math.floor(uy0 - margin_px), 0), h)
            x1, y1 = min(max(math.ceil(ux1 + margin_px) + 1, 0), w), min(max(math.ceil(uy1 + margin_px) + 1, 0), h)
            if x1 <= x0 or y1 <= y0:
                continue
            ii = present_integral[v]
            inside = float(ii[y1, x1] - ii[y0, x1] - ii[y1, x0] + ii[y0, x0])
            area = (x1 - x0) * (y1 - y0)
            noise = (total[v] - inside) / max(h * w - area, 1) * area
            perimeter = max(2.0 * ((ux1 - ux0) + (uy1 - uy0)), 1.0)
            swept_px = max(inside - noise, 0.0) / perimeter * gain
            vals.append(swept_px * zv / focal[v] / window_s)
        if vals:
            out[hand] = sum(vals) / len(vals)
    return out


# Keypoints of each finger, thumb to little finger (0 is the wrist), within a hand's 21.
FINGERS = tuple(tuple(range(1 + 4 * f, 5 + 4 * f)) for f in range(5))


def _boxes(pts: np.ndarray, margin_px: float, image_wh: tuple[int, int]) -> tuple:
    """The box of pts (..., K, 2) px over K, widened by margin_px, as `hand_activity` counts
    it: (first, last, area, present). first / last (..., 2): inclusive integer pixel bounds
    clipped to the image; area (...): the box's area inside the image, px^2; present (...):
    whether any point is finite (a box of no point has area 0 and matches no pixel)."""
    ok = np.isfinite(pts).all(-1, keepdims=True)
    lo = np.where(ok, pts, np.inf).min(-2) - margin_px
    hi = np.where(ok, pts, -np.inf).max(-2) + margin_px
    size = np.array(image_wh, np.float64)
    with np.errstate(invalid="ignore"):   # inf - inf where no point is finite
        area = np.nan_to_num(np.prod(np.clip(np.minimum(hi, size) - np.maximum(lo, 0), 0, None), axis=-1))
    present = ok.any(-2)[..., 0]
    # Integers, so that the uint16 coordinates are compared as they are (a float bound would
    # cast every event); a box of no point, or one wholly off the image (keypoints far out,
    # however large), gets bounds that match nothing.
    first = np.where(present[..., None], np.clip(np.ceil(lo), 0, size), 0).astype(np.int64)
    last = np.where(present[..., None], np.clip(np.floor(hi), -1, size - 1), -1).astype(np.int64)
    return first, last, area, present


def hand_boxes(uv: np.ndarray, margin_px: float, image_wh: tuple[int, int],
               finger_margin_px: float | None = None) -> tuple:
    """(hands, fingers): each hand's keypoint box in each view, widened by margin_px, and
    with finger_margin_px each finger's box (None without), as :func:`_boxes` gives them:
    hands' as nested lists [view][hand]..., fingers' as arrays (view, hand, finger, ...).
    uv (2 views, 42, 2) px; image_wh (width, height) px."""
    pts = np.asarray(uv, np.float64).reshape(2, 2, 21, 2)   # (view, hand, joint, xy)
    hands = tuple(a.tolist() for a in _boxes(pts, margin_px, image_wh))   # lists: read per frame as Python scalars
    fingers = None if finger_margin_px is None else _boxes(pts[:, :, np.array(FINGERS)], finger_margin_px, image_wh)
    return hands, fingers


def hand_activity(views, t0_us: int, t1_us: int, boxes: tuple, finger_gain: float | None = None) -> np.ndarray:
    """(2,) per hand: the events of [t0, t1) in its box (:func:`hand_boxes`), less the
    background (the view's events in [t0, t1) in proportion to the box's share of the
    image), averaged over the views; NaN for a hand with no finite keypoint in either view.

    With finger_gain (and finger boxes in `boxes`), a hand's value in a view is at least
    finger_gain x its busiest finger's events per px (less the background) x its box's area:
    a finger that moves while the hand is still counts as if the hand had moved.
    views: the two views' EventArrays at model resolution, each with `width` and `height`."""
    # Few numpy calls on the events, as in `swept_speed`: this runs every frame.
    (first, last, area, present), fingers = boxes
    out = np.full((2, 2), np.nan)   # (hand, view)
    for v, ev in enumerate(views):
        win = ev.window(t0_us, t1_us)
        density = len(win) / (ev.width * ev.height)   # the background, events per px
        for hand in range(2):
            if not present[v][hand]:
                continue
            (xa, ya), (xb, yb) = first[v][hand], last[v][hand]
            mask = (win.x >= xa) & (win.x <= xb) & (win.y >= ya) & (win.y <= yb)   # empty if xa > xb
            inside = int(np.count_nonzero(mask))
            out[hand, v] = max(inside - density * area[v][hand], 0.0)
            if finger_gain is None or not inside:
                continue
            # All five fingers at once, over the hand's events: a finger's box lies within its
            # hand's, as the config holds the finger margin to at most the hand's.
            ffirst, flast, farea = fingers[0][v, hand], fingers[1][v, hand], fingers[2][v, hand]   # (finger, xy), (finger,)
            x, y = win.x[mask][None].astype(np.int64), win.y[mask][None].astype(np.int64)   # one cast, not five
            counts = ((x >= ffirst[:, :1]) & (x <= flast[:, :1]) & (y >= ffirst[:, 1:]) & (y <= flast[:, 1:])).sum(1)
            per_px = (counts - density * farea) / np.maximum(farea, 1e-9) * (farea > 0)
            out[hand, v] = max(out[hand, v], finger_gain * max(float(per_px.max()), 0.0) * area[v][hand])
    seen = np.isfinite(out).sum(1)
    return np.where(seen > 0, np.nansum(out, axis=1) / np.maximum(seen, 1), np.nan)


def hand_confidences(conf: np.ndarray) -> np.ndarray:
    """(2,) each hand's mean 2D confidence over both views, from conf (2 views, 42)."""
    return conf.mean(0).reshape(2, 21).mean(1)


def hand_confidence(conf: np.ndarray) -> float:
    """The better hand's mean 2D confidence (both views): low when neither hand is seen well."""
    return float(hand_confidences(conf).max())


class Pipeline:
    """Runs frames of a :class:`sources.StereoWindow` through the bundle's graphs.

    mode: "keyframe" (scheduled tiers) or "full" (backbone + refiner every frame).
    """

    def __init__(self, bundle: Bundle, cfg: RuntimeConfig, mode: str | None = None):
        self.bundle, self.cfg = bundle, cfg
        self.mode = mode or cfg.mode
        if self.mode not in ("keyframe", "full"):
            raise ValueError(f"mode: expected 'keyframe' or 'full', got {self.mode!r}")
        self.dt_us = int(cfg.dt_us or bundle.lnes_dt_us)
        self.w, self.h = bundle.width, bundle.height
        self.rig = bundle.model_rig
        self.engine = Engine(bundle)
        self.tracker = KeypointTracker(cfg.tracker)
        self.gestures = GestureRunner(bundle.sessions["classifier"], cfg.classifier, bundle.classifier_window,
                                      (self.w, self.h),
                                      None if bundle.classifier_window_fixed else bundle.classifier_max_frames)
        self.sched = cfg.scheduler
        self.counts = dict.fromkeys(TIERS, 0)
        self.degraded_frames = 0
        self.late_frames = 0       # frames a live source marked late whose model tier was skipped
        self.eased_frames = 0      # REFINE frames run as KEYFRAME while a live source was behind
        self.implausible_joints = 0  # model-tier joints beyond the views (beyond_view), kept from the frame before
        self._pose = self._tri_prev = self._conf2d = self._uv = None
        self._quality = None
        self._bias = np.zeros((42, 3))
        self._bias_from = None
        self._model_t = self._key_t = self._refine_t = None
        self._prev_t = self._t_first = None
        self._speed = 0.0          # smoothed speed estimate, mm/s
        self._travel = 0.0         # estimated hand travel since the last REFINE, mm
        self._activity = 0.0       # event activity near the hands since the last REFINE (see `_add_activity`)
        self._boxes = None         # (keypoints, hand_boxes of them) for `_add_activity`
        self._was_degraded = False
        self._presence = (np.zeros((2, self.h, self.w), np.uint8), np.zeros((2, self.h + 1, self.w + 1), np.int32))
        self._estimate_speed = self.sched["refine_speed_mm_s"] is not None or self.sched["refine_displacement_mm"] is not None
        self._estimate_activity = self.sched["refine_activity"] is not None
        self._lk = cfg.tracker["method"] == "lk"
        self._velocity = (ConstantVelocity(cfg.tracker["velocity_smoothing_ms"], cfg.tracker["max_extrapolate_ms"])
                          if cfg.tracker["method"] == "extrapolate" else None)

    def _triangulate(self, uv: np.ndarray, conf: np.ndarray) -> np.ndarray:
        return self.rig.triangulate(uv, np.maximum(conf, 1e-3))

    def _monocular(self, uv: np.ndarray, view: int) -> np.ndarray:
        """Each joint at its previous depth in camera `view`, along the new ray of uv (42, 2)."""
        cam = self.rig.cam0 if view == 0 else self.rig.cam1
        prev = self._pose if view == 0 else self.rig.to_cam1(self._pose)
        xy = cam.undistort_points(uv)
        pts = np.concatenate([xy, np.ones((len(xy), 1))], -1) * prev[:, 2:3]
        pts = np.where(np.isfinite(pts), pts, prev)
        return pts if view == 0 else (pts - self.rig.T) @ self.rig.R

    # -- one frame ---------------------------------------------------------------------------

    def _motion(self, window, dt_s: float) -> float:
        """Update the smoothed speed estimate and the travel since the last REFINE (mm/s)."""
        if self._pose is None or self._uv is None:
            return self._speed
        integral = presence_integrals(window.views, int(window.t_end_us), self.dt_us, *self._presence)
        m = self.cfg.motion
        per_hand = swept_speed(integral, self._uv, self._pose, self.rig, self.dt_us / 1e6, m["margin_px"], m["gain"])
        if self._conf2d is not None:  # a hand seen far less confidently than the other is not in view
            hc = hand_confidences(self._conf2d)
            per_hand = np.where(hc >= 0.5 * hc.max(), per_hand, np.nan)
        now = float(np.nanmax(per_hand)) if np.isfinite(per_hand).any() else 0.0
        # A time constant, not a per-frame weight, so 30 and 60 Hz smooth alike.
        a = 1.0 - np.exp(-dt_s * 1e3 / self.sched["speed_smoothing_ms"])
        self._speed = a * now + (1 - a) * self._speed
        self._travel += self._speed * dt_s
        return self._speed

    def _add_activity(self, window, t: int) -> None:
        """Add this frame's event activity near the hands to the sum since the last REFINE:
        sqrt(events per second) x seconds of the events since the last frame, the busier
        hand's (:func:`hand_activity` around the keypoints shown last).

        The square root, chosen on train sequences over the counts themselves, keeps a
        burst of events (a fast hand, a noisy sensor) from firing the trigger alone."""
        if self._uv is None:
            return
        t0 = t - self.dt_us if self._prev_t is None else max(self._prev_t, t - self.dt_us)
        if t <= t0:
            return
        m = self.cfg.motion
        if self._boxes is None or self._boxes[0] is not self._uv:  # the keypoints change on model frames only
            fingers = m["activity_finger_margin_px"] if m["activity_finger_gain"] is not None else None
            self._boxes = (self._uv, hand_boxes(self._uv, m["activity_margin_px"], (self.w, self.h), fingers))
        per_hand = hand_activity(window.views, t0, t, self._boxes[1], m["activity_finger_gain"])
        if np.isfinite(per_hand).any():
            span_s = (t - t0) / 1e6
            self._activity += math.sqrt(float(np.nanmax(per_hand)) / span_s) * span_s

    def _lnes(self, window) -> np.ndarray:
        """(2 views, 2, H, W) float32 LNES of the window."""
        return self.engine.lnes(window.views, int(window.t_end_us), self.dt_us)

    def _gate_buffer(self, window, t: int) -> np.ndarray | None:
        """(2 views, 2, H, W) LNES of the window one LNES length before t, unless the last
        backbone call was that window; None keeps the last call's LNES.

        The gate was trained with the previous frame's LNES, one LNES window (33 ms)
        before. After a run of TRACK frames the last call's LNES is older than anything it
        saw; with frames closer than a window (ALWAYS-FULL at 60 Hz) it is newer, and the
        gate sees half the motion it was trained on."""
        if not self.sched["refresh_gate"] or window.before is None or self._model_t is None:
            return None
        if abs(t - self._model_t - self.dt_us) <= 500:  # the last call was one window before
            return None
        return self.engine.lnes(window.before, t - self.dt_us, self.dt_us)

    def _keyframe_bias(self) -> np.ndarray:
        """(42, 3) mm: the last REFINE's pose minus the triangulation of its backbone 2D
        (zeros before any REFINE)."""
        if self._bias is None:
            kp, conf, pose = self._bias_from
            tri = self._triangulate(kp, conf)
            self._bias = np.where(np.isfinite(tri), pose - tri, 0.0)
        return self._bias

    def _schedule(self, t: int, track_confidence: float | None) -> tuple[bool, bool, str]:
        """(run the backbone, run the refiner, why) for a healthy frame with a pose;
        track_confidence: the tracker's mean confidence, None for a tracker without one."""
        s = self.sched
        ms = lambda t0: (t - t0) / 1e3 if t0 is not None else np.inf  # noqa: E731
        # Half a millisecond of slack: frame times are rounded to whole us at 60 Hz.
        since_model = ms(self._model_t)
        if since_model + 0.5 < s["model_interval_ms"]:
            return False, False, f"model tier {since_model:.1f} ms ago < {s['model_interval_ms']:g}"
        if s["refine_speed_mm_s"] is not None and self._speed > s["refine_speed_mm_s"]:
            return True, True, f"speed {self._speed:.0f} mm/s > {s['refine_speed_mm_s']:g}"
        if s["refine_displacement_mm"] is not None and self._travel > s["refine_displacement_mm"]:
            return True, True, f"travel {self._travel:.1f} mm > {s['refine_displacement_mm']:g}"
        if s["refine_activity"] is not None and self._activity > s["refine_activity"]:
            return True, True, f"activity {self._activity:.1f} > {s['refine_activity']:g}"
        if ms(self._refine_t) + 0.5 >= s["max_refine_interval_ms"]:
            return True, True, f"no REFINE for {s['max_refine_interval_ms']:g} ms"
        margin = self.gestures.margin
        if s["refine_gesture_margin"] is not None and margin is not None and margin < s["refine_gesture_margin"]:
            return True, True, f"gesture margin {margin:.2f} < {s['refine_gesture_margin']:g}"
        if track_confidence is not None and track_confidence < s["track_confidence_min"]:
            return True, False, f"track confidence {track_confidence:.2f} < {s['track_confidence_min']:g}"
        if ms(self._key_t) + 0.5 >= s["max_keyframe_interval_ms"]:
            return True, False, f"no KEYFRAME for {s['max_keyframe_interval_ms']:g} ms"
        if not self._estimate_speed:
            return False, False, "below thresholds (no speed estimate)"
        return False, False, f"below thresholds: speed {self._speed:.0f} mm/s, travel {self._travel:.1f} mm"

    def process(self, window) -> FrameResult:
        """One StereoWindow -> FrameResult (and the scheduler's state carried on)."""
        start = time.perf_counter()
        t = int(window.t_end_us)
        lnes = self._lnes(window) if self._lk else None  # TRACK by hold needs no LNES
        live = tuple(not s for s in window.silent)
        degraded = not all(live)
        dt_s = (t - self._prev_t) / 1e6 if self._prev_t is not None else 1.0 / self.cfg.rate_hz
        model_out: dict = {}
        run_backbone = run_refine = False
        full = self.mode == "full"
        if self._t_first is None:
            firsts = [int(v.t[0]) for v in window.views if len(v)]
            self._t_first = min(firsts) if firsts else None
        # A model pose from a window the stream has barely begun to fill is a poor one (and
        # a held pose lives on): no model tier before `min_history_ms` of events.
        warm = self._t_first is not None and (t - self._t_first) / 1e3 >= self.sched["min_history_ms"]
        reason = "full mode"
        if not warm:
            reason = "warm-up: events span less than " + f"{self.sched['min_history_ms']:g} ms"
        elif degraded:
            reason = "view " + " and ".join(str(v) for v in range(2) if not live[v]) + " silent"
        if full and not degraded and warm:
            run_backbone = run_refine = True
        elif self._pose is None or self._was_degraded:
            # First frame, or stereo back after a silent view: the tracked state is stale.
            run_backbone = run_refine = not degraded and warm
            if run_backbone:
                reason = "first pose" if self._pose is None else "stereo back"
        # ALWAYS-FULL pays for the estimate too: every tier, every frame
        speed = self._motion(window, dt_s) if self._estimate_speed else float("nan")
        if self._estimate_activity:
            self._add_activity(window, t)
        images = np.stack([tracking_image(lnes[v]) for v in range(2)]) if self._lk else None
        tracked = None
        # A frame that waited past its deadline (a live source behind the stream) takes the
        # cheapest tier there is: tracking, once there is a pose to track.
        late = bool(window.late) and self._pose is not None
        if (not run_backbone or late) and self._pose is not None and (self.tracker.ready or not self._lk):
            if self._lk:
                uv, quality = self.tracker.track(images, lnes, live)
            else:
                uv, quality = self._uv, self._quality * np.float32(self.cfg.tracker["decay"])
                pose = self._pose
                if self._velocity is not None and not degraded:
                    pose, uv = self._velocity.predict(t)
            conf = self._conf2d * quality
            if degraded:
                view = 0 if live[0] else 1
                pose = self._monocular(uv[view], view) if any(live) else self._pose.copy()
                tri = self._tri_prev
            elif self._lk:
                tri = self._triangulate(uv, conf)
                delta = tri - self._tri_prev
                pose = self._pose + np.where(np.isfinite(delta), delta, 0.0)
            else:
                tri = None
            tracked = (uv, conf, tri, pose, quality)
            if not degraded and not full:  # ALWAYS-FULL never asks the scheduler: a late frame was due a model tier
                # Hold has no measurement of its own: its staleness is bounded by the intervals.
                run_backbone, run_refine, reason = self._schedule(t, float(quality.mean()) if self._lk else None)
        late = late and tracked is not None and run_backbone
        if late:
            run_backbone = run_refine = False
            reason = f"late (behind the stream): tracked instead of {reason}"
            self.late_frames += 1
        elif window.pressure and run_refine and tracked is not None and self._bias_from is not None:
            # Frames were late or dropped a moment ago: the backbone alone, with the last
            # refinement's correction, costs a fraction of a REFINE.
            run_refine = False
            reason = f"behind the stream a moment ago: KEYFRAME instead of {reason}"
            self.eased_frames += 1
        if run_backbone:
            # The gate's mask is the last backbone run's, however old (resetting stale state
            # was measured worse on train sequences); its buffer see `_gate_buffer`.
            bb = self.engine.backbone(lnes if lnes is not None else self._lnes(window), self._gate_buffer(window, t))
            model_out.update(keypoints_2d=bb["keypoints_2d"], confidence=bb["confidence"])
            conf = bb["confidence"].astype(np.float64)
            if not run_refine and self._pose is not None and not window.pressure:
                mean_conf = hand_confidence(conf)
                run_refine = mean_conf < self.sched["refine_confidence_min"]
                if run_refine:
                    reason = f"2D confidence {mean_conf:.2f} < {self.sched['refine_confidence_min']:g}"
            if run_refine:
                ref = self.engine.refine(bb)
                model_out.update(ref)
                pose = ref["joints_3d"].astype(np.float64)
                uv = ref["keypoints_2d_refined"].astype(np.float64)
                # The KEYFRAME correction is triangulated only if a KEYFRAME needs it.
                self._bias, self._bias_from = None, (bb["keypoints_2d"], conf, pose)
                tier = REFINE
                self._refine_t, self._travel, self._activity = t, 0.0, 0.0
            else:
                tri_raw = self._triangulate(bb["keypoints_2d"], conf)
                pose = np.where(np.isfinite(tri_raw), tri_raw + self._keyframe_bias(), self._pose)
                uv = self.rig.project(pose).reshape(2, 42, 2)
                tier = KEYFRAME
            bad = beyond_view(uv, self.w, self.h)
            if bad.any():
                self.implausible_joints += int(bad.sum())
                keep_pose = self._pose if self._pose is not None else np.full((42, 3), np.nan)
                keep_uv = self._uv if self._uv is not None else np.full((2, 42, 2), np.nan)
                pose, uv = np.where(bad[:, None], keep_pose, pose), np.where(bad[None, :, None], keep_uv, uv)
            self._model_t = self._key_t = t
            if self._velocity is not None:
                self._velocity.measure(t, pose, uv)
            self._conf2d = conf
            self._quality = np.ones((2, 42), np.float32)
            if self._lk:
                self.tracker.reset(images, uv)
                self._tri_prev = self._triangulate(uv, conf)
        elif tracked is not None:
            uv, conf, tri, pose, self._quality = tracked
            self._tri_prev = tri
            tier = TRACK
        else:  # degraded or warming up before any pose: nothing to report but an empty frame
            pose = np.full((42, 3), np.nan)
            uv = np.full((2, 42, 2), np.nan)
            conf = np.zeros((2, 42))
            tier = TRACK
            if self._lk:
                self.tracker.step_image(images)
        self._pose = pose if np.isfinite(pose).any() else None
        self._uv = uv if self._pose is not None else None
        self._prev_t, self._was_degraded = t, degraded
        self.counts[tier] += 1
        self.degraded_frames += degraded
        conf = np.asarray(conf, np.float64)
        if degraded:
            conf = conf * np.array(live, np.float64)[:, None]
        probs, gest = (None, [])
        if np.isfinite(uv).all():
            probs, gest = self.gestures.update(t, uv, conf, model_frame=tier != TRACK)
        latency = (time.perf_counter() - start) * 1e3
        return FrameResult(t, pose, uv, conf, tier, latency, degraded, live, tuple(window.dropped), speed,
                           gest, probs, model_out, reason, late)
