"""Staged training as in the paper (Sec. III-D): 2D pretraining -> KeypointBEV with the backbone
frozen -> classifier on cached keypoint sequences -> joint fine-tuning, then one stage the
paper does not have: `refit`, the classifier fine-tuned on keypoints cached from the jointly
fine-tuned model. The joint stage moves the backbone and refiner, so the keypoints the
deployed classifier sees are no longer those it was trained on; on the demo model that shift
cost about 10 points of Top-1.

Each stage writes `<out>/<stage>.pt` every `save_every` steps and at its end, and resumes
from it: the batch order and the augmentation of every step are functions of the seed
and the step number, each stage seeds torch's RNG at its start and the RNG state is
checkpointed, so a resumed run takes the same steps a straight run would. Under `torchrun` (WORLD_SIZE > 1) each process takes its
share of every batch and gradients are averaged by DistributedDataParallel (gloo on CPU).
"""
from __future__ import annotations

import dataclasses
import hashlib
import os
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
from .checkpoint import load_checkpoint, read_checkpoint, save_checkpoint
from .config import CONFIG_DIR, ConfigError, build_dataclass
from .data import Augment, KeypointClips, SequenceCache, StereoFrames, split_hash
from .egoev import EgoEVHandPose, detect_2d, lift_3d
from .inference import infer_sequences
from .losses import (LossWeights, gaussian_heatmaps, heatmap_loss, refinement_loss, reprojection_loss,
                     segmentation_loss)

STAGES = ("pose_2d", "bev", "classifier", "joint", "refit")
CLASSIFIER_STAGES = ("classifier", "refit")  # trained on cached keypoint clips alone


@dataclass(frozen=True)
class StageConfig:
    steps: int = 0
    lr: float = 1e-4
    decay_every: int = 0  # steps between x`decay` learning-rate steps; 0 keeps it constant
    decay: float = 0.1
    weight_decay: float = 0.0  # AdamW's decoupled weight decay; 0 is the paper's Adam
    batch_size: int = 0  # 0 takes the training config's batch_size


@dataclass(frozen=True)
class StagesConfig:
    pose_2d: StageConfig = field(default_factory=lambda: StageConfig(1000, 1e-4))
    bev: StageConfig = field(default_factory=lambda: StageConfig(1000, 1e-4))
    classifier: StageConfig = field(default_factory=lambda: StageConfig(1000, 1e-4))
    joint: StageConfig = field(default_factory=lambda: StageConfig(1000, 5e-5, 400, 0.1))
    refit: StageConfig = field(default_factory=lambda: StageConfig(0, 1e-4))  # 0 steps: the paper's recipe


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
    stages: StagesConfig = field(default_factory=StagesConfig)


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


def pose_weights_hash(model: EgoEVHandPose) -> str:
    """sha256 of the backbone and refiner weights and buffers: what cached keypoints depend on."""
    digest = hashlib.sha256()
    for name, tensor in model.state_dict().items():
        if not name.startswith("classifier."):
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
             "joint": ["backbone", "refiner", "classifier"], "refit": ["classifier"]}[stage]
    for name, module in model.named_children():
        module.requires_grad_(name in parts)
    return [p for p in model.parameters() if p.requires_grad]


