"""Model configuration: typed dataclasses loaded from YAML, with errors naming the bad key.

Each variant (`paper`, `small`, `tiny`) is one YAML file in `model/configs/`. A config
file may give only some keys; the rest keep the defaults below, which are the
`paper` values.
"""
from __future__ import annotations

import dataclasses
import math
import typing
from dataclasses import dataclass, field
from pathlib import Path

import yaml

from events.lnes import LNES_MODES

CONFIG_DIR = Path(__file__).parent / "configs"


class ConfigError(ValueError):
    """A config file or dict has an unknown key, a wrong type or a bad value."""


@dataclass(frozen=True)
class InputConfig:
    height: int = 720  # px, LNES rows fed to the backbone
    width: int = 1280  # px
    channels: int = 2  # LNES polarity channels
    # How events become the network's input; these travel with the weights (checkpoint
    # config, bundle manifest) so that every stage preprocesses as training did.
    lnes_mode: str = "newest"  # events.lnes mode: "newest" or "signed_sum"
    lnes_dt_us: int = 33_000  # LNES window, microseconds


@dataclass(frozen=True)
class BackboneConfig:
    stem_channels: int = 16
    stage_channels: tuple[int, ...] = (32, 64, 128, 192)
    stage_blocks: tuple[int, ...] = (3, 4, 6, 8)
    kernel_size: int = 5  # asymmetric depthwise kernels are 1 x k then k x 1
    ssm_layers: int = 2
    ssm_expand: int = 2
    ssm_state: int = 32
    decoder_channels: tuple[int, ...] = (192, 128, 64)  # H/16, H/8, H/4
    seg_channels: tuple[int, ...] = (128, 64, 32)
    feature_channels: int = 64  # the H/4 map handed to KeypointBEV
    gate_channels: int = 8
    num_joints: int = 42


@dataclass(frozen=True)
class RefinerConfig:
    dim: int = 256
    iterations: int = 3
    decoder_layers: int = 4
    heads: int = 8
    ffn_dim: int = 1024
    memory_pool: tuple[int, int] = (18, 32)  # memory tokens per view, rows x cols
    fourier_frequencies: int = 8
    spatial_hidden: int = 128
    pose_center_mm: tuple[float, float, float] = (0.0, 0.0, 400.0)
    pose_scale_mm: float = 300.0  # positions are normalised by this before encoding
    step_scale_mm: float = 50.0  # one unit of head output in mm


@dataclass(frozen=True)
class ClassifierConfig:
    dim: int = 512
    layers: int = 3
    heads: int = 8
    ffn_dim: int = 512
    max_frames: int = 64
    head_hidden: int = 256
    num_classes: int = 38
    dropout: float = 0.1


@dataclass(frozen=True)
class ModelConfig:
    name: str = "paper"
    input: InputConfig = field(default_factory=InputConfig)
    backbone: BackboneConfig = field(default_factory=BackboneConfig)
    refiner: RefinerConfig = field(default_factory=RefinerConfig)
    classifier: ClassifierConfig = field(default_factory=ClassifierConfig)
    # Heatmaps are trained towards Gaussians in [0, 1]; a low temperature keeps the
    # soft-argmax from being pulled to the map centre by the background.
    softargmax_temperature: float = 0.05
    # Triangulated points are clipped into this box (mm, camera-0 frame): a head-mounted
    # camera sees hands between ~10 cm and arm's length, and an untrained or confused 2D
    # stage must not hand the refiner points behind the camera.
    workspace_min_mm: tuple[float, float, float] = (-800.0, -800.0, 100.0)
    workspace_max_mm: tuple[float, float, float] = (800.0, 800.0, 1500.0)
    undistort_iterations: int = 20  # fixed-point steps; strong lenses at the corners need more than 10

    def to_dict(self) -> dict:
        return _to_plain(dataclasses.asdict(self))


def _to_plain(value):
    if isinstance(value, dict):
        return {k: _to_plain(v) for k, v in value.items()}
    if isinstance(value, (tuple, list)):
        return [_to_plain(v) for v in value]
    return value


