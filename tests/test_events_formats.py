"""Event file formats: bit layouts, writer -> reader round trips, headers,
resolution rules, atomic writes, and the cross-check against ``evt3``."""

import io
import os

import numpy as np
import pytest

import events
from events.bench import sensor_stream
from events import EventArray, EventFormatError, read_events, read_recording, write_events
from events.formats import FORMATS, TRIGGER_FORMATS, normalize_format
from events.formats.common import TRIGGER_DTYPE, make_triggers
from events.formats.evt2 import encode_evt2, encode_evt21
from events.formats.evt3 import encode_evt3

LOOP = 1 << 24  # EVT 3.0 time loop, us
W, H = 1280, 720


def sensor_like(n, seed=0, span_us=50_000, width=W, height=H, run=3.0):
    """Runs of neighbouring pixels sharing (t, y, p), as the sensor sends them."""
    return sensor_stream(n, rate_mev_s=n / span_us, width=width, height=height,
                                      mean_run=run, seed=seed)


def random_events(n, seed=0, span_us=40_000_000, width=W, height=H):
    """Uniform random events, many microseconds shared, spanning several loops."""
    rng = np.random.default_rng(seed)
    t = np.sort(rng.integers(0, span_us, n))
    t[1::3] = t[0::3][:len(t[1::3])]  # duplicate timestamps
    return EventArray.from_arrays(np.sort(t), rng.integers(0, width, n),
                                  rng.integers(0, height, n), rng.integers(0, 2, n),
                                  width, height)


def some_triggers(n=12, seed=0, span_us=40_000_000, max_id=15):
    rng = np.random.default_rng(seed)
    return make_triggers(np.sort(rng.integers(0, span_us, n)), rng.integers(0, max_id + 1, n),
                         rng.integers(0, 2, n))


def same(a: EventArray, b: EventArray) -> bool:
    return ((a.width, a.height) == (b.width, b.height)
            and all(np.array_equal(getattr(a, f), getattr(b, f)) for f in "txyp"))


EXT = {"evt3": ".raw", "evt2": ".raw", "evt21": ".raw", "evt21_legacy": ".raw", "dat": ".dat",
       "h5": ".h5", "npz": ".npz", "csv": ".csv"}


# -- round trips -----------------------------------------------------------------------


@pytest.mark.parametrize("fmt", FORMATS)
def test_round_trip_every_writable_format(tmp_path, fmt):
    a = sensor_like(3000, seed=1)          # runs: vector words
    b = random_events(3000, seed=2)        # scattered: ADDR_X words, three loops
    ev = EventArray.from_arrays(np.concatenate([a.t, b.t + a.t[-1]]), np.concatenate([a.x, b.x]),
                                np.concatenate([a.y, b.y]), np.concatenate([a.p, b.p]), W, H)
    trig = some_triggers(span_us=int(ev.t[-1])) if fmt in TRIGGER_FORMATS else None
    path = tmp_path / f"x{EXT[fmt]}"
    assert write_events(path, ev, format=fmt, triggers=trig) == fmt
    rec = read_recording(path)
    assert rec.format == fmt
    assert same(rec.events, ev)
    assert rec.stats.anomalies == 0, rec.stats
    assert rec.stats.events == len(ev)
    if trig is not None:
        assert rec.triggers.dtype == TRIGGER_DTYPE
        np.testing.assert_array_equal(rec.triggers, trig)
    else:
        assert len(rec.triggers) == 0


@pytest.mark.parametrize("fmt", ["evt3", "evt2", "evt21", "evt21_legacy", "dat", "npz", "csv"])
def test_round_trip_across_time_loops_and_large_times(tmp_path, fmt):
    # Three EVT 3.0 loops, a gap of more than one loop, a start far from 0.
    ev = random_events(2000, seed=3, span_us=3 * LOOP)
    t = ev.t.copy()
    t[1000:] += 2 * LOOP + 12345  # a silent gap longer than a loop
    t += 5_000_000_000            # starts at 83 min: beyond the DAT and EVT 3.0 counters
    ev = EventArray.from_arrays(t, ev.x, ev.y, ev.p, W, H)
    path = tmp_path / f"x{EXT[fmt]}"
    write_events(path, ev, format=fmt)
    rec = read_recording(path)
    assert same(rec.events, ev)
    assert rec.stats.anomalies == 0
    if fmt == "evt3":
        assert rec.stats.time_loops >= 5
        assert int(rec.header["egoev_time_base_us"]) % LOOP == 0


