"""TRACK by extrapolation and the gesture window resampled from model frames."""
import numpy as np
import pytest

from hands import frame_features
from runtime import ConfigError, load_config
from runtime.gestures import GestureRunner, resample
from runtime.tracker import ConstantVelocity, hand_centroids


def _hands(rng, shift3=(0.0, 0.0, 0.0), shift2=(0.0, 0.0)):
    pose = rng.normal(0, 30, (42, 3)) + [0, 0, 400]
    uv = rng.uniform(10, 80, (2, 42, 2))
    return pose + shift3, uv + shift2


def test_hand_centroids_skip_missing_joints():
    pts = np.arange(42 * 3, dtype=float).reshape(42, 3)
    pts[0] = np.nan
    c = hand_centroids(pts)
    np.testing.assert_allclose(c[0], pts[1:21].mean(0))
    np.testing.assert_allclose(c[1], pts[21:].mean(0))
    pts[21:] = np.nan
    assert np.isnan(hand_centroids(pts)[1]).all()


def test_constant_velocity_carries_a_steady_hand_on_and_stops_at_the_horizon():
    rng = np.random.default_rng(0)
    pose, uv = _hands(rng)
    cv = ConstantVelocity(smoothing_ms=1e-6, horizon_ms=50.0)  # no smoothing: the last velocity
    v3, v2 = np.array([300.0, -150.0, 60.0]), np.array([90.0, 30.0])  # mm/s, px/s
    for k in range(3):
        cv.measure(k * 33_000, pose + v3 * k * 0.033, uv + v2 * k * 0.033)
    last = 2 * 0.033
    p, u = cv.predict(2 * 33_000 + 20_000)
    np.testing.assert_allclose(p, pose + v3 * (last + 0.020), atol=1e-9)
    np.testing.assert_allclose(u, uv + v2 * (last + 0.020), atol=1e-9)
    far, _ = cv.predict(2 * 33_000 + 500_000)  # held beyond the horizon
    np.testing.assert_allclose(far, pose + v3 * (last + 0.050), atol=1e-9)


def test_constant_velocity_smooths_and_ignores_a_lost_hand():
    rng = np.random.default_rng(1)
    pose, uv = _hands(rng)
    cv = ConstantVelocity(smoothing_ms=33.0, horizon_ms=100.0)
    cv.measure(0, pose, uv)
    moved = pose + [33.0, 0, 0]                # 1000 mm/s for one 33 ms step
    moved[21:] = np.nan                        # hand 1 lost
    cv.measure(33_000, moved, uv)
    p, _ = cv.predict(33_000 + 10_000)
    a = 1 - np.exp(-1.0)                       # one time constant: the new velocity weighs 63 %
    np.testing.assert_allclose(p[:21] - moved[:21], np.tile([1000.0 * a * 0.010, 0, 0], (21, 1)), atol=1e-9)
    assert np.isnan(p[21:]).all()              # a lost hand stays lost, it is not invented
    p2, _ = cv.predict(33_000)
    np.testing.assert_array_equal(p2[:21], moved[:21])  # at the model frame: its pose


def test_resample_matches_numpy_interp_and_holds_at_the_ends():
    t = np.array([0.0, 40.0, 100.0, 130.0])
    vals = np.random.default_rng(2).normal(size=(4, 3, 2))
    want = np.array([-10.0, 0.0, 20.0, 40.0, 99.0, 130.0, 200.0])
    out = resample(t, vals, want)
    for i in np.ndindex(3, 2):
        np.testing.assert_allclose(out[(slice(None),) + i], np.interp(want, t, vals[(slice(None),) + i]))
    np.testing.assert_array_equal(resample(t[:1], vals[:1], want), np.repeat(vals[:1], len(want), 0))


class RecordingSession:
    """Stands in for the classifier's ONNX session: returns fixed logits and keeps each input."""

    def __init__(self):
        self.inputs = []

    def run(self, _, feeds):
        self.inputs.append(feeds["window"][0].copy())
        return [np.zeros((1, 38), np.float32)]


def _runner(frames, window=4, every=1):
    cfg = {**load_config().classifier, "window": window, "every": every, "sample_hz": 30.0, "frames": frames}
    session = RecordingSession()
    return GestureRunner(session, cfg, frames=window, image_size=(96, 64)), session


def test_model_frames_only_window_is_resampled_from_model_frames():
    rng = np.random.default_rng(3)
    model_t = np.arange(0, 300_001, 50_000)  # model frames every 50 ms
    model_uv = np.cumsum(rng.normal(0, 2, (len(model_t), 2, 42, 2)), 0) + 40
    conf = np.full((2, 42), 0.8)
    runner, session = _runner("model")
    frames = sorted({int(t) for t in np.arange(0, 300_001, 1e6 / 60)} | set(model_t.tolist()))
    for t in frames:
        if t in model_t:
            runner.update(t, model_uv[list(model_t).index(t)], conf, model_frame=True)
        else:  # a TRACK frame with points the classifier must never see
            runner.update(t, np.full((2, 42, 2), 1e4), conf * 0.1, model_frame=False)
    t_last = frames[-1]
    want = t_last - 1e6 / 30 * np.arange(3, -1, -1)
    expect = frame_features(resample(model_t.astype(float), model_uv, want),
                            np.repeat(conf[None], 4, 0), 96, 64)
    np.testing.assert_allclose(session.inputs[-1], expect, rtol=1e-6, atol=1e-6)

    runner_all, session_all = _runner("all")
    for t in frames:
        uv = model_uv[list(model_t).index(t)] if t in model_t else np.full((2, 42, 2), 1e4)
        runner_all.update(t, uv, conf, model_frame=t in model_t)
    assert not np.allclose(session_all.inputs[-1], expect)  # `all` sees the TRACK frames


def test_no_window_before_enough_history():
    runner, session = _runner("model", window=4)
    conf = np.ones((2, 42))
    uv = np.full((2, 42, 2), 30.0)
    for t in (0, 33_333, 66_667):
        assert runner.update(t, uv, conf)[0] is None
    probs, _ = runner.update(100_000, uv, conf)
    assert probs is not None and len(session.inputs) == 1


@pytest.mark.parametrize("section, key, value", [("tracker", "method", "kalman"), ("classifier", "frames", "some"),
                                                 ("tracker", "velocity_smoothing_ms", 0),
                                                 ("scheduler", "refresh_gate", "yes")])
def test_tracking_settings_are_validated(section, key, value):
    with pytest.raises(ConfigError, match=rf"^{section}\.{key}: "):
        load_config(**{section: {key: value}})
