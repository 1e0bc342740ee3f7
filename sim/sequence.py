"""One synthetic sequence: motion -> rendered stereo images -> events + ground truth.

Timeline of a sequence of ``duration_s``:

1. The gesture's trajectory (:mod:`sim.motion`) and the head motion are continuous
   functions of time. They are sampled on a 500 us grid to find how fast things move
   in the images (joints in both views, and the background under head rotation).
2. Render steps are placed so that nothing moves more than ``px_per_step`` (0.5 px)
   between two steps, at most ``max_step_us`` (2 ms) apart, and on every frame time. So
   steps are sub-millisecond whenever anything moves faster than 250 px/s; a still
   scene needs no finer steps, the interpolation being exact for it.
   Between steps the event simulator interpolates log intensity linearly.
3. Each step renders both views (background, then the hands far to near) and feeds the
   two event simulators; frame times also draw the hand masks.
4. Ground truth at the frame end times ``(k + 1) / fps``: 3D joints in the left camera
   frame, their projections through the rig, visibility from the 3D primitives, and an
   annotation status imitating the paper's pipeline (short gaps linearly interpolated in
   3D, long gaps invalid; an absent hand is invalid).
"""

from __future__ import annotations

import dataclasses

import numpy as np

from calibration import StereoRig
from dataset import STATUS_INTERPOLATED, STATUS_INVALID, STATUS_ORIGINAL
from hands.gestures import GESTURES, GROUPS
from hands.skeleton import JOINTS_PER_HAND, NUM_JOINTS

from .background import Background, make_background, pixel_rays, render_background
from .esim import LIGHTING, EventSimulator, Sensor, make_sensor
from .geometry import FOREARM, Parts, hand_parts, joint_visibility, stack_parts
from .hand import HandGeometry, forward_kinematics, participant
from .motion import HeadMotion, MotionStyle, draw_style, gesture_trajectory, head_motion, \
    head_pose, program_for
from .render import draw_mask, draw_view, view_geometry

__all__ = ["SimSettings", "SENSOR_MODES", "sensor_parameters", "sequence_sensors", "SequenceSpec",
           "SequenceResult", "simulate_sequence", "make_scene",
           "STATUS_ORIGINAL", "STATUS_INTERPOLATED", "STATUS_INVALID", "frame_times_us",
           "Scene", "simulate_recording"]

LIGHTING_CODES = ("normal", "low")
_GRID_US = 500
_CHUNK = 256  # render steps whose geometry is computed at once
BG_REUSE_PX = 0.1


@dataclasses.dataclass(frozen=True)
class SimSettings:
    """Settings shared by all sequences of a dataset (see README "Synthetic data").

    resolution (w, h) px; fps: label frame rate; duration_s per sequence; px_per_step /
    max_step_us: render step control; sensor: threshold mean / spread, refractory period,
    hot pixel fraction; sensors: "per_sequence" draws each sequence's two sensors, and
    their parameters around the ones above (see SENSOR_SPREAD), from the sequence's
    entropy, so a dataset holds as many cameras as sequences; "per_dataset" draws one pair
    from the dataset seed with the parameters as given; noise / head_motion / background:
    switches (off for tests);
    interp_rate / invalid_rate: expected fraction of frames per hand whose annotation is
    interpolated / invalid.
    """

    resolution: tuple = (320, 180)
    fps: float = 30.0
    duration_s: float = 1.2
    px_per_step: float = 0.5
    max_step_us: int = 2000
    c_mean: float = 0.35
    c_sigma: float = 0.04
    refractory_us: int = 100
    hot_fraction: float = 2e-4
    sensors: str = "per_sequence"
    noise: bool = True
    head_motion: bool = True
    background: bool = True
    interp_rate: float = 0.04
    invalid_rate: float = 0.02

    def as_dict(self) -> dict:
        d = dataclasses.asdict(self)
        d["resolution"] = list(self.resolution)
        return d

    @classmethod
    def from_dict(cls, d: dict) -> "SimSettings":
        d = dict(d)
        if "resolution" in d:
            d["resolution"] = tuple(d["resolution"])
        return cls(**d)


