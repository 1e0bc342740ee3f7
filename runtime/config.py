"""Runtime settings: a YAML file (runtime/default.yaml) validated key by key.

Every error is a :class:`ConfigError` naming the offending dotted key, e.g.
``scheduler.refine_speed_mm_s: expected a number > 0, got -1``.
"""
from __future__ import annotations

import copy
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

DEFAULT_PATH = Path(__file__).with_name("default.yaml")
MODES = ("keyframe", "full")


class ConfigError(ValueError):
    """A bad runtime setting; the message starts with the dotted key."""

    def __init__(self, key: str, message: str, source: str | None = None):
        self.key, self.detail = key, message
        where = f"{source}: " if source else ""
        super().__init__(f"{where}{key}: {message}")


def _num(v, key, lo=None, hi=None, integer=False, lo_open=False, src=None):
    ok_type = isinstance(v, int) if integer else isinstance(v, (int, float))
    if isinstance(v, bool) or not ok_type:
        raise ConfigError(key, f"expected {'an integer' if integer else 'a number'}, got {v!r}", src)
    if not math.isfinite(v):
        raise ConfigError(key, f"expected a finite number, got {v!r}", src)
    if lo is not None and (v <= lo if lo_open else v < lo):
        raise ConfigError(key, f"expected a value {'>' if lo_open else '>='} {lo}, got {v!r}", src)
    if hi is not None and v > hi:
        raise ConfigError(key, f"expected a value <= {hi}, got {v!r}", src)
    return int(v) if integer else float(v)


# (key, kind, lo, hi, lo_open): kind "f" float, "i" int
_SCHEMA = {
    "rate_hz": ("f", 0, 10_000, True),
    "dt_us": ("i?", 0, None, True),
    "threads": ("i", 1, 256, False),
    "mode": ("mode",),
    "scheduler": {
        "model_interval_ms": ("f", 0, None, False),
        "min_history_ms": ("f", 0, None, False),
        "track_confidence_min": ("f", 0, 1, False),
        "max_keyframe_interval_ms": ("f", 0, None, True),
        "refine_speed_mm_s": ("f?", 0, None, True),
        "refine_displacement_mm": ("f?", 0, None, True),
        "refine_activity": ("f?", 0, None, True),
        "refine_confidence_min": ("f", 0, 1, False),
        "max_refine_interval_ms": ("f", 0, None, True),
        "refine_gesture_margin": ("f?", 0, 1, False),
        "speed_smoothing_ms": ("f", 0, None, True),
        "refresh_gate": ("bool",),
    },
    "motion": {
        "margin_px": ("i", 0, 100, False),
        "gain": ("f", 0, None, True),
        "activity_margin_px": ("i", 0, 200, False),
        "activity_finger_gain": ("f?", 0, None, True),
        "activity_finger_margin_px": ("i", 0, 50, False),
    },
    "tracker": {
        "method": ("choice", ("hold", "extrapolate", "lk")),
        "velocity_smoothing_ms": ("f", 0, None, True),
        "max_extrapolate_ms": ("f", 0, None, False),
        "window_px": ("i", 3, 101, False),
        "levels": ("i", 0, 8, False),
        "max_error": ("f", 0, None, True),
        "max_step_px": ("f", 0, None, True),
        "density_radius_px": ("i", 0, 50, False),
        "density_events": ("i", 1, None, False),
        "decay": ("f", 0, 1, False),
    },
    "classifier": {
        "window": ("i?", 1, None, False),
        "every": ("i", 1, None, False),
        "sample_hz": ("f", 0, None, True),
        "enter": ("f", 0, 1, False),
        "exit": ("f", 0, 1, False),
        "hold": ("i", 1, None, False),
        "frames": ("choice", ("model", "all")),
    },
    "load": {
        "max_events_per_view": ("i", 1, None, False),
        "silent_us": ("i", 1, None, False),
    },
    "live": {
        "stall_ms": ("f", 0, None, True),
        "degrade_after_ms": ("f", 0, None, False),
        "drop_after_ms": ("f", 0, None, False),
        "max_held_events": ("i", 1, None, False),
        "max_leap_ms": ("f", 0, None, True),
        "leap_confirm_ms": ("f", 0, None, False),
        "idle_timeout_s": ("f", 0, None, True),
    },
}