def test_negative_times_round_trip_through_raw(tmp_path):
    ev = EventArray.from_arrays([-5_000_000, -1, 0, 7], [1, 2, 3, 4], [0, 0, 1, 1], [1, 0, 1, 0],
                                16, 16)
    for fmt in ("evt3", "evt2", "dat"):
        path = tmp_path / f"n{EXT[fmt]}"
        write_events(path, ev, format=fmt)
        assert same(read_events(path), ev), fmt


def test_vector_words_round_trip_and_decode_exactly():
    # One row of 30 neighbouring ON pixels at one time: VECT_BASE_X + 2 x VECT_12 + VECT_8.
    x = np.arange(100, 130)
    ev = EventArray.from_arrays(np.full(30, 5000), x, np.full(30, 7), np.ones(30, int), W, H)
    words = encode_evt3(ev.t, ev.x, ev.y, ev.p)
    types = list(words >> 12)
    assert types == [0x8, 0x6, 0x0, 0x3, 0x4, 0x4, 0x5]
    assert words[3] == 0x3000 | 1 << 11 | 100
    assert list(words[4:] & 0xFFF) == [0xFFF, 0xFFF, 0x3F]
    rec = events.decode_bytes(words.astype("<u2").tobytes(), "evt3")
    assert same(rec.events, ev)


def test_evt3_hand_built_words():
    w = [0x8000 | 1, 0x6000 | 0x10,       # t = 4096 + 16
         0x0000 | 0x800 | 9,               # y = 9 (system-type bit ignored)
         0x2000 | 0x800 | 5,               # ON at x = 5
         0x3000 | 0 | 40,                  # vector base x = 40, OFF
         0x4000 | 0b101,                   # x = 40, 42; base -> 52
         0x5000 | 0xF01,                   # VECT_8 uses bits 0-7 only: x = 52; base -> 60
         0xA000 | (3 << 8) | 1,            # trigger 3 rising
         0x6000 | 0x11, 0x2000 | 59]       # t + 1: OFF at x = 59 (same y)
    rec = events.decode_bytes(np.array(w, "<u2").tobytes(), "evt3")
    e = rec.events
    assert e.t.tolist() == [4112] * 4 + [4113]
    assert e.x.tolist() == [5, 40, 42, 52, 59]
    assert e.y.tolist() == [9] * 5
    assert e.p.tolist() == [1, 0, 0, 0, 0]
    assert rec.triggers.tolist() == [(4112, 3, 1)]


def test_evt2_hand_built_words():
    th = (0x8 << 28) | 100                      # t[33:6] = 100
    on = (0x1 << 28) | (5 << 22) | (17 << 11) | 3
    trig = (0xA << 28) | (6 << 22) | (21 << 8) | 0
    rec = events.decode_bytes(np.array([th, on, trig], "<u4").tobytes(), "evt2")
    assert rec.events.t.tolist() == [6405] and rec.events.x.tolist() == [17]
    assert rec.events.y.tolist() == [3] and rec.events.p.tolist() == [1]
    assert rec.triggers.tolist() == [(6406, 21, 0)]
    ev = rec.events
    assert list(encode_evt2(ev.t, ev.x, ev.y, ev.p)) == [th, on]


