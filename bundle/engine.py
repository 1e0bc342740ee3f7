"""A bundle opened for inference, and the one engine that runs its graphs over a stream.

`open_bundle` verifies the files (sha256) and opens one variant's three graphs;
`Engine` runs them frame by frame with the backbone's gate state carried from call to
call: LNES of both views -> backbone -> (refiner) ; windows of frame vectors ->
classifier. The runtime's scheduler decides which calls a frame makes; `run_full` makes
all of them every frame, as the quantization gate and the ALWAYS-FULL mode do.

Preprocessing is read from the manifest (`input`: resolution, LNES mode and window),
never typed here.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path

import numpy as np

import calibration
import events
from hands import frame_features

from .manifest import FP32, GRAPHS, BundleError, classifier_frames, graph_entry, read_manifest, resolve_variant, verify_unless
from .session import make_session, provider_unit, resolve_providers

BACKBONE_OUTPUTS = ("heatmaps", "mask", "features", "keypoints_2d", "confidence", "gate_buffer_out")
REFINER_OUTPUTS = ("joints_3d_init", "joints_3d", "keypoints_2d_refined")


@dataclass(frozen=True)
class Preprocessing:
    """What the weights expect of their input (the manifest's `input`)."""

    height: int
    width: int
    channels: int
    lnes_mode: str
    lnes_dt_us: int

    @classmethod
    def from_manifest(cls, manifest: dict) -> "Preprocessing":
        inp = manifest["input"]
        return cls(int(inp["height"]), int(inp["width"]), int(inp["channels"]), str(inp["lnes"]["mode"]),
                   int(inp["lnes"]["dt_us"]))

    def lnes(self, views, t_end_us: int, dt_us: int | None = None) -> np.ndarray:
        """(2 views, C, H, W) float32 LNES of the window ending at t_end_us (us); `views` are
        both cameras' EventArrays already at model resolution."""
        out = np.zeros((2, self.channels, self.height, self.width), np.float32)
        for v in range(2):
            events.lnes(views[v], int(t_end_us), int(dt_us or self.lnes_dt_us), mode=self.lnes_mode, out=out[v])
        return out


@dataclass
class Bundle:
    """An opened bundle: one variant's sessions, the rig at sensor and model resolution and
    the refiner's rig inputs (K (1, 2, 3, 3) px, dist (1, 2, 5), R (1, 3, 3), T (1, 3) mm)."""

    root: Path
    manifest: dict
    variant: str
    providers: list
    sessions: dict
    rig: calibration.StereoRig
    model_rig: calibration.StereoRig
    rig_inputs: dict
    preprocessing: Preprocessing
    verified: bool = True

    @property
    def width(self) -> int:
        return self.preprocessing.width

    @property
    def height(self) -> int:
        return self.preprocessing.height

    @property
    def lnes_dt_us(self) -> int:
        return self.preprocessing.lnes_dt_us

    @property
    def unit(self) -> str:
        return provider_unit(self.providers)

    @property
    def gate_shapes(self) -> tuple[tuple, tuple]:
        ins = {i["name"]: tuple(i["shape"]) for i in self.manifest["graphs"]["backbone"]["inputs"]}
        return ins["gate_buffer"], ins["gate_mask"]

    @property
    def classifier_max_frames(self) -> int:
        return int(self.manifest["model"]["config"]["classifier"]["max_frames"])

    @property
    def classifier_window_fixed(self) -> bool:
        """Whether the classifier graph's T is static (bundles since static export)."""
        return classifier_frames(self.manifest) is not None

    @cached_property
    def classifier_window(self) -> int:
        """The classifier's T as exported: its static input length; for bundles whose T was
        a dynamic axis, the conformance windows' length, else max_frames."""
        if self.classifier_window_fixed:
            return classifier_frames(self.manifest)
        entry = graph_entry(self.manifest, FP32, "classifier").get("conformance") or {}
        path = self.root / entry.get("file", "")
        if entry.get("file") and path.is_file():
            with np.load(path) as z:
                if "in.window" in z.files:
                    return int(z["in.window"].shape[2])
        return self.classifier_max_frames

    def describe(self) -> dict:
        """Which variant ran on which execution provider (for summaries and reports)."""
        return {"variant": self.variant, "execution_providers": list(self.providers), "unit": self.unit,
                "precision": {g: graph_entry(self.manifest, self.variant, g)["precision"] for g in GRAPHS},
                "verified": self.verified}


def open_bundle(folder: str | Path, variant: str = FP32, *, threads: int = 1, providers=("cpu",),
                verify_files: bool = True) -> Bundle:
    """Open `variant` ("auto": the manifest's choice for the unit of the first available
    provider) of the bundle in `folder`. With verify_files (the default) every file's
    sha256 is checked first and a mismatch is refused naming the file."""
    root = Path(folder)
    manifest = read_manifest(root)
    verify_unless(root, manifest, verify_files)
    chosen = resolve_providers(providers)
    name = resolve_variant(manifest, variant, provider_unit(chosen), str(root / "manifest.json"))
    sessions = {g: make_session(root / graph_entry(manifest, name, g)["file"], threads, chosen) for g in GRAPHS}
    # The providers that really run (a provider may decline a graph it cannot place).
    ran = list(sessions["backbone"].get_providers())
    rig = calibration.load_rig(root / manifest["calibration"]["file"])
    pre = Preprocessing.from_manifest(manifest)
    model_rig = rig.scaled(pre.width, pre.height)
    arrays = model_rig.to_torch_inputs()
    rig_inputs = {k: np.ascontiguousarray(np.asarray(arrays[k], dtype=np.float32)[None]) for k in ("K", "dist", "R", "T")}
    return Bundle(root, manifest, name, ran, sessions, rig, model_rig, rig_inputs, pre, verify_files)


class Engine:
    """The bundle's graphs over a stream. State: the backbone's gate (buffer, mask), which
    every backbone call reads and replaces, however many frames lie between calls."""

    def __init__(self, bundle: Bundle, sessions: dict | None = None):
        """sessions: graph -> session replacing the bundle's own (a mix of variants, as the
        quantization gate evaluates them)."""
        self.bundle = bundle
        self.sessions = {**bundle.sessions, **(sessions or {})}
        self.reset()

    def reset(self) -> None:
        gb, gm = self.bundle.gate_shapes
        self.gate_buffer = np.zeros(gb, np.float32)
        self.gate_mask = np.zeros(gm, np.float32)

    def lnes(self, views, t_end_us: int, dt_us: int | None = None) -> np.ndarray:
        return self.bundle.preprocessing.lnes(views, t_end_us, dt_us)

    def backbone_feed(self, lnes: np.ndarray, gate_buffer: np.ndarray | None = None) -> dict:
        return {"lnes": lnes, "gate_buffer": self.gate_buffer if gate_buffer is None else gate_buffer,
                "gate_mask": self.gate_mask}

    def backbone(self, lnes: np.ndarray, gate_buffer: np.ndarray | None = None) -> dict:
        """lnes (2, C, H, W) -> heatmaps, mask, features, keypoints_2d (2, 42, 2) px,
        confidence (2, 42), gate_buffer_out; the gate state moves on. gate_buffer: the
        previous frame's LNES in place of the last call's (a caller that skipped frames)."""
        out = dict(zip(BACKBONE_OUTPUTS, self.sessions["backbone"].run(list(BACKBONE_OUTPUTS),
                                                                       self.backbone_feed(lnes, gate_buffer))))
        self.gate_buffer, self.gate_mask = out["gate_buffer_out"], out["mask"]
        return out

    def refiner_feed(self, bb: dict) -> dict:
        return {"features": bb["features"][None], "keypoints_2d": bb["keypoints_2d"][None],
                "confidence": bb["confidence"][None], **self.bundle.rig_inputs}

    def refine(self, bb: dict, outputs=REFINER_OUTPUTS) -> dict:
        """Backbone outputs -> joints_3d_init, joints_3d (42, 3) mm camera 0,
        keypoints_2d_refined (2, 42, 2) px (one frame, batch dimension dropped)."""
        got = self.sessions["refiner"].run(list(outputs), self.refiner_feed(bb))
        return {k: v[0] for k, v in zip(outputs, got)}

    def classify(self, window: np.ndarray) -> np.ndarray:
        """window (1, T, F) frame vectors -> (38,) logits."""
        return self.sessions["classifier"].run(["logits"], {"window": window})[0][0]


def clip_windows(keypoints: np.ndarray, confidence: np.ndarray, width: int, height: int, window: int,
                 stride: int) -> np.ndarray:
    """(F, 2, 42, 2) px and (F, 2, 42) confidence -> (N, 1, T, F') classifier inputs
    (`hands.frame_features`), windows every `stride` frames; a sequence shorter than T
    repeats its last frame."""
    features = frame_features(keypoints, confidence, width, height)
    out = []
    for s in range(0, max(1, len(features) - window + 1), stride):
        f = features[s:s + window]
        if len(f) < window:
            f = np.concatenate([f, np.repeat(f[-1:], window - len(f), axis=0)])
        out.append(f[None])
    return np.stack(out)


@dataclass
class SequenceRun:
    """ALWAYS-FULL outputs of one sequence; `feeds` the graph inputs when they were kept."""

    joints_3d: np.ndarray             # (F, 42, 3) mm, camera-0 frame
    keypoints_2d_refined: np.ndarray  # (F, 2, 42, 2) px, model resolution
    confidence: np.ndarray            # (F, 2, 42) backbone 2D confidence
    logits: np.ndarray                # (38,) mean over the sequence's windows
    feeds: dict = field(default_factory=dict)  # graph -> list of feeds


def sequence_logits(engine: Engine, keypoints: np.ndarray, confidence: np.ndarray, window: int,
                    stride: int) -> tuple[np.ndarray, np.ndarray]:
    """The (38,) logits averaged over a sequence's windows, and the (N, 1, T, F') windows."""
    pre = engine.bundle.preprocessing
    win = clip_windows(keypoints, confidence, pre.width, pre.height, window, stride)
    return np.stack([engine.classify(w) for w in win]).mean(0), win


def run_full(engine: Engine, views, t_ends_us, *, window: int, stride: int = 4,
             keep_feeds: bool = False) -> SequenceRun:
    """Backbone + refiner on every frame ending at t_ends_us (views: both cameras'
    EventArrays at model resolution), then the classifier over the sequence's windows."""
    engine.reset()
    feeds = {g: [] for g in GRAPHS}
    joints, refined, confidence = [], [], []
    for t in t_ends_us:
        lnes = engine.lnes(views, int(t))
        if keep_feeds:
            feeds["backbone"].append(engine.backbone_feed(lnes))
        bb = engine.backbone(lnes)
        if keep_feeds:
            feeds["refiner"].append(engine.refiner_feed(bb))
        ref = engine.refine(bb, ("joints_3d", "keypoints_2d_refined"))
        joints.append(ref["joints_3d"])
        refined.append(ref["keypoints_2d_refined"])
        confidence.append(bb["confidence"])
    if not joints:
        raise BundleError("run_full: no frames to run")
    refined, confidence = np.stack(refined), np.stack(confidence)
    logits, win = sequence_logits(engine, refined, confidence, window, stride)
    if keep_feeds:
        feeds["classifier"] = [{"window": w} for w in win]
    return SequenceRun(np.stack(joints), refined, confidence, logits, feeds)
