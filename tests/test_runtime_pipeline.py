"""The lean runtime: replay conformance, tiers, sinks (JSONL, CSV, CAN + DBC), load and faults."""
import json
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import events
from bundle import BundleError
from runtime import (ArraySource, ConfigError, FileSource, Hysteresis, Pipeline, SinkSet, load_config,
                     make_sink, open_bundle, replay_recording, run_stream)
from runtime.can_codec import DBC_PATH, dbc_text
from runtime.sinks import CanSink, JsonlSink

ROOT = Path(__file__).resolve().parents[1]


def blob_events(duration_us, width=96, height=64, rate_per_s=40_000, seed=0, silent=None, burst=None):
    """Events of a bright blob circling the image: (t, x, y, p) sorted. silent: (t0, t1) with no
    events; burst: (t0, t1, factor) with `factor` times the rate."""
    rng = np.random.default_rng(seed)
    n = int(rate_per_s * duration_us / 1e6)
    t = np.sort(rng.integers(0, duration_us, n))
    if burst is not None:
        b0, b1, f = burst
        extra = np.sort(rng.integers(b0, b1, int(rate_per_s * (f - 1) * (b1 - b0) / 1e6)))
        t = np.sort(np.concatenate([t, extra]))
    if silent is not None:
        t = t[(t < silent[0]) | (t >= silent[1])]
    phase = 2 * np.pi * t / 1e6
    cx, cy = width / 2 + width / 4 * np.cos(phase), height / 2 + height / 4 * np.sin(phase)
    x = np.clip(np.round(cx + rng.normal(0, 4, len(t))), 0, width - 1).astype(np.uint16)
    y = np.clip(np.round(cy + rng.normal(0, 4, len(t))), 0, height - 1).astype(np.uint16)
    p = rng.integers(0, 2, len(t)).astype(np.uint8)
    return events.EventArray.from_arrays(t.astype(np.int64), x, y, p, width, height)


@pytest.fixture(scope="module")
def bundle(tiny_bundle):
    return open_bundle(tiny_bundle[0], threads=1)


def test_replay_reproduces_expected(tiny_bundle):
    rows = replay_recording(tiny_bundle[0], threads=1)
    assert {r.output for r in rows} == {"keypoints_2d", "confidence", "joints_3d_init", "joints_3d",
                                        "keypoints_2d_refined"}
    assert all(r.frames == 4 for r in rows)
    for r in rows:
        assert r.passed, (r.output, r.max_abs, r.tolerance)


def test_replay_tolerances_are_derived_and_tight(tiny_bundle):
    entry = tiny_bundle[1]["conformance"]["recording"]
    with np.load(tiny_bundle[0] / entry["expected"]) as z:
        tol = {k: z[f"tol.{k}"] for k in ("keypoints_2d", "joints_3d_init", "joints_3d", "keypoints_2d_refined")}
        shapes = {k: z[k].shape for k in tol}
    for k, v in tol.items():
        assert v.shape == shapes[k]
        assert v.min() >= entry["tolerances"][k] - 1e-9  # never below the parity gate
    # backbone outputs get the gate only; the lift widens only where it amplifies rounding
    assert np.allclose(tol["keypoints_2d"], entry["tolerances"]["keypoints_2d"])
    assert np.median(tol["joints_3d_init"]) < 2 * entry["tolerances"]["joints_3d_init"]
    assert tol["joints_3d_init"].max() > entry["tolerances"]["joints_3d_init"]  # some joints are sensitive


@pytest.mark.parametrize("tamper", ["swap_views", "lnes_dt", "rig"])
def test_replay_fails_on_wrong_input(tiny_bundle, tmp_path, tamper):
    folder = tmp_path / "b"
    shutil.copytree(tiny_bundle[0], folder)
    rec = folder / "conformance" / "recording"
    if tamper == "swap_views":
        (rec / "left.raw").rename(rec / "tmp.raw")
        (rec / "right.raw").rename(rec / "left.raw")
        (rec / "tmp.raw").rename(rec / "right.raw")
    elif tamper == "lnes_dt":  # a 25 ms LNES instead of the 33 ms the model was exported with
        m = json.loads((folder / "manifest.json").read_text())
        m["input"]["lnes"]["dt_us"] = 25_000
        (folder / "manifest.json").write_text(json.dumps(m))
    else:  # a baseline 2 mm off: the 2D is unchanged, the lift is not
        import calibration

        rig = calibration.load_rig(folder / "calibration.yaml")
        calibration.save_rig(calibration.StereoRig(rig.cam0, rig.cam1, rig.R, rig.T + [2.0, 0, 0], rig.time_offset_us),
                             folder / "calibration.yaml", format="kalibr")
    if tamper != "lnes_dt":  # a changed file is refused by its hash before anything runs
        with pytest.raises(BundleError, match="sha256 differs"):
            replay_recording(folder, threads=1)
    # Past the hash check, the replay itself catches each change.
    rows = {r.output: r for r in replay_recording(folder, threads=1, verify_files=False)}
    if tamper == "rig":
        assert rows["keypoints_2d"].passed
        assert not rows["joints_3d_init"].passed
    else:
        assert not rows["keypoints_2d"].passed and not rows["joints_3d"].passed
    assert not all(r.passed for r in rows.values())


