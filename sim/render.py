"""Drawing the hands into 8-bit images: anti-aliased, depth-ordered, lens-distorted.

Every primitive of :mod:`sim.geometry` is projected through the calibration camera
(:meth:`calibration.Camera.project`, distortion included) and drawn with
``cv2.fillConvexPoly`` at 1/16 px precision with anti-aliased edges, so that sub-pixel
motion changes the edge pixels gradually (and so makes events at the right times).
A capsule is drawn as the convex hull of its two end discs, the palm as the hull of its
outline discs. Occlusion is the painter's algorithm: parts are drawn far to near by their
mean depth, which is exact for the separated parts of two hands and close for the
fingers of one.

Shading is simple and only has to make parts distinguishable: skin brightness of the
participant, a per-phalanx factor, a palm factor that grows when the palm faces the
camera, and a gentle "nearer is brighter" depth factor. Forearms carry the sleeve's
brightness.
"""

from __future__ import annotations

import dataclasses

import cv2
import numpy as np

from calibration import Camera

from hands.skeleton import HAND_BONES

from .geometry import N_BONES, Parts

__all__ = ["SHIFT", "ARC", "ViewGeometry", "view_geometry", "draw_view", "draw_mask",
           "capsule_polygons"]

SHIFT = 4  # fractional bits of the coordinates given to OpenCV (1/16 px)
_SCALE = float(1 << SHIFT)
ARC = 7  # points per capsule end arc / palm outline disc
Z_NEAR_MM = 30.0
_METACARPALS = [b for b, (p, _) in enumerate(HAND_BONES) if p == 0]  # wrist -> CMC / MCPs

# Brightness factor of each capsule of a hand (20 bones in HAND_BONES order, forearm
# separately): metacarpals like the palm, phalanges alternating a little per joint.
_BONE_SHADE = np.array(
    [0.93, 0.97, 1.02, 0.96] + [0.95, 1.0, 0.95, 1.02] + [0.95, 1.02, 0.97, 1.04]
    + [0.95, 0.98, 0.93, 1.0] + [0.95, 0.97, 0.92, 0.99])


