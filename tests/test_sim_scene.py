"""sim: hands, participants, gesture programs, head motion, rig and drawing geometry."""

import cv2
import numpy as np
import pytest

from hands.gestures import GESTURES, NUM_GESTURES
from hands.skeleton import BONES, bone_lengths
from sim.hand import (PARTICIPANTS, HandGeometry, HandPose, forward_kinematics,
                      participant)
from sim.motion import (PROGRAMS, draw_style, gesture_trajectory, head_motion, head_pose,
                        program_for, time_warp)
from sim.render import capsule_polygons
from sim.rig import default_rig, parse_resolution, rig_for_resolution


def _random_pose(rng, T=20):
    return HandPose(pos=rng.normal([90, 70, 380], 30, (T, 3)),
                    euler=rng.uniform(-90, 90, (T, 4)),
                    fingers=rng.uniform(-10, 90, (T, 5, 4)))


def test_ten_participants_with_sizes_spanning_085_115():
    assert len(PARTICIPANTS) == 10 and [p.pid for p in PARTICIPANTS] == list(range(10))
    scales = [p.hand_scale for p in PARTICIPANTS]
    assert min(scales) == 0.85 and max(scales) == 1.15 and len(set(scales)) == 10
    hand_len = [participant(i).geometry().mcp[2, 1] + participant(i).geometry().phalanx[2].sum()
                for i in range(10)]
    assert max(hand_len) / min(hand_len) > 1.25  # a real spread of hand lengths (mm)
    assert len({round(p.skin, 3) for p in PARTICIPANTS}) == 10
    with pytest.raises(ValueError):
        participant(10)


@pytest.mark.parametrize("pid", [0, 5, 9])
def test_forward_kinematics_keeps_bone_lengths(pid):
    geom = participant(pid).geometry()
    pose = _random_pose(np.random.default_rng(pid))
    right = forward_kinematics(pose, geom, "right").joints
    left = forward_kinematics(pose, geom, "left").joints
    both = np.concatenate([left, right], axis=1)
    lengths = bone_lengths(both)  # (T, 40)
    assert np.allclose(lengths, lengths[0], atol=1e-9)  # rigid bones whatever the pose
    # Each finger's phalanges have the participant's lengths.
    for f in range(5):
        for k in range(3):
            b = BONES.index((1 + 4 * f + k, 2 + 4 * f + k)) if k or f == 0 else None
            if b is not None:
                assert np.isclose(lengths[0, b], geom.phalanx[f, k] if f else geom.phalanx[0, k])
    # The left hand is the mirror image of the right one.
    assert np.allclose(left * [-1, 1, 1], right)


def test_mediapipe_order_and_handedness():
    geom = HandGeometry.for_participant(None)
    pose = HandPose(pos=np.array([[90.0, 70, 380]]), euler=np.array([[0.0, 0, 0, 0]]),
                    fingers=np.zeros((1, 5, 4)))
    j = forward_kinematics(pose, geom, "right").joints[0]
    # Back of the right hand to the cameras, fingers up: thumb on the left (-x), tips above
    # their MCPs, index next to the thumb and pinky on the far side.
    assert j[4, 0] < j[0, 0] and j[8, 0] < j[20, 0]
    for mcp, tip in ((5, 8), (9, 12), (13, 16), (17, 20)):
        assert j[tip, 1] < j[mcp, 1] - 50


def test_38_programs_in_the_vocabulary_each_distinct():
    assert set(PROGRAMS) == {g.name for g in GESTURES} and len(PROGRAMS) == NUM_GESTURES
    geom = HandGeometry.for_participant(None)
    u = np.linspace(0.0, 1.0, 60)
    trajs = []
    for g in GESTURES:
        right, left = program_for(g.index).fn(u, 1.0)
        # The hands a gesture uses are the hands present.
        assert (right.present, left.present) == {"right": (True, False), "left": (False, True),
                                                 "both": (True, True)}[g.hands], g.name
        pts = [forward_kinematics(p, geom, s).joints * p.present
               for p, s in ((left, "left"), (right, "right"))]
        trajs.append(np.concatenate(pts, axis=1))
        # Something moves: wrist and fingers are not frozen over the gesture.
        moving = np.concatenate(pts, 1)
        assert np.ptp(moving, axis=0).max() > 40.0, g.name
    trajs = np.stack(trajs)  # (38, T, 42, 3)
    d = np.sqrt(((trajs[:, None] - trajs[None]) ** 2).sum(-1).mean((-1, -2)))
    np.fill_diagonal(d, np.inf)
    assert d.min() > 10.0  # mm RMS between any two gestures' joint trajectories


def test_mutual_occlusion_programs_overlap_the_hands_in_view():
    rig = rig_for_resolution(320, 180)
    geom = HandGeometry.for_participant(None)
    u = np.linspace(0.0, 1.0, 41)
    for g in GESTURES:
        if g.group != "mutual_occlusion":
            continue
        right, left = program_for(g.index).fn(u, 1.0)
        uv = [rig.cam0.project(forward_kinematics(p, geom, s).joints.reshape(-1, 3))
              .reshape(len(u), 21, 2) for p, s in ((left, "left"), (right, "right"))]
        lo = [x.min(1) for x in uv]
        hi = [x.max(1) for x in uv]
        overlap = (np.minimum(hi[0], hi[1]) > np.maximum(lo[0], lo[1])).all(-1)
        assert overlap.any(), g.name


