"""Kinematic model of two hands: 21 joints each in MediaPipe order, per-participant sizes.

Frames and units (millimetres, degrees in parameters, radians inside):

* **Hand-local frame** of a *right* hand: origin at the wrist joint, ``+x`` radial (toward
  the thumb), ``+y`` distal (toward the fingers), ``+z = x x y`` palmar (out of the palm).
* **Head frame** ``H``: origin midway between the two cameras, axes those of the left
  camera at rest (x right, y down, z forward). Hands are posed in ``H``.
* A left hand is a mirrored right hand: its pose is given *as if* it were a right hand and
  the resulting points are mirrored across the head's sagittal plane (``x -> -x``). So a
  symmetric bimanual gesture uses the same parameters for both hands.

Pose parameters per hand and time step (arrays with a leading time axis ``T``):

* ``pos (T, 3)`` wrist in ``H``, mm;
* ``euler (T, 4)`` degrees ``[yaw, pitch, tilt, roll]``: yaw about the head's vertical
  axis (positive turns the palm normal toward +x), pitch about its lateral axis (positive
  tips the fingers forward, away from the head), tilt about the view axis (positive leans
  the fingers toward +x in the image), roll about the hand's own long axis (pronation;
  180 shows the palm to the cameras);
* ``fingers (T, 5, 4)`` degrees. Fingers (index..pinky): ``[abduction, flex_mcp, flex_pip,
  flex_dip]``; abduction spreads away from the middle finger, flexion curls toward the
  palm. Thumb (row 0): ``[opposition, palmar_abduction, flex_mcp, flex_ip]``; opposition
  swings the thumb across the palm, palmar abduction lifts it out of the palm plane.

The rest pose has the back of the right hand toward the cameras, fingers up and tipped
forward: the egocentric view of a hand held up in front of the face.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from hands.skeleton import FINGERS, JOINTS_PER_HAND

__all__ = ["Participant", "PARTICIPANTS", "NUM_PARTICIPANTS", "HandPose", "HandGeometry",
           "HandPoints", "forward_kinematics", "local_joints", "rotation_from_euler",
           "participant"]

NUM_PARTICIPANTS = 10
# Participants are fixed identities, independent of the dataset seed, so that
# "participant 3" is the same person in every generated dataset.
_PARTICIPANT_SEED = 20_240_611

# Canonical right hand at scale 1.0 (adult average, mm). MCP / CMC positions in the
# hand-local frame, base splay of each finger (deg, toward +x) and phalanx lengths.
_MCP = np.array([[23.0, 27.0, 10.0],   # thumb CMC
                 [22.0, 88.0, 0.0],    # index MCP
                 [3.0, 91.0, 0.0],     # middle MCP
                 [-15.0, 86.0, 0.0],   # ring MCP
                 [-31.0, 77.0, 0.0]])  # pinky MCP
_SPLAY_DEG = np.array([0.0, 6.0, 0.0, -6.0, -13.0])
_PHALANX = np.array([[40.0, 32.0, 26.0],   # thumb metacarpal, proximal, distal
                     [41.0, 24.0, 21.0],
                     [45.0, 28.0, 23.0],
                     [42.0, 27.0, 22.0],
                     [33.0, 20.0, 19.0]])
# Radius (mm) of the finger at each of its 4 joints, base to tip; the wrist and palm.
_FINGER_RADIUS = np.array([[12.0, 10.0, 9.0, 8.0],
                           [9.0, 8.5, 7.5, 6.5],
                           [9.5, 9.0, 8.0, 7.0],
                           [9.0, 8.5, 7.5, 6.5],
                           [8.0, 7.5, 6.5, 6.0]])
_WRIST_RADIUS = 14.0
_PALM_RADIUS = 11.0  # half the palm's thickness: rounds the palm outline
# Extra palm outline points (hand-local) on either side of the wrist joint.
_WRIST_RADIAL = np.array([19.0, 6.0, 3.0])
_WRIST_ULNAR = np.array([-25.0, 8.0, 0.0])
_THUMB_REST_AZ, _THUMB_REST_EL = 50.0, 15.0  # metacarpal direction at rest, deg
FOREARM_LENGTH = 250.0
FOREARM_RADIUS = (26.0, 38.0)  # at the wrist, at the elbow
# Unit vector from the wrist toward the elbow when the hand gives no cue (right hand, H):
# down, outward and back toward the body.
_ELBOW_DIR = np.array([0.30, 0.80, -0.52]) / np.linalg.norm([0.30, 0.80, -0.52])

_MIRROR = np.array([-1.0, 1.0, 1.0])
# Columns: hand-local x, y, z in H for the rest orientation before pitch: back of a right
# hand toward the head, fingers up (-y), thumb toward -x, palm normal +z (away).
_R0 = np.diag([-1.0, -1.0, 1.0])


@dataclasses.dataclass(frozen=True)
class Participant:
    """One synthetic person. ``pid`` 0-9; sizes are multipliers of the canonical hand.

    hand_scale: overall size (0.85-1.15); phalanx_scale (5, 3): per-bone length jitter;
    palm_width: palm width multiplier; skin: hand brightness in (0, 1]; sleeve: forearm
    brightness; speed: motion speed habit (> 1 is faster); amplitude: motion size habit;
    rest_offset (3,): mm offset of the preferred hand position (H frame, right hand).
    """

    pid: int
    hand_scale: float
    phalanx_scale: tuple
    palm_width: float
    skin: float
    sleeve: float
    speed: float
    amplitude: float
    rest_offset: tuple

    def geometry(self) -> "HandGeometry":
        return HandGeometry.for_participant(self)

    def as_dict(self) -> dict:
        d = dataclasses.asdict(self)
        d["phalanx_scale"] = [list(r) for r in self.phalanx_scale]
        d["rest_offset"] = list(self.rest_offset)
        return d


def _make_participants() -> tuple[Participant, ...]:
    rng = np.random.default_rng(_PARTICIPANT_SEED)
    # Sizes spread evenly over 0.85-1.15 and shuffled, so that both splits see small and
    # large hands (HETER test ids 1, 2, 9 get 0.95, 1.15 and 0.88).
    scales = [1.02, 0.95, 1.15, 0.91, 1.08, 0.85, 0.98, 1.12, 1.05, 0.88]
    out = []
    for pid, s in enumerate(scales):
        out.append(Participant(
            pid=pid,
            hand_scale=s,
            phalanx_scale=tuple(tuple(float(v) for v in row)
                                for row in rng.normal(1.0, 0.04, (5, 3)).clip(0.9, 1.1)),
            palm_width=float(rng.uniform(0.93, 1.07)),
            skin=float(rng.uniform(0.5, 0.85)),
            sleeve=float(rng.uniform(0.15, 0.7)),
            speed=float(rng.uniform(0.8, 1.25)),
            amplitude=float(rng.uniform(0.85, 1.15)),
            rest_offset=tuple(float(v) for v in rng.normal(0.0, [12.0, 12.0, 30.0])),
        ))
    return tuple(out)


PARTICIPANTS: tuple[Participant, ...] = _make_participants()


def participant(pid: int) -> Participant:
    """The participant with id ``pid`` in 0..9."""
    if not 0 <= int(pid) < NUM_PARTICIPANTS:
        raise ValueError(f"participant id must be in 0..{NUM_PARTICIPANTS - 1}, got {pid}")
    return PARTICIPANTS[int(pid)]


@dataclasses.dataclass(frozen=True)
class HandGeometry:
    """Bone lengths and radii of one participant's (right) hand, mm.

    mcp (5, 3): thumb CMC and finger MCP positions, hand-local; phalanx (5, 3) lengths;
    joint_radius (21,): surface radius around each joint; palm_radius; forearm radii.
    """

    mcp: np.ndarray
    phalanx: np.ndarray
    joint_radius: np.ndarray
    palm_radius: float
    wrist_radial: np.ndarray
    wrist_ulnar: np.ndarray
    forearm_length: float
    forearm_radius: tuple

    @classmethod
    def for_participant(cls, p: Participant | None) -> "HandGeometry":
        s = 1.0 if p is None else p.hand_scale
        jit = np.ones((5, 3)) if p is None else np.asarray(p.phalanx_scale)
        width = 1.0 if p is None else p.palm_width
        widen = np.array([width, 1.0, 1.0])
        rs = s ** 0.8  # thickness grows a little slower than length
        radius = np.empty(JOINTS_PER_HAND)
        radius[0] = _WRIST_RADIUS * rs
        for f, joints in enumerate(FINGERS.values()):
            radius[list(joints)] = _FINGER_RADIUS[f] * rs
        return cls(mcp=_MCP * widen * s, phalanx=_PHALANX * jit * s, joint_radius=radius,
                   palm_radius=_PALM_RADIUS * rs, wrist_radial=_WRIST_RADIAL * widen * s,
                   wrist_ulnar=_WRIST_ULNAR * widen * s,
                   forearm_length=FOREARM_LENGTH * s,
                   forearm_radius=(FOREARM_RADIUS[0] * rs, FOREARM_RADIUS[1] * rs))


@dataclasses.dataclass
class HandPose:
    """Pose parameter trajectories of one hand (see the module docstring).

    pos (T, 3) mm; euler (T, 4) deg; fingers (T, 5, 4) deg; present: whether the hand is
    in the scene at all (a single-hand gesture's idle hand is not).
    """

    pos: np.ndarray
    euler: np.ndarray
    fingers: np.ndarray
    present: bool = True


def _rot_x(a):
    c, s = np.cos(a), np.sin(a)
    o, z = np.ones_like(a), np.zeros_like(a)
    return np.stack([np.stack([o, z, z], -1), np.stack([z, c, -s], -1),
                     np.stack([z, s, c], -1)], -2)


def _rot_y(a):
    c, s = np.cos(a), np.sin(a)
    o, z = np.ones_like(a), np.zeros_like(a)
    return np.stack([np.stack([c, z, s], -1), np.stack([z, o, z], -1),
                     np.stack([-s, z, c], -1)], -2)


def _rot_z(a):
    c, s = np.cos(a), np.sin(a)
    o, z = np.ones_like(a), np.zeros_like(a)
    return np.stack([np.stack([c, -s, z], -1), np.stack([s, c, z], -1),
                     np.stack([z, z, o], -1)], -2)


def rotation_from_euler(euler_deg: np.ndarray) -> np.ndarray:
    """(T, 4) deg ``[yaw, pitch, tilt, roll]`` -> (T, 3, 3) hand-local -> H rotations.

    ``R = Ry(yaw) Rx(-pitch) Rz(tilt) R0 Ry_local(-roll)``: yaw, pitch and tilt turn the
    hand about the head's axes, roll turns it about its own long axis. The signs make the
    module docstring's descriptions hold for a right hand.
    """
    e = np.radians(np.asarray(euler_deg, dtype=np.float64))
    yaw, pitch, tilt, roll = e[..., 0], e[..., 1], e[..., 2], e[..., 3]
    # R0 maps local y to -y_H, so a positive rotation about local y (roll) turns the
    # back of the hand (-z local) toward +x_H; -roll keeps pronation conventional.
    return (_rot_y(yaw) @ _rot_x(-pitch) @ _rot_z(tilt)) @ _R0 @ _rot_y(-roll)


def _finger_chain(base: np.ndarray, d0: np.ndarray, bend: np.ndarray, lengths: np.ndarray,
                  flex: np.ndarray) -> np.ndarray:
    """Joints of one planar finger chain.

    base (T, 3) first joint; d0 (T, 3) unit direction of the straight finger; bend (T, 3)
    unit direction it curls toward (orthogonal to d0); lengths (3,) mm; flex (T, 3)
    radians per joint (cumulative along the chain). Returns (T, 4, 3): base + 3 joints.
    """
    theta = np.cumsum(flex, axis=-1)
    out = [base]
    p = base
    for k in range(3):
        d = np.cos(theta[:, k:k + 1]) * d0 + np.sin(theta[:, k:k + 1]) * bend
        p = p + lengths[k] * d
        out.append(p)
    return np.stack(out, axis=1)


def local_joints(geom: HandGeometry, fingers_deg: np.ndarray) -> np.ndarray:
    """Hand-local joints of a right hand: (T, 5, 4) deg finger parameters -> (T, 21, 3) mm."""
    f = np.radians(np.asarray(fingers_deg, dtype=np.float64))
    T = f.shape[0]
    out = np.zeros((T, JOINTS_PER_HAND, 3))
    bend = np.broadcast_to(np.array([0.0, 0.0, 1.0]), (T, 3))  # fingers curl palmar
    for k in range(1, 5):  # index .. pinky
        # Abduction spreads away from the middle finger; the middle one leans radially.
        away = -1.0 if k >= 3 else 1.0
        a = np.radians(_SPLAY_DEG[k]) + away * f[:, k, 0]
        d0 = np.stack([np.sin(a), np.cos(a), np.zeros(T)], -1)
        base = np.broadcast_to(geom.mcp[k], (T, 3))
        out[:, 1 + 4 * k:5 + 4 * k] = _finger_chain(base, d0, bend, geom.phalanx[k],
                                                    f[:, k, 1:])
    # Thumb: CMC fixed on the palm; the metacarpal points by azimuth / elevation, then the
    # MCP and IP joints curl it toward the palm centre (-x, +z), orthogonal to the bone.
    az = np.radians(_THUMB_REST_AZ) - f[:, 0, 0]
    el = np.radians(_THUMB_REST_EL) + f[:, 0, 1]
    dm = np.stack([np.cos(el) * np.sin(az), np.cos(el) * np.cos(az), np.sin(el)], -1)
    target = np.array([-0.6, 0.0, 0.8])
    tb = target - (dm @ target)[:, None] * dm
    tb /= np.linalg.norm(tb, axis=-1, keepdims=True)
    cmc = np.broadcast_to(geom.mcp[0], (T, 3))
    mcp = cmc + geom.phalanx[0, 0] * dm
    chain = _finger_chain(mcp, dm, tb, np.append(geom.phalanx[0, 1:], 0.0),
                          np.concatenate([f[:, 0, 2:], np.zeros((T, 1))], -1))
    out[:, 1] = cmc
    out[:, 2:5] = chain[:, :3]
    return out


@dataclasses.dataclass
class HandPoints:
    """World (H-frame) points of one hand over time, mm.

    joints (T, 21, 3); palm (T, 7, 3) palm outline (wrist-radial, thumb CMC, index..pinky
    MCP, wrist-ulnar, wrist) for drawing; elbow (T, 3) the forearm's far end; normal (T, 3)
    the palmar unit normal; rot (T, 3, 3) hand-local -> H.
    """

    joints: np.ndarray
    palm: np.ndarray
    elbow: np.ndarray
    normal: np.ndarray
    rot: np.ndarray


def forward_kinematics(pose: HandPose, geom: HandGeometry, side: str) -> HandPoints:
    """Pose trajectories of one hand -> its points in the head frame H.

    side: ``"right"`` or ``"left"``; a left hand is the mirror image (x -> -x) of the right
    hand the pose describes (module docstring).
    """
    if side not in ("left", "right"):
        raise ValueError(f"side must be 'left' or 'right', got {side!r}")
    R = rotation_from_euler(pose.euler)
    loc = local_joints(geom, pose.fingers)
    T = loc.shape[0]
    extra = np.stack([np.broadcast_to(geom.wrist_radial, (T, 3)), loc[:, 1], loc[:, 5],
                      loc[:, 9], loc[:, 13], loc[:, 17],
                      np.broadcast_to(geom.wrist_ulnar, (T, 3))], axis=1)
    pos = np.asarray(pose.pos, dtype=np.float64)
    joints = np.einsum("tij,tkj->tki", R, loc) + pos[:, None]
    palm = np.einsum("tij,tkj->tki", R, extra) + pos[:, None]
    normal = R[:, :, 2]
    # The forearm leaves the wrist half along the hand's proximal axis and half along the
    # default down-and-back direction: a wrist bends, it does not swivel freely.
    d = 0.5 * -R[:, :, 1] + 0.5 * _ELBOW_DIR
    d /= np.linalg.norm(d, axis=-1, keepdims=True)
    elbow = pos + geom.forearm_length * d
    if side == "left":
        joints, palm, elbow = joints * _MIRROR, palm * _MIRROR, elbow * _MIRROR
        normal = normal * _MIRROR
        R = R * _MIRROR[:, None]
    return HandPoints(joints=joints, palm=palm, elbow=elbow, normal=normal, rot=R)
