"""Calibrating a stereo rig from blinking-checkerboard event recordings (sim/checkerboard.py)."""
import cv2
import numpy as np
import pytest

from calibration import CalibrationError, Camera, StereoRig
from calibration.from_events import (Burst, calibrate_from_events, detect_corners, find_bursts,
                                     match_bursts, parse_board, reconstruct_image)
from events import EventArray, concatenate
from sim.checkerboard import blinking_checkerboard, board_points, random_board_poses

BOARD, SQUARE = (9, 6), 25.0


def true_rig(model="radtan", offset=1234.0):
    if model == "radtan":
        d0, d1 = [-0.12, 0.05, 4e-4, -3e-4], [-0.1, 0.03, -2e-4, 5e-4]
        f0, f1 = 280.0, 283.0
    else:
        d0, d1 = [0.02, -0.01, 0.003, -0.001], [0.015, -0.005, 0.001, 0.0]
        f0, f1 = 200.0, 202.0
    cam0 = Camera.from_intrinsics(f0, f0 + 1.0, 161.3, 118.7, d0, model, (320, 240))
    cam1 = Camera.from_intrinsics(f1, f1 - 0.5, 158.2, 121.4, d1, model, (320, 240))
    R = cv2.Rodrigues(np.array([0.01, -0.03, 0.005]))[0]
    return StereoRig(cam0, cam1, R, [-64.0, 0.8, 1.5], offset)


@pytest.fixture(scope="module")
def rig():
    return true_rig()


@pytest.fixture(scope="module")
def poses(rig):
    return random_board_poses(rig, BOARD, SQUARE, n=20, seed=0)


@pytest.fixture(scope="module")
def recording(rig, poses):
    return blinking_checkerboard(rig, BOARD, SQUARE, poses=poses, seed=0)


@pytest.fixture(scope="module")
def calibrated(recording):
    return calibrate_from_events(*recording, BOARD, SQUARE)


def rel(a, b):
    return abs(a / b - 1.0)


# --------------------------------------------------------------------------- the generator

def test_generator_output(rig, recording):
    left, right = recording
    assert (left.width, left.height) == (right.width, right.height) == (320, 240)
    assert 1e6 < len(left) < 1e7 and 1e6 < len(right) < 1e7
    assert 0.3 < left.stats().on_fraction < 0.7
    # the right clock runs rig.time_offset_us behind: t_left = t_right + offset
    bl, br = find_bursts(left), find_bursts(right)
    assert len(bl) == len(br) == 40
    d = np.array([a.t_mid_us - b.t_mid_us for a, b in zip(bl, br)])
    assert np.median(d) == pytest.approx(rig.time_offset_us, abs=20)


def test_generator_is_deterministic_and_has_modes(rig):
    poses = random_board_poses(rig, BOARD, SQUARE, n=2, seed=3)
    a = blinking_checkerboard(rig, poses=poses, seed=5, noise_hz=0.1)
    b = blinking_checkerboard(rig, poses=poses, seed=5, noise_hz=0.1)
    np.testing.assert_array_equal(a[0].t, b[0].t)
    np.testing.assert_array_equal(a[1].x, b[1].x)
    inv = blinking_checkerboard(rig, poses=poses, seed=5, mode="invert", noise_hz=0.1)
    assert len(find_bursts(inv[0])) >= 3  # pose jumps fire too
    with pytest.raises(ValueError):
        blinking_checkerboard(rig, poses=poses, mode="strobe")


def test_reconstruction_finds_true_corners(rig, poses, recording):
    left = recording[0]
    bursts = find_bursts(left)
    R, t = poses[0]
    truth = rig.cam0.project(board_points(BOARD, SQUARE) @ R.T + t)
    for b in bursts[:2]:  # the board appearing, then disappearing (a negative image)
        img = reconstruct_image(left, b)
        assert img.dtype == np.uint8 and img.shape == (240, 320)
        c = detect_corners(img, BOARD)
        assert c is not None and c.shape == (54, 2)
        if np.linalg.norm(c[0] - truth[0]) > np.linalg.norm(c[0] - truth[-1]):
            c = c[::-1]
        err = np.linalg.norm(c - truth, axis=1)
        assert err.max() < 0.6 and np.sqrt(np.mean(err ** 2)) < 0.25


# --------------------------------------------------------------------------- calibration

def test_recovers_the_rig(rig, calibrated):
    est, report = calibrated
    for a, b in zip(est.cameras, rig.cameras):
        assert rel(a.fx, b.fx) < 0.005 and rel(a.fy, b.fy) < 0.005
        assert abs(a.cx - b.cx) < 3 and abs(a.cy - b.cy) < 3
    assert abs(est.baseline_mm - rig.baseline_mm) < 1.0
    np.testing.assert_allclose(est.T, rig.T, atol=1.0)
    angle = np.degrees(np.linalg.norm(cv2.Rodrigues(est.R @ rig.R.T)[0]))
    assert angle < 0.3
    assert abs(est.time_offset_us - rig.time_offset_us) < 20
    assert report.rms_stereo_px < 0.5
    assert report.rms_left_px < 0.5 and report.rms_right_px < 0.5


