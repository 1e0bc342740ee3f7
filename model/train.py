"""Staged training as in the paper (Sec. III-D): 2D pretraining -> KeypointBEV with the backbone
frozen -> classifier on cached keypoint sequences -> joint fine-tuning, then two stages the
paper does not have:
- `refit`, the classifier fine-tuned on keypoints cached from the jointly fine-tuned model.
  The joint stage moves the backbone and refiner, so the keypoints the deployed classifier
  sees are no longer those it was trained on; on the demo model that shift cost about 10
  points of Top-1.
- `deployed`, the classifier fine-tuned on what the runtime feeds it (model.deployed): the
  refit clips mixed with clips of the runtime's own keypoints (held and tracked frames
  between model frames) at each of the stage's `feeds`.

Each stage writes `<out>/<stage>.pt` every `save_every` steps and at its end, and resumes
from it: the batch order and the augmentation of every step are functions of the seed
and the step number, each stage seeds torch's RNG at its start and the RNG state is
checkpointed, so a resumed run takes the same steps a straight run would. Under `torchrun` (WORLD_SIZE > 1) each process takes its
share of every batch and gradients are averaged by DistributedDataParallel (gloo on CPU).
"""
from __future__ import annotations

import dataclasses
import hashlib
import math
import os
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import torch
import torch.distributed as dist
import yaml
from torch import nn
from torch.nn.parallel import DistributedDataParallel
from torch.utils.data import DataLoader, Sampler
from tqdm import tqdm

from common.atomic import atomic_path
from dataset import load_dataset

from . import create_model
from .checkpoint import read_checkpoint, save_checkpoint
from .config import CONFIG_DIR, ConfigError, build_dataclass
from .curve import CURVE_FILE, HeldoutScorer, append_point
from .data import Augment, InputCache, KeypointClips, SequenceCache, StereoFrames, dataset_files_hash, split_hash
from .deployed import CLIPS_FILE, make_runtime_clips, parse_feed, read_runtime_clips
from .devices import autocast_dtype, resolve_device
from .egoev import EgoEVHandPose, detect_2d, lift_3d
from .inference import infer_sequences
from .losses import (LossWeights, gaussian_heatmaps, heatmap_loss, refinement_loss, reprojection_loss,
                     segmentation_loss)

STAGES = ("pose_2d", "bev", "classifier", "joint", "refit", "deployed")
PRECISIONS = ("fp32", "bf16", "fp16", "auto")
SCHEDULES = ("step", "cosine")
CLASSIFIER_STAGES = ("classifier", "refit", "deployed")  # trained on cached keypoint clips alone


@dataclass(frozen=True)
class StageConfig:
    steps: int = 0
    lr: float = 1e-4
    decay_every: int = 0  # steps between x`decay` learning-rate steps; 0 keeps it constant
    decay: float = 0.1
    weight_decay: float = 0.0  # AdamW's decoupled weight decay; 0 is the paper's Adam
    batch_size: int = 0  # 0 takes the training config's batch_size
    # "step": x`decay` every `decay_every` steps; "cosine": half a cosine from lr to
    # lr * `decay` over the stage; both after `warmup` steps rising linearly from 0.
    schedule: str = "step"
    warmup: int = 0
    # The deployed stage only: the runtime modes and rates whose keypoints it trains on
    # ("keyframe@60"; model.deployed), under this runtime config ("": runtime/default.yaml).
    feeds: tuple[str, ...] = ()
    runtime_config: str = ""


@dataclass(frozen=True)
class StagesConfig:
    pose_2d: StageConfig = field(default_factory=lambda: StageConfig(1000, 1e-4))
    bev: StageConfig = field(default_factory=lambda: StageConfig(1000, 1e-4))
    classifier: StageConfig = field(default_factory=lambda: StageConfig(1000, 1e-4))
    joint: StageConfig = field(default_factory=lambda: StageConfig(1000, 5e-5, 400, 0.1))
    refit: StageConfig = field(default_factory=lambda: StageConfig(0, 1e-4))  # 0 steps: the paper's recipe
    deployed: StageConfig = field(default_factory=lambda: StageConfig(0, 1e-4))


