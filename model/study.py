"""Where the 2D error comes from: short runs of the 2D stage that each change one setting,
scored on the same held-out frames.

A study is a YAML file (`model/configs/study_2d.yaml`): a `base` (training config and
step count) and `rows`, each a name plus what it changes:

    train: {key: value}     TrainConfig keys (loss, augmentation, seed, ...), and the 2D
                            stage's schedule as {stages: {pose_2d: {key: value}}}
    model: {section: {key: value}}  ModelConfig keys over the base model's config
    steps: N                pose_2d steps instead of the base's
    data: f                 every (1/f)-th training sequence only (data volume)

Every row trains the backbone from scratch (`pose_2d`, nothing after it) into
`<out>/<row>/`, resumable, then runs it frame by frame over the held-out sequences
(the gate fed back, as deployed) and records the mean 2D error in sensor pixels and the
MPJPE of plain triangulation. The first row is the reference: every other row carries its
paired difference to it with a 95 % bootstrap interval over the held-out sequences.
`<out>/results.json` and `<out>/table.md` are rewritten after each row; a rerun skips
rows already measured with the same settings.
"""
from __future__ import annotations

import dataclasses
import hashlib
import json
import re
import time
from pathlib import Path

import numpy as np
import yaml

from common.atomic import atomic_write_text
from dataset import load_dataset, load_sequence
from hands.stats import paired_mean_bounds

from . import create_model
from .config import CONFIG_DIR, ConfigError, build_dataclass, load_config
from .data import SequenceCache, StereoFrames
from .evaluate import heldout_errors
from .train import STAGES, StageConfig, TrainConfig, Trainer, load_train_config

ROW_KEYS = {"name", "train", "model", "steps", "data"}


@dataclasses.dataclass(frozen=True)
class Row:
    name: str
    train: dict
    model: dict
    steps: int
    data: float

    @property
    def slug(self) -> str:
        return re.sub(r"[^a-z0-9]+", "_", self.name.lower()).strip("_")

    def key(self, base_train: str) -> str:
        """Identifies what the row measures: a changed row is measured again."""
        text = json.dumps([base_train, self.train, self.model, self.steps, self.data], sort_keys=True)
        return hashlib.sha256(text.encode()).hexdigest()[:16]


def load_study(path: str | Path) -> tuple[str, list[Row]]:
    """(base training config name, rows) of a study file; errors name the file and the bad key."""
    path = Path(path)
    if not path.suffix:
        path = CONFIG_DIR / f"study_{path}.yaml"
    try:
        spec = yaml.safe_load(path.read_text()) or {}
    except FileNotFoundError:
        raise ConfigError(f"{path}: no such study file") from None
    base = spec.get("base", {})
    unknown = set(base) - {"train", "steps"} or set(spec) - {"base", "rows"}
    if unknown:
        raise ConfigError(f"{path}: unknown key {sorted(unknown)[0]!r}")
    rows = []
    for i, raw in enumerate(spec.get("rows") or []):
        bad = set(raw) - ROW_KEYS
        if bad or "name" not in raw:
            raise ConfigError(f"{path}: rows[{i}]: " + (f"unknown key {sorted(bad)[0]!r}" if bad else "no name"))
        data = float(raw.get("data", 1.0))
        if not 0 < data <= 1:
            raise ConfigError(f"{path}: rows[{i}].data: a fraction in (0, 1], got {data}")
        rows.append(Row(str(raw["name"]), dict(raw.get("train") or {}), dict(raw.get("model") or {}),
                        int(raw.get("steps", base.get("steps", 600))), data))
    if not rows:
        raise ConfigError(f"{path}: no rows")
    if len({r.slug for r in rows}) != len(rows):
        raise ConfigError(f"{path}: two rows share a name")
    return str(base.get("train", "demo")), rows


def _merged(base: dict, changes: dict) -> dict:
    out = dict(base)
    for key, value in changes.items():
        out[key] = _merged(out.get(key) or {}, value) if isinstance(value, dict) else value
    return out