def test_evt21_layouts_match_the_vendor_byte_order_example():
    # Prophesee's example: the 64-bit word 0x0102030405060708 is sent by a
    # GenX320 as 08 07 06 05 04 03 02 01 and by an IMX636 as 04 03 02 01 08 07 06 05.
    ev = EventArray.from_arrays([64 * 7 + 3] * 3, [32, 33, 40], [5] * 3, [0] * 3, W, H)
    std = encode_evt21(ev.t, ev.x, ev.y, ev.p)
    leg = encode_evt21(ev.t, ev.x, ev.y, ev.p, legacy=True)
    std_bytes, leg_bytes = std.astype("<u8").tobytes(), leg.astype("<u8").tobytes()
    for k in range(0, len(std_bytes), 8):
        s, lg = std_bytes[k:k + 8], leg_bytes[k:k + 8]
        assert lg == s[4:] + s[:4]  # halves swapped
    word = int(std[1])
    assert word >> 60 == 0x0                          # EVT_NEG
    assert (word >> 32) & 0x7FF == 5                  # y
    assert (word >> 43) & 0x7FF == 32                 # x base
    assert word & 0xFFFFFFFF == (1 << 0) | (1 << 1) | (1 << 8)
    for fmt, data in (("evt21", std_bytes), ("evt21_legacy", leg_bytes)):
        assert same(events.decode_bytes(data, fmt).events, ev)
    # Read with the wrong layout: not silently the same events.
    wrong = events.decode_bytes(std_bytes, "evt21_legacy")
    assert not same(wrong.events, ev)


def test_dat_record_layout(tmp_path):
    ev = EventArray.from_arrays([10, 20], [3, 1279], [719, 0], [1, 0], W, H)
    path = tmp_path / "a.dat"
    write_events(path, ev)
    data = path.read_bytes()
    body = data[data.index(b"% Height 720\n") + len(b"% Height 720\n"):]
    assert body[:2] == bytes((0x0C, 8))
    rec = np.frombuffer(body[2:], "<u4").reshape(-1, 2)
    assert rec[:, 0].tolist() == [10, 20]
    assert rec[0, 1] == 3 | (719 << 14) | (1 << 28)
    assert rec[1, 1] == 1279


# -- evt3 package cross-check ---------------------------------------------------------------


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_identical_to_evt3_package(tmp_path, seed):
    evt3 = pytest.importorskip("evt3")
    # Vectors (sensor-like runs), singles, three loops, triggers.
    a = sensor_like(20_000, seed=seed, span_us=200_000)
    b = random_events(5000, seed=seed, span_us=3 * LOOP)
    ev = EventArray.from_arrays(np.concatenate([a.t, b.t + a.t[-1] + 1]),
                                np.concatenate([a.x, b.x]), np.concatenate([a.y, b.y]),
                                np.concatenate([a.p, b.p]), W, H)
    trig = some_triggers(40, seed=seed, span_us=int(ev.t[-1]))
    path = tmp_path / "x.raw"
    write_events(path, ev, triggers=trig)
    ref, ref_trig = evt3.decode_file_with_triggers(str(path))
    ours = read_recording(path)
    assert (ref.sensor_width, ref.sensor_height) == (W, H)
    np.testing.assert_array_equal(ref.timestamp.astype(np.int64), ours.events.t)
    np.testing.assert_array_equal(ref.x, ours.events.x)
    np.testing.assert_array_equal(ref.y, ours.events.y)
    np.testing.assert_array_equal(ref.polarity, ours.events.p)
    assert same(ours.events, ev)
    np.testing.assert_array_equal(np.asarray(ref_trig.timestamp, np.int64), ours.triggers["t"])
    np.testing.assert_array_equal(np.asarray(ref_trig.id), ours.triggers["id"])
    np.testing.assert_array_equal(np.asarray(ref_trig.value), ours.triggers["p"])