@dataclass(frozen=True)
class TrainConfig:
    model: str = "small"
    split: str = "heter"
    seed: int = 0
    batch_size: int = 8
    workers: int = 1
    clip_frames: int = 24
    clip_stride: int = 4
    heatmap_sigma: float = 2.0  # heatmap px
    # Weight of a soft-argmax keypoint term (Smooth-L1, heatmap px) added to the 2D stages.
    # 0 is the paper's loss; it supervises the coordinates triangulation consumes directly.
    coord_2d: float = 0.0
    heatmap_weight: float = 0.05  # lambda_hms of the heatmap MSE (the paper's); 0 trains on coord_2d alone
    grad_clip: float = 5.0
    label_smoothing: float = 0.0  # of the gesture cross-entropy; 0 is the paper's L_Act
    save_every: int = 200
    polarity_swap: float = 0.5
    window_jitter: float = 0.25
    # Sensor augmentation (model.data.Augment); 0 leaves the recorded camera as it is.
    event_drop: float = 0.0
    drop_pattern: float = 0.0
    noise_hz: float = 0.0
    hot_pixels: float = 0.0
    # Exponential moving average of the weights (per-step decay; 0: off). Checkpoints then
    # hold the average as their weights, the next stage starts from it and it is what ships.
    ema_decay: float = 0.0
    # Throughput settings: they change how fast a step runs, not what it computes, except
    # precision (bf16 autocast; "auto" takes it on CUDA with bf16, fp32 on CPUs).
    input_cache: bool = True  # LNES from a precomputed cache of newest-event ages (model.data)
    threads: int = 0  # torch intra-op threads; 0 keeps torch's default
    precision: str = "fp32"  # "fp32", "bf16", "fp16" (CUDA, with a gradient scaler) or "auto"
    compile: bool = False  # torch.compile the stage's loss module
    stages: StagesConfig = field(default_factory=StagesConfig)

    def __post_init__(self):
        if self.precision not in PRECISIONS:
            raise ConfigError(f"precision: {self.precision!r} is not one of {PRECISIONS}")
        if not 0.0 <= self.ema_decay < 1.0:
            raise ConfigError(f"ema_decay: {self.ema_decay} is not in [0, 1)")
        for name in STAGES:
            scfg = getattr(self.stages, name)
            if scfg.schedule not in SCHEDULES:
                raise ConfigError(f"stages.{name}.schedule: {scfg.schedule!r} is not one of {SCHEDULES}")
            if (scfg.feeds or scfg.runtime_config) and name != "deployed":
                raise ConfigError(f"stages.{name}: feeds and runtime_config belong to the deployed stage only")
        deployed = self.stages.deployed
        if deployed.steps and not deployed.feeds:
            raise ConfigError("stages.deployed.feeds: the stage needs at least one, for example [keyframe@60]")
        for feed in deployed.feeds:
            try:
                parse_feed(feed)
            except ValueError as err:
                raise ConfigError(f"stages.deployed.feeds: {err}") from None


def load_train_config(name_or_path: str) -> TrainConfig:
    path = Path(name_or_path)
    if not path.suffix:
        path = CONFIG_DIR / f"train_{name_or_path}.yaml"
    try:
        return build_dataclass(TrainConfig, yaml.safe_load(path.read_text()) or {})
    except FileNotFoundError:
        raise ConfigError(f"{path}: no such training config") from None
    except ConfigError as err:
        raise ConfigError(f"{path}: {err}") from None


