"""EventArray: construction, validation, slicing, windows, stats."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from events import EventArray, concatenate

W, H = 64, 48


def make(t, x=None, y=None, p=None, width=W, height=H, **kw):
    n = len(t)
    x = np.arange(n) % max(width, 1) if x is None else x
    y = np.arange(n) % height if y is None else y
    p = np.arange(n) % 2 if p is None else p
    return EventArray.from_arrays(t, x, y, p, width, height, **kw)


def random_events(n, seed=0, span=10_000):
    rng = np.random.default_rng(seed)
    return make(np.sort(rng.integers(0, span, n)), rng.integers(0, W, n),
                rng.integers(0, H, n), rng.integers(0, 2, n))


def test_dtypes_and_len():
    ev = make([1, 2, 2, 5])
    assert len(ev) == 4
    assert (ev.t.dtype, ev.x.dtype, ev.y.dtype, ev.p.dtype) == (
        np.int64, np.uint16, np.uint16, np.int8)
    assert (ev.width, ev.height) == (W, H)


def test_fields_are_read_only_but_caller_arrays_stay_writeable():
    t = np.array([1, 2, 3], np.int64)
    ev = make(t)
    with pytest.raises(ValueError):
        ev.t[0] = 9
    t[0] = 0  # the caller's own array is untouched by the read-only view
    assert ev.t[0] == 0


def test_signed_polarity():
    ev = make([0, 1, 2], p=[1, 0, 1])
    assert ev.signed_polarity().tolist() == [1, -1, 1]
    assert ev.signed_polarity().dtype == np.int8


def test_bool_polarity_accepted():
    assert make([0, 1], p=np.array([True, False])).p.tolist() == [1, 0]


def test_empty():
    ev = EventArray.empty(W, H)
    assert len(ev) == 0 and ev.duration_us == 0
    assert ev.stats().count == 0
    assert list(ev.iter_windows(10)) == []
    assert len(ev.window(0, 100)) == 0


@pytest.mark.parametrize("field, kwargs, pattern", [
    ("x", dict(x=[0, 64, 1]), r"x\[1\] = 64 .*width=64"),
    ("x", dict(x=[0, 1, -1]), r"x\[2\] = -1"),
    ("y", dict(y=[0, 0, 48]), r"y\[2\] = 48 .*height=48"),
    ("p", dict(p=[0, -1, 1]), r"p\[1\] = -1"),
])
def test_out_of_range_names_field_and_index(field, kwargs, pattern):
    with pytest.raises(ValueError, match=pattern):
        make([0, 1, 2], **kwargs)


def test_uint16_max_coordinate_against_full_width():
    ev = make([0], x=np.array([65535], np.uint16), y=[0], width=65536)
    assert ev.x[0] == 65535


def test_decreasing_t_names_index():
    with pytest.raises(ValueError, match=r"t\[3\] = 1 < t\[2\] = 5"):
        make([0, 2, 5, 1])


def test_sort_true_is_stable():
    ev = make([5, 1, 5, 0], x=[0, 1, 2, 3], sort=True)
    assert ev.t.tolist() == [0, 1, 5, 5]
    assert ev.x.tolist() == [3, 1, 0, 2]


@pytest.mark.parametrize("kwargs, pattern", [
    (dict(x=[0, 1]), "x has length 2"),
    (dict(p=[0, 1, 0, 1]), "p has length 4"),
    (dict(x=[0.0, 1.0, 2.0]), "x must have an integer dtype"),
    (dict(width=0), "width must be in"),
    (dict(height=2.5), "height must be an int"),
])
def test_shape_dtype_resolution_errors_name_field(kwargs, pattern):
    with pytest.raises((ValueError, TypeError), match=pattern):
        make([0, 1, 2], **kwargs)


def test_t_must_be_integer():
    with pytest.raises(TypeError, match="t must have an integer dtype"):
        make(np.array([0.0, 1.0]))


def test_slicing_is_a_view_and_masks_copy():
    ev = random_events(100)
    s = ev[10:20]
    assert isinstance(s, EventArray) and len(s) == 10
    assert np.shares_memory(s.t, ev.t)
    m = ev[ev.p == 1]
    assert isinstance(m, EventArray) and np.all(m.p == 1)
    assert (m.width, m.height) == (W, H)
    one = ev[-1]
    assert len(one) == 1 and one.t[0] == ev.t[-1]
    assert ev[np.array([1, 3, 5])].t.tolist() == ev.t[[1, 3, 5]].tolist()


def test_bad_indexing():
    ev = make([0, 1, 2])
    with pytest.raises(IndexError, match="negative slice step"):
        ev[::-1]
    with pytest.raises(IndexError, match="unsort"):
        ev[np.array([2, 0])]
    with pytest.raises(IndexError, match="out of range"):
        ev[3]
    with pytest.raises(IndexError, match="mask has shape"):
        ev[np.array([True, False])]


def test_window_half_open_boundaries():
    ev = make([10, 20, 20, 30, 40])
    assert ev.window(20, 30).t.tolist() == [20, 20]
    assert ev.window(10, 41).t.tolist() == [10, 20, 20, 30, 40]
    assert ev.window(10, 40).t.tolist() == [10, 20, 20, 30]
    assert len(ev.window(41, 100)) == 0
    assert len(ev.window(30, 20)) == 0  # reversed bounds give nothing, not an error


def test_window_matches_mask_on_random_data():
    ev = random_events(2000, seed=1)
    rng = np.random.default_rng(2)
    for a, b in rng.integers(-100, 10_100, (50, 2)):
        w = ev.window(a, b)
        assert np.shares_memory(w.t, ev.t) or len(w) == 0  # a slice, no scan
        mask = (ev.t >= a) & (ev.t < b)
        assert w.t.tolist() == ev.t[mask].tolist()
        assert w.x.tolist() == ev.x[mask].tolist()


def test_iter_windows_back_to_back_cover_everything():
    ev = random_events(1000, seed=3)
    wins = list(ev.iter_windows(1000))
    assert sum(len(w) for _, w in wins) == len(ev)
    assert wins[0][0] == ev.t[0] + 1000 and wins[-1][0] >= ev.t[-1] + 1
    for t_end, w in wins:
        mask = (ev.t >= t_end - 1000) & (ev.t < t_end)
        assert w.t.tolist() == ev.t[mask].tolist()


def test_iter_windows_explicit_range_and_overlap():
    ev = make(list(range(0, 100, 10)))
    ends = [t for t, _ in ev.iter_windows(30, start=0, end=60, step_us=20)]
    assert ends == [30, 50, 70]
    counts = [len(w) for _, w in ev.iter_windows(30, start=0, end=60, step_us=20)]
    assert counts == [3, 3, 3]  # [0,30), [20,50), [40,70)
    with pytest.raises(ValueError, match="dt_us"):
        next(ev.iter_windows(0))
    with pytest.raises(ValueError, match="step_us"):
        next(ev.iter_windows(10, step_us=-1))


def test_concatenate():
    a, b = make([0, 1, 2]), make([2, 5])
    c = concatenate([a, EventArray.empty(W, H), b])
    assert c.t.tolist() == [0, 1, 2, 2, 5]
    with pytest.raises(ValueError, match=r"parts\[1\] starts at t=0"):
        concatenate([b, a])
    with pytest.raises(ValueError, match=r"parts\[1\] is 10x10"):
        concatenate([a, make([3], width=10, height=10)])
    with pytest.raises(ValueError, match="parts is empty"):
        concatenate([])


def test_stats():
    # 3 events in the first 1 ms bin, 1 in the second; pixel (1, 2) fires twice
    ev = make([0, 100, 900, 1500], x=[1, 1, 3, 4], y=[2, 2, 0, 0], p=[1, 1, 0, 1])
    s = ev.stats()
    assert s.count == 4 and ev.duration_us == 1500
    assert s.duration_s == pytest.approx(1.5e-3)
    assert s.mean_rate_ev_s == pytest.approx(4 / 1.5e-3)
    assert s.peak_rate_ev_s == pytest.approx(3000.0) and s.peak_bin_us == 1000
    assert s.on_fraction == pytest.approx(0.75)
    assert s.max_pixel_count == 2
    assert s.as_dict()["count"] == 4


def test_events_package_does_not_import_torch():
    code = ("import sys, events, events.bench, events.__main__; "
            "assert 'torch' not in sys.modules, 'events imported torch'")
    subprocess.run([sys.executable, "-c", code], check=True,
                   cwd=Path(__file__).resolve().parents[1])