def test_identical_to_evt3_package_on_unsorted_state_words():
    """Streams not written by our encoder: state words repeated, vectors
    without a preceding ADDR_Y change, TIME_HIGH without TIME_LOW."""
    evt3 = pytest.importorskip("evt3")
    rng = np.random.default_rng(7)
    words = [0x8000 | 3, 0x6000 | 1, 0x0000 | 4, 0x3000 | 100]
    th = 3
    for _ in range(3000):
        kind = rng.integers(0, 8)
        if kind == 0:
            th = (th + 1) & 0xFFF
            words.append(0x8000 | th)
        elif kind == 1:
            words.append(0x6000 | int(rng.integers(0, 4096)))  # may go back: clamped
        elif kind == 2:
            words.append(int(rng.integers(0, 700)))
        elif kind == 3:
            words.append(0x3000 | int(rng.integers(0, 2)) << 11 | int(rng.integers(0, 1200)))
        elif kind == 4:
            words.append(0x4000 | int(rng.integers(0, 4096)))
        elif kind == 5:
            words.append(0x5000 | int(rng.integers(0, 256)))
        else:
            words.append(0x2000 | int(rng.integers(0, 2)) << 11 | int(rng.integers(0, 1280)))
    data = np.array(words, "<u2").tobytes()
    ref = evt3.decode_bytes(data, sensor_width=W, sensor_height=H)
    rec = events.decode_bytes(data, "evt3")
    keep = (ref.x < W) & (ref.y < H)  # evt3 keeps out-of-sensor events; we drop and count them
    t_ref = ref.timestamp.astype(np.int64)[keep]
    assert rec.stats.out_of_bounds == int((~keep).sum())
    # evt3 passes backwards times through; we clamp them (counted), so compare
    # with the running maximum of its times.
    np.testing.assert_array_equal(np.maximum.accumulate(t_ref), rec.events.t)
    np.testing.assert_array_equal(ref.x[keep], rec.events.x)
    np.testing.assert_array_equal(ref.y[keep], rec.events.y)
    np.testing.assert_array_equal(ref.polarity[keep], rec.events.p)


# -- headers and formats ------------------------------------------------------------------------


def raw_file(header: bytes, words) -> bytes:
    return header + np.asarray(words, "<u2").tobytes()


EVT3_WORDS = [0x8000, 0x6000 | 1, 0x0000 | 2, 0x2000 | 3]


@pytest.mark.parametrize("header, fmt, size", [
    (b"% format EVT3;height=480;width=640\n% end\n", "evt3", (640, 480)),
    (b"% evt 3.0\n% geometry 320x240\n", "evt3", (320, 240)),
    (b"% evt 3.0\r\n% Width 304\r\n% Height 240\r\n% end\r\n", "evt3", (304, 240)),
    (b"% camera_integrator_name Prophesee\n% evt 3.0\n", "evt3", (1280, 720)),
    (b"% format EVT3\n% geometry 100x50\n% end\n", "evt3", (100, 50)),
])
def test_raw_header_variants(header, fmt, size):
    rec = events.decode_bytes(raw_file(header, EVT3_WORDS), name="h.raw")
    assert rec.format == fmt and (rec.width, rec.height) == size
    assert rec.events.t.tolist() == [1] and rec.events.x.tolist() == [3]


def test_header_end_line_lets_data_start_with_percent():
    # After '% end' the data may begin with the byte '%' (0x25): an ADDR_Y of y = 0x25.
    data = raw_file(b"% evt 3.0\n% end\n", [0x0025, 0x8000, 0x6000 | 2, 0x2000 | 1])
    rec = events.decode_bytes(data, name="a.raw")
    assert rec.events.y.tolist() == [0x25]


def test_format_keyword_overrides_and_reads_headerless_data():
    data = np.array(EVT3_WORDS, "<u2").tobytes()
    rec = events.decode_bytes(data, "evt3")
    assert rec.format == "evt3" and len(rec.events) == 1
    assert rec.header == {}


def test_explicit_format_reads_past_an_unknown_header_tag():
    data = raw_file(b"% format EVT4;height=480;width=640\n% end\n", EVT3_WORDS)
    with pytest.raises(EventFormatError, match="unknown RAW format 'EVT4'"):
        events.decode_bytes(data, name="a.raw")
    rec = events.decode_bytes(data, "evt3", name="a.raw", resolution=(640, 480))
    assert rec.format == "evt3" and rec.events.x.tolist() == [3]


def test_format_names_and_aliases():
    assert normalize_format("EVT3.0") == "evt3"
    assert normalize_format("evt 2.1") == "evt21"
    assert normalize_format("EVT21_legacy") == "evt21_legacy"
    assert normalize_format("raw") == "raw"
    with pytest.raises(ValueError, match="unknown event format"):
        normalize_format("aedat4")