class StepBatches(Sampler):
    """Infinite batches from `start_step` on: step s uses permutation(seed, epoch) and this
    process's slice of it, each index paired with a per-(step, index) augmentation seed."""

    def __init__(self, n: int, batch_size: int, seed: int, start_step: int = 0, rank: int = 0, world: int = 1):
        if n < batch_size * world:
            raise ValueError(f"dataset of {n} items is smaller than one global batch ({batch_size} x {world})")
        self.n, self.batch, self.seed, self.start, self.rank, self.world = n, batch_size, seed, start_step, rank, world
        self.per_epoch = n // (batch_size * world)

    def __iter__(self):
        step = self.start
        while True:
            epoch, pos = divmod(step, self.per_epoch)
            perm = torch.randperm(self.n, generator=torch.Generator().manual_seed(self.seed * 100_003 + epoch))
            first = (pos * self.world + self.rank) * self.batch
            yield [(int(i), self.seed * 1_000_003 + step * 7919 + int(i)) for i in perm[first:first + self.batch]]
            step += 1

    def __len__(self):
        return self.per_epoch


def _stack(batch: list[dict]) -> dict[str, torch.Tensor]:
    return {k: torch.stack([b[k] for b in batch]) for k in batch[0]}


def frame_loss(model: EgoEVHandPose, batch: dict, stage: str, tcfg: TrainConfig,
               weights: LossWeights) -> tuple[torch.Tensor, dict]:
    """The pose losses of a stage on a batch of StereoFrames items."""
    b = batch["lnes"].shape[0]
    flat = lambda x: x.reshape(b * 2, *x.shape[2:])  # noqa: E731 - (B, 2, ...) -> (2B, ...)
    # Channels-last: PyTorch's CPU depthwise convolutions are several times faster in it.
    image = lambda x: flat(x).contiguous(memory_format=torch.channels_last)  # noqa: E731
    grad = torch.enable_grad() if stage != "bev" else torch.no_grad()
    with grad:
        views = detect_2d(model.backbone, image(batch["lnes"]), image(batch["gate_buffer"]), image(batch["gate_mask"]),
                          model.cfg.softargmax_temperature)
    terms = {}
    total = torch.zeros(())
    if stage in ("pose_2d", "joint"):
        h, w = views["heatmaps"].shape[-2:]
        target = gaussian_heatmaps(flat(batch["joints_2d"]), (h, w), tcfg.heatmap_sigma)
        terms["hms"] = heatmap_loss(views["heatmaps"], target, flat(batch["valid_2d"]))
        terms["seg"] = segmentation_loss(views["mask_logits"], flat(batch["masks"]))
        total = total + weights.hms * terms["hms"] + weights.seg * terms["seg"]
        if tcfg.coord_2d:
            terms["coord"] = reprojection_loss(views["keypoints_2d"], flat(batch["joints_2d"]), flat(batch["valid_2d"]))
            total = total + tcfg.coord_2d * terms["coord"]
    if stage in ("bev", "joint"):
        unflat = lambda x: x.reshape(b, 2, *x.shape[1:])  # noqa: E731
        lifted = lift_3d(model.refiner, unflat(views["features"]), unflat(views["keypoints_2d"]),
                         unflat(views["confidence"]), batch["K"], batch["dist"], batch["R"], batch["T"],
                         model.image_size, model.cfg.undistort_iterations, model.workspace_mm)
        bev, parts = refinement_loss(lifted, batch["joints_3d"], batch["joints_2d"], batch["valid_3d"],
                                     batch["valid_2d"], weights)
        if stage == "joint":  # the paper's joint loss carries the iteration terms, not lambda_3d L_3D
            bev = bev - weights.final_3d * parts["final_3d"]
        terms.update(parts)
        total = total + bev
    return total, terms


def classifier_loss(model: EgoEVHandPose, batch, label_smoothing: float = 0.0) -> torch.Tensor:
    """L_Act: cross-entropy of the gesture logits of KeypointClips items (keypoints (B, T, 2, 42, 2)
    px, confidence (B, T, 2, 42), labels (B,))."""
    keypoints, confidence, labels = batch
    return torch.nn.functional.cross_entropy(model.classify(keypoints, confidence), labels,
                                             label_smoothing=label_smoothing)


