"""CAN layout of the pose stream, and the DBC that describes it (runtime/egoev_hands.dbc).

All messages use 11-bit identifiers, little-endian (Intel) signals. Per output frame:
    EGOEV_STATUS      0x100  CAN FD 64 B: frame counter, tier, flags, latency, time,
                             per-joint confidence (mean of the views, 42 x u8)
    EGOEV_J3D_0..4    0x101+ CAN FD 64 B: counter + 10 joints (the last: 2) x, y, z int16, 0.1 mm
    EGOEV_J2D_V{v}_{k} 0x110+ CAN FD 64 B: counter + 14 joints u, v int16, 0.1 px, view v, sensor px
Per gesture event:
    EGOEV_GESTURE     0x080  classic 8 B: event counter, start/end, class, confidence, time ms
The frame counter (mod 256) ties the frame's messages together.
"""
from __future__ import annotations

import struct
from pathlib import Path

import numpy as np

DBC_PATH = Path(__file__).with_name("egoev_hands.dbc")
STATUS_ID, J3D_ID, J2D_ID, GESTURE_ID = 0x100, 0x101, 0x110, 0x080
J3D_PER_MSG, J2D_PER_MSG, JOINTS = 10, 14, 42
TIER_CODES = {"TRACK": 0, "KEYFRAME": 1, "REFINE": 2}
FD_BYTES, CLASSIC_BYTES = 64, 8


def _i16(values: np.ndarray, scale: float) -> np.ndarray:
    raw = np.nan_to_num(np.asarray(values, np.float64) / scale, nan=-32768.0)
    return np.clip(np.round(raw), -32768, 32767).astype("<i2")


def _groups(n: int, per: int) -> list[range]:
    return [range(a, min(n, a + per)) for a in range(0, n, per)]


def message_layout() -> list[dict]:
    """Every message: name, id, size, fd, signals [(name, start_bit, bits, signed, scale, offset, unit, comment)]."""
    msgs = [{"name": "EGOEV_GESTURE", "id": GESTURE_ID, "size": CLASSIC_BYTES, "fd": False, "signals": [
        ("Counter", 0, 8, False, 1, 0, "", "gesture events sent so far, mod 256"),
        ("Event", 8, 8, False, 1, 0, "", "1 start, 0 end"),
        ("Gesture", 16, 8, False, 1, 0, "", "class 0-37 (hands.gestures)"),
        ("Confidence", 24, 8, False, 1 / 255, 0, "", "classifier probability"),
        ("TimeMs", 32, 32, False, 1, 0, "ms", "event time, camera-0 clock, mod 2^32")]}]
    status = [("Counter", 0, 8, False, 1, 0, "", "frame counter, mod 256"),
              ("Tier", 8, 8, False, 1, 0, "", "0 TRACK, 1 KEYFRAME, 2 REFINE"),
              ("Degraded", 16, 1, False, 1, 0, "", "1: one camera silent, monocular"),
              ("LeftLive", 17, 1, False, 1, 0, "", "left camera delivered events"),
              ("RightLive", 18, 1, False, 1, 0, "", "right camera delivered events"),
              ("LatencyMs", 24, 16, False, 0.01, 0, "ms", "processing latency of the frame"),
              ("TimeUs", 40, 32, False, 1, 0, "us", "frame end time, camera-0 clock, mod 2^32")]
    status += [(f"Conf{j:02d}", 72 + 8 * j, 8, False, 1 / 255, 0, "", f"joint {j} confidence") for j in range(JOINTS)]
    msgs.append({"name": "EGOEV_STATUS", "id": STATUS_ID, "size": FD_BYTES, "fd": True, "signals": status})
    for k, g in enumerate(_groups(JOINTS, J3D_PER_MSG)):
        msgs.append({"name": f"EGOEV_J3D_{k}", "id": J3D_ID + k, "size": FD_BYTES, "fd": True,
                     "signals": _joint_signals(g, "XYZ", "mm", "{j} {axis}, camera-0 frame")})
    for v in range(2):
        for k, g in enumerate(_groups(JOINTS, J2D_PER_MSG)):
            msgs.append({"name": f"EGOEV_J2D_V{v}_{k}", "id": J2D_ID + 3 * v + k, "size": FD_BYTES, "fd": True,
                         "signals": _joint_signals(g, "UV", "px", f"{{j}} {{axis}} in view {v}, sensor pixels")})
    return msgs