def _convert(value, annotation, where: str):
    """Check `value` against a dataclass field type; return it in that type."""
    if dataclasses.is_dataclass(annotation):
        return build_dataclass(annotation, value, where)
    origin = typing.get_origin(annotation)
    if origin is tuple:
        args = typing.get_args(annotation)
        if not isinstance(value, (list, tuple)):
            raise ConfigError(f"{where}: expected a list, got {type(value).__name__} {value!r}")
        if len(args) == 2 and args[1] is Ellipsis:
            args = (args[0],) * len(value)
        elif len(value) != len(args):
            raise ConfigError(f"{where}: expected {len(args)} values, got {len(value)}")
        return tuple(_convert(v, a, f"{where}[{i}]") for i, (v, a) in enumerate(zip(value, args)))
    if annotation is bool:
        if not isinstance(value, bool):
            raise ConfigError(f"{where}: expected true or false, got {type(value).__name__} {value!r}")
        return value
    if annotation is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ConfigError(f"{where}: expected a number, got {type(value).__name__} {value!r}")
        if not math.isfinite(value):
            raise ConfigError(f"{where}: expected a finite number, got {value!r}")
        return float(value)
    if annotation is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise ConfigError(f"{where}: expected an integer, got {type(value).__name__} {value!r}")
        return value
    if annotation is str:
        if not isinstance(value, str):
            raise ConfigError(f"{where}: expected a string, got {type(value).__name__} {value!r}")
        return value
    raise TypeError(f"{where}: unsupported field type {annotation}")


def build_dataclass(cls, data, where: str = ""):
    """Build dataclass `cls` from a plain dict, naming any unknown, mistyped or malformed key."""
    if not isinstance(data, dict):
        raise ConfigError(f"{where or 'config'}: expected a mapping, got {type(data).__name__}")
    hints = typing.get_type_hints(cls)
    names = {f.name for f in dataclasses.fields(cls)}
    unknown = sorted(set(data) - names)
    if unknown:
        key = f"{where}.{unknown[0]}" if where else unknown[0]
        raise ConfigError(f"unknown config key '{key}' (allowed: {', '.join(sorted(names))})")
    kwargs = {k: _convert(v, hints[k], f"{where}.{k}" if where else k) for k, v in data.items()}
    return cls(**kwargs)


def _validate(cfg: ModelConfig) -> ModelConfig:
    b, r = cfg.backbone, cfg.refiner
    checks = [
        (len(b.stage_channels) == len(b.stage_blocks), "backbone.stage_blocks", "needs one entry per stage_channels entry"),
        (len(b.stage_channels) >= 2, "backbone.stage_channels", "needs at least 2 stages (H/4 and below)"),
        (len(b.decoder_channels) == len(b.stage_channels) - 1, "backbone.decoder_channels", "needs len(stage_channels) - 1 entries"),
        (len(b.seg_channels) == len(b.stage_channels) - 1, "backbone.seg_channels", "needs len(stage_channels) - 1 entries"),
        (b.num_joints == 42, "backbone.num_joints", "must be 42 (21 joints x 2 hands)"),
        (b.kernel_size % 2 == 1, "backbone.kernel_size", "must be odd"),
        (cfg.input.height % 4 == 0 and cfg.input.width % 4 == 0, "input", "height and width must be multiples of 4"),
        (r.dim % r.heads == 0, "refiner.heads", "must divide refiner.dim"),
        (r.iterations >= 1, "refiner.iterations", "must be >= 1"),
        (cfg.classifier.dim % cfg.classifier.heads == 0, "classifier.heads", "must divide classifier.dim"),
        (cfg.softargmax_temperature > 0, "softargmax_temperature", "must be > 0"),
        (cfg.input.lnes_mode in LNES_MODES, "input.lnes_mode", f"must be one of {', '.join(LNES_MODES)}"),
        (cfg.input.lnes_dt_us > 0, "input.lnes_dt_us", "must be > 0 microseconds"),
    ]
    for ok, key, why in checks:
        if not ok:
            raise ConfigError(f"config '{cfg.name}': {key} {why}")
    return cfg


def config_from_dict(data: dict) -> ModelConfig:
    """Build and validate a ModelConfig from a plain dict (as read from YAML)."""
    return _validate(build_dataclass(ModelConfig, data, ""))


def load_config(name_or_path: str | Path) -> ModelConfig:
    """Load a variant by name (`paper`, `small`, `tiny`) or a YAML file path."""
    path = Path(name_or_path)
    if not path.suffix:
        path = CONFIG_DIR / f"{name_or_path}.yaml"
        if not path.exists():
            raise ConfigError(f"unknown model config '{name_or_path}' (available: {', '.join(available_configs())})")
    try:
        data = yaml.safe_load(path.read_text()) or {}
    except yaml.YAMLError as err:
        raise ConfigError(f"{path}: not valid YAML: {err}") from err
    try:
        return config_from_dict(data)
    except ConfigError as err:
        raise ConfigError(f"{path}: {err}") from None


def available_configs() -> list[str]:
    return sorted(p.stem for p in CONFIG_DIR.glob("*.yaml"))
