"""The deployed stage's clips are what the runtime's classifier is fed, and the gesture-aware
scheduler asks for fresh keypoints when the classifier is unsure."""
import numpy as np
import pytest

import bundle as fmt
from dataset import load_dataset
from hands import frame_features
from export.deployed import runtime_keypoints
from model.deployed import parse_feed
from runtime import load_config
from runtime.bench import run_sequence


@pytest.fixture(scope="module")
def window8_bundle(tiny_dataset, tmp_path_factory):
    """A tiny-config bundle on the tiny dataset's rig whose classifier takes 8-frame windows,
    so that its 0.5 s sequences are classified."""
    from export.bundle import write_bundle
    from model import create_model

    out = tmp_path_factory.mktemp("deployed") / "bundle"
    write_bundle(create_model("tiny", seed=0).eval(), load_dataset(tiny_dataset).rig, out, samples=2,
                 window_frames=8, log=lambda *_: None)
    return out


class RecordingSession:
    """Wraps an ONNX Runtime session; keeps every input it is run on."""

    def __init__(self, session):
        self.session, self.inputs = session, []

    def run(self, names, feeds):
        self.inputs.append({k: np.array(v) for k, v in feeds.items()})
        return self.session.run(names, feeds)


@pytest.mark.parametrize("feed", ["keyframe@60", "keyframe@30"])
def test_runtime_clips_are_the_windows_the_runtime_classifier_runs_on(tiny_dataset, window8_bundle, feed):
    name = load_dataset(tiny_dataset).list("heter", "train")[0]
    kp, conf, times = runtime_keypoints(window8_bundle, tiny_dataset, [name], feed)
    mode, rate = parse_feed(feed)
    opened = fmt.open_bundle(window8_bundle, fmt.FP32, threads=1)
    recorder = RecordingSession(opened.sessions["classifier"])
    opened.sessions["classifier"] = recorder
    run = run_sequence(opened, load_dataset(tiny_dataset).path(name), mode, load_config(rate_hz=rate, threads=1))
    runs = [r.t_us for r in run["res"] if r.probs is not None]
    assert runs and len(runs) == len(recorder.inputs)
    w, h = opened.width, opened.height
    for t in runs:
        assert np.abs(times[0] - t).min() < 1, "a classifier run off the clips' grid"
    # The first run's window is a clip, to float32 rounding (later ones lie within 1 us of
    # the grid: frame times are whole microseconds).
    j = int(np.argmin(np.abs(times[0] - runs[0])))
    clip = frame_features(kp[0][j - 7:j + 1], conf[0][j - 7:j + 1], w, h)
    np.testing.assert_allclose(recorder.inputs[0]["window"][0], clip, rtol=1e-5, atol=1e-5)
    # Held frames: between model frames the keypoints do not move, unlike ALWAYS-FULL's.
    full, _, _ = runtime_keypoints(window8_bundle, tiny_dataset, [name], f"full@{rate:g}")
    assert not np.allclose(full[0], kp[0])


def test_feeds_are_validated():
    from model.config import ConfigError
    from model.train import load_train_config

    assert parse_feed("full@30") == ("full", 30.0)
    for bad in ("keyframe", "fast@60", "keyframe@-1", "keyframe@x"):
        with pytest.raises(ValueError, match="MODE@HZ"):
            parse_feed(bad)
    import dataclasses
    cfg = load_train_config("tiny")
    with pytest.raises(ConfigError, match="stages.deployed.feeds"):
        dataclasses.replace(cfg, stages=dataclasses.replace(
            cfg.stages, deployed=dataclasses.replace(cfg.stages.deployed, feeds=("keyframe@0",))))
    with pytest.raises(ConfigError, match="stages.refit: feeds"):
        dataclasses.replace(cfg, stages=dataclasses.replace(
            cfg.stages, refit=dataclasses.replace(cfg.stages.refit, feeds=("keyframe@60",))))


def test_an_unsure_gesture_asks_for_refine(tiny_dataset, window8_bundle):
    name = load_dataset(tiny_dataset).list("heter", "train")[0]
    opened = fmt.open_bundle(window8_bundle, fmt.FP32, threads=1)
    folder = load_dataset(tiny_dataset).path(name)
    base = run_sequence(opened, folder, "keyframe", load_config(rate_hz=60, threads=1))
    # A random-weight classifier is never sure: every model interval after its first run refines.
    unsure = run_sequence(opened, folder, "keyframe", load_config(
        rate_hz=60, threads=1, scheduler={"refine_gesture_margin": 1.0}))
    reasons = [r.reason for r in unsure["res"] if r.tier == "REFINE"]
    assert any(r.startswith("gesture margin") for r in reasons)
    assert unsure["summary"]["tiers"]["REFINE"] > base["summary"]["tiers"]["REFINE"]
