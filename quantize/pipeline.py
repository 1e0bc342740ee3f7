"""The bundle's three graphs run over dataset recordings as the runtime runs them.

Per frame: events of both views -> LNES at model resolution -> backbone (gate state
carried from the previous frame) -> refiner (rig at model resolution) ; per sequence:
T-frame windows of the refined 2D keypoints -> classifier, logits averaged.
numpy + onnxruntime only.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import onnxruntime as ort

import calibration
import events
from hands import frame_features

from .errors import QuantizeError

BACKBONE_OUTPUTS = ("heatmaps", "mask", "features", "keypoints_2d", "confidence", "gate_buffer_out")
REFINER_INPUTS = ("features", "keypoints_2d", "confidence", "K", "dist", "R", "T")
STATUS_INVALID = 2


def window_starts(frames: int, window: int, stride: int) -> list[int]:
    """Start indices of the T-frame windows of an F-frame sequence (one when F < T)."""
    return list(range(0, max(1, frames - window + 1), stride))


def windows(keypoints: np.ndarray, confidence: np.ndarray, spec: "BundleSpec") -> np.ndarray:
    """(F, 2, 42, 2) px and (F, 2, 42) confidence -> (N, 1, T, 188) classifier inputs
    (`hands.frame_features`); short sequences repeat their last frame."""
    features = frame_features(keypoints, confidence, spec.width, spec.height)
    out = []
    for s in window_starts(len(features), spec.window, spec.stride):
        f = features[s:s + spec.window]
        if len(f) < spec.window:
            f = np.concatenate([f, np.repeat(f[-1:], spec.window - len(f), axis=0)])
        out.append(f[None])
    return np.stack(out)


def session(path: str | Path, threads: int = 1) -> ort.InferenceSession:
    """A CPU session set up as the runtime sets it up."""
    options = ort.SessionOptions()
    options.intra_op_num_threads = threads
    options.add_session_config_entry("session.set_denormal_as_zero", "1")
    return ort.InferenceSession(str(path), options, providers=["CPUExecutionProvider"])


@dataclass
class Recording:
    """One dataset sequence at model resolution: rescaled events, frame end times, labels."""

    name: str
    left: "events.EventArray"
    right: "events.EventArray"
    t_us: np.ndarray          # (F,) int64 frame end times
    joints_3d: np.ndarray     # (F, 42, 3) mm, camera-0 frame
    valid_3d: np.ndarray      # (F, 42) bool
    gesture: int


@dataclass
class BundleSpec:
    """What the pipeline needs from a bundle's manifest and calibration."""

    height: int
    width: int
    lnes_mode: str
    lnes_dt_us: int
    rig: dict                 # K (1, 2, 3, 3), dist (1, 2, 5), R (1, 3, 3), T (1, 3) float32, model resolution
    window: int               # classifier T
    stride: int = 4
    gate_shapes: dict = field(default_factory=dict)  # gate_buffer / gate_mask shapes

    @classmethod
    def from_bundle(cls, root: Path, manifest: dict, window: int | None = None, stride: int = 4) -> "BundleSpec":
        try:
            inp = manifest["input"]
            h, w = int(inp["height"]), int(inp["width"])
            lnes_cfg = inp["lnes"]
            backbone_inputs = {s["name"]: tuple(s["shape"]) for s in manifest["graphs"]["backbone"]["inputs"]}
            cal_file = manifest["calibration"]["file"]
        except (KeyError, TypeError) as err:
            raise QuantizeError(f"{root / 'manifest.json'}: missing key {err}") from None
        rig = calibration.load_rig(root / cal_file).scaled(w, h).to_torch_inputs()
        rig = {k: np.asarray(rig[k], dtype=np.float32)[None] for k in ("K", "dist", "R", "T")}
        if window is None:
            window = _window_from_bundle(root, manifest)
        return cls(h, w, str(lnes_cfg["mode"]), int(lnes_cfg["dt_us"]), rig, int(window), stride,
                   {k: backbone_inputs[k] for k in ("gate_buffer", "gate_mask")})


