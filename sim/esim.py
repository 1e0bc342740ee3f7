"""Contrast-threshold event generation from rendered log-intensity images.

The model (ESIM / v2e style, per pixel):

* The pixel keeps a reference log intensity ``ref``. Between two rendered steps the log
  intensity is taken to vary linearly from ``L0`` to ``L1``; each time it crosses
  ``ref + k C_on`` (ON) or ``ref - k C_off`` (OFF) an event fires at the interpolated
  crossing time and ``ref`` moves by one threshold. ``C_on`` / ``C_off`` differ per pixel
  (a fixed normal spread per sensor: the threshold mismatch of real pixels).
* A refractory period: a pixel that fired ignores crossings for ``refractory_us``. The
  crossings it misses are lost (the reference still follows the signal), as a real
  pixel held in reset loses them.
* Noise: background-activity events (Poisson in time, uniform over pixels and polarity)
  and hot pixels (a few fixed pixels firing at tens to hundreds of Hz).
* Log intensity is ``log(gain * v / 255 + eps)`` of the rendered 8-bit value ``v``: the
  lighting's ``gain`` dims the scene, ``eps`` (dark current) flattens the contrast of dark
  scenes. So "low light" has lower contrast (fewer signal events) and more noise.

The initial reference is the first image's log intensity plus a random offset within
+-C/2 per pixel, so that pixels do not all fire in lockstep and nothing fires at t=0.
"""

from __future__ import annotations

import dataclasses

import cv2
import numpy as np

from events import EventArray

__all__ = ["Lighting", "LIGHTING", "Sensor", "make_sensor", "EventSimulator", "noise_events"]


@dataclasses.dataclass(frozen=True)
class Lighting:
    """An illumination condition.

    gain: scene brightness multiplier; eps: dark-current floor added before the log
    (both in units of full scale); noise_hz: background-activity rate per pixel (both
    polarities together, events/s); hot_scale: multiplier of the hot pixels' rates.
    """

    name: str
    gain: float
    eps: float
    noise_hz: float
    hot_scale: float = 1.0

    def log_lut(self) -> np.ndarray:
        """(256,) float32 log intensity of each 8-bit rendered value."""
        v = np.arange(256, dtype=np.float64) / 255.0
        return np.log(self.gain * v + self.eps).astype(np.float32)

    def quiet(self) -> "Lighting":
        """The same light with noise and hot pixels off."""
        return dataclasses.replace(self, noise_hz=0.0, hot_scale=0.0)


LIGHTING: dict[str, Lighting] = {
    "normal": Lighting("normal", gain=1.0, eps=0.03, noise_hz=0.05),
    "low": Lighting("low", gain=0.15, eps=0.03, noise_hz=0.3, hot_scale=1.5),
}


@dataclasses.dataclass(frozen=True)
class Sensor:
    """Fixed properties of one event sensor (one view).

    c_on, c_off (H, W) float32 log-intensity thresholds; hot_idx (K,) flat pixel indices of
    hot pixels, hot_hz (K,) their rates, hot_on (K,) the probability that a hot event is
    ON; refractory_us; noise_scale: multiplier of the lighting's background-activity rate
    (leakage differs between sensors as much as thresholds do).
    """

    width: int
    height: int
    c_on: np.ndarray
    c_off: np.ndarray
    hot_idx: np.ndarray
    hot_hz: np.ndarray
    hot_on: np.ndarray
    refractory_us: int
    noise_scale: float = 1.0


def make_sensor(width: int, height: int, seed, c_mean: float = 0.35, c_sigma: float = 0.04,
                hot_fraction: float = 2e-4, refractory_us: int = 100, noise_scale: float = 1.0) -> Sensor:
    """Draw a sensor: per-pixel thresholds ~ N(c_mean, c_sigma) clipped to
    [0.4, 2] c_mean, and ``hot_fraction`` of the pixels hot (at least one when > 0)."""
    rng = np.random.default_rng(seed)
    lo, hi = 0.4 * c_mean, 2.0 * c_mean
    c_on = rng.normal(c_mean, c_sigma, (height, width)).clip(lo, hi).astype(np.float32)
    c_off = rng.normal(c_mean, c_sigma, (height, width)).clip(lo, hi).astype(np.float32)
    n_hot = 0 if hot_fraction <= 0 else max(1, int(round(hot_fraction * width * height)))
    hot_idx = np.sort(rng.choice(width * height, n_hot, replace=False)).astype(np.int64)
    hot_hz = rng.uniform(20.0, 300.0, n_hot)
    hot_on = rng.choice([0.1, 0.5, 0.9], n_hot)
    return Sensor(width, height, c_on, c_off, hot_idx, hot_hz, hot_on, int(refractory_us), float(noise_scale))


