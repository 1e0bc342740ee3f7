"""Sensor augmentation of training items, and the 2D study runner."""
import json
import math
from pathlib import Path

import numpy as np
import pytest
import torch

from events import EventArray
from model.config import ConfigError
from model.data import Augment, SensorDraw, StereoFrames, draw_sensor, resensed_window

W, H = 40, 30


def _events(n=4000, seed=0):
    rng = np.random.default_rng(seed)
    return EventArray.from_arrays(np.sort(rng.integers(0, 100_000, n)), rng.integers(0, W, n),
                                  rng.integers(0, H, n), rng.integers(0, 2, n), W, H)


def _draw(keep=None, noise_hz=0.0, hot=()):
    hot = np.asarray(hot, np.int64)
    return SensorDraw(keep, noise_hz, hot, np.full(hot.shape, 300.0))


def _window(ev, t0, t1):
    w = ev.window(t0, t1)
    return np.stack([w.t, w.x, w.y, w.p])


def test_an_unchanged_sensor_sees_the_same_events():
    ev = _events()
    out = resensed_window(ev, 60_000, 33_000, _draw(), np.random.default_rng(0))
    np.testing.assert_array_equal(_window(out, 0, 10**9), _window(ev, 27_000, 60_000))


def test_dropping_follows_the_per_pixel_keep_probability():
    ev = _events(20_000)
    keep = np.ones(W * H, np.float32)
    keep[: W * H // 2] = 0.0  # the top half of the sensor is blind
    out = resensed_window(ev, 90_000, 80_000, _draw(keep), np.random.default_rng(1))
    window = ev.window(10_000, 90_000)
    assert (out.y >= H // 2).all()
    assert len(out) == int((window.y >= H // 2).sum())


def test_noise_and_hot_pixels_arrive_at_their_rates_inside_the_window():
    ev = EventArray.empty(W, H)
    hot = [5, 77]
    counts, hot_counts = [], []
    rng = np.random.default_rng(2)
    for _ in range(200):
        out = resensed_window(ev, 50_000, 20_000, _draw(None, 10.0, hot), rng)
        assert (out.t >= 30_000).all() and (out.t < 50_000).all() and (np.diff(out.t) >= 0).all()
        flat = out.y.astype(int) * W + out.x
        hot_counts.append(int(np.isin(flat, hot).sum()))
        counts.append(len(out))
    noise_mean = 10.0 * W * H * 0.02  # events per window from background activity
    hot_mean = 2 * 300.0 * 0.02
    total = noise_mean + hot_mean
    assert abs(np.mean(counts) - total) < 5 * math.sqrt(total / 200)
    assert np.mean(hot_counts) > 0.9 * hot_mean  # noise alone would put ~0.5 events there


def test_draws_stay_in_their_ranges():
    rng = np.random.default_rng(3)
    aug = Augment(event_drop=0.4, drop_pattern=0.1, noise_hz=2.0, hot_pixels=1e-2)
    for _ in range(20):
        d = draw_sensor(aug, W, H, rng)
        assert d.keep.shape == (W * H,) and (d.keep >= 0).all() and (d.keep <= 1).all()
        assert 0 <= d.noise_hz <= 2.0 and len(d.hot_idx) == len(set(d.hot_idx.tolist())) <= W * H * 1e-2 * 3
    assert draw_sensor(Augment(), W, H, rng).keep is None


def test_a_resensed_item_is_a_function_of_its_seed_and_keeps_its_hot_pixels(tiny_dataset):
    from model import create_model
    from sim.dataset import load_dataset

    cfg = create_model("tiny").cfg
    names = load_dataset(tiny_dataset).list("heter", "train")[:1]
    plain = StereoFrames(tiny_dataset, names, cfg)
    aug = Augment(hot_pixels=0.01)
    frames = StereoFrames(tiny_dataset, names, cfg, augment=aug, caches=plain.sequences)
    a, b = frames[(5, 11)], frames[(5, 11)]
    assert torch.equal(a["lnes"], b["lnes"]) and not torch.equal(a["lnes"], plain[5]["lnes"])
    # The added pixels are those of one drawn sensor: present in both windows of the item.
    new_now = (a["lnes"] > 0) & (plain[5]["lnes"] == 0)
    new_before = (a["gate_buffer"] > 0) & (plain[5]["gate_buffer"] == 0)
    pixels_now, pixels_before = new_now.any(1), new_before.any(1)
    assert pixels_now.sum() > 0
    assert (pixels_now & pixels_before).sum() >= 0.5 * pixels_now.sum()


STUDY = """
base: {train: tiny, steps: 2}
rows:
  - name: reference
  - name: same as reference
  - name: sensor augmentation
    train: {event_drop: 0.3, noise_hz: 1.0}
  - name: half the data
    data: 0.5
"""


def test_study_rows_are_paired_on_the_same_frames_and_kept_on_rerun(tiny_dataset, tmp_path):
    from model.study import run_study

    spec = tmp_path / "study.yaml"
    spec.write_text(STUDY)
    out = tmp_path / "out"
    logs = []
    results = run_study(spec, tiny_dataset, tiny_dataset, out, every=1, log=logs.append)
    assert [r["name"] for r in results] == ["reference", "same as reference", "sensor augmentation", "half the data"]
    assert results[3]["train_sequences"] < results[0]["train_sequences"]
    # Identical settings train identical weights: the paired difference is exactly zero.
    assert results[1]["per_sequence"] == results[0]["per_sequence"]
    table = (out / "table.md").read_text()
    assert "| same as reference | 2 |" in table and "+0.00 [+0.00, +0.00]" in table
    assert results[0]["m2d_px"] > 0 and np.isfinite(results[0]["init_mpjpe_mm"])
    # A rerun measures nothing again; a changed row is measured again.
    logs.clear()
    run_study(spec, tiny_dataset, tiny_dataset, out, every=1, log=logs.append)
    assert not [line for line in logs if "steps on" in line]
    spec.write_text(STUDY.replace("noise_hz: 1.0", "noise_hz: 2.0"))
    run_study(spec, tiny_dataset, tiny_dataset, out, every=1, log=logs.append)
    assert [line.split("]")[0] for line in logs if "steps on" in line] == ["[sensor augmentation"]
    assert len(json.loads((out / "results.json").read_text())["rows"]) == 4


@pytest.mark.parametrize("text, message", [
    ("rows: [{name: a, trian: {}}]", "rows\\[0\\]: unknown key 'trian'"),
    ("rows: [{train: {}}]", "rows\\[0\\]: no name"),
    ("rows: [{name: a, data: 2}]", "rows\\[0\\].data"),
    ("rows: [{name: a}, {name: A}]", "two rows share a name"),
    ("base: {stepz: 3}\nrows: [{name: a}]", "unknown key 'stepz'"),
])
def test_bad_study_files_name_the_key(tmp_path, text, message):
    from model.study import load_study

    spec = tmp_path / "s.yaml"
    spec.write_text(text)
    with pytest.raises(ConfigError, match=message):
        load_study(spec)


def test_a_bad_training_key_in_a_row_names_the_row(tmp_path):
    from model.study import Row, row_configs

    with pytest.raises(ConfigError, match="row 'x'.*coord_2e"):
        row_configs("tiny", Row("x", {"coord_2e": 1.0}, {}, 2, 1.0), tmp_path)


def test_a_bad_model_row_stops_the_study_before_anything_trains(tiny_dataset, tmp_path):
    from model.study import run_study

    spec = tmp_path / "study.yaml"
    spec.write_text(STUDY + "  - name: odd input\n    model: {input: {width: 90, height: 62}}\n")
    logs = []
    with pytest.raises(ConfigError, match="multiples of 4"):
        run_study(spec, tiny_dataset, tiny_dataset, tmp_path / "out", every=1, log=logs.append)
    assert logs == [] and not (tmp_path / "out" / "results.json").exists()


def test_the_committed_study_file_loads():
    from model.study import load_study

    base, rows = load_study(Path(__file__).resolve().parents[1] / "model" / "configs" / "study_2d.yaml")
    assert base == "demo" and rows[0].name == "demo recipe" and len(rows) > 5
