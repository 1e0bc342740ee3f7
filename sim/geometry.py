"""The hands as solid primitives, and which joints each camera can see.

Each hand is built from

* 20 bone capsules (``hands.skeleton.HAND_BONES``; the five wrist -> MCP / CMC bones
  are the metacarpals inside the palm) whose end radii are the joint radii,
* one forearm capsule from just behind the wrist toward the elbow,
* the palm: a slab through its 7 outline points (wrist sides, thumb CMC, four MCPs),
  i.e. the outline polygon thickened by a radius per outline point.

The renderer draws exactly these shapes (capsules as the convex hull of their two end
discs, the palm as the hull of its outline discs), and visibility is decided on the same
shapes in 3D: a joint is *occluded* in a view when the ray from that camera's centre to
the joint's own surface passes through another primitive first. Primitives a joint is
part of (its bones; the palm for the palm joints) do not count, nor does its own forearm
(the renderer paints a hand over its own forearm, as a sleeve ends at the wrist).
"""

from __future__ import annotations

import dataclasses

import numpy as np

from hands.skeleton import HAND_BONES, JOINTS_PER_HAND

from .hand import HandGeometry

__all__ = ["Parts", "hand_parts", "stack_parts", "VISIBLE", "OCCLUDED", "OUT_OF_VIEW",
           "joint_visibility", "segment_distance", "PARTS_PER_HAND", "PALM", "FOREARM"]

VISIBLE, OCCLUDED, OUT_OF_VIEW = 0, 1, 2
N_BONES = len(HAND_BONES)  # 20
PALM = N_BONES  # part index of the palm within a hand
FOREARM = N_BONES + 1
PARTS_PER_HAND = N_BONES + 2
PALM_JOINTS = (0, 1, 5, 9, 13, 17)  # joints on the palm outline (wrist, CMC, MCPs)
# Outline points: wrist-radial, thumb CMC, index..pinky MCP, wrist-ulnar (HandPoints.palm).
PALM_OUTLINE = 7
FOREARM_OFFSET_MM = 12.0  # the forearm capsule starts this far behind the wrist joint


@dataclasses.dataclass
class Parts:
    """Primitives of hands over time, in one frame (mm).

    cap_a, cap_b (T, C, 3): capsule end centres; cap_ra, cap_rb (C,) radii; cap_hand (C,)
    hand index; cap_part (C,) part index within the hand (bones 0-19, forearm 21).
    palm (T, 2, 7, 3) outline points of each hand, palm_r (2, 7) their radii.
    present (2,) bool.
    """

    cap_a: np.ndarray
    cap_b: np.ndarray
    cap_ra: np.ndarray
    cap_rb: np.ndarray
    cap_hand: np.ndarray
    cap_part: np.ndarray
    palm: np.ndarray
    palm_r: np.ndarray
    present: np.ndarray

    def transformed(self, R: np.ndarray, T: np.ndarray) -> "Parts":
        """The same primitives in another frame: ``X' = R X + T``."""
        f = lambda P: P @ R.T + T  # noqa: E731
        return dataclasses.replace(self, cap_a=f(self.cap_a), cap_b=f(self.cap_b),
                                   palm=f(self.palm))


def hand_parts(joints: np.ndarray, palm: np.ndarray, elbow: np.ndarray,
               geom: HandGeometry) -> tuple:
    """One hand's capsules and palm from its points (any frame, mm).

    joints (T, 21, 3); palm (T, 7, 3) outline; elbow (T, 3). Returns
    (cap_a (T, 21, 3), cap_b (T, 21, 3), ra (21,), rb (21,), palm (T, 7, 3), palm_r (7,)):
    20 bones then the forearm.
    """
    par, chi = np.asarray(HAND_BONES).T
    r = geom.joint_radius
    d = elbow - joints[:, 0]
    d = d / np.linalg.norm(d, axis=-1, keepdims=True)
    fa_a = joints[:, 0] + FOREARM_OFFSET_MM * d
    cap_a = np.concatenate([joints[:, par], fa_a[:, None]], axis=1)
    cap_b = np.concatenate([joints[:, chi], elbow[:, None]], axis=1)
    ra = np.concatenate([r[par], [geom.forearm_radius[0]]])
    rb = np.concatenate([r[chi], [geom.forearm_radius[1]]])
    palm_r = np.array([geom.palm_radius, r[1], r[5], r[9], r[13], r[17], geom.palm_radius])
    return cap_a, cap_b, ra, rb, palm, palm_r


