"""Bad input: each documented case raises EventFormatError (naming the file
and byte offset) or is counted in DecodeStats; random and mutated byte
strings fed to every decoder let nothing else escape."""

import io
import os

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import events
from events import EventArray, EventFormatError, EventReader, decode_bytes, write_events
from events.formats.common import make_triggers

# The suite runs the same derandomized examples every time (a test run must not pass or
# fail by luck). A long randomised search (make fuzz): EVENTS_FUZZ_RANDOM=1 draws fresh
# examples, EVENTS_FUZZ_EXAMPLES=2000 sets how many; a failure prints the blob that
# reproduces it (@reproduce_failure).
RANDOM = os.environ.get("EVENTS_FUZZ_RANDOM", "") not in ("", "0")
FUZZ = settings(max_examples=int(os.environ.get("EVENTS_FUZZ_EXAMPLES", 40)), deadline=None,
                database=None, derandomize=not RANDOM, print_blob=RANDOM,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
W, H = 64, 48


def w3(*words) -> bytes:
    return np.array(words, "<u2").tobytes()


TH = lambda v: 0x8000 | v          # noqa: E731  EVT 3.0 word builders
TL = lambda v: 0x6000 | v          # noqa: E731
Y = lambda v: v                    # noqa: E731
X = lambda x, p=1: 0x2000 | p << 11 | x  # noqa: E731
VB = lambda x, p=1: 0x3000 | p << 11 | x  # noqa: E731
V12 = lambda m: 0x4000 | m         # noqa: E731


def _sample_files(tmp_dir):
    """One small valid file per format (events with runs, loops, triggers)."""
    rng = np.random.default_rng(0)
    n = 300
    t = np.sort(rng.integers(0, 3 << 24, n))
    t[1::2] = t[0::2]
    x = rng.integers(0, W - 2, n)
    x[1::2] = x[0::2] + 1
    y = rng.integers(0, H, n)
    y[1::2] = y[0::2]
    p = rng.integers(0, 2, n)
    p[1::2] = p[0::2]
    ev = EventArray.from_arrays(t, x, y, p, W, H)
    trig = make_triggers([5, 1 << 25], [1, 2], [1, 0])
    out = {}
    for fmt, ext in [("evt3", "raw"), ("evt2", "raw"), ("evt21", "raw"), ("evt21_legacy", "raw"),
                     ("dat", "dat"), ("npz", "npz"), ("csv", "csv")]:
        path = tmp_dir / f"{fmt}.{ext}"
        write_events(path, ev[:60] if fmt == "csv" else ev, format=fmt,
                     triggers=trig if fmt not in ("dat", "csv") else None)
        out[fmt] = path.read_bytes()
    return out


_SAMPLES = {}


def samples():
    """The sample files, made once (a plain function, not a fixture, so that
    hypothesis does not print them with every failing example)."""
    if not _SAMPLES:
        import tempfile
        from pathlib import Path
        with tempfile.TemporaryDirectory() as d:
            _SAMPLES.update(_sample_files(Path(d)))
    return _SAMPLES


# name given to in-memory data: None = the format is passed explicitly
TARGETS = [("evt3", None), ("evt2", None), ("evt21", None), ("evt21_legacy", None),
           ("dat", None), ("npz", None), ("csv", None), (None, "x.raw"), (None, "x.dat"),
           (None, "x.bin")]


def check_decode(data: bytes, fmt, name, strict=False):
    """Decode; the only exception allowed is EventFormatError, and a success
    must satisfy the EventArray and DecodeStats invariants."""
    try:
        rec = decode_bytes(data, fmt, name=name or "<fuzz>", strict=strict,
                           chunk_bytes=97)
    except EventFormatError as err:
        assert err.path == (name or "<fuzz>")
        assert err.offset is None or 0 <= err.offset <= len(data)
        assert err.path in str(err)
        return None
    ev = rec.events
    assert len(ev) == rec.stats.events
    if len(ev):
        assert np.all(np.diff(ev.t) >= 0)
        assert int(ev.x.max()) < ev.width and int(ev.y.max()) < ev.height
    assert rec.triggers.dtype.names == ("t", "id", "p")
    assert rec.stats.anomalies >= 0
    if strict:
        assert rec.stats.anomalies == 0
    return rec


@pytest.mark.parametrize("fmt, name", TARGETS)
@FUZZ
@given(data=st.binary(max_size=3000))
def test_random_bytes(fmt, name, data):
    check_decode(data, fmt, name)


@FUZZ
@given(data=st.binary(max_size=2000), signed=st.booleans())
def test_random_bytes_as_hdf5(data, signed):
    """HDF5 (h5py's C library) gets no mutated real files here, only garbage: a broken
    superblock must come back as EventFormatError."""
    pytest.importorskip("h5py")
    if signed:
        data = b"\x89HDF\r\n\x1a\n" + data
    for fmt, name in (("h5", None), (None, "x.h5")):
        check_decode(data, fmt, name)


# Positions as fractions of the file; no subnormals: ONNX Runtime sessions that flush
# denormals (as the runtime runs) leave that CPU state behind for later tests.
MUTATION = st.tuples(st.sampled_from(["flip", "set", "insert", "delete", "truncate"]),
                     st.floats(0, 1, allow_subnormal=False), st.integers(0, 255), st.integers(1, 16))


def mutate(data: bytes, ops) -> bytes:
    b = bytearray(data)
    for op, where, value, size in ops:
        if not b:
            b = bytearray([value])
        i = min(int(where * len(b)), len(b) - 1)
        if op == "flip":
            b[i] ^= 1 << (value % 8)
        elif op == "set":
            b[i] = value
        elif op == "insert":
            b[i:i] = bytes([value]) * size
        elif op == "delete":
            del b[i:i + size]
        else:
            del b[i:]
    return bytes(b)


@pytest.mark.parametrize("fmt, name", TARGETS)
@FUZZ
@given(ops=st.lists(MUTATION, min_size=1, max_size=6), strict=st.booleans())
def test_mutated_valid_files(fmt, name, ops, strict):
    base = samples()[fmt or {"x.raw": "evt3", "x.dat": "dat", "x.bin": "npz"}[name]]
    check_decode(mutate(base, ops), fmt, name, strict=strict)


@FUZZ
@given(lines=st.lists(st.binary(max_size=40), max_size=6), tail=st.binary(max_size=200))
def test_random_headers(lines, tail):
    head = b"".join(b"%" + line.replace(b"\n", b" ") + b"\n" for line in lines)
    for fmt, name in ((None, "x.raw"), ("evt3", None), (None, "x.dat")):
        check_decode(head + tail, fmt, name)
        check_decode(head + samples()["evt3"][-400:], fmt, name)


# -- the documented cases, one by one --------------------------------------------------------


def test_truncated_last_word_is_counted_with_its_offset():
    data = samples()["evt3"][:-1]
    rec = decode_bytes(data, name="t.raw")
    assert rec.stats.truncated_bytes == 1
    assert rec.stats.first_offset["truncated_bytes"] == len(data) - 1
    whole = decode_bytes(samples()["evt3"], name="t.raw")
    assert len(rec.events) <= len(whole.events)
    with pytest.raises(EventFormatError, match=rf"t\.raw: byte {len(data) - 1}: truncated_bytes"):
        decode_bytes(data, name="t.raw", strict=True)
    dat = samples()["dat"][:-3]
    assert decode_bytes(dat, name="t.dat").stats.truncated_bytes == 5


@pytest.mark.parametrize("head, offset, match", [
    (b"%\xff\xfe\x00garbage\n", 0, "not a '% key value' header line"),
    (b"% evt \xff\xfe\n", 0, "header line is not text"),
    (b"% evt 3.0\x01\x02\x03 x\n", 0, "control characters"),
    (b"% camera Prophesee\n% end\n", 25, "names no format"),
    (b"% format EVT4;height=720;width=1280\n", 0, "unknown RAW format 'EVT4'"),
    (b"% serial 1\n% evt 4.0\n", 11, "unknown RAW format 'evt 4.0'"),
    (b"% format EVT3;height=720;width=wide\n", 0, "width 'wide' is not an integer"),
    (b"% evt 3.0\n% geometry 1280-720\n", 10, "is not WxH"),
    (b"% evt 3.0\n% egoev_time_base_us soon\n", 10, "egoev_time_base_us"),
])
def test_bad_headers_raise_at_the_line(head, offset, match):
    with pytest.raises(EventFormatError, match=match) as info:
        decode_bytes(head + w3(TH(0), TL(1), Y(0), X(1)), name="h.raw")
    assert info.value.offset == offset
    assert info.value.path == "h.raw"
    assert f"h.raw: byte {offset}:" in str(info.value)


def test_a_line_that_is_not_a_header_line_ends_the_header():
    """Older files have no '% end': their data may begin with the byte '%'. A line that
    does not read as '% key value' is data, not a garbage header."""
    data = b"% evt 3.0\n% geometry 64x48\n" + w3(0x0025, TH(0), TL(1), X(2))
    rec = decode_bytes(data, name="old.raw")
    assert rec.header == {"evt": "3.0", "geometry": "64x48"}
    assert rec.events.y.tolist() == [0x25] and rec.events.x.tolist() == [2]
    assert rec.stats.anomalies == 0


@pytest.mark.parametrize("fmt, words", [
    # EVT 2.0: a TIME_HIGH that spells "% A" (t >> 6 = 0x412025), then an event.
    ("evt2", np.array([0x8 << 28 | 0x412025, 1 << 28 | 7 << 11 | 3], "<u4")),
    # EVT 3.0: an ADDR_Y of y = 0x25 first, then TIME_HIGH, TIME_LOW, ADDR_X.
    ("evt3", np.array([0x0025, 0x8001, 0x6002, 0x2005], "<u2")),
    # A stray CD word that spells "% A\n" (y 0x25, x 36, t low 41): its event is an
    # orphan (no TIME_HIGH yet) and the bytes carry no known header key.
    ("evt2", np.array([0x0A412025, 0x8 << 28 | 5, 1 << 28 | 9 << 11 | 4], "<u4")),
])
def test_headerless_stream_starting_with_percent_is_data(fmt, words):
    """The case that failed on a clean clone: a headerless stream whose first byte is '%'
    taken for a header when the caller named the encoding."""
    data = words.tobytes()
    assert data[:1] == b"%"
    rec = decode_bytes(data, fmt, resolution=(2048, 2048))
    assert rec.header == {}
    assert len(rec.events) == 1
    # Without format= there is nothing to say what the bytes are: an error, not a guess.
    with pytest.raises(EventFormatError, match=r"headerless\.raw: byte \d+: "):
        decode_bytes(data, name="headerless.raw")


def test_missing_header_raises_unless_the_format_is_given():
    data = w3(TH(0), TL(1), Y(2), X(3))
    with pytest.raises(EventFormatError, match="no '% key value' header") as info:
        decode_bytes(data, name="m.raw")
    assert info.value.offset == 0
    assert decode_bytes(data, "evt3").events.x.tolist() == [3]


def test_header_without_end_of_line_runs_out():
    data = b"% evt 3.0\n% x" + b"x" * (1 << 20)  # no newline for a MiB
    with pytest.raises(EventFormatError, match="header runs past"):
        decode_bytes(data, name="long.raw")


def test_time_high_going_back_without_a_loop_is_counted_and_clamped():
    data = w3(TH(0x800), TL(5), Y(1), X(1), TH(0x700), TL(1), X(2), X(3), TH(0x801), TL(0), X(4))
    rec = decode_bytes(data, "evt3", resolution=(W, H))
    assert rec.stats.time_backwards == 1
    assert rec.stats.first_offset["time_backwards"] == 8  # the fifth word
    assert rec.stats.non_monotonic == 2  # x = 2, 3 raised to the running maximum
    assert rec.stats.time_loops == 0
    assert rec.events.t.tolist() == [0x800005] * 3 + [0x801000]
    assert rec.events.x.tolist() == [1, 2, 3, 4]


def test_a_real_loop_is_not_an_anomaly():
    rec = decode_bytes(w3(TH(0xFFF), TL(7), Y(0), X(0), TH(0x000), TL(3), X(1)), "evt3")
    assert rec.stats.anomalies == 0 and rec.stats.time_loops == 1
    assert rec.events.t.tolist() == [0xFFF007, (1 << 24) + 3]


def test_coordinates_outside_the_sensor_are_counted_and_dropped():
    head = b"% format EVT3;height=48;width=64\n% end\n"
    data = head + w3(TH(0), TL(1), Y(3), X(10), X(64), Y(48), X(5), Y(4), VB(60), V12(0xFFF))
    rec = decode_bytes(data, name="o.raw")
    assert rec.events.x.tolist() == [10, 60, 61, 62, 63]
    assert rec.stats.out_of_bounds == 2 + 8  # x = 64, y = 48, and 8 vector bits past x = 63
    assert rec.stats.first_offset["out_of_bounds"] == len(head) + 8


def test_events_before_the_state_is_set_are_orphans():
    data = w3(X(1), TL(3), Y(2), X(2), TH(1), V12(0x3), TL(4), X(3), VB(8), V12(0x1))
    rec = decode_bytes(data, "evt3", resolution=(W, H))
    # X(1): no time, no y; X(2): no TIME_HIGH yet; V12 before any VECT_BASE_X: 2 events.
    assert rec.stats.orphan_events == 4
    assert rec.stats.first_offset["orphan_events"] == 0
    assert rec.events.x.tolist() == [3, 8] and rec.events.t.tolist() == [4100, 4100]


def test_unknown_word_types_are_counted_and_skipped():
    rec = decode_bytes(w3(TH(0), 0x1234, TL(1), Y(0), 0x9FFF, X(7), 0xE001, 0xF123), "evt3")
    assert rec.stats.unknown_words == 2 and rec.stats.first_offset["unknown_words"] == 2
    assert rec.stats.other_words == 2  # OTHERS and CONTINUED_12: valid, skipped
    assert rec.events.x.tolist() == [7]
    evt2 = np.array([0x8 << 28, 0x3 << 28, (1 << 28) | 5 << 11 | 2], "<u4").tobytes()
    rec2 = decode_bytes(evt2, "evt2", resolution=(W, H))
    assert rec2.stats.unknown_words == 1 and rec2.events.x.tolist() == [5]


@pytest.mark.parametrize("tail, offset, match", [
    (bytes((0x0E, 8)), 0, "external trigger events"),
    (bytes((0x07, 8)), 0, "unknown DAT event type 0x07"),
    (bytes((0x0C, 16)), 1, "event size 16"),
])
def test_dat_type_and_size_bytes(tail, offset, match):
    head = b"% Data file containing CD events\n% Version 2\n"
    with pytest.raises(EventFormatError, match=match) as info:
        decode_bytes(head + tail + bytes(16), name="d.dat")
    assert info.value.offset == len(head) + offset


def test_npz_and_csv_errors():
    with pytest.raises(EventFormatError, match="not a readable npz") as info:
        decode_bytes(b"PK\x03\x04 not really a zip", name="z.npz")
    assert info.value.offset == 0
    buf = io.BytesIO()
    np.savez(buf, a=np.arange(3))
    with pytest.raises(EventFormatError, match="no event columns") as info:
        decode_bytes(buf.getvalue(), name="z.npz")
    assert info.value.offset is None and "no byte offset" in str(info.value)
    csv = b"t,x,y,p\n1,2,3,1\n2,x,3,1\n"
    with pytest.raises(EventFormatError, match="not an integer") as info:
        decode_bytes(csv, name="c.csv")
    assert info.value.offset == csv.index(b"2,x")
    with pytest.raises(EventFormatError, match="fields, expected 4"):
        decode_bytes(b"1,2,3\n", name="c.csv")
    with pytest.raises(EventFormatError, match="not UTF-8") as info:
        decode_bytes(b"1,2,3,1\n\xff\n", name="c.csv")
    assert info.value.offset == 8
    csv = b"# width=4 height=4\n1,2,3,1\n0,9,0,1\n"
    rec = decode_bytes(csv, name="c.csv")
    assert rec.stats.out_of_bounds == 1
    assert rec.stats.first_offset["out_of_bounds"] == csv.index(b"0,9")


def test_strict_mode_raises_at_the_first_anomaly():
    data = w3(TH(0), TL(1), Y(0), X(1), 0x1111, X(2))
    assert decode_bytes(data, "evt3").stats.unknown_words == 1
    with pytest.raises(EventFormatError, match="byte 8: unknown_words") as info:
        decode_bytes(data, "evt3", strict=True)
    assert info.value.offset == 8


def test_error_is_a_value_error_and_pickles():
    import pickle
    err = EventFormatError("f.raw", 12, "bad")
    assert isinstance(err, ValueError)
    again = pickle.loads(pickle.dumps(err))
    assert (again.path, again.offset, again.reason, str(again)) == ("f.raw", 12, "bad",
                                                                    "f.raw: byte 12: bad")


def test_describe_lists_every_anomaly():
    d = events.DecodeStats.describe()
    assert set(d) == set(events.DecodeStats.ANOMALIES)


def test_reader_on_a_missing_file_is_an_os_error(tmp_path):
    with pytest.raises(FileNotFoundError):
        EventReader(tmp_path / "nope.raw")