def test_run_never_imports_torch(tiny_bundle, tmp_path):
    folder = tiny_bundle[0] / "conformance" / "recording"
    code = ("import sys, runtime.__main__ as m\n"
            f"rc = m.main(['run', '--bundle', {str(tiny_bundle[0])!r}, '--left', {str(folder / 'left.raw')!r},"
            f" '--right', {str(folder / 'right.raw')!r}, '--out', {str(tmp_path / 'p.jsonl')!r}, '--quiet',"
            " '--can', 'virtual:notorch'])\n"
            "assert rc == 0\n"
            "assert 'torch' not in sys.modules, 'torch was imported'\n"
            "assert 'model' not in sys.modules and 'export' not in sys.modules\n")
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True,
                         env={"OMP_NUM_THREADS": "1", "PATH": "/usr/bin:/bin"}, timeout=120)
    assert out.returncode == 0, out.stderr[-2000:]
    summary = json.loads(out.stdout)
    lines = (tmp_path / "p.jsonl").read_text().splitlines()
    assert len(lines) == summary["frames"] > 0
    rec = json.loads(lines[0])
    assert np.array(rec["joints_3d"]).shape == (42, 3) and np.array(rec["keypoints_2d"]).shape == (2, 42, 2)
    assert rec["tier"] in ("TRACK", "KEYFRAME", "REFINE") and rec["latency_ms"] > 0