def pose_weights_hash(model: EgoEVHandPose | dict, classifier: bool = False) -> str:
    """sha256 of the backbone and refiner weights and buffers of a model or state dict (what
    cached keypoints depend on), and with `classifier` of the classifier's too (the
    runtime's scheduler may ask it)."""
    digest = hashlib.sha256()
    state = model.state_dict() if isinstance(model, nn.Module) else model
    for name, tensor in state.items():
        if classifier or not name.startswith("classifier."):
            digest.update(name.encode())
            digest.update(tensor.detach().cpu().contiguous().numpy().tobytes())
    return digest.hexdigest()


class StageLoss(nn.Module):
    """One stage's loss as a module, so DistributedDataParallel can wrap it (its forward is the step)."""

    def __init__(self, model: EgoEVHandPose, stage: str, tcfg: TrainConfig):
        super().__init__()
        self.model, self.stage, self.tcfg = model, stage, tcfg
        self.weights = LossWeights(hms=tcfg.heatmap_weight)

    def forward(self, batch, clips=None) -> tuple[torch.Tensor, dict]:
        if self.stage in CLASSIFIER_STAGES:
            act = classifier_loss(self.model, batch, self.tcfg.label_smoothing)
            return act, {"act": act}
        loss, terms = frame_loss(self.model, batch, self.stage, self.tcfg, self.weights)
        if clips is not None:  # joint stage: the action term on cached keypoint clips
            terms["act"] = classifier_loss(self.model, clips, self.tcfg.label_smoothing)
            loss = loss + self.weights.act * terms["act"]
        return loss, terms


def trainable(model: EgoEVHandPose, stage: str) -> list[torch.nn.Parameter]:
    """Freeze what the stage does not train; return the parameters it does."""
    parts = {"pose_2d": ["backbone"], "bev": ["refiner"], "classifier": ["classifier"],
             "joint": ["backbone", "refiner", "classifier"], "refit": ["classifier"],
             "deployed": ["classifier"]}[stage]
    for name, module in model.named_children():
        module.requires_grad_(name in parts)
    return [p for p in model.parameters() if p.requires_grad]