def test_time_warp_mixes_holds_and_fast_strokes():
    rng = np.random.default_rng(0)
    for g in (0, 8, 24, 33):
        style = draw_style(rng, program_for(g), participant(2), 1.0)
        assert np.isclose(style.stroke_s.sum() + style.holds_s.sum(), 1.0)
        assert style.stroke_s.sum() <= 0.8 + 1e-9
        t = np.linspace(0, 1.0, 1001)
        u = time_warp(t, 1.0, program_for(g).strokes, style.stroke_s, style.holds_s)
        assert u[0] == 0 and np.isclose(u[-1], 1.0) and np.all(np.diff(u) >= -1e-12)
        du = np.diff(u)
        assert (du == 0).mean() > 0.1  # still periods
        right, left = gesture_trajectory(g, participant(2), style, t, 1.0)
        geom = participant(2).geometry()
        j = np.concatenate([forward_kinematics(p, geom, s).joints for p, s in
                            ((left, "left"), (right, "right")) if p.present], 1)
        speed = np.linalg.norm(np.diff(j, axis=0), axis=-1).max(-1) / 1e-3  # mm/s
        assert speed.max() > 400.0  # fast strokes
        assert (speed < 0.1 * speed.max()).mean() > 0.1  # slow or still periods


def test_repetitions_vary_speed_amplitude_and_timing():
    rng = np.random.default_rng(1)
    styles = [draw_style(rng, program_for(5), participant(0), 1.2) for _ in range(4)]
    for attr in ("amplitude", "speed"):
        assert len({round(getattr(s, attr), 4) for s in styles}) == 4
    assert len({round(float(s.holds_s[0]), 4) for s in styles}) == 4


def test_head_motion_turns_and_still():
    rng = np.random.default_rng(2)
    t = np.linspace(0, 1.0, 101)
    R, c = head_pose(head_motion(rng, 1.0, still=True), t)
    assert np.allclose(R, np.eye(3)) and np.allclose(c, 0)
    angles = []
    for _ in range(6):
        R, c = head_pose(head_motion(rng, 1.0), t)
        assert np.allclose(R @ np.swapaxes(R, -1, -2), np.eye(3), atol=1e-9)
        angles.append(np.degrees(np.arccos(np.clip((np.trace(R, axis1=1, axis2=2) - 1) / 2,
                                                   -1, 1))).max())
    assert max(angles) > 2.0  # some sequences turn the head by degrees


def test_default_rig_resembles_the_papers_pair():
    rig = default_rig()
    assert rig.cam0.resolution == rig.cam1.resolution == (1280, 720)
    assert 60.0 <= rig.baseline_mm <= 80.0
    assert abs(rig.cam0.fx - 4.0 / 4.86e-3) < 5.0  # 4 mm lens on 4.86 um pixels
    assert rig.cam0.model == rig.cam1.model == "radtan" and np.abs(rig.cam0.dist).max() > 0.01
    small = rig_for_resolution(320, 180)
    assert small.cam0.resolution == (320, 180) and np.isclose(small.cam0.fx, rig.cam0.fx / 4)
    assert parse_resolution("96x64") == (96, 64)
    with pytest.raises(ValueError):
        parse_resolution("96by64")
    # Distortion is part of the projection: an off-axis point lands off its pinhole spot.
    P = np.array([[300.0, 150.0, 400.0]])
    uv = small.project(P)[0, 0]
    K = small.cam0.K
    pin = K[:2, :2] @ (P[0, :2] / P[0, 2]) + K[:2, 2]
    assert np.linalg.norm(uv - pin) > 1.0


def test_capsule_polygon_contains_both_discs():
    rng = np.random.default_rng(4)
    p, q = rng.uniform(0, 100, (50, 2)), rng.uniform(0, 100, (50, 2))
    r1, r2 = rng.uniform(1, 15, 50), rng.uniform(1, 15, 50)
    poly = capsule_polygons(p, q, r1, r2, arc=16)
    for k in range(50):
        P = poly[k]
        edges = np.roll(P, -1, 0) - P
        # Convex and counter-clockwise or clockwise consistently.
        cross = edges[:, 0] * np.roll(edges, -1, 0)[:, 1] - edges[:, 1] * np.roll(edges, -1, 0)[:, 0]
        assert (cross >= -1e-6).all() or (cross <= 1e-6).all()
        # Both end discs lie inside, up to the polygon's chords; vertices lie on a disc.
        shrink = np.cos(np.pi / 15)
        ang = np.linspace(0, 2 * np.pi, 64, endpoint=False)
        ring = np.stack([np.cos(ang), np.sin(ang)], -1)
        for c, r in ((p[k], r1[k]), (q[k], r2[k])):
            for pt in c + shrink * r * ring:
                assert cv2.pointPolygonTest(P.astype(np.float32), tuple(map(float, pt)),
                                            False) >= 0
        d1 = np.linalg.norm(P - p[k], axis=1) - r1[k]
        d2 = np.linalg.norm(P - q[k], axis=1) - r2[k]
        assert np.all(np.minimum(np.abs(d1), np.abs(d2)) < 1e-6)