def stack_parts(left: tuple, right: tuple, present: tuple[bool, bool]) -> Parts:
    """Both hands' :func:`hand_parts` in skeleton order (left = hand 0, right = hand 1);
    present: (left, right)."""
    hands = (left, right)
    n = left[0].shape[1]
    return Parts(cap_a=np.concatenate([h[0] for h in hands], axis=1),
                 cap_b=np.concatenate([h[1] for h in hands], axis=1),
                 cap_ra=np.concatenate([h[2] for h in hands]),
                 cap_rb=np.concatenate([h[3] for h in hands]),
                 cap_hand=np.repeat([0, 1], n),
                 cap_part=np.tile(np.append(np.arange(N_BONES), FOREARM), 2),
                 palm=np.stack([h[4] for h in hands], axis=1),
                 palm_r=np.stack([h[5] for h in hands]),
                 present=np.array(present, dtype=bool))


# ---------------------------------------------------------------- visibility

def segment_distance(p1, q1, p2, q2):
    """Closest approach of segments p1-q1 and p2-q2 (broadcast over leading axes).

    Returns (dist, s, t): the distance and the parameters in [0, 1] of the closest points
    ``p1 + s (q1 - p1)`` and ``p2 + t (q2 - p2)`` (Ericson, Real-Time Collision Detection
    5.1.9, with the degenerate cases clamped).
    """
    d1, d2, r = q1 - p1, q2 - p2, p1 - p2
    a = np.sum(d1 * d1, -1)
    e = np.sum(d2 * d2, -1)
    f = np.sum(d2 * r, -1)
    c = np.sum(d1 * r, -1)
    b = np.sum(d1 * d2, -1)
    denom = a * e - b * b
    eps = 1e-12
    s = np.where(denom > eps, np.clip((b * f - c * e) / np.where(denom > eps, denom, 1.0), 0, 1), 0.0)
    t = (b * s + f) / np.where(e > eps, e, 1.0)
    # t outside [0, 1]: clamp it and recompute s for that end.
    t_c = np.clip(t, 0.0, 1.0)
    s = np.where(t != t_c, np.clip((b * t_c - c) / np.where(a > eps, a, 1.0), 0.0, 1.0), s)
    t = np.where(e > eps, t_c, 0.0)
    c1 = p1 + s[..., None] * d1
    c2 = p2 + t[..., None] * d2
    return np.linalg.norm(c1 - c2, axis=-1), s, t


def _excluded() -> tuple[np.ndarray, np.ndarray]:
    """(21, 21) capsules and (21,) palm flags a local joint is part of (so cannot occlude)."""
    cap = np.zeros((JOINTS_PER_HAND, N_BONES + 1), dtype=bool)
    for b, (p, c) in enumerate(HAND_BONES):
        cap[p, b] = cap[c, b] = True
    palm = np.zeros(JOINTS_PER_HAND, dtype=bool)
    palm[list(PALM_JOINTS)] = True
    metacarpals = [b for b, (p, _) in enumerate(HAND_BONES) if p == 0]
    for j in PALM_JOINTS:
        cap[j, metacarpals] = True
    # The renderer paints a hand over its own forearm, so the own forearm hides nothing.
    cap[:, N_BONES] = True
    return cap, palm


_EXCL_CAP, _EXCL_PALM = _excluded()


