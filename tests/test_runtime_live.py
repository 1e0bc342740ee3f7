"""Live inputs: packet decoding, the transports, the player and its faults, real time."""
import json
import os
import threading
import time

import numpy as np
import pytest

import events
from events.play import Faults, play
from events.stream import StreamDecoder
from events.transports import Sender, TcpTransport, TransportError, open_transport
from runtime import FileSource, Pipeline, SinkSet, load_config, open_bundle, run_stream
from runtime.live import LiveSource
from runtime.sinks import JsonlSink

from test_runtime_pipeline import blob_events

# Real time is not under test here: a loaded CI host must not turn frames late.
PATIENT = {"stall_ms": 2000.0, "degrade_after_ms": 5000.0, "drop_after_ms": 10000.0, "idle_timeout_s": 2.0}


@pytest.fixture(scope="module")
def bundle(tiny_bundle):
    return open_bundle(tiny_bundle[0], threads=1)


@pytest.fixture(scope="module")
def recordings(tmp_path_factory):
    """left.raw / right.raw (EVT 3.0) of 0.8 s of a circling blob, 96x64."""
    root = tmp_path_factory.mktemp("live")
    for name, seed in (("left", 1), ("right", 2)):
        events.write_events(root / f"{name}.raw", blob_events(800_000, seed=seed))
    return root


def _same(a, b):
    return len(a) == len(b) and all(np.array_equal(getattr(a, c), getattr(b, c)) for c in "txyp")


@pytest.mark.parametrize("fmt", ["evt3", "evt2", "dat"])
@pytest.mark.parametrize("packet", [1, 7, 1023])
def test_stream_decoder_reassembles_words_split_across_packets(tmp_path, fmt, packet):
    ev = blob_events(100_000, seed=3)
    path = tmp_path / ("rec.dat" if fmt == "dat" else "rec.raw")
    events.write_events(path, ev, format=fmt)
    raw = path.read_bytes()
    dec = StreamDecoder(name="stream")
    parts = [c for a in range(0, len(raw), packet) for c in dec.feed(raw[a:a + packet])] + dec.finish()
    assert _same(events.concatenate(parts), events.read_events(path))
    assert dec.stats.anomalies == 0 and (dec.width, dec.height) == (96, 64)


def test_headerless_stream_needs_its_encoding(tmp_path):
    ev = blob_events(50_000, seed=4)
    events.write_events(tmp_path / "rec.raw", ev)
    raw = (tmp_path / "rec.raw").read_bytes()
    body = raw[events.EventReader(tmp_path / "rec.raw").data_offset:]
    with pytest.raises(events.EventFormatError, match="no '%' header.*--format"):
        StreamDecoder(name="tcp://x:1").feed(body)
    dec = StreamDecoder(format="evt3", resolution=(96, 64))
    got = events.concatenate(dec.feed(body[:1001]) + dec.feed(body[1001:]))
    assert _same(got, events.read_events(tmp_path / "rec.raw"))


def test_restart_drops_the_partial_word_and_a_repeated_header(tmp_path):
    ev = blob_events(100_000, seed=5)
    events.write_events(tmp_path / "rec.raw", ev)
    raw = (tmp_path / "rec.raw").read_bytes()
    start = events.EventReader(tmp_path / "rec.raw").data_offset
    dec = StreamDecoder()
    first = dec.feed(raw[:start + 1001])            # ends in half a word
    dec.restart()                                   # reconnect: the header comes again
    second = dec.feed(raw[:start] + raw[start + 1000:])
    assert dec.stats.truncated_bytes == 1
    got = events.concatenate(first + second)
    assert 0 < len(got) <= len(ev) and (np.diff(got.t) >= 0).all()


def test_transport_specs_are_checked(tmp_path):
    for bad in ("tcp://nohost", "tcp://h:99999", "udp://h:1"):
        with pytest.raises(TransportError, match=bad.split(":")[0]):
            open_transport(bad)
    with pytest.raises(TransportError, match="cannot open"):
        open_transport(f"fifo:{tmp_path}/missing")


