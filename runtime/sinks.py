"""Output sinks, chosen by name: ``make_sink("jsonl", path)``, ``"csv"``, ``"can"``.

Each is a context manager with ``write(record)`` for a frame record (see
:func:`frame_record`) and ``close()``. JSONL and CSV flush every record, so a run that
stops (a crash, a truncated input) leaves every frame written so far, and create their
file at the first record, so a run that produces none leaves the old file.
A :class:`SinkSet` fans records out and isolates failures: a sink whose ``write`` raises
has its errors counted (``errors``, ``last_error``) and the other sinks carry on.
:func:`open_sinks` opens a run's sinks so that a failing one loses nothing: every target
is checked, and every CAN bus opened, before any file is created or truncated.
"""
from __future__ import annotations

import csv
import json
import os
from abc import ABC, abstractmethod
from pathlib import Path

import numpy as np

from common.outputs import check_output_file, same_file

from . import can_codec
from .util import Closing


def frame_record(result, model_wh, sensor_wh, window=None, latency_ms: float | None = None) -> dict:
    """The plain-JSON record of a FrameResult; 2D joints in sensor px, NaN as null.

    latency_ms: from the arrival of the window's last event to publication (live
    sources); else the frame's compute time. compute_ms is always the pipeline's time.
    From the window (a StereoWindow): `seq` on the due grid (null for files), `late`,
    `frames_dropped` just before this frame, `notes` on breaks in the streams."""
    from .pipeline import to_sensor_px

    def arr(a, nd=2):
        a = np.round(np.asarray(a, np.float64), nd)
        return np.where(np.isfinite(a), a, None).tolist()

    rec = {"t_us": int(result.t_us), "tier": result.tier, "reason": result.reason,
           "latency_ms": round(float(result.latency_ms if latency_ms is None else latency_ms), 3),
           "compute_ms": round(float(result.latency_ms), 3),
           "seq": None if window is None or window.seq is None else int(window.seq),
           "late": bool(result.late), "frames_dropped": 0 if window is None else int(window.frames_dropped),
           "notes": [] if window is None else list(window.notes),
           "degraded": bool(result.degraded), "live": [bool(v) for v in result.live],
           "dropped": [int(d) for d in result.dropped], "speed_mm_s": arr(result.speed_mm_s, 1),
           "joints_3d": arr(result.joints_3d), "keypoints_2d": arr(to_sensor_px(result.keypoints_2d, model_wh, sensor_wh)),
           "confidence": arr(result.confidence, 4), "gestures": [g.as_dict() for g in result.gestures]}
    return rec


class Sink(Closing, ABC):
    """An output: ``write(record)`` per frame record, ``close()`` (also on leaving a ``with``)."""

    name = "sink"

    @abstractmethod
    def write(self, record: dict) -> None: ...


class FileSink(Sink):
    """A file output flushed per record. The file is created (or truncated) at the first
    record, not before: a run that produces no frame leaves an earlier run's file as it was."""

    def __init__(self, path: str | Path):
        self.path = Path(path)
        self._f = None

    def _open(self):
        return open(self.path, "w", encoding="utf-8", newline="")

    @abstractmethod
    def _write(self, record: dict) -> None: ...

    def write(self, record: dict) -> None:
        if self._f is None:
            self._f = self._open()
        self._write(record)
        self._f.flush()

    def close(self) -> None:
        if self._f is not None and not self._f.closed:
            self._f.close()


class JsonlSink(FileSink):
    """One JSON object per line."""

    name = "jsonl"

    def _write(self, record: dict) -> None:
        self._f.write(json.dumps(record, separators=(",", ":")) + "\n")


def csv_header() -> list[str]:
    cols = ["t_us", "tier", "latency_ms", "degraded", "left_live", "right_live", "dropped_left", "dropped_right",
            "speed_mm_s", "gestures", "seq", "compute_ms", "late", "frames_dropped", "notes"]
    cols += [f"j{j:02d}_{a}_mm" for j in range(42) for a in "xyz"]
    cols += [f"v{v}_j{j:02d}_{a}_px" for v in range(2) for j in range(42) for a in "uv"]
    cols += [f"v{v}_j{j:02d}_conf" for v in range(2) for j in range(42)]
    return cols


class CsvSink(FileSink):
    """One row per frame (columns from :func:`csv_header`) under a header row."""

    name = "csv"

    def _open(self):
        f = super()._open()
        self._w = csv.writer(f)
        self._w.writerow(csv_header())
        return f

    def _write(self, record: dict) -> None:
        flat = lambda a: ["" if v is None else v for v in np.asarray(a, dtype=object).ravel().tolist()]  # noqa: E731
        row = [record["t_us"], record["tier"], record["latency_ms"], int(record["degraded"]), int(record["live"][0]),
               int(record["live"][1]), *record["dropped"], record["speed_mm_s"],
               ";".join(f"{g['kind']}:{g['gesture']}:{g['confidence']}" for g in record["gestures"]),
               "" if record["seq"] is None else record["seq"], record["compute_ms"], int(record["late"]),
               record["frames_dropped"], "; ".join(record["notes"])]
        row += flat(record["joints_3d"]) + flat(record["keypoints_2d"]) + flat(record["confidence"])
        self._w.writerow(row)