SENSOR_MODES = ("per_sequence", "per_dataset")

# How far one camera's parameters stray from the settings' (multiplicative, log-uniform):
# published DVS / Prophesee thresholds span about 0.15-0.5 log units, mismatch 2-8 %,
# background activity and hot pixel counts an order of magnitude between sensors and
# bias settings.
SENSOR_SPREAD = {"c_mean": (0.7, 1.45), "c_sigma": (0.5, 2.0), "hot_fraction": (0.25, 4.0),
                 "refractory_us": (0.5, 4.0), "noise_scale": (0.33, 3.0)}


def sensor_parameters(settings: SimSettings, rng: np.random.Generator | None = None) -> dict:
    """make_sensor's keyword arguments: the settings' values, or with `rng` each scaled by a
    log-uniform draw within SENSOR_SPREAD."""
    base = {"c_mean": settings.c_mean, "c_sigma": settings.c_sigma, "hot_fraction": settings.hot_fraction,
            "refractory_us": settings.refractory_us, "noise_scale": 1.0}
    if rng is None:
        return base
    out = {k: v * float(np.exp(rng.uniform(*np.log(SENSOR_SPREAD[k])))) for k, v in base.items()}
    out["refractory_us"] = int(round(out["refractory_us"]))
    return out


def sequence_sensors(spec: "SequenceSpec", settings: SimSettings) -> tuple[tuple[Sensor, Sensor], dict]:
    """The two sensors of a sequence under settings.sensors == "per_sequence", and their
    shared parameters: one camera model per sequence, each view its own pixels."""
    w, h = settings.resolution
    params = sensor_parameters(settings, np.random.default_rng([*spec.entropy, 1_000_003]))
    return tuple(make_sensor(w, h, [*spec.entropy, 1_000_003, v], **params) for v in range(2)), params


@dataclasses.dataclass(frozen=True)
class SequenceSpec:
    """Which sequence: participant 0-9, gesture 0-37, repetition, lighting, and the
    entropy its random streams are spawned from (derived from the dataset seed)."""

    participant: int
    gesture: int
    rep: int
    lighting: str
    entropy: tuple

    @property
    def name(self) -> str:
        return f"p{self.participant:02d}_g{self.gesture:02d}_r{self.rep}_{self.lighting}"


@dataclasses.dataclass
class SequenceResult:
    """events: (left, right) EventArray; labels: arrays for ``labels.npz``; meta: JSON."""

    events: tuple
    labels: dict
    meta: dict
    render_steps: int


def frame_times_us(duration_s: float, fps: float) -> np.ndarray:
    """(F,) int64 frame end times ``round((k + 1) 1e6 / fps)`` within the duration."""
    n = int(np.floor(duration_s * fps + 1e-6))
    return np.round((np.arange(n) + 1) * 1e6 / fps).astype(np.int64)


