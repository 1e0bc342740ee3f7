"""The bimanual 42-joint skeleton: 21 joints per hand in MediaPipe order.

Joint index j in [0, 42): hand = j // 21 (0 left, 1 right), local = j % 21.
Local order: 0 wrist; 1-4 thumb CMC, MCP, IP, TIP; 5-8 index MCP, PIP, DIP,
TIP; 9-12 middle; 13-16 ring; 17-20 pinky (same MCP, PIP, DIP, TIP order).
"""

from __future__ import annotations

import numpy as np

JOINTS_PER_HAND = 21
NUM_HANDS = 2
NUM_JOINTS = JOINTS_PER_HAND * NUM_HANDS
HAND_NAMES = ("left", "right")

# Local (per-hand) indices of the joints the classifier normalises by.
WRIST = 0
MIDDLE_MCP = 9

_FINGER_JOINT_NAMES = {
    "thumb": ("cmc", "mcp", "ip", "tip"),
    "index": ("mcp", "pip", "dip", "tip"),
    "middle": ("mcp", "pip", "dip", "tip"),
    "ring": ("mcp", "pip", "dip", "tip"),
    "pinky": ("mcp", "pip", "dip", "tip"),
}

#: Finger name -> local joint indices (base to tip), wrist excluded.
FINGERS: dict[str, tuple[int, ...]] = {
    finger: tuple(range(1 + 4 * i, 5 + 4 * i))
    for i, finger in enumerate(_FINGER_JOINT_NAMES)
}

LOCAL_JOINT_NAMES: tuple[str, ...] = ("wrist",) + tuple(
    f"{finger}_{part}"
    for finger, parts in _FINGER_JOINT_NAMES.items()
    for part in parts
)

#: 42 names such as "left_wrist", "right_index_tip".
JOINT_NAMES: tuple[str, ...] = tuple(
    f"{hand}_{name}" for hand in HAND_NAMES for name in LOCAL_JOINT_NAMES
)

#: 20 (parent, child) pairs within one hand, local indices; each finger
#: chains from the wrist to its tip.
HAND_BONES: tuple[tuple[int, int], ...] = tuple(
    (WRIST if k == 0 else joints[k - 1], joints[k])
    for joints in FINGERS.values()
    for k in range(len(joints))
)

#: 40 (parent, child) pairs over all 42 joints; right hand = left + 21.
BONES: tuple[tuple[int, int], ...] = tuple(
    (p + h * JOINTS_PER_HAND, c + h * JOINTS_PER_HAND)
    for h in range(NUM_HANDS)
    for p, c in HAND_BONES
)

#: (42,) int parent joint of each joint; -1 for the two wrists.
PARENTS = np.full(NUM_JOINTS, -1, dtype=np.int64)
for _p, _c in BONES:
    PARENTS[_c] = _p
PARENTS.setflags(write=False)
del _p, _c


def _hand_index(hand: str | int) -> int:
    if isinstance(hand, str):
        key = hand.lower()
        if key not in HAND_NAMES:
            raise ValueError(f"hand must be 'left', 'right', 0 or 1, got {hand!r}")
        return HAND_NAMES.index(key)
    # bool is an int subclass but True/False as a hand is almost surely a bug
    if isinstance(hand, (int, np.integer)) and not isinstance(hand, bool) and hand in (0, 1):
        return int(hand)
    raise ValueError(f"hand must be 'left', 'right', 0 or 1, got {hand!r}")


def hand_slice(hand: str | int) -> slice:
    """Slice of the 42-joint axis holding one hand: 'left'/0 or 'right'/1."""
    start = _hand_index(hand) * JOINTS_PER_HAND
    return slice(start, start + JOINTS_PER_HAND)


def hand_joints(hand: str | int) -> np.ndarray:
    """(21,) int global joint indices of one hand: 'left'/0 or 'right'/1."""
    s = hand_slice(hand)
    return np.arange(s.start, s.stop)