def _validate(data: Any, schema: dict, prefix: str, src) -> dict:
    if not isinstance(data, dict):
        raise ConfigError(prefix or "<root>", f"expected a mapping, got {type(data).__name__}", src)
    unknown = sorted(set(data) - set(schema))
    if unknown:
        raise ConfigError(f"{prefix}{unknown[0]}", f"unknown key (known: {', '.join(schema)})", src)
    out = {}
    for key, rule in schema.items():
        dotted = f"{prefix}{key}"
        if key not in data:
            raise ConfigError(dotted, "missing", src)
        v = data[key]
        if isinstance(rule, dict):
            out[key] = _validate(v, rule, dotted + ".", src)
        elif rule[0] in ("mode", "choice"):
            choices = MODES if rule[0] == "mode" else rule[1]
            if v not in choices:
                raise ConfigError(dotted, f"expected one of {choices}, got {v!r}", src)
            out[key] = v
        elif rule[0] == "bool":
            if not isinstance(v, bool):
                raise ConfigError(dotted, f"expected true or false, got {v!r}", src)
            out[key] = v
        elif rule[0] in ("i?", "f?"):  # null: unset (the key's comment in default.yaml says what that means)
            out[key] = None if v is None else _num(v, dotted, rule[1], rule[2], rule[0] == "i?", rule[3], src)
        else:
            out[key] = _num(v, dotted, rule[1], rule[2], rule[0] == "i", rule[3], src)
    return out


def _merge(base: dict, over: dict, prefix: str = "", src=None) -> dict:
    out = copy.deepcopy(base)
    for k, v in over.items():
        if k not in base:
            raise ConfigError(f"{prefix}{k}", f"unknown key (known: {', '.join(base)})", src)
        if isinstance(base[k], dict):
            if not isinstance(v, dict):
                raise ConfigError(f"{prefix}{k}", f"expected a mapping, got {type(v).__name__}", src)
            out[k] = _merge(base[k], v, f"{prefix}{k}.", src)
        else:
            out[k] = v
    return out


@dataclass(frozen=True)
class RuntimeConfig:
    """Validated settings; sections are plain dicts (see default.yaml for the keys)."""

    rate_hz: float
    dt_us: int | None
    threads: int
    mode: str
    scheduler: dict
    motion: dict
    tracker: dict
    classifier: dict
    load: dict
    live: dict

    def as_dict(self) -> dict:
        return {k: copy.deepcopy(getattr(self, k)) for k in _SCHEMA}

    def replace(self, **changes) -> "RuntimeConfig":
        """A copy with (possibly nested, as dicts) keys overridden, validated again."""
        return RuntimeConfig(**_validate(_merge(self.as_dict(), changes), _SCHEMA, "", None))

    @property
    def frame_us(self) -> float:
        return 1e6 / self.rate_hz


def _read_yaml(path: Path) -> dict:
    try:
        data = yaml.safe_load(path.read_text())
    except OSError as err:
        raise ConfigError("<file>", f"cannot read ({err.strerror})", str(path)) from None
    except yaml.YAMLError as err:
        raise ConfigError("<file>", f"not valid YAML ({err})", str(path)) from None
    return data if data is not None else {}


def load_config(path: str | Path | None = None, **overrides) -> RuntimeConfig:
    """The defaults, then the keys of the YAML file at `path` (a partial file is fine),
    then `overrides` (nested dicts for sections)."""
    base = _read_yaml(DEFAULT_PATH)
    data = base
    if path is not None:
        over = _read_yaml(Path(path))
        if not isinstance(over, dict):
            raise ConfigError("<root>", f"expected a mapping, got {type(over).__name__}", str(path))
        data = _merge(base, over, "", str(path))
    data = _merge(data, overrides)
    cfg = RuntimeConfig(**_validate(data, _SCHEMA, "", str(path) if path else None))
    if cfg.classifier["exit"] > cfg.classifier["enter"]:
        raise ConfigError("classifier.exit", f"must be <= classifier.enter ({cfg.classifier['enter']})",
                          str(path) if path else None)
    m = cfg.motion
    # The finger boxes are counted within their hand's events (runtime.pipeline.hand_activity).
    if m["activity_finger_gain"] is not None and m["activity_finger_margin_px"] > m["activity_margin_px"]:
        raise ConfigError("motion.activity_finger_margin_px", f"expected at most activity_margin_px "
                          f"({m['activity_margin_px']}), got {m['activity_finger_margin_px']}", str(path) if path else None)
    return cfg