def _ray_triangle(D, v0, v1, v2, s_max):
    """Does the ray ``s D`` (origin 0, 0 < s < s_max) hit triangle v0 v1 v2? (broadcast)."""
    e1, e2 = v1 - v0, v2 - v0
    h = np.cross(D, e2)
    a = np.sum(e1 * h, -1)
    ok = np.abs(a) > 1e-9
    inv = 1.0 / np.where(ok, a, 1.0)
    sv = -v0
    u = inv * np.sum(sv * h, -1)
    q = np.cross(sv, e1)
    v = inv * np.sum(D * q, -1)
    s = inv * np.sum(e2 * q, -1)
    return ok & (u >= 0) & (v >= 0) & (u + v <= 1) & (s > 0) & (s < s_max)


def joint_visibility(joints: np.ndarray, joint_r: np.ndarray, parts: Parts,
                     uv: np.ndarray, size: tuple[int, int], margin_mm: float = 1.0) -> np.ndarray:
    """Visibility (T, 42) int8 of the joints in one camera.

    joints (T, 42, 3) and ``parts`` in this camera's frame (mm); joint_r (42,) surface
    radius of each joint; uv (T, 42, 2) their projections; size (width, height).
    0 visible, 1 occluded (another primitive lies between the camera and the joint's
    surface), 2 out of view (behind the camera or outside the image; an absent hand).
    """
    w, h = size
    T = joints.shape[0]
    vis = np.zeros((T, 2 * JOINTS_PER_HAND), dtype=np.int8)
    z = joints[..., 2]
    inside = (z > 0) & np.isfinite(uv).all(-1) & (uv[..., 0] >= -0.5) & (uv[..., 0] < w - 0.5) \
        & (uv[..., 1] >= -0.5) & (uv[..., 1] < h - 0.5)
    # Stop the ray at the front of the joint's own surface: things touching the joint
    # from the side or behind do not hide it.
    dist = np.linalg.norm(joints, axis=-1)
    s_max = np.clip(1.0 - (joint_r + margin_mm) / np.maximum(dist, 1e-6), 0.0, 1.0)
    end = joints * s_max[..., None]  # (T, 42, 3)
    origin = np.zeros(3)
    # Capsules: (T, 42, C)
    dd, _, tt = segment_distance(origin, end[:, :, None, :], parts.cap_a[:, None],
                                 parts.cap_b[:, None])
    rad = parts.cap_ra + (parts.cap_rb - parts.cap_ra) * tt
    hit = dd < rad
    jh = np.repeat([0, 1], JOINTS_PER_HAND)
    jl = np.tile(np.arange(JOINTS_PER_HAND), 2)
    own = (jh[:, None] == parts.cap_hand[None, :])
    capidx = np.where(parts.cap_part == FOREARM, N_BONES, parts.cap_part)
    excl = own & _EXCL_CAP[jl][:, capidx]
    active = parts.present[parts.cap_hand]
    hit &= ~excl[None] & active[None, None, :]
    occluded = hit.any(-1)
    # Palms: the outline's edges as capsules plus a fan of triangles through its centre.
    for hand in range(2):
        if not parts.present[hand]:
            continue
        P = parts.palm[:, hand]  # (T, 7, 3)
        r = parts.palm_r[hand]
        nxt = np.roll(np.arange(PALM_OUTLINE), -1)
        de, _, te = segment_distance(origin, end[:, :, None, :], P[:, None, :, :],
                                     P[:, None, nxt, :])
        rad_e = r + (r[nxt] - r) * te
        phit = (de < rad_e).any(-1)
        c = P.mean(axis=1)  # (T, 3)
        D = end[:, :, None, :]
        tri = _ray_triangle(D, c[:, None, None, :], P[:, None, :, :], P[:, None, nxt, :], 1.0)
        phit |= tri.any(-1)
        mine = (jh == hand) & _EXCL_PALM[jl]
        occluded |= phit & ~mine[None]
    vis[occluded] = OCCLUDED
    vis[~inside] = OUT_OF_VIEW
    for hand in range(2):
        if not parts.present[hand]:
            vis[:, jh == hand] = OUT_OF_VIEW
    return vis