def bone_lengths(joints: np.ndarray) -> np.ndarray:
    """Bone lengths of a bimanual pose.

    joints: (..., 42, D) coordinates (D usually 3, mm).
    Returns (..., 40) lengths in the same unit, ordered as BONES.
    """
    joints = np.asarray(joints, dtype=np.float64)
    if joints.ndim < 2 or joints.shape[-2] != NUM_JOINTS:
        raise ValueError(
            f"joints must have shape (..., {NUM_JOINTS}, D), got {joints.shape}"
        )
    parents, children = np.asarray(BONES).T
    return np.linalg.norm(joints[..., children, :] - joints[..., parents, :], axis=-1)


def normalize_keypoints(keypoints: np.ndarray, eps: float = 1e-5) -> np.ndarray:
    """The gesture classifier's input (paper eqs. 6-7), as `model.classifier` computes it.

    keypoints: (..., 2 views, 42, 2) px. Each hand in each view is shifted so its wrist
    (joint 0) is the origin and divided by its palm length (wrist to middle MCP, joint 9).
    Returns (..., 168) float32, ordered view, hand, joint, (u, v).
    """
    kp = np.asarray(keypoints, dtype=np.float32)
    if kp.shape[-3:] != (2, 2 * JOINTS_PER_HAND, 2):
        raise ValueError(f"keypoints: expected (..., 2, 42, 2), got {kp.shape}")
    hands = kp.reshape(kp.shape[:-2] + (2, JOINTS_PER_HAND, 2))
    centred = hands - hands[..., WRIST:WRIST + 1, :]
    palm = np.linalg.norm(centred[..., MIDDLE_MCP:MIDDLE_MCP + 1, :], axis=-1, keepdims=True)
    out = centred / (palm + np.float32(eps))
    return out.reshape(kp.shape[:-3] + (-1,)).astype(np.float32)


#: Length of a `frame_features` vector: the paper's 168 plus 20 numbers of hand placement.
FRAME_FEATURES = 2 * NUM_JOINTS * 2 + 20


def frame_features(keypoints: np.ndarray, confidence: np.ndarray, image_width: float, image_height: float,
                   eps: float = 1e-5) -> np.ndarray:
    """The gesture classifier's frame vectors, as `model.classifier.frame_features` computes them.

    keypoints: (..., 2 views, 42, 2) px in a W x H image; confidence: (..., 2 views, 42).
    Returns (..., 188) float32: normalize_keypoints (168), then wrist offset from the image
    centre / W (view, hand, u/v: 8), wrist of hand 1 - wrist of hand 0 / mean palm / 5
    (view, u/v: 4), log(palm / W + 1e-4) (view, hand: 4), mean confidence (view, hand: 4).
    """
    kp = np.asarray(keypoints, dtype=np.float32)
    conf = np.asarray(confidence, dtype=np.float32)
    if conf.shape != kp.shape[:-1]:
        raise ValueError(f"confidence: expected {kp.shape[:-1]}, got {conf.shape}")
    lead = kp.shape[:-3]
    hands = kp.reshape(lead + (2, NUM_HANDS, JOINTS_PER_HAND, 2))
    wrist = hands[..., WRIST, :]  # (..., view, hand, 2)
    palm = np.linalg.norm(hands[..., MIDDLE_MCP, :] - wrist, axis=-1)  # (..., view, hand)
    centre = np.array([image_width / 2, image_height / 2], np.float32)
    between = (wrist[..., 1, :] - wrist[..., 0, :]) / (palm.mean(-1, keepdims=True) + np.float32(eps)) / 5
    parts = [normalize_keypoints(kp, eps), (wrist - centre) / np.float32(image_width), between,
             np.log(palm / np.float32(image_width) + np.float32(1e-4)),
             conf.reshape(lead + (2, NUM_HANDS, JOINTS_PER_HAND)).mean(-1)]
    return np.concatenate([p.reshape(lead + (-1,)) for p in parts], axis=-1).astype(np.float32)