class Scene:
    """The continuous scene of one sequence: hands, head and background.

    :meth:`at` evaluates it at any times, so render steps, the speed grid and the label
    frames all sample one and the same motion.
    """

    def __init__(self, spec: SequenceSpec, settings: SimSettings, rig: StereoRig,
                 style: MotionStyle, head: HeadMotion, background: Background | None):
        self.spec, self.settings, self.rig = spec, settings, rig
        self.who = participant(spec.participant)
        self.geom: HandGeometry = self.who.geometry()
        self.style, self.head, self.background = style, head, background
        right, left = program_for(spec.gesture).fn(np.zeros(1), 1.0)
        self.present = (left.present, right.present)  # (left, right): skeleton order
        # H origin is midway between the camera centres; camera-0 axes are H's axes.
        self.h_to_cam0 = 0.5 * rig.centre1_mm

    def at(self, t_us: np.ndarray) -> tuple[Parts, np.ndarray, np.ndarray, np.ndarray]:
        """Primitives (camera-0 frame), joints (T, 42, 3) camera-0 mm, head R (T, 3, 3) and
        head position (T, 3) at integer microsecond times t_us (T,)."""
        t_s = np.asarray(t_us, dtype=np.float64) * 1e-6
        right, left = gesture_trajectory(self.spec.gesture, self.who, self.style, t_s,
                                         self.settings.duration_s)
        R_h, c_h = head_pose(self.head, t_s)
        Rt = np.swapaxes(R_h, -1, -2)

        def to_cam0(P):  # world (T, N, 3) -> camera 0 (T, N, 3)
            return np.einsum("tij,tnj->tni", Rt, P - c_h[:, None]) + self.h_to_cam0

        hands = []
        for pose, side in ((left, "left"), (right, "right")):
            pts = forward_kinematics(pose, self.geom, side)
            j = to_cam0(pts.joints)
            palm = to_cam0(pts.palm)
            elbow = to_cam0(pts.elbow[:, None])[:, 0]
            hands.append((j, hand_parts(j, palm, elbow, self.geom)))
        parts = stack_parts(hands[0][1], hands[1][1], self.present)
        joints = np.concatenate([hands[0][0], hands[1][0]], axis=1)
        return parts, joints, R_h, c_h

    def view_rays(self, R_h: np.ndarray, c_h: np.ndarray):
        """Per view: (G (T, 3, 3) ray directions -> world, origin (T, 3) mm)."""
        rig = self.rig
        half = self.h_to_cam0
        cam_in_h = (-half, rig.centre1_mm - half)
        M = (np.eye(3), rig.R.T)  # camera ray -> camera-0 / H axes
        out = []
        for v in range(2):
            G = R_h @ M[v]
            origin = np.einsum("tij,j->ti", R_h, cam_in_h[v]) + c_h
            out.append((G, origin))
        return out


def _step_times(scene: Scene, frames: np.ndarray, duration_us: int) -> np.ndarray:
    """Render step times (S,) int64 us, starting at 0 and containing every frame time."""
    s = scene.settings
    grid = np.unique(np.append(np.arange(0, duration_us, _GRID_US, dtype=np.int64), duration_us))
    parts, joints, R_h, c_h = scene.at(grid)
    elbows = parts.cap_b[:, parts.cap_part == FOREARM]  # the forearms' far ends (T, 2, 3)
    pts = np.concatenate([joints, elbows], 1)
    T, N = pts.shape[:2]
    uv = scene.rig.project(pts.reshape(-1, 3)).reshape(2, T, N, 2)
    w, h = s.resolution
    near = (uv[..., 0] > -0.25 * w) & (uv[..., 0] < 1.25 * w) & (uv[..., 1] > -0.25 * h) \
        & (uv[..., 1] < 1.25 * h)
    present = np.concatenate([np.repeat(scene.present, JOINTS_PER_HAND), scene.present])
    d = np.linalg.norm(np.diff(uv, axis=1), axis=-1)  # (2, T-1, N)
    ok = near[:, 1:] & near[:, :-1] & present[None, None, :]
    disp = np.where(ok & np.isfinite(d), d, 0.0).max(axis=(0, 2))
    if scene.background is not None:
        rel = np.einsum("tji,tjk->tik", R_h[:-1], R_h[1:])
        ang = np.arccos(np.clip((np.trace(rel, axis1=1, axis2=2) - 1.0) / 2.0, -1.0, 1.0))
        f = max(scene.rig.cam0.fx, scene.rig.cam1.fx)
        move = np.linalg.norm(np.diff(c_h, axis=0), axis=-1)
        disp = np.maximum(disp, 1.3 * f * ang + f * move / scene.background.depth_mm)
    cum = np.concatenate([[0.0], np.cumsum(disp)])
    levels = np.arange(s.px_per_step, cum[-1], s.px_per_step)
    t_motion = np.interp(levels, cum, grid.astype(np.float64))
    t_cap = np.arange(0, duration_us, s.max_step_us, dtype=np.int64)
    steps = np.concatenate([np.round(t_motion).astype(np.int64), t_cap, frames, [0, duration_us]])
    return np.unique(steps[(steps >= 0) & (steps <= duration_us)])