class Trainer:
    """Runs the stages of `tcfg` on the split's training sequences of `data_root`, or on
    `sequences` (SequenceCache of that dataset at the model's input size) when given, so that
    several short runs can share one load of the data."""

    def __init__(self, tcfg: TrainConfig, data_root: str | Path, out_dir: str | Path, log=print,
                 sequences: list[SequenceCache] | None = None):
        self.tcfg, self.out, self.log = tcfg, Path(out_dir), log
        self.world = int(os.environ.get("WORLD_SIZE", "1"))
        self.rank = int(os.environ.get("RANK", "0"))
        if self.world > 1 and not dist.is_initialized():
            dist.init_process_group("gloo")
        torch.manual_seed(tcfg.seed)
        np.random.seed(tcfg.seed)
        self.train_names = ([c.name for c in sequences] if sequences is not None
                            else load_dataset(data_root).list(tcfg.split, "train"))
        self.split_hash = split_hash(self.train_names)
        self.model = create_model(tcfg.model, seed=tcfg.seed).to(memory_format=torch.channels_last)
        augment = Augment(**{f.name: getattr(tcfg, f.name) for f in dataclasses.fields(Augment)})
        self.frames = StereoFrames(data_root, self.train_names, self.model.cfg, augment=augment, caches=sequences)
        self.plain_frames = StereoFrames(data_root, self.train_names, self.model.cfg, caches=self.frames.sequences)
        self.out.mkdir(parents=True, exist_ok=True)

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
                          persistent_workers=False)

    def cached_clips(self, source: str) -> KeypointClips:
        """The current model's refined 2D keypoints and confidence on every training sequence, as
        clips; cached in `<out>/keypoints_<source>.npz`, `source` naming the stage whose weights
        the model holds. A cache made by other backbone or refiner weights is made again."""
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
                results = infer_sequences(self.model, sequences, progress=bar)
            keypoints = [r["keypoints_2d_refined"] for r in results]
            confidence = [r["confidence"] for r in results]
            if self.is_main:
                with atomic_path(path) as tmp:
                    np.savez(tmp, weights=np.array(weights), **{f"kp{i}": k for i, k in enumerate(keypoints)},
                             **{f"conf{i}": c for i, c in enumerate(confidence)})
        labels = [seq.gesture for seq in self.frames.sequences]
        return KeypointClips(keypoints, confidence, labels, self.tcfg.clip_frames, self.tcfg.clip_stride)

    def run_stage(self, stage: str, previous: Path | None) -> None:
        scfg: StageConfig = getattr(self.tcfg.stages, stage)
        path = self.checkpoint_path(stage)
        state = read_checkpoint(path) if path.exists() else None
        if state is not None and state["step"] >= scfg.steps:
            self.model.load_state_dict(state["model"])
            self.log(f"[{stage}] complete at step {state['step']} ({path}), skipping")
            return
        source = state or (read_checkpoint(previous) if previous is not None and previous.exists() else None)
        if source is not None:
            self.model.load_state_dict(source["model"])
        params = trainable(self.model, stage)
        optimizer = torch.optim.AdamW(params, lr=scfg.lr, weight_decay=scfg.weight_decay)
        scheduler = torch.optim.lr_scheduler.StepLR(optimizer, step_size=scfg.decay_every or 10**9, gamma=scfg.decay)
        step = 0
        # Each stage starts from its own seed, so its dropout draws do not depend on whether the
        # stages before it ran in this process or were loaded complete from their checkpoints.
        torch.manual_seed(self.tcfg.seed * 1000 + STAGES.index(stage))
        if state is not None:
            optimizer.load_state_dict(state["optimizer"])
            scheduler.load_state_dict(state["scheduler"])
            # The config, not the checkpoint, holds the schedule: a stage lengthened with a new
            # decay resumes into the learning rates a straight run of the new config takes.
            scheduler.step_size, scheduler.gamma = scfg.decay_every or 10**9, scfg.decay
            torch.set_rng_state(state["extra"]["torch_rng"])
            step = state["step"]
            self.log(f"[{stage}] resuming at step {step} from {path}")
        net = StageLoss(self.model, stage, self.tcfg)
        if self.world > 1:
            net = DistributedDataParallel(net)
        # Before model.train(): computing the cache puts the model in eval mode.
        clips = None
        if stage in ("classifier", "joint"):
            clips = self.cached_clips("bev")
        elif stage == "refit":
            clips = self.cached_clips("joint")
        self.model.train()
        if stage == "bev":
            self.model.backbone.eval()  # frozen: its BatchNorm statistics stay as pretrained
        batch_size = scfg.batch_size or self.tcfg.batch_size
        batches = iter(self._loader(clips if stage in CLASSIFIER_STAGES else self.frames, step, batch_size))
        clip_batches = iter(self._loader(clips, step, batch_size)) if stage == "joint" else None
        bar = tqdm(total=scfg.steps, initial=step, desc=stage, disable=not self.is_main, dynamic_ncols=True)
        while step < scfg.steps:
            loss, terms = net(next(batches), next(clip_batches) if clip_batches else None)
            optimizer.zero_grad(set_to_none=True)
            loss.backward()
            torch.nn.utils.clip_grad_norm_(params, self.tcfg.grad_clip)
            optimizer.step()
            scheduler.step()
            step += 1
            bar.update(1)
            bar.set_postfix(loss=f"{loss.item():.4f}", **{k: f"{v.item():.3f}" for k, v in list(terms.items())[:3]})
            if self.is_main and (step % self.tcfg.save_every == 0 or step == scfg.steps):
                save_checkpoint(path, self.model, optimizer=optimizer, scheduler=scheduler, step=step, stage=stage,
                                split_hash=self.split_hash,
                                extra={"torch_rng": torch.get_rng_state(), "clip_frames": self.tcfg.clip_frames})
        bar.close()
        if self.world > 1:
            dist.barrier()


def export_demo(checkpoint: str | Path, out: str | Path) -> None:
    """A weights-only copy (no optimiser state) for committing: config, weights, step, split hash."""
    model, state = load_checkpoint(checkpoint)
    save_checkpoint(out, model, step=state["step"], stage=state.get("stage", ""), split_hash=state.get("split_hash", ""),
                    extra={"clip_frames": state.get("extra", {}).get("clip_frames", 24)})
