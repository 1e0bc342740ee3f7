"""LNES: hand-built values, both modes against a per-event reference, config, bench."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from events import EventArray, LnesConfig, lnes, lnes_sequence, signed_surface
from events import bench
from events.__main__ import main as events_main

W, H, DT = 8, 6, 1000
REPO = Path(__file__).resolve().parents[1]


def make(t, x, y, p, width=W, height=H):
    return EventArray.from_arrays(t, x, y, p, width, height)


def reference(ev, t_now, dt, mode):
    """Per-event loop straight from the definitions (module docstring)."""
    img = np.zeros((2, ev.height, ev.width), np.float64)
    for t, x, y, p in zip(ev.t.tolist(), ev.x.tolist(), ev.y.tolist(), ev.p.tolist()):
        if not t_now - dt <= t < t_now:
            continue
        v = max(0.0, 1.0 - (t_now - t) / dt)
        if mode == "newest":
            img[p, y, x] = v  # events are time-sorted, so the last write is the newest
        else:
            img[p, y, x] += v
    return img


def test_single_event_value_at_known_age():
    ev = make([750], [3], [2], [1])
    img = lnes(ev, t_now_us=1000, dt_us=DT)
    assert img.shape == (2, H, W) and img.dtype == np.float32
    assert img[1, 2, 3] == pytest.approx(0.75)  # age 250 us of 1000
    assert np.count_nonzero(img) == 1
    off = lnes(make([750], [3], [2], [0]), 1000, DT)
    assert off[0, 2, 3] == pytest.approx(0.75) and np.count_nonzero(off[1]) == 0


def test_newest_overwrites_older_same_polarity_only():
    # ON at t=100, OFF at t=500, ON at t=300 at one pixel: ON channel keeps
    # its newest (t=300) even though an older value came first; OFF is separate.
    ev = make([100, 300, 500], [1, 1, 1], [1, 1, 1], [1, 1, 0])
    img = lnes(ev, 1000, DT, mode="newest")
    assert img[1, 1, 1] == pytest.approx(0.3)
    assert img[0, 1, 1] == pytest.approx(0.5)


def test_newest_keeps_newest_even_when_older_has_many_duplicates():
    t = np.r_[np.full(500, 200), 900]
    ev = make(t, np.zeros(501, int), np.zeros(501, int), np.ones(501, int))
    assert lnes(ev, 1000, DT)[1, 0, 0] == pytest.approx(0.9)


def test_events_outside_window_ignored_half_open():
    # window [1000, 2000): t=999 too old, t=2000 is "now", not yet in
    ev = make([999, 1000, 1999, 2000], [0, 1, 2, 3], [0, 0, 0, 0], [1, 1, 1, 1])
    for mode in ("newest", "signed_sum"):
        img = lnes(ev, 2000, DT, mode=mode)
        assert img[1, 0].tolist() == pytest.approx([0, 0, 0.999, 0, 0, 0, 0, 0])
        # the oldest event in the window weighs exactly 0: max(0, 1 - dT/dT)


def test_signed_sum_adds_and_splits_by_polarity():
    ev = EventArray.from_arrays([500, 750, 900, 600], [2, 2, 2, 4], [3, 3, 3, 0], [1, 1, 0, 0],
                                W, H, sort=True)
    img = lnes(ev, 1000, DT, mode="signed_sum")
    assert img[1, 3, 2] == pytest.approx(0.5 + 0.75)
    assert img[0, 3, 2] == pytest.approx(0.9)
    assert img[0, 0, 4] == pytest.approx(0.6)
    s = signed_surface(img)
    assert s.shape == (H, W)
    assert s[3, 2] == pytest.approx(0.5 + 0.75 - 0.9)  # the paper's S with p in {-1, +1}
    assert s[0, 4] == pytest.approx(-0.6)


@pytest.mark.parametrize("mode", ["newest", "signed_sum"])
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_matches_per_event_reference(mode, seed):
    rng = np.random.default_rng(seed)
    n, w, h = 3000, 13, 7  # small image: many duplicate cells
    t0 = 5_000_000_000  # large timestamps exercise the int64 subtraction
    ev = EventArray.from_arrays(np.sort(rng.integers(t0, t0 + 3000, n)), rng.integers(0, w, n),
                                rng.integers(0, h, n), rng.integers(0, 2, n), w, h)
    for t_now in (t0 + 500, t0 + 2000, t0 + 3100):
        got = lnes(ev, t_now, DT, mode=mode)
        np.testing.assert_allclose(got, reference(ev, t_now, DT, mode), rtol=1e-6, atol=1e-6)


def test_out_buffer_and_resolution_padding():
    ev = make([900], [7], [5], [1])
    out = np.full((2, 8, 10), 7.0, np.float32)
    res = lnes(ev, 1000, DT, out=out, resolution=(10, 8))
    assert res is out and out[1, 5, 7] == pytest.approx(0.9)
    assert np.count_nonzero(out) == 1  # stale contents cleared
    with pytest.raises(ValueError, match="out must be"):
        lnes(ev, 1000, DT, out=np.zeros((2, H, W), np.float64))
    with pytest.raises(ValueError, match="resolution 4x4 is smaller"):
        lnes(ev, 1000, DT, resolution=(4, 4))


def test_empty_window_and_bad_arguments():
    ev = make([10], [0], [0], [0])
    assert not lnes(ev, 5000, DT).any()
    with pytest.raises(ValueError, match="mode must be one of"):
        lnes(ev, 1000, DT, mode="sum")
    with pytest.raises(ValueError, match="dt_us must be positive"):
        lnes(ev, 1000, 0)


def test_lnes_sequence_matches_single_calls():
    rng = np.random.default_rng(4)
    ev = make(np.sort(rng.integers(0, 5000, 400)), rng.integers(0, W, 400),
              rng.integers(0, H, 400), rng.integers(0, 2, 400))
    ends = [1000, 1500, 4000]
    seq = lnes_sequence(ev, ends, DT, mode="signed_sum")
    assert seq.shape == (3, 2, H, W)
    for k, t_end in enumerate(ends):
        np.testing.assert_array_equal(seq[k], lnes(ev, t_end, DT, mode="signed_sum"))


def test_config_from_dict():
    assert LnesConfig.from_dict({}) == LnesConfig("newest", 33_000)
    cfg = LnesConfig.from_dict({"mode": "signed_sum", "dt_us": 20_000})
    assert cfg.as_dict() == {"mode": "signed_sum", "dt_us": 20_000}


@pytest.mark.parametrize("d, exc, pattern", [
    ({"dt": 33_000}, KeyError, "unknown LNES config key 'dt'"),
    ({"dt_us": "33ms"}, TypeError, "dt_us must be an int"),
    ({"dt_us": 33.0}, TypeError, "dt_us must be an int"),
    ({"dt_us": True}, TypeError, "dt_us must be an int"),
    ({"dt_us": -5}, ValueError, "dt_us must be positive"),
    ({"mode": 1}, TypeError, "mode must be a str"),
    ({"mode": "latest"}, ValueError, "mode must be one of"),
])
def test_config_errors_name_the_key(d, exc, pattern):
    with pytest.raises(exc, match=pattern):
        LnesConfig.from_dict(d)


def test_bench_smoke(capsys):
    r = bench.run(n_events=20_000, repeat=2, warmup=1, width=320, height=240)
    assert r["events_in_window"] == 20_000
    assert set(r["modes"]) == {"newest", "signed_sum"}
    assert all(m[path]["mev_s"] > 0 for m in r["modes"].values() for path in ("compiled", "numpy"))
    assert "Mev/s" in bench.format_report(r)
    assert events_main(["bench", "--events", "5000", "--repeat", "1", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["events"] == 5000


def test_cli_module_entry_point():
    out = subprocess.run([sys.executable, "-m", "events", "bench", "--events", "2000",
                          "--repeat", "1", "--warmup", "0"], cwd=REPO, check=True,
                         capture_output=True, text=True).stdout
    assert "CPU:" in out and "newest" in out and "signed_sum" in out
