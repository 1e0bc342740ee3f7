"""DSEC's events.h5 as an event format: files the test writes with h5py in DSEC's layout
(no real one is in shared/data), read whole, in chunks, by sniffing; bad layouts refused."""
import io
import json

import numpy as np
import pytest

h5py = pytest.importorskip("h5py")

import events  # noqa: E402
from events import EventArray, EventFormatError, EventReader, read_recording  # noqa: E402
from events.__main__ import main  # noqa: E402

T_OFFSET = 52_437_125_000  # us, a DSEC-like absolute start


def dsec_events(n=20_000, seed=0):
    rng = np.random.default_rng(seed)
    t = np.sort(rng.integers(0, 2_500_000, n)).astype(np.uint32)  # 2.5 s, relative
    return (t, rng.integers(0, 640, n).astype(np.uint16), rng.integers(0, 480, n).astype(np.uint16),
            rng.integers(0, 2, n).astype(np.uint8))


def write_dsec(path, t, x, y, p, t_offset=T_OFFSET, compression=None, **attrs):
    """The layout as DSEC ships it: events/{p,t,x,y}, ms_to_idx, t_offset; no sensor size."""
    ms = np.searchsorted(t, 1000 * np.arange(int(t[-1]) // 1000 + 1), side="left")
    kw = {} if compression is None else dict(compression, chunks=(4096,))
    with h5py.File(path, "w") as f:
        g = f.create_group("events")
        for name, a in (("p", p), ("t", t), ("x", x), ("y", y)):
            g.create_dataset(name, data=a, **kw)
        f.create_dataset("ms_to_idx", data=ms.astype(np.uint64))
        f.create_dataset("t_offset", data=np.int64(t_offset))
        for k, v in attrs.items():
            f.attrs[k] = v


def same(ev, t, x, y, p, t_offset=T_OFFSET):
    return (np.array_equal(ev.t, t.astype(np.int64) + t_offset) and np.array_equal(ev.x, x)
            and np.array_equal(ev.y, y) and np.array_equal(ev.p, p.astype(np.int8)))


@pytest.fixture()
def dsec_file(tmp_path):
    cols = dsec_events()
    path = tmp_path / "events.h5"
    write_dsec(path, *cols)
    return path, cols


def test_reads_the_dsec_layout(dsec_file):
    path, cols = dsec_file
    rec = read_recording(path)
    assert rec.format == "h5" and (rec.width, rec.height) == (640, 480)
    assert rec.resolution_source.kind == "layout"
    assert same(rec.events, *cols)
    assert rec.stats.anomalies == 0 and rec.stats.events == len(cols[0])
    assert rec.header["t_offset"] == str(T_OFFSET)


@pytest.mark.parametrize("chunk_bytes", [100, 1000, 1 << 20])
def test_chunked_reads_and_windows(dsec_file, chunk_bytes):
    path, cols = dsec_file
    with EventReader(path, chunk_bytes=chunk_bytes) as r:
        parts = list(r)
    assert same(events.concatenate(parts), *cols)
    assert len(parts) == -(-len(cols[0]) // max(1, chunk_bytes // 9))
    wins = list(EventReader(path, chunk_bytes=5000).windows(33_000))
    assert sum(len(w) for _, w in wins) == len(cols[0])
    assert all(len(w) == 0 or (w.t[0] >= end - 33_000 and w.t[-1] < end) for end, w in wins)


def test_one_event_per_chunk(tmp_path):
    cols = dsec_events(50)
    write_dsec(tmp_path / "e.h5", *cols)
    with EventReader(tmp_path / "e.h5", chunk_bytes=1) as r:
        parts = list(r)
    assert len(parts) == 50 and same(events.concatenate(parts), *cols)


def test_sniffed_from_bytes_and_from_a_file_object(dsec_file):
    path, cols = dsec_file
    data = path.read_bytes()
    assert same(events.decode_bytes(data).events, *cols)  # no name: the HDF5 signature
    with open(path, "rb") as f:
        assert same(events.read_events(f, format="dsec"), *cols)


def test_compressed_like_dsec(tmp_path):
    hdf5plugin = pytest.importorskip("hdf5plugin")
    cols = dsec_events(5000, seed=3)
    path = tmp_path / "blosc.h5"
    write_dsec(path, *cols, compression=hdf5plugin.Blosc(cname="zstd", clevel=5))
    assert same(events.read_events(path), *cols)


def test_resolution_from_attributes_or_the_option(tmp_path, capsys):
    cols = dsec_events(300)
    path = tmp_path / "attrs.h5"
    write_dsec(path, *cols, width=1280, height=720)
    rec = read_recording(path)
    assert (rec.width, rec.height) == (1280, 720) and rec.resolution_source.kind == "metadata"
    small = read_recording(path, resolution=(320, 240))
    assert small.resolution_source.kind == "option"
    assert small.stats.out_of_bounds == int(((cols[1] >= 320) | (cols[2] >= 240)).sum()) > 0
    assert main(["info", str(path), "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["format"] == "h5" and d["events"] == 300
    assert d["t_first_us"] == T_OFFSET + int(cols[0][0])


def test_negative_coordinates_of_signed_columns_are_dropped_and_counted(tmp_path):
    t, x, y, p = dsec_events(1000)
    x, y = x.astype(np.int16), y.astype(np.int16)
    x[10], y[20] = -1, -3
    write_dsec(tmp_path / "signed.h5", t, x, y, p)
    rec = read_recording(tmp_path / "signed.h5", resolution=(640, 480))
    assert rec.stats.out_of_bounds == 2 and len(rec.events) == 998
    assert int(rec.events.x.max()) < 640 and int(rec.events.y.max()) < 480


def test_late_events_are_raised_and_counted(tmp_path):
    t, x, y, p = dsec_events(1000)
    t = t.copy()
    t[500] = 0  # one event back in time
    write_dsec(tmp_path / "late.h5", t, x, y, p)
    rec = read_recording(tmp_path / "late.h5")
    assert rec.stats.non_monotonic == 1 and np.all(np.diff(rec.events.t) >= 0)
    with pytest.raises(EventFormatError, match="non_monotonic"):
        read_recording(tmp_path / "late.h5", strict=True)


def test_round_trip_through_the_writer_and_convert(tmp_path, capsys):
    rng = np.random.default_rng(4)
    t = np.sort(rng.integers(10_000_000, 12_000_000, 3000))
    ev = EventArray.from_arrays(t, rng.integers(0, 346, 3000), rng.integers(0, 260, 3000),
                                rng.integers(0, 2, 3000), 346, 260)
    events.write_events(tmp_path / "w.h5", ev)
    with h5py.File(tmp_path / "w.h5") as f:  # DSEC's own keys, readable without this package
        assert int(f["t_offset"][()]) == t[0] and f["events/t"].dtype == np.uint32
        assert int(f["ms_to_idx"][1]) == int(np.searchsorted(t - t[0], 1000))
    back = events.read_events(tmp_path / "w.h5")
    assert all(np.array_equal(getattr(back, k), getattr(ev, k)) for k in "txyp")
    assert (back.width, back.height) == (346, 260)
    assert main(["convert", str(tmp_path / "w.h5"), str(tmp_path / "w.raw")]) == 0
    capsys.readouterr()
    again = events.read_events(tmp_path / "w.raw")
    assert all(np.array_equal(getattr(again, k), getattr(ev, k)) for k in "txyp")


@pytest.mark.parametrize("build, match", [
    (lambda f: f.create_dataset("x", data=np.zeros(3)), "without the DSEC layout: needs datasets "
                                                        "events/x"),
    (lambda f: f.create_group("CD").create_dataset("events", data=np.zeros(3)),
     "Prophesee's HDF5 event file"),
    (lambda f: [f.create_dataset(f"events/{k}", data=np.zeros(n, np.uint16))
                for k, n in (("x", 3), ("y", 3), ("p", 3), ("t", 4))], "differ in length"),
    (lambda f: [f.create_dataset(f"events/{k}", data=np.zeros(3, np.float32))
                for k in "xypt"], "1-D integer dataset"),
    (lambda f: [f.create_dataset(f"events/{k}", data=np.zeros(3, np.uint16)) for k in "xypt"]
     + [f.create_dataset("ms_to_idx", data=np.array([0, 5], np.uint64))], "ms_to_idx must be"),
])
def test_bad_layouts_name_what_is_wrong(tmp_path, build, match):
    path = tmp_path / "bad.h5"
    with h5py.File(path, "w") as f:
        build(f)
    with pytest.raises(EventFormatError, match=match) as e:
        read_recording(path)
    assert e.value.path == str(path)


def test_not_hdf5_at_all():
    with pytest.raises(EventFormatError, match=r"x\.h5: byte 0: not a readable HDF5 file"):
        events.decode_bytes(b"\x89HDF\r\n\x1a\n" + bytes(200), name="x.h5")
    with pytest.raises(EventFormatError, match="not a readable HDF5 file"):
        events.read_events(io.BytesIO(b"garbage"), format="h5")
