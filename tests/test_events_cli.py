"""``python -m events info`` / ``convert`` / ``bench`` (decode part)."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from events import EventArray, read_recording, write_events
from events.__main__ import COMMANDS, main
from events.bench import sensor_stream
from events.formats.common import make_triggers

REPO = Path(__file__).resolve().parents[1]


@pytest.fixture()
def recording(tmp_path):
    ev = sensor_stream(5000, rate_mev_s=1.0, width=320, height=240, seed=3)
    trig = make_triggers([10, 2000], [1, 4], [1, 0])
    path = tmp_path / "rec.raw"
    write_events(path, ev, triggers=trig)
    return path, ev, trig


def test_verbs_are_registered():
    assert {"bench", "info", "convert"} <= set(COMMANDS)


def test_info_text(recording, capsys):
    path, ev, _ = recording
    assert main(["info", str(path)]) == 0
    out = capsys.readouterr().out
    assert "format:      evt3 (Prophesee RAW, EVT 3.0)" in out
    assert "resolution:  320 x 240 from the header (% format ...;width=;height=)" in out
    assert "extent:      x " in out
    assert f"events:      {len(ev):,}" in out
    assert "triggers:    2" in out
    assert "anomalies:   none" in out
    assert "mean rate:" in out and "peak rate:" in out


def test_info_json_matches_event_stats(recording, capsys):
    path, ev, _ = recording
    assert main(["info", str(path), "--json", "--peak-bin-us", "500"]) == 0
    info = json.loads(capsys.readouterr().out)
    ref = ev.stats(peak_bin_us=500)
    assert info["events"] == ref.count == len(ev)
    assert info["duration_s"] == pytest.approx(ref.duration_s)
    assert info["mean_rate_ev_s"] == pytest.approx(ref.mean_rate_ev_s)
    assert info["peak_rate_ev_s"] == pytest.approx(ref.peak_rate_ev_s)
    assert info["format"] == "evt3" and (info["width"], info["height"]) == (320, 240)
    assert info["anomalies"] == 0


def test_info_peak_rate_joins_bins_split_across_chunks(tmp_path, capsys, monkeypatch):
    # 3 events in one 1 ms bin, read in chunks that split the bin.
    ev = EventArray.from_arrays([0, 100, 200, 300, 5000], [1, 2, 3, 4, 5], [0] * 5, [1] * 5,
                                8, 8)
    path = tmp_path / "s.dat"
    write_events(path, ev)
    import events.io
    orig = events.io.EventReader.__init__
    monkeypatch.setattr(events.io.EventReader, "__init__",
                        lambda self, p, chunk_bytes=1 << 20, *a, **k: orig(self, p, 8, *a, **k))
    assert main(["info", str(path), "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["peak_rate_ev_s"] == 4 * 1000


def test_info_reports_anomalies(tmp_path, capsys):
    path = tmp_path / "bad.raw"
    words = np.array([0x8000, 0x6000 | 1, 0x0000, 0x2000 | 3, 0x1111, 0x2000 | 4], "<u2")
    path.write_bytes(b"% evt 3.0\n% geometry 8x8\n" + words.tobytes() + b"\x01")
    assert main(["info", str(path)]) == 0
    out = capsys.readouterr().out
    assert "unknown_words=1 (first at byte 33)" in out  # 25 header bytes + 4 words
    assert "truncated_bytes=1" in out


def test_info_on_a_bad_file_names_file_and_offset(tmp_path, capsys):
    path = tmp_path / "junk.raw"
    path.write_bytes(b"% format HISTO3D;width=1;height=1\n")
    assert main(["info", str(path)]) == 2
    err = capsys.readouterr().err
    assert f"error: {path}: byte 0: unknown RAW format 'HISTO3D'" in err
    assert main(["info", str(tmp_path / "missing.raw")]) == 2


@pytest.mark.parametrize("ext, fmt", [(".dat", "dat"), (".npz", "npz"), (".csv", "csv"),
                                      (".raw", "evt3")])
def test_convert_by_extension(recording, tmp_path, capsys, ext, fmt):
    path, ev, trig = recording
    out = tmp_path / f"out{ext}"
    assert main(["convert", str(path), str(out)]) == 0
    msg = capsys.readouterr()
    rec = read_recording(out)
    assert rec.format == fmt
    assert all(np.array_equal(getattr(rec.events, f), getattr(ev, f)) for f in "txyp")
    if fmt in ("dat", "csv"):
        assert "2 external triggers not written" in msg.err
    else:
        np.testing.assert_array_equal(rec.triggers, trig)


@pytest.mark.parametrize("to", ["evt2", "evt21", "evt21_legacy", "evt3"])
def test_convert_with_to_flag_and_back(recording, tmp_path, to):
    path, ev, trig = recording
    mid, back = tmp_path / "mid.raw", tmp_path / "back.npz"
    assert main(["convert", str(path), str(mid), "--to", to]) == 0
    assert read_recording(mid).format == to
    assert main(["convert", str(mid), str(back)]) == 0
    rec = read_recording(back)
    assert all(np.array_equal(getattr(rec.events, f), getattr(ev, f)) for f in "txyp")
    np.testing.assert_array_equal(rec.triggers, trig)


def test_convert_keeps_raw_header_keys(tmp_path):
    src = tmp_path / "a.raw"
    write_events(src, sensor_stream(100, width=64, height=64), header={"serial_number": "X1"})
    dst = tmp_path / "b.raw"
    assert main(["convert", str(src), str(dst), "--to", "evt2"]) == 0
    assert read_recording(dst).header["serial_number"] == "X1"


def test_convert_csv_needs_and_takes_a_resolution(tmp_path):
    src = tmp_path / "a.csv"
    src.write_text("1,2,3,1\n5,6,7,0\n")
    dst = tmp_path / "a.raw"
    assert main(["convert", str(src), str(dst), "--resolution", "640x480"]) == 0
    rec = read_recording(dst)
    assert (rec.width, rec.height) == (640, 480) and rec.events.x.tolist() == [2, 6]


def test_convert_errors(tmp_path, capsys):
    src = tmp_path / "a.raw"
    write_events(src, sensor_stream(100, width=64, height=64))
    assert main(["convert", str(src), str(tmp_path / "out.xyz")]) == 2
    assert "cannot tell the format" in capsys.readouterr().err
    big = tmp_path / "big.npz"
    write_events(big, EventArray.from_arrays([0], [4000], [0], [1], 4096, 8))
    assert main(["convert", str(big), str(tmp_path / "big.raw")]) == 2
    assert "at most 2048" in capsys.readouterr().err
    garbage = tmp_path / "g.dat"
    garbage.write_bytes(b"% Version 2\n\x55\x08")
    assert main(["convert", str(garbage), str(tmp_path / "g.npz")]) == 2
    assert f"{garbage}: byte 12: unknown DAT event type 0x55" in capsys.readouterr().err


def test_bench_prints_lnes_and_decode_figures():
    out = subprocess.run([sys.executable, "-m", "events", "bench", "--events", "2000",
                          "--repeat", "1", "--warmup", "0", "--decode-events", "20000"],
                         cwd=REPO, check=True, capture_output=True, text=True).stdout
    assert "newest" in out and "signed_sum" in out
    assert "EVT 3.0 decode" in out and "events (compiled)" in out and "events (NumPy)" in out
    try:
        import evt3  # noqa: F401
        assert "ratio ours / evt3" in out
    except ImportError:
        assert "evt3 package not installed" in out


def test_bench_json_has_both_measured_in_one_run(capsys):
    assert main(["bench", "--events", "2000", "--repeat", "1", "--warmup", "0",
                 "--decode-events", "20000", "--json"]) == 0
    r = json.loads(capsys.readouterr().out)
    d = r["decode"]
    assert r["events"] == 2000  # the LNES part is unchanged
    assert d["ours_identical"] and d["ours_mev_s"] > 0 and d["compiled"]
    assert d["numpy_identical"] and d["numpy_mev_s"] > 0
    assert 2.0 < d["bytes_per_event"] < 4.0  # sensor-like: vectors and shared rows
    if d["evt3_version"]:
        assert d["evt3_identical"] and d["evt3_mev_s"] > 0
        assert d["ratio_ours_to_evt3"] == pytest.approx(d["ours_mev_s"] / d["evt3_mev_s"])


def test_bench_can_skip_decode(capsys):
    assert main(["bench", "--events", "2000", "--repeat", "1", "--warmup", "0",
                 "--decode-events", "0", "--json"]) == 0
    assert "decode" not in json.loads(capsys.readouterr().out)


def test_convert_warns_about_anomalies_in_the_input(tmp_path, capsys):
    src = tmp_path / "bad.raw"
    words = np.array([0x8000, 0x6000 | 1, 0x0000, 0x2000 | 3, 0x1111, 0x2000 | 4], "<u2")
    src.write_bytes(b"% evt 3.0\n% geometry 8x8\n" + words.tobytes())
    assert main(["convert", str(src), str(tmp_path / "ok.npz")]) == 0
    err = capsys.readouterr().err
    assert "1 anomalies" in err and "unknown_words first at byte 33" in err
    assert read_recording(tmp_path / "ok.npz").events.x.tolist() == [3, 4]