def _live_run(bundle, left, right, live=None, mode="keyframe", out=None, pipeline_hook=None, **kw):
    cfg = load_config(mode=mode, threads=1)
    pipe = Pipeline(bundle, cfg, mode)
    if pipeline_hook is not None:
        pipeline_hook(pipe)
    results = []
    src = LiveSource(left, right, bundle.width, bundle.height, pipe.dt_us, rate_hz=60,
                     resolution=tuple(bundle.rig.cam0.resolution), live={**cfg.live, **(live or PATIENT)}, **kw)
    sinks = [JsonlSink(out)] if out else []
    with src, SinkSet(sinks) as s:
        summary = run_stream(pipe, src, s, on_frame=results.append)
    return results, summary


def _players(rec, specs, **kw):
    threads = [threading.Thread(target=play, args=(rec / f"{n}.raw", spec), kwargs=kw, daemon=True)
               for n, spec in zip(("left", "right"), specs)]
    for t in threads:
        t.start()
    return threads


def test_tcp_at_recording_speed_gives_the_file_run_poses(bundle, recordings):
    cfg = load_config(threads=1)
    pipe = Pipeline(bundle, cfg)
    ref = []
    with FileSource(recordings / "left.raw", recordings / "right.raw", bundle.width, bundle.height, pipe.dt_us,
                    rate_hz=60) as src:
        run_stream(pipe, src, SinkSet([]), on_frame=ref.append)
    servers = [TcpTransport("tcp-listen://127.0.0.1:0") for _ in range(2)]
    ports = [s.address[1] for s in servers]
    for s in servers:
        s.close()
    players = _players(recordings, [f"tcp-listen://127.0.0.1:{p}" for p in ports], packet_bytes=1000)
    got, summary = _live_run(bundle, *(f"tcp://127.0.0.1:{p}" for p in ports))
    for t in players:
        t.join(5)
    live = summary["live"]
    assert live["frames_dropped"] == 0 and live["late_frames"] == 0
    assert live["frames_due"] == live["frames_published"] == len(got)
    assert len(got) == len(ref) > 40
    for a, b in zip(ref, got):
        assert a.t_us == b.t_us and a.tier == b.tier
        np.testing.assert_allclose(b.joints_3d, a.joints_3d, rtol=0, atol=1e-4, equal_nan=True)
    assert all(r.arrival_latency_ms is not None and r.arrival_latency_ms >= 0 for r in got)


def test_behind_the_stream_frames_are_dropped_and_every_one_counted(bundle, recordings, tmp_path):
    """A pipeline that needs 12 ms per model frame, a stream 8x faster than the recording:
    frames are due every 2 ms of wall clock, so the runtime must fall behind."""

    def slow(pipe):
        process = pipe.process

        def slowed(window):
            r = process(window)
            if r.tier != "TRACK":
                time.sleep(0.012)
            return r
        pipe.process = slowed

    fifos = [tmp_path / "l.fifo", tmp_path / "r.fifo"]
    for f in fifos:
        os.mkfifo(f)
    players = _players(recordings, [f"fifo:{f}" for f in fifos], speed=8.0)
    live = {**PATIENT, "degrade_after_ms": 3.0, "drop_after_ms": 6.0, "stall_ms": 200.0}
    got, summary = _live_run(bundle, *(f"fifo:{f}" for f in fifos), live=live, mode="full",
                             out=tmp_path / "poses.jsonl", pipeline_hook=slow)
    for t in players:
        t.join(5)
    s = summary["live"]
    assert s["frames_dropped"] > 0 and s["late_frames"] > 0
    records = [json.loads(line) for line in (tmp_path / "poses.jsonl").read_text().splitlines()]
    assert len(records) == s["frames_published"] == len(got)
    assert s["frames_due"] == s["frames_published"] + s["frames_dropped"]
    assert sum(r["frames_dropped"] for r in records) == s["frames_dropped"]
    seq = [r["seq"] for r in records]
    # Frames dropped before the first published one are counted on it, as on any other.
    assert seq == sorted(seq) and seq[-1] - seq[0] + 1 + records[0]["frames_dropped"] == s["frames_due"]
    assert any(r["late"] and r["tier"] == "TRACK" for r in records)