class CanSink(Sink):
    """Frames and gesture events on a python-can bus (layout: runtime/egoev_hands.dbc).

    target: "INTERFACE:CHANNEL" (e.g. "virtual:vcan0", "socketcan:can0") or an open
    ``can.BusABC`` (then the caller owns it). Keypoints go as CAN FD frames, gesture events
    as classic frames.
    """

    name = "can"

    def __init__(self, target, **bus_kwargs):
        import can

        self._can = can
        if isinstance(target, str):
            interface, sep, channel = target.partition(":")
            if not sep or not interface or not channel:
                raise SinkError(f"--can: expected INTERFACE:CHANNEL (e.g. virtual:vcan0), got {target!r}")
            try:
                self.bus = can.Bus(interface=interface, channel=channel, fd=True, **bus_kwargs)
            except (can.CanError, can.CanInterfaceNotImplementedError, OSError, ValueError, ImportError) as err:
                # python-can names unknown interfaces and missing drivers in its own words
                raise SinkError(f"--can {target}: CAN bus unavailable ({type(err).__name__}: {err})") from None
            self._own = True
        else:
            self.bus, self._own = target, False
        self.frames = self.gesture_events = self.sent = 0

    def _send(self, ident: int, data: bytes, fd: bool) -> None:
        self.bus.send(self._can.Message(arbitration_id=ident, data=data, is_extended_id=False, is_fd=fd,
                                        bitrate_switch=fd))
        self.sent += 1

    def write(self, record: dict) -> None:
        nan = lambda a: np.array(np.asarray(a, dtype=object).tolist(), dtype=np.float64)  # noqa: E731 - None -> nan
        conf = np.nan_to_num(nan(record["confidence"]))
        msgs = can_codec.encode_frame(self.frames, record["tier"], record["degraded"], record["live"],
                                      record["latency_ms"], record["t_us"], conf, nan(record["joints_3d"]),
                                      nan(record["keypoints_2d"]))
        self.frames += 1
        for g in record["gestures"]:
            msgs.append(can_codec.encode_gesture(self.gesture_events, g["kind"], g["gesture"], g["confidence"],
                                                 g["t_us"]))
            self.gesture_events += 1
        for m in msgs:
            self._send(*m)

    def close(self) -> None:
        if self._own:
            try:
                self.bus.shutdown()
            except Exception:  # noqa: BLE001 - a broken bus must not stop the shutdown of the run
                pass


SINKS = {"jsonl": JsonlSink, "csv": CsvSink, "can": CanSink}
FILE_SINKS = ("jsonl", "csv")


class SinkError(ValueError):
    """A sink that cannot be opened; names the option and target."""


def make_sink(kind: str, target, **kw) -> Sink:
    """A sink by name ("jsonl", "csv", "can") for a path or a CAN target."""
    if kind not in SINKS:
        raise SinkError(f"sink: unknown kind {kind!r} (one of {', '.join(SINKS)})")
    return SINKS[kind](target, **kw)


def check_file_target(path: str | Path, inputs=()) -> Path:
    """A file sink's path, refused (an error naming it) when it is a folder, the same file
    as one of `inputs` (common.outputs), or cannot be written."""
    path = check_output_file(path, inputs)
    if not os.access(path.parent, os.W_OK) or (path.exists() and not os.access(path, os.W_OK)):
        raise SinkError(f"{path}: not writable")
    return path


def open_sinks(targets: list[tuple[str, object]], inputs=()) -> list[Sink]:
    """Sinks for (kind, target) pairs: file targets checked first, CAN buses opened next,
    files opened (truncated) last, so that a failure leaves every existing file as it was."""
    opened: list[Sink] = []
    try:
        files = [(k, check_file_target(t, inputs)) for k, t in targets if k in FILE_SINKS]
        if any(same_file(a, b) for i, (_, a) in enumerate(files) for _, b in files[i + 1:]):
            raise SinkError(f"{files[0][1]}: the same file given to two outputs")
        opened += [make_sink(k, t) for k, t in targets if k not in FILE_SINKS]
        opened += [make_sink(k, p) for k, p in files]
    except BaseException:
        for s in opened:
            s.close()
        raise
    return opened


class SinkSet(Closing):
    """Writes each record to every sink; one failing sink does not stop the others."""

    def __init__(self, sinks=()):
        self.sinks = list(sinks)
        self.errors = {id(s): 0 for s in self.sinks}
        self.last_error: dict = {}

    def write(self, record: dict) -> None:
        for s in self.sinks:
            try:
                s.write(record)
            except Exception as err:  # noqa: BLE001 - counted and reported, the run goes on
                self.errors[id(s)] += 1
                self.last_error[s.name] = f"{type(err).__name__}: {err}"

    def error_counts(self) -> dict:
        return {s.name: self.errors[id(s)] for s in self.sinks}

    def close(self) -> None:
        for s in self.sinks:
            try:
                s.close()
            except Exception as err:  # noqa: BLE001
                self.last_error[s.name] = f"{type(err).__name__}: {err}"
