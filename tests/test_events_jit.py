"""The compiled loops (events.jit) against their NumPy twins: EVT 3.0 decoding and LNES
give identical events, triggers, counters and images, on clean streams and on garbage."""

import contextlib
import io

import numpy as np
import pytest

from events import EventArray, EventReader, decode_bytes, jit, lnes
from events.bench import sensor_stream, synthetic_stream
from events.formats.evt3 import Evt3Decoder, encode_evt3

pytest.importorskip("numba")  # a requirement; without it only the NumPy paths exist

W, H = 64, 48


def random_words(rng, n: int) -> list[int]:
    """``n`` EVT 3.0 words, mostly a clean stream, with each kind of fault now and then:
    coordinates just past the sensor, vectors past the right edge, TIME_LOW going back,
    TIME_HIGH jumping (a loop when near the 12-bit wrap, a glitch otherwise), triggers,
    OTHERS / CONTINUED and unknown word types; with or without the state set first."""
    high, low = int(rng.choice([0, 4093])), 0
    words = [0x8000 | high, 3, 0x3000] if rng.random() < 0.8 else []
    edge = lambda size: int(rng.choice([size - 1, size, size + 1]))  # noqa: E731
    while len(words) < n:
        kind = rng.choice(["y", "x", "base", "v12", "v8", "low", "high", "other"],
                          p=[0.2, 0.3, 0.1, 0.05, 0.1, 0.15, 0.05, 0.05])
        rare = rng.random() < 0.03
        if kind == "y":
            words.append(edge(H) if rare else int(rng.integers(0, H)))
        elif kind == "x":
            words.append(0x2000 | int(rng.integers(0, 2)) << 11
                         | (edge(W) if rare else int(rng.integers(0, W))))
        elif kind == "base":
            words.append(0x3000 | int(rng.integers(0, 2)) << 11
                         | (edge(W - 12) if rare else int(rng.integers(0, W - 24))))
        elif kind in ("v12", "v8"):
            bits = 12 if kind == "v12" else 8
            words.append((0x4000 if bits == 12 else 0x5000) | int(rng.integers(0, 1 << bits)))
        elif kind == "low":
            low = int(rng.integers(0, low + 1)) if rare else min(0xFFF, low + int(rng.integers(0, 9)))
            words.append(0x6000 | low)
        elif kind == "high":
            high = int(rng.integers(0, 0x1000)) if rare else (high + int(rng.integers(0, 3))) & 0xFFF
            low = 0
            words.append(0x8000 | high)
        else:
            words.append(int(rng.choice([0xA101, 0xA200, 0x7000, 0xE000, 0xF123]
                                        + ([0x1000, 0x9000, 0xC000] if rare else []))))
    return words


def header(width=W, height=H) -> bytes:
    return f"% evt 3.0\n% format EVT3;width={width};height={height}\n% end\n".encode()


def decoded_both_ways(data: bytes, chunk_bytes: int):
    """(compiled, NumPy) results of a whole-file read and of a chunked stream read."""
    out = []
    for off in (False, True):
        with jit.disabled() if off else contextlib.nullcontext():
            rec = decode_bytes(data, "evt3", chunk_bytes=chunk_bytes)
            with EventReader(io.BytesIO(data), chunk_bytes, "evt3") as r:
                chunks = list(r)
                streamed = (chunks, r.triggers.copy(), r.stats.as_dict())
        out.append((rec, streamed))
    return out


def assert_same_events(a: EventArray, b: EventArray):
    for name in ("t", "x", "y", "p"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name), err_msg=name)


@pytest.mark.parametrize("seed", range(40))
def test_compiled_decode_equals_numpy_on_faulty_streams(seed):
    rng = np.random.default_rng(seed)
    data = header() + np.array(random_words(rng, 3000), "<u2").tobytes()
    chunk_bytes = 2 * int(rng.choice([7, 64, 500, 4000]))
    (rec_c, (chunks_c, trig_c, stats_c)), (rec_n, (chunks_n, trig_n, stats_n)) = \
        decoded_both_ways(data, chunk_bytes)
    assert_same_events(rec_c.events, rec_n.events)
    np.testing.assert_array_equal(rec_c.triggers, rec_n.triggers)
    assert rec_c.stats.as_dict() == rec_n.stats.as_dict()
    assert [len(c) for c in chunks_c] == [len(c) for c in chunks_n]
    for a, b in zip(chunks_c, chunks_n):
        assert_same_events(a, b)
    np.testing.assert_array_equal(trig_c, trig_n)
    assert stats_c == stats_n