def test_injected_faults_are_survived_and_reported(bundle, recordings, tmp_path):
    faults = Faults(stall=[(0.15, 120.0)], disconnect=[(0.3, 150.0)], burst=[(0.45, 60.0, 6.0)], corrupt=[0.6])
    servers = [TcpTransport("tcp-listen://127.0.0.1:0") for _ in range(2)]
    ports = [s.address[1] for s in servers]
    for s in servers:
        s.close()
    left = threading.Thread(target=play, args=(recordings / "left.raw", f"tcp-listen://127.0.0.1:{ports[0]}"),
                            kwargs={"faults": faults}, daemon=True)
    right = threading.Thread(target=play, args=(recordings / "right.raw", f"tcp-listen://127.0.0.1:{ports[1]}"),
                             daemon=True)
    left.start(), right.start()
    live = {**PATIENT, "stall_ms": 40.0, "degrade_after_ms": 40.0, "drop_after_ms": 80.0}
    got, summary = _live_run(bundle, *(f"tcp://127.0.0.1:{p}" for p in ports), live=live,
                             out=tmp_path / "poses.jsonl")
    left.join(5), right.join(5)
    s = summary["live"]
    records = [json.loads(line) for line in (tmp_path / "poses.jsonl").read_text().splitlines()]
    assert len(records) == s["frames_published"] and s["frames_due"] == s["frames_published"] + s["frames_dropped"]
    assert s["breaks"][0] == 1 and any("left: disconnected" in n for r in records for n in r["notes"])
    assert s["stalled_frames"][0] > 0                  # the stall and the disconnect: left not waited for
    assert any(r["degraded"] and r["live"] == [False, True] for r in records)
    assert sum(summary["dropped_events"]) > 0 or max(len(r["notes"]) for r in records) > 0
    assert summary["decode"][0], "the corrupt packet left no trace in the decode counters"
    assert records[-1]["t_us"] > 700_000                # the run went on to the end


def test_soak_runs_the_live_path_and_judges_it(bundle, recordings, tmp_path):
    from runtime.soak import run_soak

    seq = tmp_path / "seq"
    seq.mkdir()
    for v in ("left", "right"):
        (seq / f"{v}.raw").write_bytes((recordings / f"{v}.raw").read_bytes())
    report = run_soak(bundle, seq, minutes=6 / 60, speed=2.0, realtime=(2 / 60, 4 / 60), out=tmp_path / "soak",
                      bucket_s=0.5)
    v, live = report["verdict"], report["summary"]["live"]
    assert v["frames_unaccounted"] == 0 and live["frames_due"] == live["frames_published"] + live["frames_dropped"]
    assert report["summary"]["frames"] > 250            # ~6 s of stream at 60 Hz
    rows = report["buckets"]
    assert len(rows) >= 10 and all(r["rss_mb"] > 0 and r["frames"] > 0 for r in rows)
    assert all(p["packets"] > 0 for p in report["players"])
    text = (tmp_path / "soak" / "report.md").read_text()
    assert "RSS growth" in text and (tmp_path / "soak" / "soak.png").stat().st_size > 1000


def test_looped_player_keeps_time_across_counter_wraps(tmp_path):
    """300 passes of 0.1 s: past the 12-bit TIME_HIGH counter's wrap (16.8 s) and past
    uint16 sums of the shifted words."""
    from events.play import looped_packets

    ev = blob_events(100_000, rate_per_s=20_000, seed=6)
    events.write_events(tmp_path / "rec.raw", ev)
    head, packets = looped_packets(tmp_path / "rec.raw", 300)
    dec = StreamDecoder()
    parts = dec.feed(head)
    times = []
    for t, data in packets:
        parts += dec.feed(data)
        times.append(t)
    got = events.concatenate(parts)
    n = len(ev)
    assert len(got) == 300 * n and dec.stats.anomalies == 0 and (np.diff(times) > 0).all()
    span = int(got.t[n] - got.t[0])
    assert span % 4096 == 0 and got.t[-1] > 25_000_000
    np.testing.assert_array_equal(got.t[-n:] - 299 * span, ev.t)
    np.testing.assert_array_equal(got.x[-n:], ev.x)