class EventSimulator:
    """Turns a stream of rendered 8-bit images of one view into events.

    ``EventSimulator(sensor, lighting, image0, t0_us, rng)`` starts at time t0 with the
    first image; each :meth:`step` ``(t1_us, image)`` emits the events in ``(t0, t1]``
    (integer microseconds, sorted). :meth:`events` returns everything so far plus noise
    as one :class:`events.EventArray`.
    """

    def __init__(self, sensor: Sensor, lighting: Lighting, image0: np.ndarray, t0_us: int,
                 rng: np.random.Generator):
        self.sensor, self.lighting, self.rng = sensor, lighting, rng
        self.lut = lighting.log_lut()
        # Flat per-pixel state: threshold maps, log intensity at the last step, reference.
        self.c_on = sensor.c_on.reshape(-1)
        self.neg_c_off = -sensor.c_off.reshape(-1)
        self.L = self._log(image0).reshape(-1)
        u = rng.uniform(-0.5, 0.5, self.L.shape).astype(np.float32)
        self.ref = self.L + u * np.where(u > 0, self.c_on, -self.neg_c_off)
        self.t_last = np.full(self.L.shape, np.iinfo(np.int64).min // 2, dtype=np.int64)
        self._prev = np.array(image0, dtype=np.uint8)
        self._prev_flat = self._prev.reshape(-1)
        self.t0 = int(t0_us)
        self.t_start = int(t0_us)
        self._chunks: list[tuple[np.ndarray, ...]] = []

    def _log(self, image: np.ndarray) -> np.ndarray:
        if image.shape != (self.sensor.height, self.sensor.width) or image.dtype != np.uint8:
            raise ValueError(f"image must be uint8 ({self.sensor.height}, {self.sensor.width}), "
                             f"got {image.dtype} {image.shape}")
        return cv2.LUT(image, self.lut)  # 2-3x faster than np.take here

    def step(self, t1_us: int, image: np.ndarray) -> int:
        """Advance to ``t1_us`` (> the previous time) with the image rendered there.

        Only pixels whose 8-bit value changed since the previous step can fire (the
        others still satisfy ``|L - ref| < C``), so a step where the hands cover a small
        part of a still background touches few pixels. Returns the events emitted.
        """
        t0, t1 = self.t0, int(t1_us)
        if t1 <= t0:
            raise ValueError(f"time must increase: step to {t1} us after {t0} us")
        if image.shape != self._prev.shape or image.dtype != np.uint8:
            self._log(image)  # raises the shape / dtype error
        flat = image.reshape(-1)
        changed = np.flatnonzero(flat != self._prev_flat)
        n_ev = 0
        if changed.size > flat.size // 4:  # most of the frame: whole-image ops are faster
            L1 = self._log(image).reshape(-1)
            d = L1 - self.ref
            cand = np.flatnonzero((d >= self.c_on) | (d <= self.neg_c_off))
            if cand.size:
                n_ev = self._fire(cand, d[cand], L1[cand], t0, t1)
            self.L[:] = L1
        elif changed.size:
            l1 = self.lut[flat[changed]]
            d = l1 - self.ref[changed]
            hit = (d >= self.c_on[changed]) | (d <= self.neg_c_off[changed])
            if hit.any():
                n_ev = self._fire(changed[hit], d[hit], l1[hit], t0, t1)
            self.L[changed] = l1
        np.copyto(self._prev, image)
        self.t0 = t1
        return n_ev

    def _fire(self, cand, dc, l1, t0, t1) -> int:
        """Emit the crossings of the candidate pixels ``cand`` (flat indices) in (t0, t1].

        dc: L1 - ref and l1: L1 at the candidates. Most steps cross each threshold at most
        once per pixel, which takes the short path; several crossings expand to one row
        per crossing.
        """
        on = dc > 0
        C = np.where(on, self.c_on[cand], -self.neg_c_off[cand])
        n = (np.abs(dc) / C).astype(np.int64)  # floor; >= 1 for every candidate
        step = np.where(on, C, -C)
        l0 = self.L[cand]
        ref = self.ref[cand]
        self.ref[cand] = ref + n * step
        # |l0 - ref| < C <= |l1 - ref| makes the slope non-zero; a float32 rounding of the
        # reference can break that by an ulp in a static pixel, which must stay silent.
        slope = l1 - l0
        moving = np.abs(slope) > 1e-6
        slope = np.where(moving, slope, 1.0)
        dt = t1 - t0
        refr = self.sensor.refractory_us
        t_last = self.t_last[cand]
        if n.max() == 1:
            frac = np.clip((ref + step - l0) / slope, 0.0, 1.0)
            t_int = t0 + np.floor(frac * dt).astype(np.int64)
            keep = moving & (t_int >= t_last + refr)
            if not keep.any():
                return 0
            t_int, pix, pol = t_int[keep], cand[keep], on[keep]
            self.t_last[pix] = t_int
        else:
            t_int, pix, pol = self._fire_many(cand, n, step, ref, l0, slope, moving, t_last,
                                              t0, dt, refr, on)
            if t_int is None:
                return 0
        order = np.argsort(t_int, kind="stable")
        self._chunks.append((t_int[order], pix[order], pol[order]))
        return int(t_int.size)

    def _fire_many(self, cand, n, step, ref, l0, slope, moving, t_last, t0, dt, refr, on):
        # One row per crossing k = 1..n of each candidate pixel.
        starts = np.concatenate([[0], np.cumsum(n)[:-1]])
        rows = np.repeat(np.arange(cand.size), n)
        k = np.arange(rows.size) - starts[rows] + 1
        frac = np.clip((ref[rows] + k * step[rows] - l0[rows]) / slope[rows], 0.0, 1.0)
        t_int = t0 + np.floor(frac * dt).astype(np.int64)
        # Refractory period: keep a crossing only if it is far enough from the pixel's last
        # kept event. Crossings of one pixel within a step are evenly spaced, so the kept
        # ones are the first admissible crossing and every m-th after it.
        ok = (t_int >= t_last[rows] + refr) & moving[rows]
        if refr > 0:
            big = np.iinfo(np.int64).max
            k0 = np.minimum.reduceat(np.where(ok, k, big), starts)
            spacing = np.abs(step / slope) * dt
            m = np.maximum(1, np.ceil(refr / np.maximum(spacing, 1e-9))).astype(np.int64)
            ok &= (k - k0[rows]) % m[rows] == 0
        if not ok.any():
            return None, None, None
        rows, t_int = rows[ok], t_int[ok]
        last = np.full(cand.size, np.iinfo(np.int64).min, dtype=np.int64)
        np.maximum.at(last, rows, t_int)
        fired = last > np.iinfo(np.int64).min
        self.t_last[cand[fired]] = last[fired]
        return t_int, cand[rows], on[rows]

    def signal_count(self) -> int:
        return int(sum(len(c[0]) for c in self._chunks))

    def events(self, noise: bool = True) -> EventArray:
        """All events emitted so far (plus noise over the simulated span when ``noise``)."""
        w, h = self.sensor.width, self.sensor.height
        if self._chunks:
            t = np.concatenate([c[0] for c in self._chunks])
            pix = np.concatenate([c[1] for c in self._chunks])
            p = np.concatenate([c[2] for c in self._chunks]).astype(np.int8)
        else:
            t, pix, p = (np.zeros(0, np.int64), np.zeros(0, np.int64), np.zeros(0, np.int8))
        if noise:
            nt, npix, np_ = noise_events(self.sensor, self.lighting, self.t_start, self.t0,
                                         self.rng)
            if nt.size:
                t = np.concatenate([t, nt])
                pix = np.concatenate([pix, npix])
                p = np.concatenate([p, np_])
                order = np.argsort(t, kind="stable")
                t, pix, p = t[order], pix[order], p[order]
        x = (pix % w).astype(np.uint16)
        y = (pix // w).astype(np.uint16)
        return EventArray.from_arrays(t, x, y, p, w, h)


def noise_events(sensor: Sensor, lighting: Lighting, t0_us: int, t1_us: int,
                 rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Background activity and hot-pixel events in ``[t0, t1)``, time-sorted.

    Returns t (N,) int64 us, flat pixel index (N,) int64, polarity (N,) int8.
    """
    span = max(0, int(t1_us) - int(t0_us))
    npx = sensor.width * sensor.height
    parts_t, parts_i, parts_p = [], [], []
    rate_hz = lighting.noise_hz * sensor.noise_scale
    n_ba = rng.poisson(rate_hz * npx * span * 1e-6) if rate_hz > 0 else 0
    if n_ba:
        parts_t.append(rng.integers(t0_us, t1_us, n_ba))
        parts_i.append(rng.integers(0, npx, n_ba))
        parts_p.append((rng.random(n_ba) < 0.5).astype(np.int8))
    if lighting.hot_scale > 0 and sensor.hot_idx.size:
        counts = rng.poisson(sensor.hot_hz * lighting.hot_scale * span * 1e-6)
        total = int(counts.sum())
        if total:
            parts_t.append(rng.integers(t0_us, t1_us, total))
            parts_i.append(np.repeat(sensor.hot_idx, counts))
            parts_p.append((rng.random(total) < np.repeat(sensor.hot_on, counts)).astype(np.int8))
    if not parts_t:
        return np.zeros(0, np.int64), np.zeros(0, np.int64), np.zeros(0, np.int8)
    t = np.concatenate(parts_t).astype(np.int64)
    order = np.argsort(t, kind="stable")
    return t[order], np.concatenate(parts_i)[order].astype(np.int64), np.concatenate(parts_p)[order]