def test_config_errors_name_the_key(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("scheduler:\n  refine_speed_mm_s: -3\n")
    with pytest.raises(ConfigError, match=r"scheduler\.refine_speed_mm_s"):
        load_config(bad)
    bad.write_text("tracker:\n  windw_px: 3\n")
    with pytest.raises(ConfigError, match=r"tracker\.windw_px: unknown key"):
        load_config(bad)
    with pytest.raises(ConfigError, match="classifier.exit"):
        load_config(classifier={"enter": 0.3, "exit": 0.5})
    assert load_config(rate_hz=30).frame_us == pytest.approx(33333.33, abs=0.01)


def test_hysteresis_does_not_flicker():
    h = Hysteresis(enter=0.6, exit=0.4, hold=2)
    probs = lambda p: np.array([p, 1 - p])  # noqa: E731
    seq = [0.7, 0.65, 0.55, 0.45, 0.62, 0.5, 0.35, 0.2, 0.1]
    events_ = [e for k, p in enumerate(seq) for e in h.update(k, probs(p))]
    kinds = [(e.kind, e.gesture, e.t_us) for e in events_]
    # class 0 starts after two runs >= 0.6, survives the dips to 0.45-0.55, ends below 0.4;
    # class 1 (0.65 at run 6, 0.8 at run 7) needs two runs of its own >= 0.6 before it starts.
    assert kinds == [("start", 0, 1), ("end", 0, 6), ("start", 1, 7)]
    assert all(0 <= e.confidence <= 1 for e in events_)


def _run(bundle, source, mode="keyframe", sinks=(), **cfg):
    pipe = Pipeline(bundle, load_config(**cfg), mode)
    results = []
    with source, SinkSet(list(sinks)) as s:
        summary = run_stream(pipe, source, s, on_frame=results.append)
    return pipe, results, summary


def test_keyframe_mode_schedules_tiers(bundle):
    ev = blob_events(1_000_000)
    src = ArraySource(ev, ev, bundle.width, bundle.height, bundle.lnes_dt_us, rate_hz=60)
    # motion triggers off: only the interval schedules the model (60 ms at 60 Hz: every 4th frame)
    pipe, res, summary = _run(bundle, src, scheduler={"max_refine_interval_ms": 60.0, "max_keyframe_interval_ms": 60.0,
                                                      "refine_speed_mm_s": 1e9, "refine_displacement_mm": 1e9})
    assert summary["frames"] == len(res) >= 58
    tiers = [r.tier for r in res]
    # 17 ms of events are not a full LNES window: no model yet, an empty frame
    assert tiers[0] == "TRACK" and not np.isfinite(res[0].joints_3d).any() and not res[0].model
    assert tiers[1] == "REFINE"  # then the model, as there is no state to track
    assert tiers.count("TRACK") > 1 and tiers.count("TRACK") < len(tiers)
    model = [i for i, t in enumerate(tiers) if t != "TRACK"]
    assert max(np.diff(model)) == 4
    assert all(np.array_equal(res[i].joints_3d, res[i - 1].joints_3d)  # hold keeps the pose
               for i in range(2, len(res)) if tiers[i] == "TRACK")
    src = ArraySource(ev, ev, bundle.width, bundle.height, bundle.lnes_dt_us, rate_hz=60)
    _, full, _ = _run(bundle, src, mode="full")
    assert full[0].tier == "TRACK" and not full[0].model  # the same warm-up in both modes
    assert {r.tier for r in full[1:]} == {"REFINE"}


def test_lk_tracker_moves_the_pose(bundle):
    ev = blob_events(500_000)
    src = ArraySource(ev, ev, bundle.width, bundle.height, bundle.lnes_dt_us, rate_hz=60)
    _, res, _ = _run(bundle, src, tracker={"method": "lk"},
                     scheduler={"refine_speed_mm_s": 1e9, "refine_displacement_mm": 1e9})
    track = [i for i, r in enumerate(res) if r.tier == "TRACK" and i > 1]
    assert track and all(np.isfinite(res[i].joints_3d).all() for i in track)
    # LK moves points where events are: some tracked frame differs from the one before
    assert any(not np.array_equal(res[i].keypoints_2d, res[i - 1].keypoints_2d) for i in track)


def test_extrapolating_tracker_translates_each_hand(bundle):
    ev = blob_events(500_000)
    src = ArraySource(ev, ev, bundle.width, bundle.height, bundle.lnes_dt_us, rate_hz=60)
    _, res, _ = _run(bundle, src, tracker={"method": "extrapolate", "max_extrapolate_ms": 1000.0},
                     scheduler={"max_refine_interval_ms": 60.0, "max_keyframe_interval_ms": 60.0,
                                "refine_speed_mm_s": 1e9, "refine_displacement_mm": 1e9})
    moved = 0
    for i in range(3, len(res)):
        if res[i].tier != "TRACK" or res[i - 1].tier == "TRACK":
            continue
        shift = (res[i].joints_3d - res[i - 1].joints_3d).reshape(2, 21, 3)
        # one rigid translation per hand: the skeleton's shape is the model's
        np.testing.assert_allclose(shift, np.broadcast_to(shift[:, :1], shift.shape), atol=1e-9)
        moved += bool(np.abs(shift).max() > 0)
    assert moved  # the random-weight model's hands move between model frames, so TRACK moves them on


def _gate_feeds(bundle, pipe, ev, rate_hz):
    """Run `pipe` over `ev` in both views; (model frames, the gate buffer each backbone call
    was given, a check that a buffer is the LNES of the window one LNES length back)."""
    src = ArraySource(ev, ev, bundle.width, bundle.height, bundle.lnes_dt_us, rate_hz=rate_hz)
    fed, real = [], pipe.engine.backbone
    pipe.engine.backbone = lambda lnes, gate_buffer=None: fed.append(gate_buffer) or real(lnes, gate_buffer)
    with src, SinkSet([]) as sinks:
        res = []
        run_stream(pipe, src, sinks, on_frame=res.append)
    model = [r for r in res if r.tier != "TRACK"]
    assert len(model) == len(fed) > 3
    dt = bundle.lnes_dt_us

    def is_window_before(r, buf):
        w = ev.window(r.t_us - 2 * dt, r.t_us - dt)
        np.testing.assert_array_equal(buf, pipe.engine.lnes((w, w), r.t_us - dt, dt))
    return model, fed, is_window_before


@pytest.mark.parametrize("refresh", [True, False])
def test_gate_gets_the_previous_window_after_track_frames(bundle, refresh):
    pipe = Pipeline(bundle, load_config(scheduler={"max_refine_interval_ms": 60.0, "max_keyframe_interval_ms": 60.0,
                                                   "refine_speed_mm_s": 1e9, "refine_displacement_mm": 1e9,
                                                   "refresh_gate": refresh}), "keyframe")
    model, fed, is_window_before = _gate_feeds(bundle, pipe, blob_events(400_000), 60)
    for r, buf in zip(model[1:], fed[1:]):  # every later model frame follows TRACK frames here
        if refresh:
            is_window_before(r, buf)
        else:
            assert buf is None


@pytest.mark.parametrize("rate_hz", [30.0, 60.0])
def test_always_full_gate_sees_one_window_before_at_any_rate(bundle, rate_hz):
    """At 30 Hz the previous frame is one LNES window before (its LNES is reused); at 60 Hz
    it is half a window before, so the gate gets the window one LNES length back, as trained."""
    pipe = Pipeline(bundle, load_config(rate_hz=rate_hz), "full")
    model, fed, is_window_before = _gate_feeds(bundle, pipe, blob_events(300_000), rate_hz)
    for r, buf in zip(model[1:], fed[1:]):
        if rate_hz == 60.0:
            is_window_before(r, buf)
        else:
            assert buf is None


def test_swept_speed_follows_the_events(bundle):
    """A band of events d px deep along a hand's outline reads as d px swept per window."""
    import cv2

    from runtime.pipeline import swept_speed

    rig, h, w = bundle.model_rig, bundle.height, bundle.width
    pose = np.tile([0.0, 0.0, 400.0], (42, 1))
    uv = rig.project(pose).reshape(2, 42, 2)
    uv[:, :21] += np.random.default_rng(0).uniform(-10, 10, (2, 21, 2))  # hand 0: a 20 px box
    uv[:, 21:] = np.nan                                                  # hand 1 not in view

    def integral(depth_px):
        img = np.zeros((2, h, w), np.uint8)
        for v in range(2):
            (x0, y0), (x1, y1) = np.floor(uv[v, :21].min(0)).astype(int), np.ceil(uv[v, :21].max(0)).astype(int)
            img[v, y0:y1, x0:x0 + depth_px] = 1  # the leading edge sweeps depth_px columns
            img[v, y0:y0 + depth_px, x0:x1] = 1
        return np.stack([cv2.integral(img[v]) for v in range(2)])

    still = swept_speed(integral(0), uv, pose, rig, 0.033, 4, 1.0)
    slow, fast = (swept_speed(integral(d), uv, pose, rig, 0.033, 4, 1.0) for d in (1, 4))
    assert still[0] == 0 and np.isnan(still[1])
    assert fast[0] > 3 * slow[0] > 0
    # about half the outline swept d px: ~d/2 px x z / f / window, mm/s
    expect = 4 / 2 * 400 / rig.cam0.K[0, 0] / 0.033
    assert 0.5 * expect < fast[0] < 1.5 * expect


def test_hand_activity_counts_a_hands_box_less_the_background():
    from runtime.pipeline import hand_activity, hand_boxes

    width, height = 96, 64
    rng = np.random.default_rng(1)
    # A uniform background of 600 events, then 200 more inside hand 0's box of view 0, all in [0, 10 ms)
    bx, by = rng.integers(0, width, 600), rng.integers(0, height, 600)
    hx, hy = rng.integers(30, 41, 200), rng.integers(20, 31, 200)
    x, y = np.concatenate([bx, hx]), np.concatenate([by, hy])
    t = np.sort(rng.integers(0, 10_000, len(x)))
    ev = events.EventArray.from_arrays(t, x.astype(np.uint16), y.astype(np.uint16), np.zeros(len(x), np.uint8),
                                       width, height)
    empty = events.EventArray.empty(width, height)
    uv = np.full((2, 42, 2), np.nan)
    uv[0, :21] = rng.uniform([32, 22], [38, 28], (21, 2))   # hand 0 in view 0 only; hand 1 nowhere
    uv[0, 0], uv[0, 1] = (32, 22), (38, 28)                  # its keypoints span [32, 38] x [22, 28]

    got = hand_activity((ev, empty), 0, 10_000, hand_boxes(uv, 2, (width, height)))
    in_box = np.count_nonzero((x >= 30) & (x <= 40) & (y >= 20) & (y <= 30))
    assert got[0] == pytest.approx(in_box - len(x) * 100 / (width * height))  # box 10 x 10 px
    assert np.isnan(got[1])
    assert hand_activity((ev, empty), 10_000, 20_000, hand_boxes(uv, 2, (width, height)))[0] == 0  # no events in that span
    # Background alone (no events near the hand) reads as nothing, never below zero.
    assert hand_activity((ev[:0], empty), 0, 10_000, hand_boxes(uv, 2, (width, height)))[0] == 0
    # A box on the image's edge is charged the background of its part inside the image only.
    edge = uv.copy()
    edge[0, :21] -= (32, 22)
    corner = np.count_nonzero((x <= 8) & (y <= 8))   # the box [-2, 8] x [-2, 8], 8 x 8 px of it in the image
    assert hand_activity((ev, empty), 0, 10_000, hand_boxes(edge, 2, (width, height)))[0] == pytest.approx(
        max(corner - len(x) * 64 / (width * height), 0.0))
    # Keypoints far off the image (a degenerate triangulation projected back), however large,
    # give a box that matches nothing, on either side and without an invalid integer cast.
    for far in (1e30, -1e300):
        off = uv.copy()
        off[0, :21] = far
        with np.errstate(all="raise"):
            boxes = hand_boxes(off, 2, (width, height), finger_margin_px=2)
        assert hand_activity((ev, empty), 0, 10_000, boxes, finger_gain=0.5)[0] == 0


def test_a_moving_finger_counts_as_its_hand_with_a_finger_gain():
    from runtime.pipeline import FINGERS, hand_activity, hand_boxes

    width, height = 96, 64
    uv = np.full((2, 42, 2), np.nan)
    hand = np.stack([np.linspace(20, 60, 21), np.linspace(10, 50, 21)], -1)   # a 40 x 40 px hand in view 0
    uv[0, :21] = hand
    index = hand[list(FINGERS[1])]                                            # the index finger's keypoints
    (fx0, fy0), (fx1, fy1) = index.min(0) - 2, index.max(0) + 2
    rng = np.random.default_rng(2)
    n = 60
    x = rng.integers(int(np.ceil(fx0)), int(np.floor(fx1)) + 1, n)
    y = rng.integers(int(np.ceil(fy0)), int(np.floor(fy1)) + 1, n)
    ev = events.EventArray.from_arrays(np.sort(rng.integers(0, 1000, n)), x.astype(np.uint16), y.astype(np.uint16),
                                       np.zeros(n, np.uint8), width, height)
    empty = events.EventArray.empty(width, height)
    density = n / (width * height)
    hand_area, finger_area = 44.0 * 44.0, (fx1 - fx0) * (fy1 - fy0)
    plain = hand_activity((ev, empty), 0, 1000, hand_boxes(uv, 2, (width, height)))[0]
    assert plain == pytest.approx(n - density * hand_area)
    boxes = hand_boxes(uv, 2, (width, height), finger_margin_px=2)
    got = hand_activity((ev, empty), 0, 1000, boxes, finger_gain=0.5)[0]
    assert got == pytest.approx(0.5 * (n - density * finger_area) / finger_area * hand_area)
    assert got > 3 * plain   # the finger's 60 events over 11 x 11 px weigh as a hand's
    # A gain too small to matter leaves the hand's own count.
    assert hand_activity((ev, empty), 0, 1000, boxes, finger_gain=1e-6)[0] == pytest.approx(plain)


def test_a_finger_box_wider_than_its_hands_is_refused():
    with pytest.raises(ConfigError, match=r"motion\.activity_finger_margin_px: expected at most activity_margin_px"):
        load_config(motion={"activity_finger_gain": 0.5, "activity_margin_px": 4, "activity_finger_margin_px": 6})


def test_scheduler_refines_on_activity_and_restarts_its_sum(bundle):
    ev = blob_events(600_000)
    fired = {}
    for threshold in (2.0, 6.0):
        src = ArraySource(ev, ev, bundle.width, bundle.height, bundle.lnes_dt_us, rate_hz=60)
        _, res, _ = _run(bundle, src, scheduler={"refine_activity": threshold, "max_refine_interval_ms": 1000.0})
        fired[threshold] = [r for r in res if r.reason.startswith("activity ")]
        assert fired[threshold] and all(r.tier == "REFINE" for r in fired[threshold])
        assert all(float(r.reason.split()[1]) >= threshold - 0.05 for r in fired[threshold])  # printed to 0.1
    # The sum restarts at each REFINE: a higher threshold fires less often.
    assert len(fired[6.0]) < len(fired[2.0])
    # Off, nothing is counted.
    pipe, res, _ = _run(bundle, ArraySource(ev, ev, bundle.width, bundle.height, bundle.lnes_dt_us, rate_hz=60),
                        scheduler={"refine_activity": None})
    assert pipe._activity == 0.0 and not any(r.reason.startswith("activity ") for r in res)
    cfg = load_config(scheduler={"refine_activity": 7.5})
    pipe = Pipeline(bundle, cfg, "keyframe")
    pipe._model_t = pipe._key_t = pipe._refine_t = 1_000_000
    pipe._activity = 8.0
    assert pipe._schedule(1_050_000, None) == (True, True, "activity 8.0 > 7.5")
    pipe._activity = 7.0
    assert pipe._schedule(1_050_000, None)[:2] == (False, False)


def test_a_late_always_full_frame_is_tracked_and_counted_whatever_the_scheduler_says(bundle):
    """ALWAYS-FULL runs the model every frame, so a late one was always due a model tier: it
    is tracked and counted late even where KEYFRAME's scheduler would not have run one."""
    import dataclasses

    ev = blob_events(300_000)
    src = ArraySource(ev, ev, bundle.width, bundle.height, bundle.lnes_dt_us, rate_hz=60)
    pipe = Pipeline(bundle, load_config(scheduler={"max_refine_interval_ms": 1000.0}), "full")
    with src:
        windows = list(src.windows())
    for w in windows[:6]:
        pipe.process(w)
    late = pipe.process(dataclasses.replace(windows[6], late=True))
    assert late.tier == "TRACK" and late.late and pipe.late_frames == 1
    assert pipe.process(windows[7]).tier == "REFINE"


def test_presence_integrals_fill_their_buffers_afresh():
    import cv2

    from runtime.pipeline import presence_integrals

    ev = blob_events(200_000)
    image = np.zeros((2, ev.height, ev.width), np.uint8)
    integral = np.zeros((2, ev.height + 1, ev.width + 1), np.int32)
    for t_end, dt in ((100_000, 33_000), (150_000, 5_000)):  # the second, sparser window must not keep the first's
        out = presence_integrals((ev, ev.window(0, 120_000)), t_end, dt, image, integral)
        assert out is integral
        for v, src in enumerate((ev, ev.window(0, 120_000))):
            w = src.window(t_end - dt, t_end)
            naive = np.zeros((ev.height, ev.width), np.uint8)
            naive[w.y, w.x] = 1
            np.testing.assert_array_equal(image[v], naive)
            np.testing.assert_array_equal(integral[v], cv2.integral(naive))
    assert integral[1, -1, -1] == 0  # view 1 has no event after 120 ms


@pytest.mark.parametrize("speed", [None, 1e9])
def test_speed_is_estimated_only_when_a_threshold_uses_it(bundle, monkeypatch, speed):
    import runtime.pipeline as P
    from runtime.sinks import frame_record

    calls = []
    real = P.presence_integrals
    monkeypatch.setattr(P, "presence_integrals", lambda *a: calls.append(1) or real(*a))
    ev = blob_events(300_000)
    src = ArraySource(ev, ev, bundle.width, bundle.height, bundle.lnes_dt_us, rate_hz=60)
    _, res, _ = _run(bundle, src, scheduler={"refine_speed_mm_s": speed, "refine_displacement_mm": None})
    posed = [r for r in res if np.isfinite(r.joints_3d).any()]
    records = [frame_record(r, (bundle.width, bundle.height), (bundle.width, bundle.height)) for r in posed]
    if speed is None:
        assert not calls and all(np.isnan(r.speed_mm_s) for r in posed)
        assert all(rec["speed_mm_s"] is None for rec in records)  # null in JSON, not NaN
        assert all("mm/s" not in r.reason for r in posed)  # no speed figure is quoted
    else:
        assert len(calls) == len(posed) - 1  # every frame after the first pose
        assert all(np.isfinite(r.speed_mm_s) for r in posed)
        assert all(isinstance(rec["speed_mm_s"], float) for rec in records)


def test_scheduler_refines_on_speed_and_travel(bundle):
    cfg = load_config(scheduler={"refine_speed_mm_s": 300.0, "refine_displacement_mm": 25.0,
                                 "max_refine_interval_ms": 400.0, "max_keyframe_interval_ms": 400.0,
                                 "model_interval_ms": 33.0})
    pipe = Pipeline(bundle, cfg, "keyframe")
    pipe._model_t = pipe._key_t = pipe._refine_t = 1_000_000
    t = 1_000_000 + 50_000
    pipe._speed, pipe._travel = 100.0, 5.0
    # Each decision says why, with the figures it compared.
    assert pipe._schedule(t, None) == (False, False, "below thresholds: speed 100 mm/s, travel 5.0 mm")
    pipe._speed = 301.0
    assert pipe._schedule(t, None) == (True, True, "speed 301 mm/s > 300")
    assert pipe._schedule(1_000_000 + 20_000, None) == (False, False, "model tier 20.0 ms ago < 33")
    pipe._speed, pipe._travel = 100.0, 26.0
    assert pipe._schedule(t, None) == (True, True, "travel 26.0 mm > 25")
    pipe._travel = 0.0
    assert pipe._schedule(1_000_000 + 400_000, None) == (True, True, "no REFINE for 400 ms")
    assert pipe._schedule(t, 0.2) == (True, False, "track confidence 0.20 < 0.35")  # tracking lost: KEYFRAME
    assert pipe._schedule(t, 0.9)[:2] == (False, False)


def test_every_frame_says_why_its_tier_was_chosen(bundle):
    ev = blob_events(500_000)
    src = ArraySource(ev, ev, bundle.width, bundle.height, bundle.lnes_dt_us, rate_hz=60)
    _, res, _ = _run(bundle, src, scheduler={"max_refine_interval_ms": 60.0, "max_keyframe_interval_ms": 60.0,
                                             "refine_speed_mm_s": 1e9, "refine_displacement_mm": 1e9,
                                             "refine_activity": None})
    reasons = [(r.tier, r.reason) for r in res]
    assert reasons[0] == ("TRACK", "warm-up: events span less than 25 ms")
    assert reasons[1] == ("REFINE", "first pose")
    assert {reason for tier, reason in reasons[2:] if tier == "REFINE"} == {"no REFINE for 60 ms"}
    track = [reason for tier, reason in reasons[2:] if tier == "TRACK"]
    assert all(reason.startswith(("model tier ", "below thresholds: ")) for reason in track)
    assert any(reason.startswith("below thresholds: ") for reason in track)
    from runtime.sinks import frame_record

    assert frame_record(res[1], (bundle.width, bundle.height), (bundle.width, bundle.height))["reason"] == "first pose"


def test_event_burst_keeps_work_bounded(bundle):
    cap = 3000
    ev = blob_events(600_000, burst=(200_000, 400_000, 10), rate_per_s=60_000)
    src = ArraySource(ev, ev, bundle.width, bundle.height, bundle.lnes_dt_us, rate_hz=60, max_events_per_view=cap)
    stats = src.stats
    windows = []
    orig = src._cut

    def spy(stream, t_end):
        out = orig(stream, t_end)
        windows.append(len(out[0]))
        return out

    src._cut = spy
    _, res, summary = _run(bundle, src, mode="full", load={"max_events_per_view": cap, "silent_us": 100_000})
    assert max(windows) <= cap
    assert stats["dropped"][0] > 0 and summary["dropped_events"] == stats["dropped"]
    burst = [r for r in res if 250_000 <= r.t_us < 400_000]
    assert all(sum(r.dropped) > 0 for r in burst)
    calm = [r.latency_ms for r in res if r.t_us < 180_000 and r.t_us > 50_000]
    assert max(r.latency_ms for r in burst) < 3 * np.median(calm) + 20


def test_silent_camera_degrades_then_recovers(bundle):
    left = blob_events(2_500_000, seed=1)
    right = blob_events(2_500_000, seed=2, silent=(700_000, 1_700_000))
    src = ArraySource(left, right, bundle.width, bundle.height, bundle.lnes_dt_us, rate_hz=60)
    _, res, summary = _run(bundle, src)
    t = np.array([r.t_us for r in res])
    assert t[-1] >= 2_400_000 and np.all(np.diff(t) > 0)  # frames kept coming
    deg = np.array([r.degraded for r in res])
    assert deg[(t > 820_000) & (t < 1_700_000)].all()
    assert not deg[t < 700_000].any() and not deg[t > 1_800_000].any()
    assert all(r.live == (True, False) for r in res if 820_000 < r.t_us < 1_700_000)
    assert not np.isfinite(res[0].joints_3d).any()  # before a full LNES window: no pose yet
    assert all(np.isfinite(r.joints_3d).all() for r in res[1:])
    # stereo is back: the first healthy frame re-runs the model
    back = int(np.argmax(t > 1_800_000))
    first_healthy = next(i for i in range(int(np.argmax(deg)), len(res)) if not deg[i] and i > np.argmax(deg))
    assert res[first_healthy].tier == "REFINE" and first_healthy <= back
    assert summary["degraded_frames"] == int(deg.sum())


def _decode_all(db, msgs):
    return [(m.arbitration_id, db.decode_message(m.arbitration_id, m.data)) for m in msgs]


def test_can_output_decodes_with_dbc(bundle, tmp_path):
    import can
    import cantools

    assert DBC_PATH.read_text() == dbc_text()  # the file in the repository is the layout sent
    db = cantools.database.load_file(str(DBC_PATH))
    ev = blob_events(300_000)
    rx = can.Bus(interface="virtual", channel="rt_test", fd=True, receive_own_messages=False)
    tx = can.Bus(interface="virtual", channel="rt_test", fd=True)
    src = ArraySource(ev, ev, bundle.width, bundle.height, bundle.lnes_dt_us, rate_hz=60)
    try:
        _, res, summary = _run(bundle, src, sinks=[CanSink(tx), JsonlSink(tmp_path / "p.jsonl")])
        msgs = []
        while (m := rx.recv(timeout=0.05)) is not None:
            msgs.append(m)
    finally:
        rx.shutdown()
        tx.shutdown()
    assert summary["sink_errors"] == {"can": 0, "jsonl": 0}
    assert len(msgs) == 12 * len(res)  # status + 5 x 3D + 6 x 2D per frame
    decoded = _decode_all(db, msgs)
    status = [d for i, d in decoded if i == 0x100]
    assert [s["TimeUs"] for s in status] == [r.t_us for r in res]
    assert {str(s["Tier"]) for s in status} <= {"TRACK", "KEYFRAME", "REFINE"}
    last = res[-1]
    j3 = {}
    for i, d in decoded[-12:]:
        if 0x101 <= i <= 0x105:
            j3.update(d)
    got = np.array([[j3[f"J{j:02d}{a}"] for a in "XYZ"] for j in range(42)])
    np.testing.assert_allclose(got, np.clip(last.joints_3d, -3276.8, 3276.7), atol=0.061)  # 0.01 (record) + 0.05 (0.1 mm step)
    assert all(m.is_fd for m in msgs) and all(not m.is_extended_id for m in msgs)
    rec = json.loads((tmp_path / "p.jsonl").read_text().splitlines()[-1])
    j2 = {}
    for i, d in decoded[-12:]:
        if 0x110 <= i <= 0x112:
            j2.update(d)
    np.testing.assert_allclose([j2["J05U"], j2["J05V"]], rec["keypoints_2d"][0][5], atol=0.051)  # the record is the CAN input


def test_can_gesture_frame_is_classic():
    import cantools

    from runtime.can_codec import encode_gesture

    db = cantools.database.load_file(str(DBC_PATH))
    ident, data, fd = encode_gesture(3, "start", 17, 0.8, 1_234_567)
    assert not fd and len(data) == 8
    d = db.decode_message(ident, data)
    assert (d["Counter"], str(d["Event"]), d["Gesture"], d["TimeMs"]) == (3, "start", 17, 1234)
    assert d["Confidence"] == pytest.approx(0.8, abs=0.004)


def test_can_bus_failure_loses_no_jsonl(bundle, tmp_path):
    import can

    tx = can.Bus(interface="virtual", channel="rt_fail", fd=True)
    can_sink = CanSink(tx)
    ev = blob_events(500_000)
    src = ArraySource(ev, ev, bundle.width, bundle.height, bundle.lnes_dt_us, rate_hz=60)
    pipe = Pipeline(bundle, load_config(), "keyframe")
    seen = []

    def close_bus(r):
        seen.append(r)
        if len(seen) == 10:
            tx.shutdown()  # the bus goes away mid-run

    with src, SinkSet([can_sink, make_sink("jsonl", tmp_path / "p.jsonl")]) as sinks:
        summary = run_stream(pipe, src, sinks, on_frame=close_bus)
    lines = (tmp_path / "p.jsonl").read_text().splitlines()
    assert len(lines) == summary["frames"] == len(seen) >= 29
    assert [json.loads(x)["t_us"] for x in lines] == [r.t_us for r in seen]
    assert summary["sink_errors"]["can"] == summary["frames"] - 10
    assert summary["sink_errors"]["jsonl"] == 0 and "can" in summary["sink_last_error"]


def test_truncated_file_ends_cleanly(tiny_bundle, bundle, tmp_path):
    ev = blob_events(800_000)
    events.write_events(tmp_path / "l.raw", ev)
    events.write_events(tmp_path / "r.raw", ev)
    data = (tmp_path / "l.raw").read_bytes()
    (tmp_path / "l_cut.raw").write_bytes(data[: len(data) // 2 + 1])  # odd: a split 16-bit word
    for name, out in (("l.raw", "full.jsonl"), ("l_cut.raw", "cut.jsonl")):
        src = FileSource(tmp_path / name, tmp_path / "r.raw", bundle.width, bundle.height, bundle.lnes_dt_us,
                         resolution=(96, 64), rate_hz=60, chunk_bytes=4096)
        _, res, summary = _run(bundle, src, sinks=[make_sink("jsonl", tmp_path / out),
                                                   make_sink("csv", tmp_path / (out + ".csv"))])
        lines = (tmp_path / out).read_text().splitlines()
        assert len(lines) == len(res) == summary["frames"]
        assert len((tmp_path / (out + ".csv")).read_text().splitlines()) == len(res) + 1
        if name == "l_cut.raw":
            assert summary["ended_by"] == "left"
            assert summary["decode"][0].get("truncated_bytes") == 1
            cut_frames = len(res)
        else:
            full_frames = len(res)
    assert 0 < cut_frames < full_frames


def test_a_joint_projected_far_past_the_views_keeps_its_last_place(bundle):
    """A refined joint near a camera's plane projects to astronomically large pixels: the
    runtime keeps that joint where the frame before had it, counts it, and the classifier's
    features stay finite."""
    from runtime.pipeline import beyond_view

    uv = np.zeros((2, 3, 2))
    uv[0, 1] = [1e30, 5.0]            # far past the view
    uv[1, 2] = [np.nan, 0.0]          # not finite
    uv[0, 0] = [-5 * 96, 3 * 64]      # a hand partly out of view: kept
    assert beyond_view(uv, 96, 64).tolist() == [False, True, True]

    pipe = Pipeline(bundle, load_config(threads=1, mode="full"), "full")
    real, calls = pipe.engine.refine, []

    def refine(bb):
        out = dict(real(bb))
        calls.append(1)
        if len(calls) == 3:
            out["keypoints_2d_refined"] = out["keypoints_2d_refined"].copy()
            out["keypoints_2d_refined"][0, 7] = [3e38, -3e38]
        return out
    pipe.engine.refine = refine
    ev = blob_events(400_000)
    src = ArraySource(ev, ev, bundle.width, bundle.height, bundle.lnes_dt_us, rate_hz=30.0)
    res = []
    with src, SinkSet([]) as sinks, np.errstate(over="raise"):
        summary = run_stream(pipe, src, sinks, on_frame=res.append)
    model = [r for r in res if r.tier == "REFINE"]
    assert len(model) >= 4 and summary["implausible_joints"] == 1
    np.testing.assert_array_equal(model[2].keypoints_2d[:, 7], model[1].keypoints_2d[:, 7])
    np.testing.assert_array_equal(model[2].joints_3d[7], model[1].joints_3d[7])
    assert np.isfinite(model[2].keypoints_2d).all() and np.abs(model[2].keypoints_2d).max() < 1e4