def _bg_path_px(scene: Scene, R_h: np.ndarray, c_h: np.ndarray, R_prev, c_prev) -> np.ndarray:
    """(S,) cumulative image motion (px) of the background over a chunk of steps, from
    the pose before the chunk (R_prev, c_prev; None at the start): rotation angle times
    1.3 f (the field's edge moves faster than its centre) plus translation parallax."""
    if R_prev is None:
        R_prev, c_prev = R_h[0], c_h[0]
    R0 = np.concatenate([R_prev[None], R_h[:-1]])
    c0 = np.concatenate([c_prev[None], c_h[:-1]])
    cos = (np.einsum("tij,tij->t", R0, R_h) - 1.0) / 2.0
    ang = np.arccos(np.clip(cos, -1.0, 1.0))
    f = max(scene.rig.cam0.fx, scene.rig.cam1.fx)
    step = 1.3 * f * ang + f * np.linalg.norm(c_h - c0, axis=-1) / scene.background.depth_mm
    return np.cumsum(step)


def _annotation_status(rng: np.random.Generator, n_frames: int, present: tuple,
                       settings: SimSettings) -> np.ndarray:
    """(F, 2) int8 per-hand status: short gaps (1-3 frames, bracketed by original frames)
    are interpolated, long gaps (4-8 frames) invalid; an absent hand is invalid."""
    st = np.zeros((n_frames, 2), dtype=np.int8)
    for h in range(2):
        if not present[h]:
            st[:, h] = STATUS_INVALID
            continue
        for _ in range(rng.poisson(n_frames * settings.invalid_rate / 6.0)):
            n = int(rng.integers(4, 9))
            a = int(rng.integers(0, max(1, n_frames - n + 1)))
            st[a:a + n, h] = STATUS_INVALID
        for _ in range(rng.poisson(n_frames * settings.interp_rate / 2.0)):
            n = int(rng.integers(1, 4))
            if n_frames < n + 2:
                continue
            a = int(rng.integers(1, n_frames - n))
            seg = st[a:a + n, h]
            seg[seg == STATUS_ORIGINAL] = STATUS_INTERPOLATED
        # Interpolation needs original frames on both sides of each run.
        k = 0
        while k < n_frames:
            if st[k, h] != STATUS_INTERPOLATED:
                k += 1
                continue
            e = k
            while e < n_frames and st[e, h] == STATUS_INTERPOLATED:
                e += 1
            if k == 0 or e == n_frames or st[k - 1, h] != STATUS_ORIGINAL \
                    or st[e, h] != STATUS_ORIGINAL:
                st[k:e, h] = STATUS_INVALID
            k = e
    return st


def _interpolate_gaps(joints: np.ndarray, t_us: np.ndarray, st: np.ndarray) -> np.ndarray:
    """Replace interpolated frames' joints by the linear interpolation in 3D between the
    nearest original frames of that hand (what the paper's annotation did)."""
    out = joints.copy()
    for h in range(2):
        sl = slice(h * JOINTS_PER_HAND, (h + 1) * JOINTS_PER_HAND)
        orig = np.flatnonzero(st[:, h] == STATUS_ORIGINAL)
        for k in np.flatnonzero(st[:, h] == STATUS_INTERPOLATED):
            a = orig[orig < k].max()
            b = orig[orig > k].min()
            w = (t_us[k] - t_us[a]) / (t_us[b] - t_us[a])
            out[k, sl] = joints[a, sl] + w * (joints[b, sl] - joints[a, sl])
    return out


