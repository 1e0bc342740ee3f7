"""Streaming reads: decoder state across chunk boundaries, the 24-bit time
loop, arbitrary chunk splits, time windows, triggers kept apart."""

import io
import os

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import events
from events import EventArray, EventReader, read_recording, write_events
from events.bench import sensor_stream
from events.formats.common import make_triggers
from events.formats.evt2 import encode_evt2, encode_evt21
from events.formats.evt3 import encode_evt3

LOOP = 1 << 24
W, H = 640, 480
# Derandomized: the same examples every run. EVENTS_FUZZ_RANDOM=1 (make fuzz) draws fresh
# ones, EVENTS_FUZZ_EXAMPLES of them (see test_events_fuzz.py).
RANDOM = os.environ.get("EVENTS_FUZZ_RANDOM", "") not in ("", "0")
FAST = settings(max_examples=int(os.environ.get("EVENTS_FUZZ_EXAMPLES", 15)) if RANDOM else 15,
                deadline=None, database=None, derandomize=not RANDOM, print_blob=RANDOM,
                suppress_health_check=[HealthCheck.too_slow])


def mixed_events(seed=0, n=4000, loops=3):
    """Sensor-like runs (vector words) then scattered events over `loops` loops."""
    a = sensor_stream(n, rate_mev_s=n / 20_000, width=W, height=H, mean_run=3.0, seed=seed)
    rng = np.random.default_rng(seed)
    t = np.sort(rng.integers(0, loops * LOOP, n)) + int(a.t[-1]) + 1
    return EventArray.from_arrays(np.concatenate([a.t, t]),
                                  np.concatenate([a.x, rng.integers(0, W, n)]),
                                  np.concatenate([a.y, rng.integers(0, H, n)]),
                                  np.concatenate([a.p, rng.integers(0, 2, n)]), W, H)


def same(a, b):
    return all(np.array_equal(getattr(a, f), getattr(b, f)) for f in "txyp")


def chunks_of(data: bytes, fmt: str, chunk_bytes: int):
    with EventReader(io.BytesIO(data), chunk_bytes=chunk_bytes, format=fmt) as r:
        parts = list(r)
        return parts, r


@pytest.fixture(scope="module")
def encoded(tmp_path_factory):
    """The same events and triggers written in every RAW / DAT format."""
    d = tmp_path_factory.mktemp("stream")
    ev = mixed_events()
    trig = make_triggers(np.sort(np.random.default_rng(1).integers(0, int(ev.t[-1]), 30)),
                         np.arange(30) % 8, np.arange(30) % 2)
    files = {}
    for fmt in ("evt3", "evt2", "evt21", "evt21_legacy", "dat"):
        path = d / (f"{fmt}.dat" if fmt == "dat" else f"{fmt}.raw")
        write_events(path, ev, format=fmt, triggers=None if fmt == "dat" else trig)
        files[fmt] = path.read_bytes()
    return ev, trig, files


@pytest.mark.parametrize("fmt", ["evt3", "evt2", "evt21", "evt21_legacy", "dat"])
@pytest.mark.parametrize("chunk_bytes", [999, 4096, 1 << 20])
def test_any_chunk_split_gives_the_same_events(encoded, fmt, chunk_bytes):
    ev, trig, files = encoded
    parts, r = chunks_of(files[fmt], fmt, chunk_bytes)
    assert same(events.concatenate(parts), ev)
    assert r.stats.anomalies == 0
    if fmt != "dat":
        np.testing.assert_array_equal(r.triggers, trig)


@pytest.mark.parametrize("fmt", ["evt3", "evt2", "evt21", "evt21_legacy", "dat"])
@pytest.mark.parametrize("chunk_bytes", [1, 3, 7, 8, 13])
def test_tiny_chunks_split_every_word(encoded, fmt, chunk_bytes):
    """Byte-sized reads (words reassembled from pieces): same events and
    same counters as one read, on a prefix of the file (the prefix may end
    inside a word: that is counted the same way both times)."""
    data = encoded[2][fmt][:1501]
    parts, r = chunks_of(data, fmt, chunk_bytes)
    whole = events.decode_bytes(data, fmt)
    assert len(whole.events) > 50
    assert same(events.concatenate(parts), whole.events)
    assert r.stats.as_dict() == whole.stats.as_dict()
    assert r.stats.truncated_bytes == whole.stats.truncated_bytes