def test_extension_picks_the_format_and_raw_defaults_to_evt3(tmp_path):
    ev = sensor_like(500)
    assert write_events(tmp_path / "a.raw", ev) == "evt3"
    assert write_events(tmp_path / "b.raw", ev, format="evt2") == "evt2"
    assert write_events(tmp_path / "c.bin", ev, format="npz") == "npz"
    assert read_recording(tmp_path / "b.raw").format == "evt2"
    assert read_recording(tmp_path / "c.bin").format == "npz"  # sniffed: a zip
    with pytest.raises(ValueError, match="cannot tell the format"):
        write_events(tmp_path / "d.bin", ev)


def test_write_rejects_what_a_format_cannot_hold(tmp_path):
    ev = sensor_like(100)
    trig = some_triggers(3)
    for fmt in ("dat", "csv"):
        with pytest.raises(ValueError, match="cannot store external triggers"):
            write_events(tmp_path / f"x{EXT[fmt]}", ev, triggers=trig)
    big = EventArray.from_arrays([0], [3000], [0], [1], 4096, 16)
    with pytest.raises(ValueError, match="at most 2048"):
        write_events(tmp_path / "big.raw", big)
    write_events(tmp_path / "big.dat", big)  # DAT has 14-bit coordinates
    assert same(read_events(tmp_path / "big.dat"), big)
    with pytest.raises(ValueError, match="trigger ids go up to 15"):
        write_events(tmp_path / "t.raw", ev, triggers=make_triggers([1], [20], [1]))
    write_events(tmp_path / "t2.raw", ev, format="evt2", triggers=make_triggers([1], [20], [1]))
    with pytest.raises(ValueError, match="DAT cannot encode that gap"):
        gap = EventArray.from_arrays([0, (1 << 32) + (1 << 31)], [0, 0], [0, 0], [0, 0], 8, 8)
        write_events(tmp_path / "gap.dat", gap)


def test_writes_are_atomic(tmp_path, monkeypatch):
    path = tmp_path / "a.raw"
    write_events(path, sensor_like(200))
    before = path.read_bytes()

    def boom(*a, **k):
        raise RuntimeError("disk full")

    monkeypatch.setattr(events.io, "encode_evt3", boom)
    with pytest.raises(RuntimeError):
        write_events(path, sensor_like(300))
    assert path.read_bytes() == before
    assert sorted(os.listdir(tmp_path)) == ["a.raw"]  # no temp file left behind
    monkeypatch.undo()
    write_events(path, sensor_like(300))
    assert sorted(os.listdir(tmp_path)) == ["a.raw"]
    umask = os.umask(0)
    os.umask(umask)
    assert path.stat().st_mode & 0o777 == 0o666 & ~umask  # a normal file, not mkstemp's 0600


def test_pinned_date_gives_byte_identical_files(tmp_path):
    ev = sensor_like(100)
    for ext, fmt in ((".raw", "evt3"), (".dat", "dat")):
        a, b = tmp_path / f"a{ext}", tmp_path / f"b{ext}"
        write_events(a, ev, format=fmt, header={"date": "2024-01-02 03:04:05"})
        write_events(b, ev, format=fmt, header={"Date": "2024-01-02 03:04:05"})
        assert a.read_bytes() == b.read_bytes()
        assert b"2024-01-02 03:04:05" in a.read_bytes()[:200]


def test_extra_header_lines(tmp_path):
    path = tmp_path / "a.raw"
    write_events(path, sensor_like(10), header={"serial_number": "00ca0009", "format": "EVT2"})
    rec = read_recording(path)
    assert rec.header["serial_number"] == "00ca0009"
    assert rec.header["format"].startswith("EVT3")  # the writer owns 'format'
    with pytest.raises(ValueError, match="cannot be written"):
        write_events(path, sensor_like(10), header={"bad": "two\nlines"})


# -- npz and CSV -------------------------------------------------------------------------------