def make_scene(spec: SequenceSpec, settings: SimSettings,
               rig: StereoRig) -> tuple[Scene, tuple[np.random.Generator, ...]]:
    """The scene of a sequence and its remaining random streams (left / right event
    noise, annotation status). Each part draws from its own stream spawned from
    ``spec.entropy``, so changing one part leaves the others as they were."""
    ss = np.random.SeedSequence(list(spec.entropy))
    r_style, r_head, r_bg, r_left, r_right, r_status = (np.random.default_rng(c)
                                                        for c in ss.spawn(6))
    who = participant(spec.participant)
    style = draw_style(r_style, program_for(spec.gesture), who, settings.duration_s)
    head = head_motion(r_head, settings.duration_s, still=not settings.head_motion)
    bg = make_background(r_bg, rig) if settings.background else None
    return Scene(spec, settings, rig, style, head, bg), (r_left, r_right, r_status)


def simulate_sequence(spec: SequenceSpec, settings: SimSettings, rig: StereoRig,
                      sensors: tuple[Sensor, Sensor]) -> SequenceResult:
    """Simulate one sequence; deterministic given ``spec.entropy`` and the arguments."""
    w, h = settings.resolution
    if rig.cam0.resolution != (w, h) or rig.cam1.resolution != (w, h):
        raise ValueError(f"rig is {rig.cam0.resolution}, settings say {w}x{h}")
    scene, (r_left, r_right, r_status) = make_scene(spec, settings, rig)
    who, bg = scene.who, scene.background
    light = LIGHTING[spec.lighting]
    if not settings.noise:
        light = light.quiet()
    duration_us = int(round(settings.duration_s * 1e6))
    frames = frame_times_us(settings.duration_s, settings.fps)
    steps = _step_times(scene, frames, duration_us)
    frame_set = {int(t): i for i, t in enumerate(frames)}
    masks = np.zeros((len(frames), 2, h, w), dtype=bool)
    rays = pixel_rays(rig) if bg is not None else None
    flat = np.full((h, w), 60, np.uint8)
    sims: list[EventSimulator | None] = [None, None]
    last_bg, moved, pose_prev = None, 0.0, (None, None)
    rngs = (r_left, r_right)
    for c0 in range(0, len(steps), _CHUNK):
        t_chunk = steps[c0:c0 + _CHUNK]
        parts0, _, R_h, c_h = scene.at(t_chunk)
        parts = (parts0, parts0.transformed(rig.R, rig.T))
        vgs = [view_geometry(parts[v], rig.cameras[v], who.skin, who.sleeve) for v in range(2)]
        view_rays = path = None
        if bg is not None:
            view_rays = scene.view_rays(R_h, c_h)
            path = (_bg_path_px(scene, R_h, c_h, *pose_prev) + moved).tolist()
            pose_prev = (R_h[-1], c_h[-1])
        base = 0.0  # path length at the background's last render (this chunk's origin)
        for s, t in enumerate(t_chunk.tolist()):
            # The background is re-rendered once it has moved BG_REUSE_PX since its last
            # render: a slowly drifting head moves it ~0.02 px per step, and reusing it
            # keeps its events' timing within a few ms while saving most remaps.
            if bg is not None and (last_bg is None or path[s] - base >= BG_REUSE_PX):
                last_bg = [render_background(bg, rays[v], view_rays[v][0][s], view_rays[v][1][s],
                                             (h, w)) for v in range(2)]
                base = path[s]
            for v in range(2):
                img = flat.copy() if bg is None else last_bg[v].copy()
                draw_view(img, vgs[v], s)
                if sims[v] is None:
                    sims[v] = EventSimulator(sensors[v], light, img, t, rngs[v])
                else:
                    sims[v].step(t, img)
                if t in frame_set:
                    masks[frame_set[t], v] = draw_mask(vgs[v], s, (h, w)).astype(bool)
        if path is not None:
            moved = path[-1] - base
    ev = tuple(sim.events(noise=settings.noise) for sim in sims)
    labels = _labels(scene, frames, masks, r_status)
    g = GESTURES[spec.gesture]
    meta = {
        "name": spec.name,
        "gesture": {"index": g.index, "name": g.name, "group": g.group, "hands": g.hands},
        "participant": spec.participant,
        "rep": spec.rep,
        "lighting": spec.lighting,
        "resolution": [w, h],
        "fps": settings.fps,
        "duration_s": settings.duration_s,
        "duration_us": duration_us,
        "frames": int(len(frames)),
        "events": {"left": int(len(ev[0])), "right": int(len(ev[1]))},
        "render_steps": int(len(steps)),
        "hands_present": {"left": bool(scene.present[0]), "right": bool(scene.present[1])},
        "motion": {"amplitude": round(scene.style.amplitude, 4),
                   "speed": round(scene.style.speed, 4),
                   "strokes_s": [round(float(x), 4) for x in scene.style.stroke_s],
                   "holds_s": [round(float(x), 4) for x in scene.style.holds_s]},
        "head_turn_deg": [round(float(x), 3) for x in scene.head.turn_deg],
        "background_depth_mm": None if bg is None else round(bg.depth_mm, 2),
        "entropy": [int(x) for x in spec.entropy],
    }
    return SequenceResult(events=ev, labels=labels, meta=meta, render_steps=int(len(steps)))