def test_report_lists_views(calibrated):
    _, report = calibrated
    assert len(report.views) == 40 and report.used_stereo == 40 and not report.failed
    for v in report.views:
        assert v.found_left and v.found_right and v.reason is None
        assert 0 < v.rms_left_px < 0.5 and 0 < v.rms_stereo_px < 0.5
    text = report.format()
    assert "RMS reprojection error" in text and "stereo" in text
    d = report.to_dict()
    assert d["failed"] == [] and len(d["views"]) == 40


def first_poses(recording, n):
    """The recording cut after ``n`` poses (100 ms slots from t = 100 ms)."""
    return tuple(ev.window(0, 100_000 + n * 100_000) for ev in recording)


def test_failed_views_are_listed(rig, recording):
    left, right = first_poses(recording, 10)
    bl, br = find_bursts(left), find_bursts(right)
    # drop the right camera's 3rd blink, and add a flash of random events (no board) to the left
    b = br[2]
    keep = (right.t < b.t_start_us) | (right.t >= b.t_end_us)
    right2 = right[keep]
    rng = np.random.default_rng(0)
    t0 = int(bl[5].t_end_us + 10_000)
    n = 30_000
    flash = EventArray.from_arrays(np.sort(rng.integers(t0, t0 + 2000, n)),
                                   rng.integers(0, 320, n), rng.integers(0, 240, n),
                                   rng.integers(0, 2, n), 320, 240)
    i = np.searchsorted(left.t, t0)
    j = np.searchsorted(left.t, t0 + 2000)
    left2 = concatenate([left[:i], flash, left[j:]])
    est, report = calibrate_from_events(left2, right2, BOARD, SQUARE)
    reasons = {v.index: v.reason for v in report.failed}
    assert len(report.views) == 21 and report.used_stereo == 19
    assert "right: no blink at this time" in reasons.values()
    assert any("left: board not found" in r for r in reasons.values())
    assert "failed views:" in report.format()
    assert abs(est.baseline_mm - rig.baseline_mm) < 1.0


def test_known_time_offset_and_initial_guess(rig, recording, calibrated):
    est, _ = calibrated
    est2, report = calibrate_from_events(*first_poses(recording, 8), BOARD, SQUARE,
                                         time_offset_us=1234.0, initial=est)
    assert report.time_offset_us == 1234.0
    assert rel(est2.cam0.fx, rig.cam0.fx) < 0.005


def test_resolution_mismatch_and_too_few_views(recording):
    left, right = recording
    wrong = true_rig().scaled(640, 480)
    with pytest.raises(CalibrationError, match="cam0.resolution: calibration is 640x480 but the "
                                               "events are 320x240"):
        calibrate_from_events(left, right, BOARD, SQUARE, initial=wrong)
    short = left.window(0, int(left.t[0]) + 120_000)
    with pytest.raises(CalibrationError, match="left.views: 2 blinks found in the left events"):
        calibrate_from_events(short, right, BOARD, SQUARE)
    with pytest.raises(CalibrationError, match="model"):
        calibrate_from_events(left, right, BOARD, SQUARE, model="omni")


def test_equidistant_rig():
    rig = true_rig("equidistant", offset=-500.0)
    left, right = blinking_checkerboard(rig, BOARD, SQUARE, seed=2, n_poses=16)
    est, report = calibrate_from_events(left, right, BOARD, SQUARE, model="equidistant")
    assert est.cam0.model == est.cam1.model == "equidistant"
    for a, b in zip(est.cameras, rig.cameras):
        assert rel(a.fx, b.fx) < 0.005 and rel(a.fy, b.fy) < 0.005
    assert abs(est.baseline_mm - rig.baseline_mm) < 1.0
    assert report.rms_stereo_px < 0.5


# --------------------------------------------------------------------------- pieces

def test_match_bursts_estimates_offset_and_leaves_strays():
    def bursts(times):
        return [Burst(int(t) - 1000, int(t) + 1000, float(t), 5000) for t in times]

    left = bursts([100_000, 150_000, 200_000, 250_000, 300_000])
    right = bursts([10_000 + t for t in (100_000, 150_000, 250_000, 300_000, 350_000)])
    pairs, offset = match_bursts(left, right)
    assert offset == pytest.approx(-10_000)
    assert pairs == [(0, 0), (1, 1), (2, None), (3, 2), (4, 3), (None, 4)]
    pairs, offset = match_bursts(left, right, time_offset_us=-10_000)
    assert offset == -10_000 and len(pairs) == 6


def test_find_bursts_on_synthetic_rate():
    rng = np.random.default_rng(1)
    noise = rng.integers(0, 500_000, 20_000)
    blinks = np.concatenate([c + rng.exponential(400, 40_000) for c in (100_000, 300_000)])
    t = np.sort(np.concatenate([noise, blinks.astype(np.int64)]))
    ev = EventArray.from_arrays(t, np.zeros_like(t), np.zeros_like(t), np.ones_like(t), 10, 10)
    b = find_bursts(ev)
    assert len(b) == 2
    assert b[0].t_start_us <= 100_000 < b[0].t_end_us and b[0].count > 35_000
    assert find_bursts(EventArray.empty(10, 10)) == []


def test_parse_board():
    assert parse_board("9x6") == (9, 6) and parse_board("7X5") == (7, 5)
    for bad in ("9", "9x", "axb", "1x6"):
        with pytest.raises(ValueError):
            parse_board(bad)