def test_cli_live_run_from_fifos_never_imports_torch(tiny_bundle, recordings, tmp_path):
    """`events play` into two FIFOs, `runtime run` reading them: the command lines end to end."""
    import subprocess
    import sys
    from pathlib import Path

    root = Path(__file__).resolve().parents[1]
    fifos = [tmp_path / "l.fifo", tmp_path / "r.fifo"]
    for f in fifos:
        os.mkfifo(f)
    env = {"OMP_NUM_THREADS": "1", "PATH": "/usr/bin:/bin"}
    config = tmp_path / "patient.yaml"
    config.write_text("live:\n" + "".join(f"  {k}: {v}\n" for k, v in PATIENT.items()))
    players = [subprocess.Popen([sys.executable, "-m", "events", "play", str(recordings / f"{v}.raw"), "--to",
                                 f"fifo:{f}", "--speed", "4", "--packet-bytes", "777"], cwd=root, env=env,
                                stderr=subprocess.PIPE, text=True)
               for v, f in zip(("left", "right"), fifos)]
    code = ("import sys, runtime.__main__ as m\n"
            f"rc = m.main(['run', '--bundle', {str(tiny_bundle[0])!r}, '--left', 'fifo:{fifos[0]}',"
            f" '--right', 'fifo:{fifos[1]}', '--out', {str(tmp_path / 'p.jsonl')!r}, '--quiet', '--mode', 'full',"
            f" '--config', {str(config)!r}])\n"
            "assert rc == 0, rc\n"
            "assert 'torch' not in sys.modules, 'torch was imported'\n")
    out = subprocess.run([sys.executable, "-c", code], cwd=root, capture_output=True, text=True, env=env, timeout=120)
    for p in players:
        p.wait(timeout=30)
        assert p.returncode == 0 and json.loads(p.stderr.read().strip().splitlines()[-1])["packets"] > 0
    assert out.returncode == 0, out.stderr[-2000:]
    live = json.loads(out.stdout)["live"]
    records = [json.loads(line) for line in (tmp_path / "p.jsonl").read_text().splitlines()]
    assert len(records) == live["frames_published"] > 20
    assert live["frames_due"] == live["frames_published"] + live["frames_dropped"]


def test_a_frame_behind_the_stream_gets_a_cheaper_tier(bundle):
    """late -> tracking; pressure (a late or dropped frame a moment ago) -> no refiner."""
    import dataclasses

    from runtime import ArraySource

    ev = blob_events(1_000_000, seed=7)
    windows = list(ArraySource(ev, ev, bundle.width, bundle.height, bundle.lnes_dt_us, rate_hz=60).windows())

    def tiers(change):
        pipe = Pipeline(bundle, load_config(threads=1, scheduler={"max_refine_interval_ms": 1.0}))
        return [pipe.process(change(w) if i >= 20 else w) for i, w in enumerate(windows)], pipe

    calm, _ = tiers(lambda w: w)
    pressed, pipe = tiers(lambda w: dataclasses.replace(w, pressure=True))
    late, pipe_late = tiers(lambda w: dataclasses.replace(w, late=True))
    assert {r.tier for r in calm[20:]} == {"TRACK", "REFINE"}
    assert {r.tier for r in pressed[20:]} == {"TRACK", "KEYFRAME"} and pipe.eased_frames > 0
    assert all("instead of" in r.reason for r in pressed[20:] if r.tier == "KEYFRAME")
    assert {r.tier for r in late[20:]} == {"TRACK"} and any(r.late for r in late[20:])
    assert pipe_late.late_frames == sum(r.late for r in late)