def _clamp_near(a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Clip capsule ends (..., 3) to ``z >= Z_NEAR_MM`` along the capsule; valid (...)."""
    za, zb = a[..., 2], b[..., 2]
    valid = (za >= Z_NEAR_MM) | (zb >= Z_NEAR_MM)
    dz = np.where(np.abs(zb - za) > 1e-9, zb - za, 1e-9)
    ta = np.clip((Z_NEAR_MM - za) / dz, 0.0, 1.0)
    tb = np.clip((Z_NEAR_MM - zb) / -dz, 0.0, 1.0)
    a2 = np.where((za < Z_NEAR_MM)[..., None], a + (b - a) * ta[..., None], a)
    b2 = np.where((zb < Z_NEAR_MM)[..., None], b + (a - b) * tb[..., None], b)
    return a2, b2, valid


def _max_normalized_radius(cam: Camera) -> float:
    """1.5 x the normalized radius of the image corners: beyond it the lens model may fold
    back into the image, so drawn points are pulled in to it (they stay off-image)."""
    w, h = cam.resolution
    c = cam.undistort_points(np.array([[-0.5, -0.5], [w - 0.5, -0.5], [-0.5, h - 0.5],
                                       [w - 0.5, h - 0.5]]))
    r = np.hypot(c[:, 0], c[:, 1])
    return 1.5 * float(np.nanmax(r)) if np.isfinite(r).any() else 2.0


def _project(cam: Camera, P: np.ndarray, r_max: float) -> np.ndarray:
    """(..., 3) mm (z >= Z_NEAR_MM) -> (..., 2) px through the calibration camera."""
    shape = P.shape[:-1]
    P = P.reshape(-1, 3)
    z = np.maximum(P[:, 2], Z_NEAR_MM)
    rn = np.hypot(P[:, 0], P[:, 1]) / z
    k = np.where(rn > r_max, r_max / np.maximum(rn, 1e-12), 1.0)
    Q = np.stack([P[:, 0] * k, P[:, 1] * k, z], -1)
    return cam.project(Q).reshape(shape + (2,))


def capsule_polygons(p: np.ndarray, q: np.ndarray, r1: np.ndarray, r2: np.ndarray,
                     arc: int = ARC) -> np.ndarray:
    """Convex hull of the discs (p, r1) and (q, r2) as a (..., 2 arc, 2) polygon.

    p, q (..., 2) px; r1, r2 (...) px. With ``alpha = asin((r1 - r2) / |q - p|)`` the
    outer tangents touch both discs at angle ``theta + 90 deg - alpha`` from the axis
    direction theta: the arc of q's disc spans ``theta +- (90 - alpha)``, the arc of p's
    disc the rest. A disc that contains the other gives the larger disc alone.
    """
    v = q - p
    L = np.hypot(v[..., 0], v[..., 1])
    theta = np.arctan2(v[..., 1], v[..., 0])
    ratio = (r1 - r2) / np.maximum(L, 1e-9)
    inside = np.abs(ratio) >= 1.0
    beta = np.pi / 2 - np.arcsin(np.clip(ratio, -1.0, 1.0))
    s = np.linspace(0.0, 1.0, arc)
    a_q = theta[..., None] - beta[..., None] + 2 * beta[..., None] * s
    a_p = theta[..., None] + beta[..., None] + (2 * np.pi - 2 * beta[..., None]) * s
    poly_q = q[..., None, :] + r2[..., None, None] * np.stack([np.cos(a_q), np.sin(a_q)], -1)
    poly_p = p[..., None, :] + r1[..., None, None] * np.stack([np.cos(a_p), np.sin(a_p)], -1)
    poly = np.concatenate([poly_q, poly_p], axis=-2)
    if inside.any():
        big_c = np.where((r1 >= r2)[..., None], p, q)
        big_r = np.maximum(r1, r2)
        a = np.linspace(0.0, 2 * np.pi, 2 * arc, endpoint=False)
        circ = big_c[..., None, :] + big_r[..., None, None] * np.stack([np.cos(a), np.sin(a)], -1)
        poly = np.where(inside[..., None, None], circ, poly)
    return poly


@dataclasses.dataclass
class ViewGeometry:
    """Everything needed to draw S time steps of one view.

    polys (S, C, 2 ARC, 2) int32 capsule outlines in 1/16 px; cap_valid (S, C);
    palm_pts (S, 2, 7 ARC, 2) int32 palm disc points (hull taken when drawing);
    palm_valid (S, 2); order (S, C + 2) parts far to near (capsules 0..C-1, then the
    palms of hands 0 and 1); color (S, C + 2) uint8; is_hand (C + 2,) part belongs to a
    hand (not a forearm); drawn (C,) capsules worth drawing (not the metacarpals).
    """

    polys: np.ndarray
    cap_valid: np.ndarray
    palm_pts: np.ndarray
    palm_valid: np.ndarray
    order: np.ndarray
    color: np.ndarray
    is_hand: np.ndarray
    drawn: np.ndarray


def view_geometry(parts: Parts, cam: Camera, skin: float, sleeve: float) -> ViewGeometry:
    """Project ``parts`` (already in this camera's frame, mm) for drawing."""
    r_max = _max_normalized_radius(cam)
    f = cam.fx
    a, b, cap_ok = _clamp_near(parts.cap_a, parts.cap_b)
    pa, pb = _project(cam, a, r_max), _project(cam, b, r_max)
    ra = f * parts.cap_ra / np.maximum(a[..., 2], Z_NEAR_MM)
    rb = f * parts.cap_rb / np.maximum(b[..., 2], Z_NEAR_MM)
    polys = capsule_polygons(pa, pb, ra, rb)
    cap_ok &= parts.present[parts.cap_hand][None, :] & np.isfinite(polys).all((-1, -2))
    palm = parts.palm  # (S, 2, 7, 3)
    palm_ok = (palm[..., 2] >= Z_NEAR_MM).all(-1) & parts.present[None, :]
    pp = _project(cam, palm, r_max)
    pr = f * parts.palm_r[None, :, :] / np.maximum(palm[..., 2], Z_NEAR_MM)
    ang = np.linspace(0.0, 2 * np.pi, ARC, endpoint=False)
    ring = np.stack([np.cos(ang), np.sin(ang)], -1)
    palm_pts = pp[..., None, :] + pr[..., None, None] * ring  # (S, 2, 7, ARC, 2)
    S = palm_pts.shape[0]
    palm_pts = palm_pts.reshape(S, 2, -1, 2)
    palm_ok &= np.isfinite(palm_pts).all((-1, -2))
    # Depth order and shading.
    zc = 0.5 * (a[..., 2] + b[..., 2])
    zp = palm[..., 2].mean(-1)
    # A forearm is drawn before its own hand (a sleeve does not cover its own palm), but
    # by its own depth against the other hand.
    fore = parts.cap_part == N_BONES + 1
    zc[:, fore] = np.maximum(zc[:, fore], zp[:, parts.cap_hand[fore]] + 5.0)
    depth = np.concatenate([zc, zp], axis=1)
    order = np.argsort(-depth, axis=1, kind="stable")
    shade_depth = np.clip(1.0 + 0.3 * (400.0 - depth) / 400.0, 0.8, 1.25)
    n_cap = parts.cap_a.shape[1]
    base = np.where(parts.cap_part == N_BONES + 1, sleeve / max(skin, 1e-6),
                    _BONE_SHADE[np.minimum(parts.cap_part, N_BONES - 1)])
    n = np.cross(palm[:, :, 4] - palm[:, :, 0], palm[:, :, 6] - palm[:, :, 1])
    nz = np.abs(n[..., 2]) / np.maximum(np.linalg.norm(n, axis=-1), 1e-9)
    factor = np.concatenate([np.broadcast_to(base, (S, n_cap)), 0.85 + 0.15 * nz], axis=1)
    color = np.clip(255.0 * skin * factor * shade_depth, 0, 255).round().astype(np.uint8)
    is_hand = np.concatenate([parts.cap_part != N_BONES + 1, [True, True]])
    drawn = ~np.isin(parts.cap_part, _METACARPALS)
    fix = lambda x: np.round(np.nan_to_num(x) * _SCALE).astype(np.int32)  # noqa: E731
    return ViewGeometry(polys=fix(polys), cap_valid=cap_ok, palm_pts=fix(palm_pts),
                        palm_valid=palm_ok, order=order, color=color, is_hand=is_hand,
                        drawn=drawn)


def _parts_to_draw(vg: ViewGeometry, s: int, hands_only: bool) -> list[int]:
    """Part indices of step ``s`` far to near, without the invalid ones and without the
    metacarpals: those lie inside the palm's hull, which covers them in every view."""
    ok = np.concatenate([vg.cap_valid[s] & vg.drawn, vg.palm_valid[s]])
    if hands_only:
        ok &= vg.is_hand
    order = vg.order[s]
    return order[ok[order]].tolist()


def _polygon(vg: ViewGeometry, s: int, k: int) -> np.ndarray:
    n_cap = vg.polys.shape[1]
    return vg.polys[s, k] if k < n_cap else cv2.convexHull(vg.palm_pts[s, k - n_cap])


def draw_view(img: np.ndarray, vg: ViewGeometry, s: int) -> np.ndarray:
    """Paint step ``s``'s parts far to near over ``img`` (uint8 (H, W), modified)."""
    colors = vg.color[s].tolist()
    for k in _parts_to_draw(vg, s, False):
        cv2.fillConvexPoly(img, _polygon(vg, s, k), colors[k], cv2.LINE_AA, SHIFT)
    return img


def draw_mask(vg: ViewGeometry, s: int, shape: tuple[int, int]) -> np.ndarray:
    """Hand mask of step ``s``: uint8 (H, W), 1 where a palm or finger covers the pixel
    centre (forearms excluded; both hands)."""
    mask = np.zeros(shape, np.uint8)
    for k in _parts_to_draw(vg, s, True):
        cv2.fillConvexPoly(mask, _polygon(vg, s, k), 1, cv2.LINE_8, SHIFT)
    return mask