@FAST
@given(cuts=st.lists(st.integers(1, 3000), min_size=1, max_size=8).filter(
    lambda c: sum(c) >= 200))
def test_random_chunk_sizes_evt3(encoded, cuts):
    """Reads of varying size (a file object returning short reads), the
    header included."""
    ev, trig, files = encoded
    data = files["evt3"][:40_000]
    ev = events.decode_bytes(data, "evt3").events
    trig = trig[trig["t"] <= ev.t[-1]]

    class Ragged(io.BytesIO):
        k = 0

        def read(self, n=-1):
            size = cuts[self.k % len(cuts)]
            self.k += 1
            return super().read(min(n, size) if n and n > 0 else size)

    with EventReader(Ragged(data), chunk_bytes=1 << 16) as r:
        got = events.concatenate(list(r))
    assert same(got, ev)
    np.testing.assert_array_equal(r.triggers[:len(trig)], trig)


def test_state_carries_across_a_boundary_inside_a_vector_run():
    # TIME_HIGH, TIME_LOW, ADDR_Y and VECT_BASE_X in chunk 1; VECT_12 words in chunk 2.
    words = np.array([0x8000 | 0xFFF, 0x6000 | 5, 0x0000 | 11, 0x3000 | 0x800 | 200,
                      0x4000 | 0x001, 0x4000 | 0x800, 0x8000 | 0x000, 0x6000 | 1,
                      0x2000 | 9], "<u2").tobytes()
    for split in range(2, len(words), 2):
        with EventReader(io.BytesIO(words), chunk_bytes=split, format="evt3") as r:
            ev = events.concatenate(list(r))
        assert ev.x.tolist() == [200, 223, 9], split
        assert ev.y.tolist() == [11, 11, 11]
        assert ev.p.tolist() == [1, 1, 0]
        # The third event is after a loop: 0xFFF -> 0x000 is 4096 us later, not 16.7 s earlier.
        assert ev.t.tolist() == [0xFFF005, 0xFFF005, LOOP + 1]
        assert r.stats.time_loops == 1


