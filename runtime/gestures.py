"""Gesture recognition on the device: the classifier graph over the last T frames every S
frames, with hysteresis so gesture events do not flicker.

The classifier's input is `hands.frame_features` (the model's frame vectors, numpy) of
keypoints resampled at the classifier's clip rate.
"""
from __future__ import annotations

from collections import deque
from dataclasses import dataclass

import numpy as np

from hands import frame_features


def softmax(logits: np.ndarray) -> np.ndarray:
    z = np.exp(logits - logits.max(-1, keepdims=True))
    return z / z.sum(-1, keepdims=True)


@dataclass(frozen=True)
class GestureEvent:
    """A gesture starting ("start") or ending ("end") at t_us, with its probability."""

    t_us: int
    kind: str
    gesture: int
    confidence: float

    def as_dict(self) -> dict:
        return {"t_us": self.t_us, "kind": self.kind, "gesture": self.gesture, "confidence": round(self.confidence, 4)}


class Hysteresis:
    """Starts a gesture after `hold` consecutive runs with the same class at probability >=
    `enter`; ends it when its probability falls below `exit`."""

    def __init__(self, enter: float, exit: float, hold: int):
        self.enter, self.exit, self.hold = enter, exit, hold
        self.active: int | None = None
        self._candidate, self._count = None, 0

    def update(self, t_us: int, probs: np.ndarray) -> list[GestureEvent]:
        out = []
        if self.active is not None and probs[self.active] < self.exit:
            out.append(GestureEvent(t_us, "end", self.active, float(probs[self.active])))
            self.active = None
        best = int(np.argmax(probs))
        if best != self.active and probs[best] >= self.enter:
            self._count = self._count + 1 if best == self._candidate else 1
            self._candidate = best
            if self._count >= self.hold:
                if self.active is not None:
                    out.append(GestureEvent(t_us, "end", self.active, float(probs[self.active])))
                self.active, self._candidate, self._count = best, None, 0
                out.append(GestureEvent(t_us, "start", best, float(probs[best])))
        else:
            self._candidate, self._count = None, 0
        return out


def resample(times_us: np.ndarray, values: np.ndarray, want_us: np.ndarray) -> np.ndarray:
    """values (N, ...) at increasing times_us (N,) linearly interpolated at want_us (M,),
    held beyond the ends -> (M, ...)."""
    if len(times_us) == 1:
        return np.repeat(values, len(want_us), axis=0)
    i = np.clip(np.searchsorted(times_us, want_us, side="right") - 1, 0, len(times_us) - 2)
    w = np.clip((want_us - times_us[i]) / (times_us[i + 1] - times_us[i]), 0.0, 1.0)
    w = w.reshape((-1,) + (1,) * (values.ndim - 1))
    return values[i] * (1 - w) + values[i + 1] * w


def sample_kept(kept, want_us: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Kept frames [(t_us, keypoints (2, 42, 2) px, confidence (2, 42)), ...] in time order,
    linearly interpolated at want_us (M,) and held beyond the ends: the classifier's view of
    them -> keypoints (M, 2, 42, 2) px, confidence (M, 2, 42)."""
    times = np.array([t for t, _, _ in kept], np.float64)
    return (resample(times, np.stack([k[1] for k in kept]), want_us),
            resample(times, np.stack([k[2] for k in kept]), want_us))


class GestureRunner:
    """Keeps the keypoints of recent frames; every `every` frames samples `window` of them
    at `sample_hz` back from now and runs the classifier session.

    `frames: model` keeps only frames a model tier produced: the classifier then sees
    keypoints as it saw them in training, linearly resampled between model frames (the
    newest held up to now), not the held or extrapolated points of TRACK frames. `all`
    keeps every frame. Keypoints are px in the model's `image_size` (width, height).
    """

    def __init__(self, session, cfg: dict, frames: int, image_size: tuple[int, int], max_frames: int | None = None):
        """frames: the T the classifier graph takes. max_frames: only for graphs whose T is a
        dynamic axis (older bundles): then `cfg["window"]` may ask for any T up to it."""
        if max_frames is not None:
            frames = min(int(cfg.get("window") or frames), int(max_frames))
        elif cfg.get("window") not in (None, frames):
            raise ValueError(f"classifier.window {cfg['window']}: this bundle's classifier takes windows of "
                             f"{frames} frames (export --frames); set it to {frames} or null")
        self.image_size = image_size
        self.session, self.cfg = session, {**cfg, "window": int(frames)}
        self.step_us = 1e6 / self.cfg["sample_hz"]
        self.history: deque = deque()
        self.frames = 0
        self.hysteresis = Hysteresis(self.cfg["enter"], self.cfg["exit"], self.cfg["hold"])
        # The sequence's mean logits (what the bench scores), kept as a sum: a run of hours
        # must not hold every classifier output.
        self._logit_sum: np.ndarray | None = None
        self.runs = 0
        self.margin: float | None = None  # the last run's top-1 minus top-2 probability
        # A list to record every (t_us, keypoints, confidence) the window samples from, as
        # it is kept: what training clips "as deployed" are cut from. None records nothing.
        self.kept: list | None = None

    @property
    def mean_logits(self) -> np.ndarray | None:
        """(38,) the mean of every classifier output so far (None before the first)."""
        return None if self._logit_sum is None else self._logit_sum / self.runs

    def _window(self, t_now: int) -> np.ndarray | None:
        """(T, 188) frame features sampled back from t_now (the newest kept frame held up to
        t_now), or None before T samples of history."""
        want = t_now - self.step_us * np.arange(self.cfg["window"] - 1, -1, -1)
        if want[0] < self.history[0][0] - self.step_us / 2:
            return None
        return frame_features(*sample_kept(self.history, want), *self.image_size)

    def update(self, t_us: int, keypoints_2d: np.ndarray, confidence: np.ndarray, model_frame: bool = True
               ) -> tuple[np.ndarray | None, list[GestureEvent]]:
        """Add a frame's (2, 42, 2) px and (2, 42) confidence (`model_frame`: a model tier
        made them); returns (probabilities or None, events)."""
        if model_frame or self.cfg["frames"] == "all":
            self.history.append((int(t_us), np.asarray(keypoints_2d, np.float64), np.asarray(confidence, np.float64)))
            if self.kept is not None:
                self.kept.append(self.history[-1])
        horizon = self.step_us * (self.cfg["window"] + 1)
        while len(self.history) > 1 and self.history[1][0] < t_us - horizon:
            self.history.popleft()
        self.frames += 1
        if self.frames % self.cfg["every"] or not self.history:
            return None, []
        window = self._window(int(t_us))
        if window is None:
            return None, []
        logits = self.session.run(None, {"window": window[None]})[0][0]
        self._logit_sum = logits.astype(np.float64) if self._logit_sum is None else self._logit_sum + logits
        self.runs += 1
        probs = softmax(logits.astype(np.float64))
        second, first = np.sort(probs)[-2:]
        self.margin = float(first - second)
        return probs, self.hysteresis.update(int(t_us), probs)