def test_npz_from_elsewhere_aliases_and_structured(tmp_path):
    p1 = tmp_path / "a.npz"
    np.savez(p1, timestamp=np.array([5, 1]), x=np.array([3, 9]), y=np.array([2, 4]),
             polarity=np.array([-1, 1]))
    rec = read_recording(p1)
    assert rec.events.t.tolist() == [1, 5]  # sorted, counted
    assert rec.stats.non_monotonic == 1
    assert rec.events.p.tolist() == [1, 0]
    assert (rec.width, rec.height) == (10, 5)  # max coordinate + 1
    s = np.zeros(3, [("x", "<u2"), ("y", "<u2"), ("p", "<i2"), ("t", "<i8")])
    s["t"], s["x"], s["y"], s["p"] = [1, 2, 3], [0, 1, 2], [2, 1, 0], [1, 0, 1]
    p2 = tmp_path / "b.npz"
    np.savez(p2, events=s)
    ev = read_events(p2, resolution=(640, 480))
    assert ev.t.tolist() == [1, 2, 3] and (ev.width, ev.height) == (640, 480)


def test_npz_rejects_float_times(tmp_path):
    p = tmp_path / "f.npz"
    np.savez(p, t=np.array([0.5]), x=np.array([1]), y=np.array([1]), p=np.array([1]))
    with pytest.raises(EventFormatError, match="integer microseconds"):
        read_events(p)


def test_csv_variants(tmp_path):
    p = tmp_path / "a.csv"
    p.write_text("# recorded by hand\nx,y,p,t\n3,4,1,100\n5,6,-1,200\n\n")
    rec = read_recording(p)
    assert rec.events.t.tolist() == [100, 200] and rec.events.x.tolist() == [3, 5]
    assert rec.events.p.tolist() == [1, 0] and (rec.width, rec.height) == (6, 7)
    q = tmp_path / "b.txt"
    q.write_text("100 3 4 1\n200 5 6 0\n")  # no header row: t x y p, whitespace
    assert read_events(q).x.tolist() == [3, 5]
    m = tmp_path / "metavision.csv"
    m.write_text("3,4,1,100\n5,6,0,200\n")  # Metavision's column order, no header row
    ev = read_events(m, columns="x,y,p,t", resolution=(1280, 720))
    assert ev.t.tolist() == [100, 200] and ev.y.tolist() == [4, 6] and ev.width == 1280
    r = tmp_path / "c.csv"
    r.write_text("# width=640 height=480\nt,x,y,p\n1,2,3,1\n")
    assert (read_events(r).width, read_events(r).height) == (640, 480)
    assert (read_events(tmp_path / "c.csv", resolution=(100, 100)).width) == 100


def test_empty_files_of_each_writable_format(tmp_path):
    empty = EventArray.empty(320, 240)
    for fmt in FORMATS:
        path = tmp_path / f"e{EXT[fmt]}"
        write_events(path, empty, format=fmt)
        ev = read_events(path, format=fmt)
        assert len(ev) == 0 and (ev.width, ev.height) == (320, 240), fmt
    (tmp_path / "none.csv").write_text("t,x,y,p\n")
    assert read_events(tmp_path / "none.csv").width == 1280  # no events, no metadata


def test_recording_fields_and_public_names():
    rec = events.decode_bytes(raw_file(b"% evt 3.0\n", EVT3_WORDS), name="a.raw")
    assert isinstance(rec, events.Recording)
    assert isinstance(rec.stats, events.DecodeStats)
    assert rec.header == {"evt": "3.0"} and rec.format == "evt3"
    assert rec.triggers.dtype.names == ("t", "id", "p")
    assert issubclass(EventFormatError, ValueError)
    for name in ("read_events", "read_recording", "write_events", "EventReader",
                 "EventFormatError", "Recording", "DecodeStats"):
        assert hasattr(events, name)


def test_file_objects_are_accepted():
    buf = io.BytesIO(raw_file(b"% evt 3.0\n", EVT3_WORDS))
    assert len(read_events(buf)) == 1