def test_evt3_time_loop_many_times_over(tmp_path):
    rng = np.random.default_rng(5)
    t = np.sort(rng.integers(0, 10 * LOOP, 5000))
    ev = EventArray.from_arrays(t, rng.integers(0, W, 5000), rng.integers(0, H, 5000),
                                rng.integers(0, 2, 5000), W, H)
    path = tmp_path / "long.raw"
    write_events(path, ev)
    rec = read_recording(path, chunk_bytes=999)
    assert same(rec.events, ev)
    assert rec.stats.time_loops == int(t[-1] // LOOP)
    assert ev.duration_us > 9 * LOOP


# Many windows per chunk; many chunks per window.
@pytest.mark.parametrize("dt", [33_000, 20_000_000])
def test_windows_are_consecutive_and_match_iter_windows(encoded, dt):
    ev, _, files = encoded
    got = list(EventReader(io.BytesIO(files["evt3"]), chunk_bytes=5000,
                           format="evt3").windows(dt))
    ref = list(ev.iter_windows(dt))
    assert [e for e, _ in got] == [e for e, _ in ref]
    assert all(same(a, b) for (_, a), (_, b) in zip(got, ref))
    ends = np.array([e for e, _ in got])
    assert np.all(np.diff(ends) == dt)
    assert sum(len(w) for _, w in got) == len(ev)
    for end, w in got[:50]:
        assert len(w) == 0 or (w.t[0] >= end - dt and w.t[-1] < end)


def test_windows_with_start_and_gaps():
    ev = EventArray.from_arrays([100, 150, 5_000, 5_001], [1, 2, 3, 4], [0] * 4, [1] * 4, 8, 8)
    r = EventReader(io.BytesIO(_raw_bytes(ev)), chunk_bytes=6, format="evt3")
    wins = list(r.windows(1000, start=120))
    assert [e for e, _ in wins] == [1120, 2120, 3120, 4120, 5120]
    assert [len(w) for _, w in wins] == [1, 0, 0, 0, 2]  # the event at 100 is before start


def _raw_bytes(ev):
    return encode_evt3(ev.t, ev.x, ev.y, ev.p).astype("<u2").tobytes()


def test_windows_validate_dt():
    r = EventReader(io.BytesIO(_raw_bytes(EventArray.empty(4, 4))), format="evt3")
    with pytest.raises(ValueError, match="dt_us must be a positive int"):
        next(r.windows(0))
    assert list(r.windows(10)) == []


def test_reader_is_a_context_manager_and_single_pass(tmp_path):
    path = tmp_path / "a.raw"
    ev = mixed_events(n=500, loops=1)
    write_events(path, ev)
    with EventReader(path, chunk_bytes=1000) as r:
        assert r.format == "evt3" and (r.width, r.height) == (W, H)
        assert r.header["evt"] == "3.0"
        first = list(r)
        assert list(r) == []  # a stream: one pass
    assert r._f.closed
    assert same(events.concatenate(first), ev)


def test_triggers_are_kept_apart_from_change_events():
    w = np.array([0x8000, 0x6000 | 7, 0xA000 | (2 << 8) | 1, 0x0000 | 3, 0x2000 | 4,
                  0x6000 | 9, 0xA000 | (2 << 8)], "<u2").tobytes()
    with EventReader(io.BytesIO(w), chunk_bytes=4, format="evt3") as r:
        ev = events.concatenate(list(r))
        assert r.triggers.tolist() == [(7, 2, 1), (9, 2, 0)]
    assert ev.t.tolist() == [7] and r.stats.triggers == 2 and r.stats.events == 1


@FAST
@given(data=st.data())
def test_property_round_trip_any_events_any_chunks(data):
    """Random events (shared microseconds, neighbour runs, gaps of a loop and
    more) -> encoder -> reader in random-sized chunks: the same events."""
    n = data.draw(st.integers(0, 100))
    gaps = data.draw(st.lists(st.sampled_from([0, 0, 0, 1, 2, 4095, 4096, 70_000, LOOP - 1,
                                               LOOP, LOOP + 3]), min_size=n, max_size=n))
    # The first event within the first loop: the encoders alone (no header) keep
    # times modulo the loop; write_events adds the time base for the rest.
    gaps = np.array(gaps, np.int64)
    gaps[:1] = 0
    t = np.cumsum(gaps) + data.draw(st.integers(0, LOOP - 1))
    ints = lambda lo, hi: np.array(data.draw(st.lists(st.integers(lo, hi), min_size=n,  # noqa
                                                      max_size=n)), np.int64)
    x, y, p = ints(0, 2047), ints(0, 7), ints(0, 1)
    if n > 3:  # neighbour runs, so that vector words appear
        x[1::2] = np.minimum(x[0::2][:len(x[1::2])] + 1, 2047)
    ev = EventArray.from_arrays(t, x, y, p, 2048, 8)
    fmt = data.draw(st.sampled_from(["evt3", "evt2", "evt21", "evt21_legacy"]))
    enc = {"evt3": encode_evt3, "evt2": encode_evt2, "evt21": encode_evt21,
           "evt21_legacy": lambda *a: encode_evt21(*a, legacy=True)}[fmt]
    words = enc(ev.t, ev.x, ev.y, ev.p)
    raw = words.astype(words.dtype.newbyteorder("<")).tobytes()
    chunk = data.draw(st.sampled_from([1, 2, 5, 16, 64, 4096]))
    with EventReader(io.BytesIO(raw), chunk_bytes=chunk, format=fmt, resolution=(2048, 8)) as r:
        got = list(r)
    assert same(events.concatenate(got) if got else EventArray.empty(2048, 8), ev)
    assert r.stats.anomalies == 0


def test_whole_file_read_grows_past_its_first_guess(encoded, monkeypatch):
    ev, _, files = encoded
    from events.formats.evt3 import Evt3Decoder
    monkeypatch.setattr(Evt3Decoder, "events_per_byte", 1e-6)  # first buffer: 1024 events
    rec = events.decode_bytes(files["evt3"], chunk_bytes=3000)
    assert len(ev) > 4 * 1024
    assert same(rec.events, ev)
