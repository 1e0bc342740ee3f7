"""hands: the bimanual skeleton, the 38-gesture vocabulary and pose/gesture metrics.

numpy only; this package must never import torch (the runtime depends on it).
"""

from .gestures import (
    GESTURES,
    GROUPS,
    NUM_GESTURES,
    Gesture,
    gesture_by_name,
    gestures_in_group,
    group_of,
)
from .metrics import (
    confusion_matrix,
    error_2d,
    mpjpe,
    pa_mpjpe,
    pck_auc,
    pck_curve,
    per_joint_error,
    procrustes_align,
    top1_accuracy,
)
from .skeleton import (
    BONES,
    FRAME_FEATURES,
    FINGERS,
    HAND_BONES,
    JOINT_NAMES,
    JOINTS_PER_HAND,
    MIDDLE_MCP,
    NUM_HANDS,
    NUM_JOINTS,
    PARENTS,
    WRIST,
    bone_lengths,
    frame_features,
    hand_joints,
    hand_slice,
    normalize_keypoints,
)

__all__ = [
    "BONES", "FINGERS", "FRAME_FEATURES", "HAND_BONES", "JOINT_NAMES", "JOINTS_PER_HAND", "MIDDLE_MCP",
    "NUM_HANDS", "NUM_JOINTS", "PARENTS", "WRIST", "bone_lengths", "frame_features", "hand_joints", "hand_slice",
    "normalize_keypoints",
    "GESTURES", "GROUPS", "NUM_GESTURES", "Gesture", "gesture_by_name", "gestures_in_group",
    "group_of",
    "confusion_matrix", "error_2d", "mpjpe", "pa_mpjpe", "pck_auc", "pck_curve",
    "per_joint_error", "procrustes_align", "top1_accuracy",
]