def row_configs(base_train: str, row: Row, row_dir: Path) -> TrainConfig:
    """The row's TrainConfig: the base one with the row's changes, the 2D stage alone, and
    its model config written into row_dir (so that the checkpoint carries it)."""
    base = load_train_config(base_train)
    model_file = Path(base.model) if Path(base.model).suffix else CONFIG_DIR / f"{base.model}.yaml"
    model_cfg = _merged(yaml.safe_load(model_file.read_text()) or {}, row.model)
    row_dir.mkdir(parents=True, exist_ok=True)
    atomic_write_text(row_dir / "model.yaml", yaml.safe_dump(model_cfg, sort_keys=False))
    stages = {s: dataclasses.asdict(StageConfig(0)) for s in STAGES}
    # A row may change the 2D stage's own settings (its schedule) but not its length.
    changes = dict(row.train)
    stage_changes = (changes.pop("stages", None) or {}).get("pose_2d", {})
    stages["pose_2d"] = {**dataclasses.asdict(base.stages.pose_2d), **stage_changes, "steps": row.steps}
    fields = {**dataclasses.asdict(base), **changes, "model": str(row_dir / "model.yaml"), "stages": stages}
    try:
        return build_dataclass(TrainConfig, fields)
    except ConfigError as err:
        raise ConfigError(f"row {row.name!r}: {err}") from None


class _Caches:
    """Sequences loaded once per model input size and shared by the rows."""

    def __init__(self, root: str | Path, names: list[str]):
        self.root, self.names, self.by_size = Path(root), names, {}

    def get(self, width: int, height: int) -> list[SequenceCache]:
        if (width, height) not in self.by_size:
            dataset = load_dataset(self.root)
            self.by_size[(width, height)] = [SequenceCache(load_sequence(dataset.path(n)), width, height)
                                             for n in self.names]
        return self.by_size[(width, height)]


def _mean(errors: dict, kind: str) -> float:
    return float(errors[f"err_{kind}"].sum() / errors[f"n_{kind}"].sum())


def run_study(spec: str | Path, data: str | Path, heldout: str | Path, out: str | Path, every: int = 12,
              only: list[str] | None = None, log=print) -> list[dict]:
    """Measure the rows of a study (see the module docstring), or of it only those named in
    `only` (names or their slugs); returns every row measured so far.

    data: training dataset (its HETER train split); heldout: a dataset whose HETER test
    split is scored, every `every`-th sequence of it."""
    base_train, rows = load_study(spec)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    results_path = out / "results.json"
    done = {r["key"]: r for r in json.loads(results_path.read_text())["rows"]} if results_path.exists() else {}
    held_set = load_dataset(heldout)
    held_names = held_set.list("heter", "test")[::every]
    if not held_names:
        raise ValueError(f"{heldout}: its HETER test split is empty")
    train_caches = _Caches(data, load_dataset(data).list(load_train_config(base_train).split, "train"))
    held_caches = _Caches(heldout, held_names)
    context = {"spec": str(spec), "base_train": base_train, "data": str(data), "heldout": str(heldout),
               "every": every, "heldout_sequences": held_names}
    configs, params = {}, {}
    for row in rows:  # every row's model built once before the first hour of training
        configs[row.name] = row_configs(base_train, row, out / row.slug)
        try:
            backbone = create_model(configs[row.name].model).backbone
        except ValueError as err:
            raise ConfigError(f"row {row.name!r}: {err}") from None
        params[row.name] = sum(p.numel() for p in backbone.parameters())
    results = []
    for row in rows:
        key = row.key(base_train)
        if key in done:
            results.append({**done[key], "backbone_params": params[row.name]})
        elif not only or row.name in only or row.slug in only:
            results.append({**_measure(row, key, out / row.slug, configs[row.name], train_caches, held_caches,
                                       held_set.rig.cam0.resolution, log), "backbone_params": params[row.name]})
        else:
            continue
        _write(out, results, context)
    return results