def simulate_recording(rig: StereoRig, frames: int = 10, seed: int = 0):
    """A short bimanual recording through ``rig`` at its resolution: (left EventArray,
    right EventArray, frame end times (frames,) int64 us at 30 Hz). Participant 0, the
    first two-hand gesture, normal light; deterministic given ``seed``."""
    w, h = rig.cam0.resolution
    gesture = next(g.index for g in GESTURES if g.hands == "both")
    settings = SimSettings(resolution=(w, h), duration_s=frames / 30.0)
    spec = SequenceSpec(0, gesture, 0, "normal", (seed, 0, gesture, 0, 0))
    sensors = tuple(make_sensor(w, h, [seed, view], **sensor_parameters(settings)) for view in range(2))
    left, right = simulate_sequence(spec, settings, rig, sensors).events
    return left, right, frame_times_us(settings.duration_s, settings.fps)[:frames]


def _labels(scene: Scene, frames: np.ndarray, masks: np.ndarray,
            rng: np.random.Generator) -> dict:
    rig, spec = scene.rig, scene.spec
    w, h = scene.settings.resolution
    parts0, true_joints, _, _ = scene.at(frames)
    F = len(frames)
    status_h = _annotation_status(rng, F, scene.present, scene.settings)
    joints = _interpolate_gaps(true_joints, frames, status_h).astype(np.float32)
    uv = rig.project(joints.reshape(-1, 3).astype(np.float64)).reshape(2, F, NUM_JOINTS, 2)
    # Visibility comes from the true pose (what the cameras saw), also for frames whose
    # annotation is interpolated.
    true_uv = rig.project(true_joints.reshape(-1, 3)).reshape(2, F, NUM_JOINTS, 2)
    jr = np.tile(scene.geom.joint_radius, 2)
    parts = (parts0, parts0.transformed(rig.R, rig.T))
    jv = (true_joints, rig.to_cam1(true_joints.reshape(-1, 3)).reshape(F, NUM_JOINTS, 3))
    vis = np.stack([joint_visibility(jv[v], jr, parts[v], true_uv[v], (w, h))
                    for v in range(2)], axis=1)
    status = np.repeat(status_h, JOINTS_PER_HAND, axis=1)
    packed = np.packbits(masks.reshape(F, 2, -1), axis=-1)
    return {
        "t_us": frames.astype(np.int64),
        "joints_3d": joints,
        "joints_2d": np.transpose(uv, (1, 0, 2, 3)).astype(np.float32),
        "visibility": vis.astype(np.int8),
        "status": status.astype(np.int8),
        "masks": packed,
        "mask_shape": np.array([h, w], dtype=np.int64),
        "gesture": np.array(spec.gesture, dtype=np.int64),
        "group": np.array(GROUPS.index(GESTURES[spec.gesture].group), dtype=np.int64),
        "participant": np.array(spec.participant, dtype=np.int64),
        "rep": np.array(spec.rep, dtype=np.int64),
        "lighting": np.array(LIGHTING_CODES.index(spec.lighting), dtype=np.int64),
    }
