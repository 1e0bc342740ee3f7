"""A textured background plane seen by the moving head: the source of ego-motion events.

The background is a fronto-parallel plane ``Z = depth_mm`` of the world frame (the head
frame at rest) carrying a procedural texture: smooth multi-scale noise plus a few
rectangles and bars, like an indoor wall with furniture. Each camera pixel's ray
(undistorted once through the calibration, so lens distortion is included) is
intersected with the plane for the current head pose; the plane-induced mapping from
normalized ray to texture coordinates is a 3x3 homography, so one small matrix product
and ``cv2.remap`` render a view.
"""

from __future__ import annotations

import dataclasses

import cv2
import numpy as np

from calibration import StereoRig

__all__ = ["Background", "make_background", "pixel_rays", "render_background"]


@dataclasses.dataclass(frozen=True)
class Background:
    """texture (Ht, Wt) uint8; texel_mm: size of one texel on the plane; depth_mm: the
    plane's distance in the world frame."""

    texture: np.ndarray
    texel_mm: float
    depth_mm: float


def make_background(rng: np.random.Generator, rig: StereoRig, depth_mm: float | None = None,
                    lo: int = 45, hi: int = 130) -> Background:
    """Draw a background texture for a rig's field of view (with margin for head turns).

    Texel size follows the image scale at the plane's depth (about 1.5 texels per pixel),
    so that the texture's detail and the number of events it makes do not depend on the
    rendering resolution. Values span ``lo..hi`` (darker than skin).
    """
    depth = float(rng.uniform(1200.0, 3000.0) if depth_mm is None else depth_mm)
    cam = rig.cam0
    texel = depth / cam.fx / 1.5
    # Half extents (mm) of the view at the plane, with 35 % margin for the head's motion.
    half_w = depth * (cam.width / 2.0) / cam.fx * 1.35 + 150.0
    half_h = depth * (cam.height / 2.0) / cam.fy * 1.35 + 250.0
    wt, ht = int(2 * half_w / texel) + 2, int(2 * half_h / texel) + 2
    img = np.zeros((ht, wt), np.float32)
    # Smooth noise at three scales (features of ~60, ~20 and ~7 texels).
    for cells, amp in ((max(2, wt // 60), 1.0), (max(2, wt // 20), 0.45), (max(2, wt // 7), 0.18)):
        small = rng.random((max(2, cells * ht // wt), cells)).astype(np.float32)
        img += amp * cv2.resize(small, (wt, ht), interpolation=cv2.INTER_CUBIC)
    img = (img - img.min()) / max(1e-6, float(np.ptp(img)))
    # A few flat rectangles and bars (furniture, frames, door edges): sharp edges.
    for _ in range(int(rng.integers(3, 8))):
        x0, y0 = int(rng.integers(0, wt)), int(rng.integers(0, ht))
        w, h = int(rng.integers(wt // 20, wt // 4)), int(rng.integers(ht // 20, ht // 3))
        cv2.rectangle(img, (x0, y0), (x0 + w, y0 + h), float(rng.uniform(0.0, 1.0)), -1)
    for _ in range(int(rng.integers(1, 4))):
        x0 = int(rng.integers(0, wt))
        cv2.line(img, (x0, 0), (x0 + int(rng.integers(-wt // 10, wt // 10)), ht),
                 float(rng.uniform(0.0, 1.0)), int(rng.integers(2, 6)))
    img = cv2.GaussianBlur(img, (0, 0), 0.8)
    tex = (lo + (hi - lo) * np.clip(img, 0.0, 1.0)).round().astype(np.uint8)
    return Background(texture=tex, texel_mm=texel, depth_mm=depth)


_RAYS: dict[str, tuple[np.ndarray, np.ndarray]] = {}


def pixel_rays(rig: StereoRig) -> tuple[np.ndarray, np.ndarray]:
    """Per-pixel undistorted rays ``(x/z, y/z, 1)`` of both cameras, each (3, H*W) float32
    in its own camera frame. Cached per rig: undistortion is iterative and every
    sequence of a dataset shares the rig."""
    key = repr(rig)
    if key not in _RAYS:
        out = []
        for cam in rig.cameras:
            w, h = cam.resolution
            xs, ys = np.meshgrid(np.arange(w, dtype=np.float64), np.arange(h, dtype=np.float64))
            xy = np.nan_to_num(cam.undistort_points(np.stack([xs.ravel(), ys.ravel()], -1)))
            out.append(np.concatenate([xy, np.ones((len(xy), 1))], -1).T.astype(np.float32))
        if len(_RAYS) > 8:
            _RAYS.clear()
        _RAYS[key] = (out[0], out[1])
    return _RAYS[key]


def render_background(bg: Background, rays: np.ndarray, G: np.ndarray, origin: np.ndarray,
                      shape: tuple[int, int]) -> np.ndarray:
    """One view of the plane: uint8 (H, W).

    rays (3, H*W) from :func:`pixel_rays`; G (3, 3) maps that camera's ray directions into
    the world; origin (3,) mm the camera centre in the world.
    """
    ht, wt = bg.texture.shape
    s = 1.0 / bg.texel_mm
    A = np.empty((3, 3))
    depth = bg.depth_mm - origin[2]
    A[0] = depth * G[0] + origin[0] * G[2]
    A[1] = depth * G[1] + origin[1] * G[2]
    A[2] = G[2]
    Tex = np.array([[s, 0.0, wt / 2.0], [0.0, s, ht / 2.0], [0.0, 0.0, 1.0]])
    H = (Tex @ A).astype(np.float32)
    m = H @ rays
    inv = 1.0 / m[2]
    mx = (m[0] * inv).reshape(shape)
    my = (m[1] * inv).reshape(shape)
    return cv2.remap(bg.texture, mx, my, cv2.INTER_LINEAR, borderMode=cv2.BORDER_REFLECT_101)
