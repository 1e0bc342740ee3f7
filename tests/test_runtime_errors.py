"""`runtime run` under bad input, misuse and interruption: nothing lost, nothing silent."""
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

import events

ROOT = Path(__file__).resolve().parents[1]


def _run(*args, timeout=60) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "runtime", "run", *map(str, args)], cwd=ROOT, capture_output=True,
                          text=True, timeout=timeout)


@pytest.fixture(scope="module")
def rec(tiny_bundle):
    folder = tiny_bundle[0] / "conformance" / "recording"
    return tiny_bundle[0], folder / "left.raw", folder / "right.raw"


def _jsonl_lines(path: Path) -> list[dict]:
    return [json.loads(line) for line in path.read_text().splitlines()]


@pytest.mark.parametrize("bad", [["--csv", "FOLDER"], ["--can", "foobar:x"], ["--can", "socketcan:vcan-missing"],
                                 ["--can", "novalue"]])
def test_a_failing_sink_leaves_existing_outputs_untouched(rec, tmp_path, bad):
    b, left, right = rec
    out = tmp_path / "X.jsonl"
    out.write_text("precious\n")
    bad = [str(tmp_path) if a == "FOLDER" else a for a in bad]
    result = _run("--bundle", b, "--left", left, "--right", right, "--out", out, *bad, "--quiet")
    assert result.returncode == 2, result.stderr
    assert out.read_text() == "precious\n"
    assert result.stderr.startswith("error: ") and "Traceback" not in result.stderr
    if bad[0] == "--can" and ":" in bad[1]:
        assert "CAN bus unavailable" in result.stderr


def test_an_output_that_is_an_input_is_refused(rec, tmp_path):
    b, left, right = rec
    copy = tmp_path / "L.raw"
    copy.write_bytes(left.read_bytes())
    result = _run("--bundle", b, "--left", copy, "--right", right, "--out", tmp_path / "." / "L.raw", "--quiet")
    assert result.returncode == 2 and "is the same file as the input" in result.stderr
    assert copy.read_bytes() == left.read_bytes()


@pytest.mark.parametrize("rate", ["0", "-30", "nan"])
def test_a_rate_that_is_not_positive_is_refused(rec, rate):
    b, left, right = rec
    result = _run("--bundle", b, "--left", left, "--right", right, f"--rate={rate}", "--quiet")
    assert result.returncode == 2 and "--rate" in result.stderr


def _payload(path: Path) -> tuple[bytes, bytes]:
    """(header, body) of a RAW file: the header is its leading `%` lines."""
    data = path.read_bytes()
    end = 0
    while data.startswith(b"%", end):
        end = data.index(b"\n", end) + 1
    return data[:end], data[end:]


def _corrupt(kind: str, src: Path, dst: Path) -> None:
    head, body = _payload(src)
    rng = np.random.default_rng(7)
    words = np.frombuffer(body[:len(body) // 2 * 2], np.uint16).copy()
    if kind == "truncated":
        data = head + body[:len(body) // 3 + 1]
    elif kind == "random":
        data = head + rng.integers(0, 256, len(body), dtype=np.uint8).tobytes()
    elif kind == "shuffled":
        rng.shuffle(words)
        data = head + words.tobytes()
    elif kind == "evt21_header":  # EVT 3.0 data under an EVT 2.1 header
        data = head.replace(b"evt 3.0", b"evt 2.1").replace(b"EVT3", b"EVT21") + body
    elif kind == "empty":
        data = head
    elif kind == "backwards":  # the second half of the stream first
        half = len(words) // 2
        data = head + np.concatenate([words[half:], words[:half]]).tobytes()
    else:  # "burst": the recording's words repeated 40 times
        data = head + body * 40
    dst.write_bytes(data)


@pytest.mark.parametrize("kind", ["truncated", "random", "shuffled", "evt21_header", "empty", "backwards", "burst"])
def test_corrupted_recordings_never_crash_hang_or_stay_silent(rec, tmp_path, kind):
    b, left, right = rec
    bad = tmp_path / "left.raw"
    _corrupt(kind, left, bad)
    out = tmp_path / "p.jsonl"
    result = _run("--bundle", b, "--left", bad, "--right", right, "--out", out, "--quiet", timeout=120)
    assert "Traceback" not in result.stderr, result.stderr[-3000:]
    assert result.returncode in (0, 2), result.stderr
    lines = _jsonl_lines(out) if out.exists() else []
    if result.returncode == 0:
        summary = json.loads(result.stdout)
        assert summary["frames"] == len(lines) > 0
    else:
        assert not lines and "error: no frame came out" in result.stderr
    if kind != "burst":  # a burst decodes cleanly: nothing to warn about
        assert "warning: " in result.stderr or result.returncode == 2, (kind, result.stderr)


def test_ctrl_c_stops_at_a_frame_flushes_and_prints_the_summary(tiny_bundle, tmp_path):
    """A 4 s recording replayed at recording speed, interrupted once the first frames are out."""
    rng = np.random.default_rng(0)
    n = 40_000
    t = np.sort(rng.integers(0, 4_000_000, n))
    for name in ("L.raw", "R.raw"):
        ev = events.EventArray.from_arrays(t, rng.integers(0, 96, n), rng.integers(0, 64, n), rng.integers(0, 2, n),
                                           96, 64)
        events.write_events(tmp_path / name, ev)
    out = tmp_path / "p.jsonl"
    proc = subprocess.Popen([sys.executable, "-m", "runtime", "run", "--bundle", str(tiny_bundle[0]), "--left",
                             str(tmp_path / "L.raw"), "--right", str(tmp_path / "R.raw"), "--out", str(out),
                             "--realtime", "--quiet"], cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True)
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline and not (out.exists() and out.read_text().count("\n") >= 3):
        time.sleep(0.05)
    os.kill(proc.pid, signal.SIGINT)
    stdout, stderr = proc.communicate(timeout=60)
    assert proc.returncode == 130, stderr
    assert "Traceback" not in stderr
    summary = json.loads(stdout)
    assert summary["ended_by"] == "interrupted"
    lines = _jsonl_lines(out)
    assert summary["frames"] == len(lines) and 3 <= len(lines) < 4 * 60


def test_a_recording_of_another_sensor_size_is_refused_unless_asked(rec, tmp_path):
    """The header states 192 x 128 while the bundle's rig is 96 x 64: refused naming both;
    --rescale-events maps it onto the calibrated sensor, --resolution overrides the file."""
    b, left, right = rec
    ev = events.read_events(left)
    big = events.EventArray.from_arrays(ev.t, ev.x * 2, ev.y * 2, ev.p, 192, 128)
    events.write_events(tmp_path / "L.raw", big)
    refused = _run("--bundle", b, "--left", tmp_path / "L.raw", "--right", right, "--quiet")
    assert refused.returncode == 2 and "192x128" in refused.stderr and "calibration is 96x64" in refused.stderr
    rescaled = _run("--bundle", b, "--left", tmp_path / "L.raw", "--right", right, "--quiet", "--rescale-events")
    assert rescaled.returncode == 0 and json.loads(rescaled.stdout)["frames"] > 0