def _measure(row: Row, key: str, row_dir: Path, tcfg: TrainConfig, train_caches: _Caches, held_caches: _Caches,
             sensor_size: tuple[int, int], log) -> dict:
    cfg = load_config(tcfg.model)
    w, h = cfg.input.width, cfg.input.height
    caches = train_caches.get(w, h)
    stride = max(1, round(1 / row.data))
    log(f"[{row.name}] {row.steps} steps on {len(caches[::stride])} sequences at {w}x{h}")
    start = time.perf_counter()
    # Rows on the same sequences share one input cache.
    trainer = Trainer(tcfg, train_caches.root, row_dir, log=log, sequences=caches[::stride],
                      cache_dir=row_dir.parent / "inputs")
    trainer.run(("pose_2d",))
    seconds = time.perf_counter() - start
    frames = StereoFrames(held_caches.root, held_caches.names, trainer.model.cfg, caches=held_caches.get(w, h))
    errors = heldout_errors(trainer.model, frames, sensor_size)
    result = {"name": row.name, "key": key, "steps": row.steps, "train": row.train, "model": row.model,
              "data": row.data, "train_sequences": len(caches[::stride]), "input": [w, h],
              "m2d_px": _mean(errors, "2d"), "init_mpjpe_mm": _mean(errors, "3d"),
              "train_seconds": round(seconds, 1), "per_sequence": {k: v.tolist() for k, v in errors.items()}}
    log(f"[{row.name}] M-2D {result['m2d_px']:.2f} px, triangulated MPJPE {result['init_mpjpe_mm']:.2f} mm "
        f"({seconds:.0f} s)")
    return result


def _paired(reference: dict, row: dict) -> dict:
    """Row minus reference on the same held-out sequences, 95 % bootstrap interval."""
    a, b = reference["per_sequence"], row["per_sequence"]
    out = {}
    for kind, unit in (("2d", "px"), ("3d", "mm")):
        # The same frames and ground truth, so the same valid joints: the counts agree.
        mean, low, high = paired_mean_bounds(a[f"err_{kind}"], b[f"err_{kind}"], b[f"n_{kind}"], alpha=0.025)
        out[kind] = {"mean": mean, "low": low, "high": high, "unit": unit}
    return out


def format_table(results: list[dict], context: dict) -> str:
    """The study as a Markdown table, one row per result, each against the first row."""
    first = results[0] if results else None
    lines = [f"Held-out frames: {len(context['heldout_sequences'])} sequences, every {context['every']}th of the "
             f"HETER test split of `{context['heldout']}`; differences paired on those frames against the first "
             "row, with 95 % bootstrap intervals over sequences.", "",
             "| row | steps | train seqs | backbone params | M-2D px | vs first | triangulated MPJPE mm | vs first "
             "| train s |", "|---|---|---|---|---|---|---|---|---|"]
    for r in results:
        cmp = _paired(first, r) if r is not first else None

        def diff(k):
            return f"{cmp[k]['mean']:+.2f} [{cmp[k]['low']:+.2f}, {cmp[k]['high']:+.2f}]" if cmp else ""
        lines.append(f"| {r['name']} | {r['steps']} | {r['train_sequences']} | {r['backbone_params'] / 1e3:.0f} k "
                     f"| {r['m2d_px']:.2f} | {diff('2d')} | {r['init_mpjpe_mm']:.1f} | {diff('3d')} "
                     f"| {r['train_seconds']:.0f} |")
    lines += ["", f"Command: `python -m model study --spec {context['spec']} --data {context['data']} "
              f"--heldout {context['heldout']} --every {context['every']}`; `--rows NAME` measures one row."]
    return "\n".join(lines) + "\n"


def _write(out: Path, results: list[dict], context: dict) -> None:
    atomic_write_text(out / "results.json", json.dumps({**context, "rows": results}, indent=1))
    atomic_write_text(out / "table.md", format_table(results, context))