def _joint_signals(joints: range, axes: str, unit: str, comment: str) -> list[tuple]:
    """The frame counter, then one int16 signal of 0.1 `unit` per joint and axis, packed in
    that order from bit 8; `comment` is formatted with j (joint) and axis."""
    sig = [("Counter", 0, 8, False, 1, 0, "", "frame counter, mod 256")]
    for i, j in enumerate(joints):
        for c, axis in enumerate(axes):
            sig.append((f"J{j:02d}{axis}", 8 + 16 * (len(axes) * i + c), 16, True, 0.1, 0, unit,
                        "joint " + comment.format(j=j, axis=axis)))
    return sig


def dbc_text() -> str:
    """The DBC describing :func:`message_layout` (what egoev_hands.dbc holds)."""
    lines = ['VERSION "egoev-hands 1"', "", "NS_ :", "    CM_", "    BA_DEF_", "    BA_", "    VAL_",
             "    BA_DEF_DEF_", "", "BS_:", "", "BU_: EGOEV_RUNTIME", ""]
    comments, fd_ids = [], []
    for m in message_layout():
        lines.append(f"BO_ {m['id']} {m['name']}: {m['size']} EGOEV_RUNTIME")
        for name, start, bits, signed, scale, offset, unit, comment in m["signals"]:
            lo = -(1 << (bits - 1)) * scale if signed else 0
            hi = ((1 << (bits - 1)) - 1) * scale if signed else ((1 << bits) - 1) * scale
            lines.append(f' SG_ {name} : {start}|{bits}@1{"-" if signed else "+"} ({scale:.10g},{offset:g}) '
                         f'[{lo:.10g}|{hi:.10g}] "{unit}" Vector__XXX')
            comments.append(f'CM_ SG_ {m["id"]} {name} "{comment}";')
        lines.append("")
        if m["fd"]:
            fd_ids.append(m["id"])
    lines += comments
    lines += ['BA_DEF_ BO_ "VFrameFormat" ENUM "StandardCAN","ExtendedCAN","reserved","reserved","reserved",'
              '"reserved","reserved","reserved","reserved","reserved","reserved","reserved","reserved","reserved",'
              '"StandardCAN_FD","ExtendedCAN_FD";',
              'BA_DEF_DEF_ "VFrameFormat" "StandardCAN";']
    lines += [f'BA_ "VFrameFormat" BO_ {i} 14;' for i in fd_ids]
    lines.append('VAL_ 256 Tier 0 "TRACK" 1 "KEYFRAME" 2 "REFINE" ;')
    lines.append('VAL_ 128 Event 0 "end" 1 "start" ;')
    return "\n".join(lines) + "\n"


def encode_frame(counter: int, tier: str, degraded: bool, live, latency_ms: float, t_us: int,
                 confidence: np.ndarray, joints_3d: np.ndarray, keypoints_2d_sensor: np.ndarray) -> list[tuple[int, bytes, bool]]:
    """(id, data, is_fd) of one frame's messages. confidence (2, 42); joints_3d (42, 3) mm;
    keypoints_2d_sensor (2, 42, 2) sensor px. NaN coordinates are sent as -32768 (raw)."""
    c = counter & 0xFF
    flags = int(bool(degraded)) | int(bool(live[0])) << 1 | int(bool(live[1])) << 2
    conf = np.clip(np.round(np.nan_to_num(np.asarray(confidence).mean(0)) * 255), 0, 255).astype(np.uint8)
    lat = int(min(65535, max(0, round(latency_ms * 100))))
    status = struct.pack("<BBBHI", c, TIER_CODES[tier], flags, lat, int(t_us) & 0xFFFFFFFF) + conf.tobytes()
    out = [(STATUS_ID, status.ljust(FD_BYTES, b"\0"), True)]
    j3 = _i16(joints_3d, 0.1)
    for k, g in enumerate(_groups(JOINTS, J3D_PER_MSG)):
        out.append((J3D_ID + k, (bytes([c]) + j3[g.start:g.stop].tobytes()).ljust(FD_BYTES, b"\0"), True))
    j2 = _i16(keypoints_2d_sensor, 0.1)
    for v in range(2):
        for k, g in enumerate(_groups(JOINTS, J2D_PER_MSG)):
            out.append((J2D_ID + 3 * v + k, (bytes([c]) + j2[v, g.start:g.stop].tobytes()).ljust(FD_BYTES, b"\0"), True))
    return out


def encode_gesture(counter: int, kind: str, gesture: int, confidence: float, t_us: int) -> tuple[int, bytes, bool]:
    data = struct.pack("<BBBBI", counter & 0xFF, 1 if kind == "start" else 0, int(gesture),
                       int(min(255, max(0, round(confidence * 255)))), (int(t_us) // 1000) & 0xFFFFFFFF)
    return GESTURE_ID, data, False


def write_dbc(path: str | Path = DBC_PATH) -> None:
    Path(path).write_text(dbc_text())