def test_a_clean_stream_takes_the_compiled_path_and_matches(monkeypatch):
    ev = sensor_stream(60_000, width=320, height=240)
    ev = EventArray.from_arrays(ev.t + (1 << 24) - 3000, ev.x, ev.y, ev.p, 320, 240)
    trig_words = [0x8000, 0xA101, 0xA200]  # a TIME_HIGH, then two triggers at t = 0
    data = header(320, 240) + np.array(trig_words, "<u2").tobytes() + \
        encode_evt3(ev.t, ev.x, ev.y, ev.p).astype("<u2").tobytes()
    with jit.disabled():
        ref = decode_bytes(data)
    monkeypatch.setattr(Evt3Decoder, "decode", _refuse)  # the NumPy decoder must not run
    got = decode_bytes(data, chunk_bytes=4096)
    assert_same_events(got.events, ref.events)
    assert_same_events(got.events, ev)
    np.testing.assert_array_equal(got.triggers, ref.triggers)
    assert list(got.triggers["id"]) == [1, 2] and got.stats.as_dict() == ref.stats.as_dict()
    assert got.stats.time_loops == 1 and got.stats.anomalies == 0


def _refuse(*args, **kwargs):
    raise AssertionError("the NumPy decoder ran on a clean stream")


def test_a_full_output_buffer_grows_and_the_piece_is_decoded_again():
    """read_recording's first guess (one event per word) is too small for full vectors."""
    x = np.tile(np.arange(48), 400)
    t = np.repeat(np.arange(400) * 10, 48)
    ev = EventArray.from_arrays(t, x, np.full(len(t), 3), np.ones(len(t), np.int8), W, H)
    data = header() + encode_evt3(ev.t, ev.x, ev.y, ev.p).astype("<u2").tobytes()
    assert len(ev) > len(data) // 2  # more events than words
    assert_same_events(decode_bytes(data).events, ev)


@pytest.mark.parametrize("mode", ["newest", "signed_sum"])
@pytest.mark.parametrize("resolution", [None, (80, 64)])
def test_compiled_lnes_equals_numpy_bit_for_bit(mode, resolution):
    ev = synthetic_stream(50_000, W, H, duration_us=40_000, seed=3)
    t_now = int(ev.t[0]) + 30_000
    with jit.disabled():
        ref = lnes(ev, t_now, 20_000, mode, resolution=resolution)
    got = lnes(ev, t_now, 20_000, mode, resolution=resolution)
    assert got.dtype == np.float32 and np.count_nonzero(got) > 1000
    np.testing.assert_array_equal(got, ref)


def test_compiled_newest_keeps_the_max_where_time_goes_back():
    """The compiled "newest" stores without reading while time moves on, and takes the max
    for an event older than one before it: out of order, it still equals np.maximum.at."""
    from events.lnes import _lnes_loop, _weights

    rng = np.random.default_rng(5)
    n, start, dt = 20_000, 1_000_000, 20_000
    t = np.sort(rng.integers(start, start + dt, n)).astype(np.int64)
    t[rng.choice(n, 500, replace=False)] -= rng.integers(0, dt // 2, 500)  # some events late
    t = np.maximum(t, start)
    x, y = rng.integers(0, 8, n).astype(np.uint16), rng.integers(0, 6, n).astype(np.uint16)
    p = rng.integers(0, 2, n).astype(np.int8)
    got = np.zeros(2 * 6 * 8, np.float32)
    _lnes_loop(t, x, y, p, start, dt, False, 6, 8, got)
    ref = np.zeros_like(got)
    flat = (p.astype(np.intp) * 6 + y) * 8 + x
    np.maximum.at(ref, flat, _weights(t, start + dt, dt))
    np.testing.assert_array_equal(got, ref)