def lr_factor(scfg: StageConfig, step: int) -> float:
    """The learning rate of the update at `step` (0-based) as a fraction of scfg.lr."""
    warm = min(1.0, (step + 1) / scfg.warmup) if scfg.warmup else 1.0
    if scfg.schedule == "cosine":
        span = max(1, scfg.steps - scfg.warmup)
        progress = min(1.0, max(0.0, (step - scfg.warmup) / span))
        return warm * (scfg.decay + (1.0 - scfg.decay) * 0.5 * (1.0 + math.cos(math.pi * progress)))
    return warm * scfg.decay ** (step // scfg.decay_every) if scfg.decay_every else warm


class WeightAverage:
    """Exponential moving average of the floating-point state of the trained modules
    (parameters and BatchNorm statistics); everything else is copied. The decay ramps up
    as (1 + n) / (10 + n) over the first updates, so the average does not hold the
    initial weights for thousands of steps."""

    def __init__(self, model: nn.Module, decay: float, trained: tuple[str, ...]):
        self.decay, self.trained, self.updates = decay, trained, 0
        self.state = {k: v.detach().clone() for k, v in model.state_dict().items()}

    def _averaged(self, name: str, value: torch.Tensor) -> bool:
        return value.is_floating_point() and name.split(".")[0] in self.trained

    @torch.no_grad()
    def update(self, model: nn.Module) -> None:
        d = min(self.decay, (1 + self.updates) / (10 + self.updates))
        for name, value in model.state_dict().items():
            if self._averaged(name, value):
                self.state[name].lerp_(value.detach(), 1.0 - d)
            else:
                self.state[name].copy_(value)
        self.updates += 1


@dataclass
class StageRun:
    """A stage in progress: what `Trainer.train_step` advances and `Trainer.save` writes."""
    stage: str
    scfg: StageConfig
    path: Path
    net: nn.Module
    optimizer: torch.optim.Optimizer
    params: list
    step: int
    batches: object
    clip_batches: object | None
    average: WeightAverage | None
    scaler: torch.amp.GradScaler | None
    dtype: torch.dtype | None
    seconds: float = 0.0  # training time of the stage so far, over every resumed run


class Trainer:
    """Runs the stages of `tcfg` on the split's training sequences of `data_root`, or on
    `sequences` (SequenceCache of that dataset at the model's input size) when given, so that
    several short runs can share one load of the data. `device`: see resolve_device; the
    input cache goes to `cache_dir` (default `<out_dir>/inputs`). With `heldout` (a
    dataset folder) the pose stages append a learning-curve point to `<out>/curve.jsonl`
    every `eval_every` steps and at their end (model.curve)."""

    def __init__(self, tcfg: TrainConfig, data_root: str | Path, out_dir: str | Path, log=print,
                 sequences: list[SequenceCache] | None = None, device: str = "cpu",
                 cache_dir: str | Path | None = None, heldout: str | Path | None = None, eval_every: int = 0):
        self.tcfg, self.out, self.log, self.data_root = tcfg, Path(out_dir), log, Path(data_root)
        self.eval_every = eval_every
        self.world = int(os.environ.get("WORLD_SIZE", "1"))
        self.rank = int(os.environ.get("RANK", "0"))
        self.device = resolve_device(device)
        self.dtype = autocast_dtype(tcfg.precision, self.device)
        if tcfg.threads:
            torch.set_num_threads(tcfg.threads)
        if self.world > 1 and not dist.is_initialized():
            dist.init_process_group("nccl" if self.device.type == "cuda" else "gloo")
        if self.device.type == "cuda":
            torch.cuda.set_device(self.device)
        torch.manual_seed(tcfg.seed)
        np.random.seed(tcfg.seed)
        self.train_names = ([c.name for c in sequences] if sequences is not None
                            else load_dataset(data_root).list(tcfg.split, "train"))
        self.split_hash = split_hash(self.train_names)
        self.model = create_model(tcfg.model, seed=tcfg.seed).to(self.device, memory_format=torch.channels_last)
        augment = Augment(**{f.name: getattr(tcfg, f.name) for f in dataclasses.fields(Augment)})
        self.frames = StereoFrames(data_root, self.train_names, self.model.cfg, augment=augment, caches=sequences)
        self.plain_frames = StereoFrames(data_root, self.train_names, self.model.cfg, caches=self.frames.sequences)
        self.out.mkdir(parents=True, exist_ok=True)
        if tcfg.input_cache and self.model.cfg.input.lnes_mode == "newest" and not augment.changes_sensor:
            self._use_input_cache(data_root, Path(cache_dir) if cache_dir else self.out / "inputs")
        self.heldout = HeldoutScorer(heldout, self.model.cfg) if heldout is not None and self.is_main else None

    def _use_input_cache(self, data_root, cache_dir: Path) -> None:
        # One process builds it; the others open what it wrote.
        inputs = None
        for turn in (True, False):
            if turn == self.is_main:
                inputs = InputCache.open_or_build(cache_dir, dataset_files_hash(data_root, self.train_names),
                                                  self.frames.sequences, self.frames.max_window_us,
                                                  log=self.log if self.is_main else None)
            if self.world > 1:
                dist.barrier()
        self.frames.use_inputs(inputs)
        self.plain_frames.use_inputs(inputs)

    @property
    def is_main(self) -> bool:
        return self.rank == 0

    def checkpoint_path(self, stage: str) -> Path:
        return self.out / f"{stage}.pt"

    def run(self, stages=STAGES) -> Path:
        previous = None
        for stage in STAGES:
            if getattr(self.tcfg.stages, stage).steps == 0:
                continue  # a stage the config leaves out (refit, in the paper's recipe)
            if stage in stages:
                self.run_stage(stage, previous)
            previous = self.checkpoint_path(stage)
        return previous

    def _loader(self, dataset, start_step: int, batch_size: int) -> DataLoader:
        sampler = StepBatches(len(dataset), batch_size, self.tcfg.seed, start_step, self.rank, self.world)
        collate = _stack if isinstance(dataset, StereoFrames) else None
        return DataLoader(dataset, batch_sampler=sampler, num_workers=self.tcfg.workers, collate_fn=collate,
                          persistent_workers=False, pin_memory=self.device.type == "cuda")

    def cached_clips(self, source: str) -> KeypointClips:
        """The current model's refined 2D keypoints and confidence on every training sequence, as
        clips; cached in `<out>/keypoints_<source>.npz`, `source` naming the stage whose weights
        the model holds. A cache made by other backbone or refiner weights is made again."""
        keypoints, confidence = self.cached_keypoints(source)
        labels = [seq.gesture for seq in self.frames.sequences]
        return KeypointClips(keypoints, confidence, labels, self.tcfg.clip_frames, self.tcfg.clip_stride)

    def cached_keypoints(self, source: str) -> tuple[list[np.ndarray], list[np.ndarray]]:
        """cached_clips' keypoints (F, 2, 42, 2) px and confidence (F, 2, 42), per sequence."""
        path = self.out / f"keypoints_{source}.npz"
        n = len(self.frames.sequences)
        weights = pose_weights_hash(self.model)
        cached = {}
        if path.exists():
            with np.load(path) as z:
                cached = dict(z)
        if str(cached.get("weights", "")) == weights:
            keypoints, confidence = [cached[f"kp{i}"] for i in range(n)], [cached[f"conf{i}"] for i in range(n)]
        else:
            sequences = [self.plain_frames.sequence_frames(s) for s in range(n)]
            with tqdm(total=n, desc=f"cache keypoints ({source})", disable=not self.is_main) as bar:
                results = infer_sequences(self.model, sequences, progress=bar, device=self.device)
            keypoints = [r["keypoints_2d_refined"] for r in results]
            confidence = [r["confidence"] for r in results]
            if self.is_main:
                with atomic_path(path) as tmp:
                    np.savez(tmp, weights=np.array(weights), **{f"kp{i}": k for i, k in enumerate(keypoints)},
                             **{f"conf{i}": c for i, c in enumerate(confidence)})
        return keypoints, confidence

    def deployed_clips(self, scfg: StageConfig, previous: Path | None) -> KeypointClips:
        """The refit stage's clips (ALWAYS-FULL keypoints of the model as it stands) and, per
        feed, the runtime's keypoints on the same sequences, made from `previous` (the
        checkpoint the stage starts from) by `python -m export deployed-clips`
        (model.deployed) into `<out>/keypoints_deployed.npz`."""
        if previous is None or not previous.exists():
            raise ConfigError("stages.deployed: needs the checkpoint of the stage before it (refit, or joint)")
        keypoints, confidence = self.cached_keypoints("joint")
        path = self.out / CLIPS_FILE
        if self.is_main:
            make_runtime_clips(previous, self.data_root, self.tcfg.split, scfg.feeds, scfg.runtime_config,
                               self.tcfg.clip_frames, path)
        if self.world > 1:
            dist.barrier()
        weights = pose_weights_hash(read_checkpoint(previous)["model"], classifier=True)
        arrays = read_runtime_clips(path, weights, scfg.feeds, self.train_names)
        if arrays is None:
            raise RuntimeError(f"{path}: not made from {previous} for feeds {list(scfg.feeds)}")
        n = len(self.frames.sequences)
        for f in range(len(scfg.feeds)):
            keypoints += [arrays[f"kp{f}_{i}"] for i in range(n)]
            confidence += [arrays[f"conf{f}_{i}"] for i in range(n)]
        labels = [seq.gesture for seq in self.frames.sequences] * (1 + len(scfg.feeds))
        return KeypointClips(keypoints, confidence, labels, self.tcfg.clip_frames, self.tcfg.clip_stride)

    def start_stage(self, stage: str, previous: Path | None) -> StageRun | None:
        """Set up `stage` from its own checkpoint (resume) or the previous stage's; None
        when its checkpoint is complete (its weights are then loaded)."""
        scfg: StageConfig = getattr(self.tcfg.stages, stage)
        path = self.checkpoint_path(stage)
        state = read_checkpoint(path) if path.exists() else None
        if state is not None and state["step"] >= scfg.steps:
            self.model.load_state_dict(state["model"])
            self.log(f"[{stage}] complete at step {state['step']} ({path}), skipping")
            return None
        source = state or (read_checkpoint(previous) if previous is not None and previous.exists() else None)
        if source is not None:
            # With an average, a checkpoint's weights are the average and the weights being
            # trained are kept beside them.
            self.model.load_state_dict(source["extra"].get("train_weights", source["model"]) if state
                                       else source["model"])
        params = trainable(self.model, stage)
        optimizer = torch.optim.AdamW(params, lr=scfg.lr, weight_decay=scfg.weight_decay)
        parts = tuple(name for name, m in self.model.named_children() if any(p.requires_grad for p in m.parameters()))
        average = WeightAverage(self.model, self.tcfg.ema_decay, parts) if self.tcfg.ema_decay else None
        step, seconds = 0, 0.0
        # Each stage starts from its own seed, so its dropout draws do not depend on whether the
        # stages before it ran in this process or were loaded complete from their checkpoints.
        torch.manual_seed(self.tcfg.seed * 1000 + STAGES.index(stage))
        if state is not None:
            optimizer.load_state_dict(state["optimizer"])
            torch.set_rng_state(state["extra"]["torch_rng"])
            step = state["step"]
            seconds = float(state["extra"].get("train_seconds", 0.0))
            if average is not None and "train_weights" in state["extra"]:
                average.state = {k: v.to(self.device) for k, v in state["model"].items()}
                average.updates = int(state["extra"].get("average_updates", step))
            self.log(f"[{stage}] resuming at step {step} from {path}")
        net = StageLoss(self.model, stage, self.tcfg)
        if self.world > 1:
            net = DistributedDataParallel(net, device_ids=[self.device.index] if self.device.type == "cuda" else None)
        if self.tcfg.compile:
            net = torch.compile(net)
        # Before model.train(): computing the cache puts the model in eval mode.
        clips = None
        if stage in ("classifier", "joint"):
            clips = self.cached_clips("bev")
        elif stage == "refit":
            clips = self.cached_clips("joint")
        elif stage == "deployed":
            clips = self.deployed_clips(scfg, previous)
        self.model.train()
        if stage == "bev":
            self.model.backbone.eval()  # frozen: its BatchNorm statistics stay as pretrained
        batch_size = scfg.batch_size or self.tcfg.batch_size
        batches = iter(self._loader(clips if stage in CLASSIFIER_STAGES else self.frames, step, batch_size))
        clip_batches = iter(self._loader(clips, step, batch_size)) if stage == "joint" else None
        scaler = torch.amp.GradScaler("cuda") if self.dtype == torch.float16 else None
        return StageRun(stage, scfg, path, net, optimizer, params, step, batches, clip_batches, average, scaler,
                        self.dtype, seconds)

    def _on_device(self, batch):
        if isinstance(batch, dict):
            return {k: v.to(self.device, non_blocking=True) for k, v in batch.items()}
        return type(batch)(v.to(self.device, non_blocking=True) for v in batch)

    def train_step(self, run: StageRun, clock=None) -> tuple[torch.Tensor, dict]:
        """One optimiser step of `run`. `clock(phase)`, when given, is called as each phase
        ends: "data", "forward", "backward", "optimizer"."""
        mark = clock or (lambda phase: None)
        batch = self._on_device(next(run.batches))
        clips = self._on_device(next(run.clip_batches)) if run.clip_batches else None
        mark("data")
        with torch.autocast(self.device.type, dtype=run.dtype or torch.float32, enabled=run.dtype is not None):
            loss, terms = run.net(batch, clips)
        mark("forward")
        run.optimizer.zero_grad(set_to_none=True)
        (run.scaler.scale(loss) if run.scaler else loss).backward()
        mark("backward")
        for group in run.optimizer.param_groups:
            group["lr"] = run.scfg.lr * lr_factor(run.scfg, run.step)
        if run.scaler:
            run.scaler.unscale_(run.optimizer)
        torch.nn.utils.clip_grad_norm_(run.params, self.tcfg.grad_clip)
        if run.scaler:
            run.scaler.step(run.optimizer)
            run.scaler.update()
        else:
            run.optimizer.step()
        if run.average is not None:
            run.average.update(self.model)
        run.step += 1
        mark("optimizer")
        return loss, terms

    def save(self, run: StageRun) -> None:
        """The stage's checkpoint at its current step (the average as its weights, if kept)."""
        extra = {"torch_rng": torch.get_rng_state(), "clip_frames": self.tcfg.clip_frames,
                 "train_seconds": run.seconds, "stage_steps": run.scfg.steps}
        weights = None
        if run.average is not None:
            weights = run.average.state
            extra.update(train_weights=self.model.state_dict(), average_updates=run.average.updates)
        save_checkpoint(run.path, self.model, optimizer=run.optimizer, step=run.step, stage=run.stage,
                        split_hash=self.split_hash, extra=extra, weights=weights)

    def record_point(self, run: StageRun) -> dict:
        """Score the weights the stage would ship now on the held-out frames; append the point."""
        point = {"stage": run.stage, "step": run.step, "stage_seconds": round(run.seconds, 3),
                 "cores": torch.get_num_threads() * self.world,
                 **self.heldout.score(self.model, run.average.state if run.average else None,
                                      refine=run.stage != "pose_2d")}
        append_point(self.out / CURVE_FILE, point)
        self.log(f"[{run.stage}] step {run.step}: held-out " + ", ".join(
            f"{k} {v:.2f}" for k, v in point.items() if k.endswith(("_px", "_mm"))))
        return point

    def run_stage(self, stage: str, previous: Path | None) -> None:
        run = self.start_stage(stage, previous)
        if run is None:
            return
        bar = tqdm(total=run.scfg.steps, initial=run.step, desc=stage, disable=not self.is_main, dynamic_ncols=True)
        last = time.perf_counter()
        while run.step < run.scfg.steps:
            loss, terms = self.train_step(run)
            bar.update(1)
            bar.set_postfix(loss=f"{loss.item():.4f}", **{k: f"{v.item():.3f}" for k, v in list(terms.items())[:3]})
            now = time.perf_counter()
            run.seconds, last = run.seconds + now - last, now
            end = run.step == run.scfg.steps
            if self.is_main and (run.step % self.tcfg.save_every == 0 or end):
                self.save(run)
            if self.heldout is not None and stage not in CLASSIFIER_STAGES and (
                    end or (self.eval_every and run.step % self.eval_every == 0)):
                self.record_point(run)
                last = time.perf_counter()  # scoring is not training time
        bar.close()
        if run.average is not None:  # the next stage starts from what this one ships
            self.model.load_state_dict(run.average.state)
        if self.world > 1:
            dist.barrier()
