"""Motion programs for the 38 gestures, their time warping, and head ego-motion.
(Over 600 lines as one concern: a table of 38 small gesture programs that read best side by side.)

A gesture program maps a *progress* ``u`` in [0, 1] to the pose of both hands (see
:mod:`sim.hand` for the parameters). Time enters only through the time warp, which holds
``u`` still at the start, between strokes and at the end, and moves it through each
stroke with a minimum-jerk profile (slow start, fast middle, slow end). So every
sequence mixes still periods with fast motion, and repetitions differ in speed (stroke
durations), timing (where the holds fall) and amplitude (a factor on each program's
displacements and rotations) without changing what the gesture is.

Left-hand poses are given in mirrored coordinates (as if a right hand, mirrored across
the head's sagittal plane by :func:`sim.hand.forward_kinematics`), so a symmetric
bimanual program uses the same numbers for both hands.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable

import numpy as np

from hands.gestures import GESTURES, NUM_GESTURES

from .hand import HandPose, Participant

__all__ = ["Program", "PROGRAMS", "program_for", "time_warp", "gesture_trajectory",
           "HeadMotion", "head_motion", "FINGER_PRESETS"]

# ---------------------------------------------------------------- finger presets (deg)
# Rows: thumb [opposition, palmar abduction, mcp, ip], then index..pinky
# [abduction, mcp, pip, dip]. The pinch / OK / fist thumbs were fitted so that the thumb
# tip meets the index tip (pinch, OK) or rests on the middle finger (fist).
_FIST_FINGERS = [[0, 85, 100, 60], [0, 88, 100, 60], [0, 90, 100, 60], [0, 90, 100, 60]]
FINGER_PRESETS: dict[str, np.ndarray] = {k: np.array(v, dtype=np.float64) for k, v in {
    "relaxed": [[5, 5, 15, 15], [2, 15, 20, 10], [0, 18, 22, 12], [2, 20, 24, 12],
                [4, 22, 26, 14]],
    "open": [[0, 0, 5, 5], [3, 3, 5, 3], [0, 3, 5, 3], [3, 3, 5, 3], [5, 3, 5, 3]],
    "flat": [[15, 0, 0, 0], [-4, 0, 0, 0], [0, 0, 0, 0], [-4, 0, 0, 0], [-6, 0, 0, 0]],
    "spread": [[-25, 5, 0, 0], [12, 0, 0, 0], [4, 0, 0, 0], [12, 0, 0, 0], [20, 0, 0, 0]],
    "fist": [[40, -20, 50, 45]] + _FIST_FINGERS,
    "point": [[40, -20, 50, 45], [0, 0, 0, 0]] + _FIST_FINGERS[1:],
    "pinch": [[45, 15, 5, 0], [0, 35, 45, 25], [0, 20, 25, 12], [0, 22, 26, 12],
              [0, 24, 28, 14]],
    "ok": [[40, 15, 15, 10], [0, 45, 50, 30], [5, 5, 5, 3], [8, 5, 5, 3], [12, 5, 5, 3]],
    "thumbs_up": [[-10, 0, 0, 0]] + _FIST_FINGERS,
    "l_shape": [[-30, 0, 0, 0], [0, 0, 0, 0]] + _FIST_FINGERS[1:],
    "grip": [[25, 10, 30, 30], [0, 60, 70, 40], [0, 62, 72, 40], [0, 64, 72, 40],
             [0, 66, 72, 40]],
    "cup": [[20, 20, 10, 10], [-3, 30, 25, 15], [0, 30, 25, 15], [-3, 30, 25, 15],
            [-5, 30, 25, 15]],
    "heart": [[-10, 10, 10, 10], [0, 45, 60, 40], [0, 45, 60, 40], [0, 45, 60, 40],
              [0, 45, 60, 40]],
    "cross": [[40, -20, 50, 45], [-2, 10, 10, 5], [24, 18, 10, 5], [0, 90, 100, 60],
              [0, 90, 100, 60]],
    "thumb_tuck": [[75, 30, 40, 45], [3, 3, 5, 3], [0, 3, 5, 3], [3, 3, 5, 3], [5, 3, 5, 3]],
    "mesh": [[-10, 10, 10, 10], [14, 50, 45, 20], [5, 50, 45, 20], [12, 50, 45, 20],
             [18, 50, 45, 20]],
}.items()}

# Rest pose of the right hand in the head frame: right of centre, below eye level,
# ~38 cm ahead; fingers tipped forward 30 deg and leaning slightly inward.
REST_POS = np.array([90.0, 70.0, 380.0])
REST_EULER = np.array([0.0, 30.0, -8.0, 0.0])
# Where an idle (absent) hand waits: below and outside the field of view.
AWAY_POS = np.array([170.0, 420.0, 260.0])


# ---------------------------------------------------------------- shape helpers

def ease(u: np.ndarray, a: float, b: float) -> np.ndarray:
    """Smoothstep from 0 at ``u <= a`` to 1 at ``u >= b``; (T,)."""
    x = np.clip((u - a) / (b - a), 0.0, 1.0)
    return x * x * (3.0 - 2.0 * x)


def there_back(u: np.ndarray, a: float = 0.0, m: float = 0.5, b: float = 1.0) -> np.ndarray:
    """0 -> 1 over [a, m], 1 -> 0 over [m, b]; (T,)."""
    return ease(u, a, m) - ease(u, m, b)


def osc(u: np.ndarray, cycles: float, a: float = 0.0, b: float = 1.0) -> np.ndarray:
    """``sin`` of ``cycles`` periods over [a, b], zero outside; (T,)."""
    x = np.clip((u - a) / (b - a), 0.0, 1.0)
    return np.sin(2.0 * np.pi * cycles * x)


def _blend(u: np.ndarray, p0, p1, w: np.ndarray) -> np.ndarray:
    """(T, ...) trajectory from constant arrays p0, p1 blended by w (T,)."""
    p0, p1 = np.asarray(p0, dtype=np.float64), np.asarray(p1, dtype=np.float64)
    shape = (len(u),) + np.broadcast_shapes(p0.shape, p1.shape)
    w = w.reshape((len(u),) + (1,) * (len(shape) - 1))
    return np.broadcast_to(p0 + (p1 - p0) * w, shape).copy()


def _const(u: np.ndarray, value) -> np.ndarray:
    value = np.asarray(value, dtype=np.float64)
    return np.broadcast_to(value, (len(u),) + value.shape).copy()


def _fingers(u, name: str) -> np.ndarray:
    return _const(u, FINGER_PRESETS[name])


def _morph(u, a: str, b: str, w) -> np.ndarray:
    return _blend(u, FINGER_PRESETS[a], FINGER_PRESETS[b], w)


def _pose(u, pos=None, euler=None, fingers=None, d_pos=None, d_euler=None) -> HandPose:
    """A HandPose from optional constant bases plus (T, k) offsets."""
    p = _const(u, REST_POS if pos is None else pos)
    e = _const(u, REST_EULER if euler is None else euler)
    if d_pos is not None:
        p = p + d_pos
    if d_euler is not None:
        e = e + d_euler
    f = _fingers(u, "relaxed") if fingers is None else fingers
    return HandPose(pos=p, euler=e, fingers=f, present=True)


def _absent(u) -> HandPose:
    return HandPose(pos=_const(u, AWAY_POS), euler=_const(u, REST_EULER),
                    fingers=_fingers(u, "relaxed"), present=False)


def _vec(*cols) -> np.ndarray:
    """Stack per-axis (T,) arrays (or scalars) into (T, k)."""
    T = max(np.size(c) for c in cols)
    return np.stack([np.broadcast_to(np.asarray(c, dtype=np.float64), (T,)) for c in cols], -1)


# ---------------------------------------------------------------- programs

@dataclasses.dataclass(frozen=True)
class Program:
    """A gesture's motion: ``fn(u (T,), amp) -> (right HandPose, left HandPose)``.

    strokes: the values of ``u`` where each stroke ends (increasing, last 1.0); the time
    warp holds ``u`` between strokes. motion_s: nominal total stroke time in seconds at
    speed 1.
    """

    name: str
    fn: Callable[[np.ndarray, float], tuple[HandPose, HandPose]]
    strokes: tuple[float, ...] = (0.5, 1.0)
    motion_s: float = 0.65


PROGRAMS: dict[str, Program] = {}


def _program(name: str, strokes=(0.5, 1.0), motion_s: float = 0.65):
    def deco(fn):
        PROGRAMS[name] = Program(name, fn, tuple(strokes), motion_s)
        return fn
    return deco


# -- single hand (right unless named left; the other hand is out of view)

@_program("swipe_left")
def _swipe_left(u, a):
    w = there_back(u)
    d = _vec(60 - 200 * a * w, -15 * np.sin(np.pi * w), 0)
    return _pose(u, euler=[-75, 10, 0, 0], fingers=_fingers(u, "flat"), d_pos=d), _absent(u)


@_program("swipe_right")
def _swipe_right(u, a):
    w = there_back(u)
    d = _vec(-110 + 200 * a * w, -15 * np.sin(np.pi * w), 0)
    return _pose(u, euler=[75, 10, 0, 0], fingers=_fingers(u, "flat"), d_pos=d), _absent(u)


@_program("swipe_up")
def _swipe_up(u, a):
    w = there_back(u)
    d = _vec(-20 * w, 50 - 170 * a * w, -20 * w)
    return _pose(u, euler=[0, 80, -5, 180], fingers=_fingers(u, "flat"), d_pos=d), _absent(u)


@_program("swipe_down")
def _swipe_down(u, a):
    w = there_back(u)
    d = _vec(-10 * w, -90 + 160 * a * w, 10 * w)
    return _pose(u, euler=[0, 80, -5, 0], fingers=_fingers(u, "flat"), d_pos=d), _absent(u)


@_program("pinch")
def _pinch(u, a):
    w = there_back(u)
    d_e = _vec(0, 10 * a * w, 0, 0)
    return (_pose(u, euler=[25, 35, -10, 20], fingers=_morph(u, "open", "pinch", w),
                  d_pos=_vec(0, 0, 20 * a * w), d_euler=d_e), _absent(u))


@_program("spread_fingers")
def _spread(u, a):
    f = _blend(u, FINGER_PRESETS["fist"], FINGER_PRESETS["spread"], ease(u, 0.0, 0.5))
    f = f + (FINGER_PRESETS["relaxed"] - FINGER_PRESETS["spread"]) * ease(u, 0.5, 1.0)[:, None, None]
    d_e = _vec(0, -15 * a * ease(u, 0.0, 0.5), 0, 15 * a * there_back(u))
    return _pose(u, fingers=f, d_euler=d_e), _absent(u)


@_program("point_forward", strokes=(0.3, 0.7, 1.0), motion_s=0.8)
def _point_forward(u, a):
    f = _blend(u, FINGER_PRESETS["relaxed"], FINGER_PRESETS["point"],
               ease(u, 0.0, 0.3) - ease(u, 0.7, 1.0))
    jab = there_back(u, 0.3, 0.5, 0.7)
    d = _vec(-10 * jab, -10 * jab, 90 * a * jab)
    return _pose(u, euler=[0, 55, -5, 0], fingers=f, d_pos=d), _absent(u)


@_program("thumbs_up")
def _thumbs_up(u, a):
    w = there_back(u)
    f = _morph(u, "relaxed", "thumbs_up", w)
    d_e = _vec(0, -25 * w, 85 * w, 0)
    return _pose(u, fingers=f, d_euler=d_e, d_pos=_vec(0, -25 * a * w, 0)), _absent(u)


def _wave_pose(u, a):
    s = osc(u, 2.0) * ease(u, 0.0, 0.1) * (1 - ease(u, 0.9, 1.0))
    d_e = _vec(0, 0, 24 * a * s, 0)
    d = _vec(20 * a * s, -40 * ease(u, 0, 0.1), 0)
    return _pose(u, euler=[0, 5, -5, 0], fingers=_fingers(u, "open"), d_pos=d, d_euler=d_e)


@_program("wave", strokes=(1.0,), motion_s=1.0)
def _wave(u, a):
    return _wave_pose(u, a), _absent(u)


def _circle(u, a, sign):
    phi = sign * 2.0 * np.pi * 1.25 * u
    r = 35.0 * a
    d = _vec(r * (np.cos(phi) - 1.0), r * np.sin(phi), 0)
    return _pose(u, euler=[0, 50, -5, 0], fingers=_fingers(u, "point"), d_pos=d), _absent(u)


@_program("rotate_clockwise", strokes=(1.0,), motion_s=0.95)
def _rot_cw(u, a):
    return _circle(u, a, 1.0)  # increasing angle with image y down is clockwise


@_program("rotate_counterclockwise", strokes=(1.0,), motion_s=0.95)
def _rot_ccw(u, a):
    return _circle(u, a, -1.0)


@_program("ok_sign")
def _ok(u, a):
    w = there_back(u)
    d_e = _vec(35 * a * w, -10 * w, 0, 25 * w)
    return _pose(u, fingers=_morph(u, "relaxed", "ok", w), d_euler=d_e), _absent(u)


@_program("left_hand_wave", strokes=(1.0,), motion_s=1.0)
def _left_wave(u, a):
    return _absent(u), _wave_pose(u, a)


@_program("left_hand_grab")
def _left_grab(u, a):
    w = there_back(u)
    return _absent(u), _pose(u, euler=[0, 40, -8, 0], fingers=_morph(u, "open", "fist", w),
                             d_pos=_vec(-10 * w, -10 * w, 50 * a * w))


# -- bimanual without occlusion: both hands, symmetric in mirrored coordinates

def _both(p: HandPose) -> tuple[HandPose, HandPose]:
    return p, HandPose(p.pos.copy(), p.euler.copy(), p.fingers.copy(), p.present)


@_program("clap", strokes=(1.0,), motion_s=0.9)
def _clap(u, a):
    c = 0.5 * (1.0 - np.cos(4.0 * np.pi * u))  # two claps
    x = 125.0 - (125.0 - 22.0) * np.minimum(1.0, a) * c
    return _both(_pose(u, pos=[0, 40, 370], euler=[-80, 20, 0, 0],
                       fingers=_fingers(u, "flat"), d_pos=_vec(x, 0, 0)))


@_program("zoom_in")
def _zoom_in(u, a):
    w = there_back(u)
    return _both(_pose(u, pos=[45, 50, 380], euler=[-20, 35, -15, 0],
                       fingers=_morph(u, "relaxed", "spread", w),
                       d_pos=_vec(125 * a * w, -10 * w, 0)))


@_program("zoom_out")
def _zoom_out(u, a):
    w = there_back(u)
    return _both(_pose(u, pos=[170, 50, 380], euler=[-20, 35, -15, 0],
                       fingers=_morph(u, "spread", "relaxed", w),
                       d_pos=_vec(-120 * a * w, 10 * w, 0)))


@_program("steering_wheel", strokes=(0.5, 1.0), motion_s=0.9)
def _steering(u, a):
    th = np.radians(38.0 * a) * (ease(u, 0.0, 0.5) - 2 * ease(u, 0.5, 0.85) + ease(u, 0.85, 1.0))
    r = 135.0
    right = _pose(u, pos=[0, 60, 390], euler=[-40, 40, 0, 0], fingers=_fingers(u, "grip"),
                  d_pos=_vec(r * np.cos(th), r * np.sin(th), 0),
                  d_euler=_vec(0, 0, np.degrees(th), 0))
    left = _pose(u, pos=[0, 60, 390], euler=[-40, 40, 0, 0], fingers=_fingers(u, "grip"),
                 d_pos=_vec(r * np.cos(-th), r * np.sin(-th), 0),
                 d_euler=_vec(0, 0, -np.degrees(th), 0))
    return right, left


@_program("photo_frame")
def _photo_frame(u, a):
    w = there_back(u)
    right = _pose(u, fingers=_morph(u, "relaxed", "l_shape", w),
                  d_pos=_vec(30 * a * w, -60 * a * w, 20 * w), d_euler=_vec(0, -20 * w, -15 * w, 0))
    left = _pose(u, fingers=_morph(u, "relaxed", "l_shape", w),
                 d_pos=_vec(20 * a * w, 40 * a * w, 20 * w), d_euler=_vec(0, -20 * w, 25 * w, 0))
    return right, left


@_program("push_both_palms")
def _push(u, a):
    w = there_back(u)
    return _both(_pose(u, pos=[85, 40, 320], euler=[0, 0, -5, 0],
                       fingers=_morph(u, "relaxed", "flat", w),
                       d_pos=_vec(0, -10 * w, 170 * a * w), d_euler=_vec(0, -20 * w, 0, 0)))


@_program("double_thumbs_up", strokes=(0.4, 1.0), motion_s=0.8)
def _double_thumbs(u, a):
    w = ease(u, 0.0, 0.4) - ease(u, 0.85, 1.0)
    bounce = osc(u, 2.0, 0.4, 0.85)
    return _both(_pose(u, fingers=_morph(u, "relaxed", "thumbs_up", w),
                       d_euler=_vec(0, -25 * w, 85 * w, 0),
                       d_pos=_vec(0, -20 * w + 18 * a * bounce, 0)))


@_program("raise_both_hands")
def _raise(u, a):
    y = 250.0 - 250.0 * np.minimum(a, 1.1) * ease(u, 0.0, 0.5) + 140.0 * ease(u, 0.5, 1.0)
    return _both(_pose(u, pos=[100, 0, 400], euler=[0, 10, -5, 0], fingers=_fingers(u, "open"),
                       d_pos=_vec(0, y, 0)))


@_program("mirror_wave", strokes=(1.0,), motion_s=1.0)
def _mirror_wave(u, a):
    return _both(_wave_pose(u, a))


@_program("double_swipe_down")
def _double_swipe_down(u, a):
    w = there_back(u)
    return _both(_pose(u, pos=[95, -20, 390], euler=[0, 80, -5, 0], fingers=_fingers(u, "flat"),
                       d_pos=_vec(0, 160 * a * w, 0)))


# -- self-occlusion (right hand)

@_program("palm_flip")
def _palm_flip(u, a):
    w = there_back(u)
    return _pose(u, euler=[0, 70, -5, 180], fingers=_fingers(u, "open"),
                 d_euler=_vec(0, 0, 0, -180 * min(1.0, a) * w)), _absent(u)


@_program("fist_rotate", strokes=(0.5, 1.0), motion_s=0.8)
def _fist_rotate(u, a):
    r = 75 * a * (ease(u, 0.0, 0.5) - 1.6 * ease(u, 0.5, 0.85) + 0.6 * ease(u, 0.85, 1.0))
    return _pose(u, euler=[0, 40, -5, 0], fingers=_fingers(u, "fist"),
                 d_euler=_vec(0, 0, 0, r)), _absent(u)


@_program("hand_edge_chop")
def _chop(u, a):
    w = there_back(u)
    return _pose(u, pos=[70, 10, 390], euler=[-88, 20, 0, 0], fingers=_fingers(u, "flat"),
                 d_pos=_vec(0, 120 * a * w, 0), d_euler=_vec(0, 45 * w, 0, 0)), _absent(u)


@_program("cross_fingers")
def _cross(u, a):
    w = there_back(u)
    return _pose(u, euler=[30, 30, -8, 0], fingers=_morph(u, "relaxed", "cross", w),
                 d_euler=_vec(10 * a * w, 0, 0, 0)), _absent(u)


@_program("thumb_tuck")
def _thumb_tuck(u, a):
    w = there_back(u)
    return _pose(u, euler=[-10, 20, -8, 0], fingers=_morph(u, "open", "thumb_tuck", w),
                 d_euler=_vec(-10 * a * w, 0, 0, 0)), _absent(u)


@_program("finger_count_sideways", strokes=(0.65, 1.0), motion_s=1.0)
def _count(u, a):
    f = _fingers(u, "fist")
    for k, (s0, s1) in enumerate(((0.05, 0.2), (0.2, 0.35), (0.35, 0.5), (0.5, 0.65)), 1):
        w = ease(u, s0, s1) - ease(u, 0.8, 1.0)
        f[:, k] = f[:, k] + (FINGER_PRESETS["open"][k] - f[:, k]) * w[:, None]
    return _pose(u, euler=[70, 20, -5, 0], fingers=f,
                 d_pos=_vec(0, -20 * a * ease(u, 0, 0.65), 0)), _absent(u)


@_program("knock", strokes=(1.0,), motion_s=0.9)
def _knock(u, a):
    raps = np.maximum(0.0, osc(u, 3.0, 0.05, 0.95)) ** 2
    return _pose(u, euler=[0, 75, -5, 0], fingers=_fingers(u, "fist"),
                 d_pos=_vec(0, -10 * raps, 45 * a * raps), d_euler=_vec(0, 15 * raps, 0, 0)), _absent(u)


# -- mutual occlusion (one hand hides part of the other)

@_program("interlock_fingers")
def _interlock(u, a):
    w = there_back(u)
    mesh = _morph(u, "spread", "mesh", ease(u, 0.3, 0.5) - ease(u, 0.5, 0.7))
    right = _pose(u, pos=[125, 45, 375], euler=[-45, 55, -30, 0], fingers=mesh,
                  d_pos=_vec(-100 * min(a, 1.05) * w, 0, 0))
    left = _pose(u, pos=[125, 45, 395], euler=[-45, 55, -30, 0], fingers=mesh.copy(),
                 d_pos=_vec(-100 * min(a, 1.05) * w, 0, 0))
    return right, left


@_program("fist_behind_palm")
def _fist_behind(u, a):
    w = there_back(u)
    left = _pose(u, pos=[15, 40, 360], euler=[0, 15, 5, 0], fingers=_fingers(u, "open"),
                 d_pos=_vec(0, -5 * w, 0))
    right = _pose(u, pos=[160, 60, 450], euler=[0, 40, -5, 0], fingers=_fingers(u, "fist"),
                  d_pos=_vec(-150 * min(a, 1.05) * w, -15 * w, 0))
    return right, left


@_program("hand_over_hand")
def _hand_over_hand(u, a):
    w = there_back(u)
    left = _pose(u, pos=[20, 60, 410], euler=[0, 45, 0, 0], fingers=_fingers(u, "flat"))
    right = _pose(u, pos=[170, 50, 380], euler=[0, 45, -5, 0], fingers=_fingers(u, "flat"),
                  d_pos=_vec(-210 * a * w, -10 * np.sin(np.pi * w), 0))
    return right, left


@_program("cross_wrists")
def _cross_wrists(u, a):
    w = there_back(u)
    right = _pose(u, pos=[110, 70, 350], euler=[0, 25, 15, 0], fingers=_fingers(u, "relaxed"),
                  d_pos=_vec(-150 * a * w, 0, 0), d_euler=_vec(0, 0, 15 * w, 0))
    left = _pose(u, pos=[110, 80, 400], euler=[0, 25, 15, 0], fingers=_fingers(u, "relaxed"),
                 d_pos=_vec(-150 * a * w, 0, 0), d_euler=_vec(0, 0, 15 * w, 0))
    return right, left


@_program("cup_hands")
def _cup(u, a):
    w = there_back(u)
    # Palms up, pinky edges meeting past each other: the nearer right hand hides the
    # left hand's ulnar edge.
    right = _pose(u, pos=[130, 60, 370], euler=[-10, 65, 0, 180], fingers=_fingers(u, "cup"),
                  d_pos=_vec(-120 * min(a, 1.05) * w, -15 * w, 0))
    left = _pose(u, pos=[130, 60, 388], euler=[-10, 65, 0, 180], fingers=_fingers(u, "cup"),
                 d_pos=_vec(-120 * min(a, 1.05) * w, -15 * w, 0))
    return right, left


@_program("rub_palms", strokes=(0.2, 0.85, 1.0), motion_s=1.1)
def _rub(u, a):
    s = osc(u, 3.0, 0.2, 0.85)
    come = ease(u, 0.0, 0.2) - ease(u, 0.85, 1.0)
    # Right hand farther, palm toward the cameras; left hand nearer, back toward them:
    # palms pressed together, the near hand hides most of the far one.
    right = _pose(u, pos=[20, 40, 420], euler=[0, 10, -5, 180], fingers=_fingers(u, "flat"),
                  d_pos=_vec(60 * (1 - come), 25 * a * s, 0))
    left = _pose(u, pos=[10, 40, 395], euler=[0, 10, -5, 0], fingers=_fingers(u, "flat"),
                 d_pos=_vec(60 * (1 - come), -25 * a * s, 0))
    return right, left


@_program("heart_shape")
def _heart(u, a):
    w = there_back(u)
    right = _pose(u, pos=[120, 40, 380], euler=[-10, 20, -35, 0],
                  fingers=_morph(u, "relaxed", "heart", w),
                  d_pos=_vec(-90 * min(a, 1.05) * w, -15 * w, 0), d_euler=_vec(0, 0, -10 * w, 0))
    left = _pose(u, pos=[120, 40, 392], euler=[-10, 20, -35, 0],
                 fingers=_morph(u, "relaxed", "heart", w),
                 d_pos=_vec(-90 * min(a, 1.05) * w, -15 * w, 0), d_euler=_vec(0, 0, -10 * w, 0))
    return right, left


if len(PROGRAMS) != NUM_GESTURES or set(PROGRAMS) != {g.name for g in GESTURES}:
    raise RuntimeError("every gesture of hands.gestures needs exactly one motion program")


def program_for(gesture: int | str) -> Program:
    """The motion program of a gesture given by label index or name."""
    name = GESTURES[int(gesture)].name if not isinstance(gesture, str) else gesture
    return PROGRAMS[name]


# ---------------------------------------------------------------- time warp

def time_warp(t_s: np.ndarray, duration_s: float, strokes: tuple[float, ...],
              stroke_s: np.ndarray, holds_s: np.ndarray) -> np.ndarray:
    """Progress u (T,) in [0, 1] at times t_s (T,) seconds.

    strokes (K,): u at the end of each stroke; stroke_s (K,): stroke durations;
    holds_s (K + 1,): hold before the first stroke, between strokes and after the last
    (their sum with stroke_s should be duration_s; any remainder extends the last hold).
    Within a stroke u follows the minimum-jerk profile ``10 s^3 - 15 s^4 + 6 s^5``.
    """
    t = np.asarray(t_s, dtype=np.float64)
    u = np.zeros_like(t)
    start = float(holds_s[0])
    u0 = 0.0
    for k, u1 in enumerate(strokes):
        s = np.clip((t - start) / stroke_s[k], 0.0, 1.0)
        prof = s ** 3 * (10.0 - 15.0 * s + 6.0 * s * s)
        u = np.where(t >= start, u0 + (u1 - u0) * prof, u)
        start += float(stroke_s[k]) + float(holds_s[k + 1])
        u0 = u1
    return u


# ---------------------------------------------------------------- one trajectory

def _drift(rng: np.random.Generator, t_s: np.ndarray, shape: tuple, amp: float,
           f_lo: float = 0.25, f_hi: float = 1.5, n: int = 3) -> np.ndarray:
    """Smooth random drift (T,) + shape: a sum of n sinusoids per component."""
    f = rng.uniform(f_lo, f_hi, (n,) + shape)
    ph = rng.uniform(0.0, 2.0 * np.pi, (n,) + shape)
    a = rng.uniform(0.4, 1.0, (n,) + shape) * amp / np.sqrt(n)
    tt = t_s.reshape((-1,) + (1,) * (len(shape) + 1))
    return np.sum(a * np.sin(2.0 * np.pi * f * tt + ph), axis=1)


@dataclasses.dataclass(frozen=True)
class MotionStyle:
    """What varies between repetitions: drawn once per sequence by :func:`draw_style`.

    amplitude, speed: factors; stroke_s (K,) and holds_s (K + 1,) seconds; pos_jitter
    (2, 3) mm and euler_jitter (2, 4) deg per hand; finger_jitter (2, 5, 4) deg.
    """

    amplitude: float
    speed: float
    stroke_s: np.ndarray
    holds_s: np.ndarray
    pos_jitter: np.ndarray
    euler_jitter: np.ndarray
    finger_jitter: np.ndarray
    drift_seed: int


def draw_style(rng: np.random.Generator, prog: Program, who: Participant,
               duration_s: float) -> MotionStyle:
    """Random speed, amplitude and timing of one repetition of ``prog`` by ``who``."""
    amp = float(np.clip(who.amplitude * rng.uniform(0.8, 1.2), 0.7, 1.3))
    speed = float(np.clip(who.speed * rng.uniform(0.75, 1.3), 0.6, 1.7))
    k = len(prog.strokes)
    widths = np.diff(np.concatenate([[0.0], prog.strokes]))
    stroke_s = prog.motion_s / speed * widths / widths.sum() * rng.uniform(0.85, 1.15, k)
    # Strokes take at most 80 % of the sequence so that still periods always remain.
    budget = 0.8 * duration_s
    if stroke_s.sum() > budget:
        stroke_s *= budget / stroke_s.sum()
    holds = rng.dirichlet(np.full(k + 1, 2.0)) * (duration_s - stroke_s.sum())
    return MotionStyle(
        amplitude=amp, speed=speed, stroke_s=stroke_s, holds_s=holds,
        pos_jitter=rng.normal(0.0, [8.0, 8.0, 18.0], (2, 3)),
        euler_jitter=rng.normal(0.0, [6.0, 5.0, 4.0, 6.0], (2, 4)),
        finger_jitter=rng.normal(0.0, 3.0, (2, 5, 4)),
        drift_seed=int(rng.integers(2 ** 31)))


def gesture_trajectory(gesture: int | str, who: Participant, style: MotionStyle,
                       t_s: np.ndarray, duration_s: float) -> tuple[HandPose, HandPose]:
    """Poses of (right, left) hand at times t_s (T,) s for one repetition.

    Adds the participant's rest offset, the repetition's jitter and a slow physiological
    drift (a few mm, a few degrees) so that "still" periods are slow, not frozen. The
    drift depends only on ``style.drift_seed`` and ``t_s``, so any sampling of the same
    repetition sees the same continuous motion.
    """
    prog = program_for(gesture)
    t_s = np.asarray(t_s, dtype=np.float64)
    u = time_warp(t_s, duration_s, prog.strokes, style.stroke_s, style.holds_s)
    right, left = prog.fn(u, style.amplitude)
    out = []
    for h, pose in enumerate((right, left)):
        rng = np.random.default_rng([style.drift_seed, h])
        if pose.present:
            pos = pose.pos + np.asarray(who.rest_offset) + style.pos_jitter[h] \
                + _drift(rng, t_s, (3,), 4.0)
            euler = pose.euler + style.euler_jitter[h] + _drift(rng, t_s, (4,), 2.0)
            fingers = pose.fingers + style.finger_jitter[h] + _drift(rng, t_s, (5, 4), 2.0)
            fingers = np.clip(fingers, -35.0, 110.0)
        else:
            pos, euler, fingers = pose.pos, pose.euler, pose.fingers
        out.append(HandPose(pos=pos, euler=euler, fingers=fingers, present=pose.present))
    return out[0], out[1]


# ---------------------------------------------------------------- head ego-motion

@dataclasses.dataclass(frozen=True)
class HeadMotion:
    """Ego-motion of the head: smooth drift plus at most one quick turn.

    drift_seed: seeds the drift; drift_deg: its amplitude; turn (yaw, pitch) deg of the
    quick turn (0 for none), turn_t0 / turn_s its start and duration in seconds, and
    turn_back whether it returns before the end. pivot: the neck, mm in H.
    """

    drift_seed: int
    drift_deg: float
    turn_deg: tuple
    turn_t0: float
    turn_s: float
    turn_back: bool
    pivot: tuple = (0.0, 120.0, -90.0)


def head_motion(rng: np.random.Generator, duration_s: float, still: bool = False) -> HeadMotion:
    """Draw one sequence's head motion (``still=True``: none at all)."""
    if still:
        return HeadMotion(0, 0.0, (0.0, 0.0), 0.0, 1.0, False)
    turn = rng.random() < 0.5
    ang = rng.uniform(2.0, 6.0) * (rng.choice([-1, 1]))
    pitch = rng.uniform(-2.0, 2.0)
    turn_s = rng.uniform(0.2, 0.4)
    return HeadMotion(int(rng.integers(2 ** 31)), float(rng.uniform(0.3, 1.0)),
                      (float(ang), float(pitch)) if turn else (0.0, 0.0),
                      float(rng.uniform(0.0, max(0.0, duration_s - turn_s))), float(turn_s),
                      bool(rng.random() < 0.5))