def _window_from_bundle(root: Path, manifest: dict) -> int:
    """Classifier T: the length of the FP32 classifier's conformance windows, else max_frames."""
    entry = manifest.get("conformance", {}).get("graphs", {}).get("classifier")
    if entry:
        with np.load(root / entry["file"]) as z:
            if "in.window" in z.files:
                return int(z["in.window"].shape[2])
    try:
        return int(manifest["model"]["config"]["classifier"]["max_frames"])
    except (KeyError, TypeError):
        raise QuantizeError(f"{root / 'manifest.json'}: cannot tell the classifier window length "
                            "(no classifier conformance vectors, no model.config.classifier.max_frames)") from None


def load_recording(dataset, name: str, spec: BundleSpec) -> Recording:
    """A dataset sequence, events rescaled to the model grid (as export.bundle.recording_lnes does)."""
    seq = dataset.sequence(name)
    lab = seq.labels
    return Recording(name, seq.left.rescaled(spec.width, spec.height), seq.right.rescaled(spec.width, spec.height),
                     np.asarray(lab["t_us"], dtype=np.int64), lab["joints_3d"].astype(np.float32),
                     lab["status"] != STATUS_INVALID, int(lab["gesture"]))


def frame_lnes(rec: Recording, t_end_us: int, spec: BundleSpec) -> np.ndarray:
    """(2 views, 2, H, W) float32 LNES of the window ending at t_end_us."""
    return np.stack([events.lnes(ev, int(t_end_us), spec.lnes_dt_us, mode=spec.lnes_mode)
                     for ev in (rec.left, rec.right)])


def classify(classifier: ort.InferenceSession, keypoints: np.ndarray, confidence: np.ndarray,
             spec: BundleSpec) -> tuple[np.ndarray, np.ndarray]:
    """(F, 2, 42, 2) px refined keypoints and (F, 2, 42) backbone confidence -> the (38,)
    logits averaged over the sequence's windows, and those (N, 1, T, 188) windows."""
    win = windows(keypoints, confidence, spec)
    logits = np.stack([classifier.run(["logits"], {"window": w})[0][0] for w in win])
    return logits.mean(0), win


@dataclass
class SequenceRun:
    """Outputs of one sequence: per-frame poses and graph feeds, and the sequence's logits."""

    joints_3d: np.ndarray             # (F, 42, 3) mm
    keypoints_2d_refined: np.ndarray  # (F, 2, 42, 2) px, model resolution
    confidence: np.ndarray            # (F, 2, 42) backbone 2D confidence
    logits: np.ndarray                # (38,) mean over windows
    feeds: dict                       # graph -> list of input dicts (kept when asked)


def run_sequence(sessions: dict, rec: Recording, spec: BundleSpec, keep_feeds: bool = False,
                 max_frames: int | None = None) -> SequenceRun:
    """Run backbone + refiner on every frame and the classifier on the sequence's windows."""
    buffer = np.zeros(spec.gate_shapes["gate_buffer"], np.float32)
    mask = np.zeros(spec.gate_shapes["gate_mask"], np.float32)
    feeds = {"backbone": [], "refiner": [], "classifier": []}
    joints, refined, confidence = [], [], []
    t_ends = rec.t_us if max_frames is None else rec.t_us[:max_frames]
    for t in t_ends:
        bb_in = {"lnes": frame_lnes(rec, int(t), spec), "gate_buffer": buffer, "gate_mask": mask}
        out = dict(zip(BACKBONE_OUTPUTS, sessions["backbone"].run(list(BACKBONE_OUTPUTS), bb_in)))
        buffer, mask = out["gate_buffer_out"], out["mask"]
        ref_in = {"features": out["features"][None], "keypoints_2d": out["keypoints_2d"][None],
                  "confidence": out["confidence"][None], **spec.rig}
        j3d, kp = sessions["refiner"].run(["joints_3d", "keypoints_2d_refined"], ref_in)
        joints.append(j3d[0])
        refined.append(kp[0])
        confidence.append(out["confidence"])
        if keep_feeds:
            feeds["backbone"].append(bb_in)
            feeds["refiner"].append(ref_in)
    refined, confidence = np.stack(refined), np.stack(confidence)
    logits, win = classify(sessions["classifier"], refined, confidence, spec)
    if keep_feeds:
        feeds["classifier"] = [{"window": w} for w in win]
    return SequenceRun(np.stack(joints), refined, confidence, logits, feeds)
