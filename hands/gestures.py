"""The 38-gesture vocabulary and its four interaction groups.

The paper splits its 38 classes into single-hand interaction, bimanual
interaction without occlusion, self-occlusion and mutual occlusion, but does
not list the classes. The names below are this project's own: synthetic
motions that the simulator can render and whose group follows from how the
hands overlap in the egocentric view.
"""

from __future__ import annotations

import difflib
from dataclasses import dataclass

GROUPS: tuple[str, ...] = ("single_hand", "bimanual", "self_occlusion", "mutual_occlusion")
HANDS = ("left", "right", "both")


@dataclass(frozen=True)
class Gesture:
    """One gesture class: its label index, snake_case name, group and hands."""

    index: int
    name: str
    group: str
    hands: str  # 'left' | 'right' | 'both'
    description: str

    def __post_init__(self) -> None:
        if self.group not in GROUPS:
            raise ValueError(f"group must be one of {GROUPS}, got {self.group!r}")
        if self.hands not in HANDS:
            raise ValueError(f"hands must be one of {HANDS}, got {self.hands!r}")


# (name, group, hands, description); the position in this list is the label.
_TABLE: tuple[tuple[str, str, str, str], ...] = (
    # single-hand: one hand moves in free space, the other stays out of view
    ("swipe_left", "single_hand", "right", "open palm sweeps right to left"),
    ("swipe_right", "single_hand", "right", "open palm sweeps left to right"),
    ("swipe_up", "single_hand", "right", "open palm sweeps upwards"),
    ("swipe_down", "single_hand", "right", "open palm sweeps downwards"),
    ("pinch", "single_hand", "right", "thumb and index tips close and reopen"),
    ("spread_fingers", "single_hand", "right", "closed hand opens to a wide spread"),
    ("point_forward", "single_hand", "right", "index extends and jabs away from the head"),
    ("thumbs_up", "single_hand", "right", "fist with the thumb raised"),
    ("wave", "single_hand", "right", "raised open palm rocks side to side"),
    ("rotate_clockwise", "single_hand", "right", "index tip draws a clockwise circle"),
    ("rotate_counterclockwise", "single_hand", "right", "index tip draws a counter-clockwise circle"),
    ("ok_sign", "single_hand", "right", "thumb and index form a ring, other fingers up"),
    ("left_hand_wave", "single_hand", "left", "raised left palm rocks side to side"),
    ("left_hand_grab", "single_hand", "left", "left hand closes into a fist and reopens"),
    # bimanual without occlusion: both hands move, never overlapping
    ("clap", "bimanual", "both", "palms meet in front of the chest and part"),
    ("zoom_in", "bimanual", "both", "both hands move apart horizontally"),
    ("zoom_out", "bimanual", "both", "both hands move together horizontally"),
    ("steering_wheel", "bimanual", "both", "hands grip an imaginary wheel and turn it"),
    ("photo_frame", "bimanual", "both", "thumbs and index fingers form a rectangle"),
    ("push_both_palms", "bimanual", "both", "both open palms push away from the head"),
    ("double_thumbs_up", "bimanual", "both", "both fists with thumbs raised"),
    ("raise_both_hands", "bimanual", "both", "both open hands rise from below the view"),
    ("mirror_wave", "bimanual", "both", "both palms wave in mirrored phase"),
    ("double_swipe_down", "bimanual", "both", "both palms sweep downwards together"),
    # self-occlusion: a hand hides part of itself from the cameras
    ("palm_flip", "self_occlusion", "right", "hand turns from palm-up to palm-down"),
    ("fist_rotate", "self_occlusion", "right", "closed fist turns about the forearm"),
    ("hand_edge_chop", "self_occlusion", "right", "flat hand edge-on to the cameras chops down"),
    ("cross_fingers", "self_occlusion", "right", "middle finger crosses over the index"),
    ("thumb_tuck", "self_occlusion", "right", "thumb folds behind the palm"),
    ("finger_count_sideways", "self_occlusion", "right", "fingers extend one by one, hand side-on"),
    ("knock", "self_occlusion", "right", "knuckles rap forward, fingers hidden"),
    # mutual occlusion: one hand hides part of the other
    ("interlock_fingers", "mutual_occlusion", "both", "fingers of both hands mesh together"),
    ("fist_behind_palm", "mutual_occlusion", "both", "one fist moves behind the other open palm"),
    ("hand_over_hand", "mutual_occlusion", "both", "one palm slides across the back of the other"),
    ("cross_wrists", "mutual_occlusion", "both", "forearms cross so the wrists overlap"),
    ("cup_hands", "mutual_occlusion", "both", "palms cup together as if holding water"),
    ("rub_palms", "mutual_occlusion", "both", "palms press together and slide"),
    ("heart_shape", "mutual_occlusion", "both", "thumbs and curled fingers meet in a heart"),
)

GESTURES: tuple[Gesture, ...] = tuple(
    Gesture(i, name, group, hands, desc) for i, (name, group, hands, desc) in enumerate(_TABLE)
)
NUM_GESTURES = 38
if len(GESTURES) != NUM_GESTURES:  # pragma: no cover - guards edits to _TABLE
    raise RuntimeError(f"vocabulary has {len(GESTURES)} gestures, expected {NUM_GESTURES}")

_BY_NAME = {g.name: g for g in GESTURES}


def gesture_by_name(name: str) -> Gesture:
    """The gesture called `name`; KeyError naming the closest names if unknown."""
    try:
        return _BY_NAME[name]
    except KeyError:
        close = difflib.get_close_matches(str(name), _BY_NAME, n=3, cutoff=0.5)
        hint = f"; did you mean {', '.join(close)}?" if close else ""
        raise KeyError(f"unknown gesture {name!r}{hint}") from None


def gestures_in_group(group: str) -> tuple[Gesture, ...]:
    """All gestures of one group, in label order."""
    if group not in GROUPS:
        raise ValueError(f"group must be one of {GROUPS}, got {group!r}")
    return tuple(g for g in GESTURES if g.group == group)


def group_of(index: int) -> str:
    """Group name of the gesture with label `index` in [0, 38)."""
    if isinstance(index, bool) or not 0 <= int(index) < NUM_GESTURES or int(index) != index:
        raise ValueError(f"index must be an integer in [0, {NUM_GESTURES}), got {index!r}")
    return GESTURES[int(index)].group