def head_pose(motion: HeadMotion, t_s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Head rotation (T, 3, 3) and position (T, 3) mm of frame H in the world at t_s.

    The world is H at rest. Rotation is yaw-pitch-roll about the neck pivot.
    """
    from .hand import _rot_x, _rot_y, _rot_z

    t_s = np.asarray(t_s, dtype=np.float64)
    if motion.drift_deg > 0:
        ang = _drift(np.random.default_rng(motion.drift_seed), t_s, (3,), motion.drift_deg,
                     0.15, 0.8)
    else:
        ang = np.zeros((len(t_s), 3))
    if motion.turn_deg != (0.0, 0.0):
        s = np.clip((t_s - motion.turn_t0) / motion.turn_s, 0.0, 1.0)
        w = s ** 3 * (10.0 - 15.0 * s + 6.0 * s * s)
        if motion.turn_back:
            s2 = np.clip((t_s - motion.turn_t0 - 2.5 * motion.turn_s) / (1.5 * motion.turn_s),
                         0.0, 1.0)
            w = w - s2 ** 3 * (10.0 - 15.0 * s2 + 6.0 * s2 * s2)
        ang[:, 0] += motion.turn_deg[0] * w
        ang[:, 1] += motion.turn_deg[1] * w
    a = np.radians(ang)
    R = _rot_y(a[:, 0]) @ _rot_x(a[:, 1]) @ _rot_z(a[:, 2])
    pivot = np.asarray(motion.pivot)
    # X_world = R X_H + c with the pivot fixed: c = pivot - R pivot.
    c = pivot - R @ pivot
    return R, c
