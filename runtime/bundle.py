"""A deployment bundle opened for inference: manifest, the three ONNX Runtime sessions, the rig.

numpy + onnxruntime + calibration only (never torch, model or export).
"""
from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import onnxruntime as ort

import calibration


class BundleError(ValueError):
    """A bundle that cannot be run; names the file and the manifest key."""


def make_session(path: Path, threads: int) -> ort.InferenceSession:
    """CPU session with `threads` intra-op threads (denormals flushed, as conformance runs)."""
    options = ort.SessionOptions()
    options.intra_op_num_threads = threads
    options.inter_op_num_threads = 1
    options.add_session_config_entry("session.set_denormal_as_zero", "1")
    try:
        return ort.InferenceSession(str(path), options, providers=["CPUExecutionProvider"])
    except Exception as err:  # onnxruntime raises its own exception types
        raise BundleError(f"{path}: cannot load the graph ({err})") from None


def _get(d: dict, dotted: str, where: Path):
    node = d
    for part in dotted.split("."):
        if not isinstance(node, dict) or part not in node:
            raise BundleError(f"{where}: missing key '{dotted}'")
        node = node[part]
    return node


@dataclass
class Bundle:
    """root, manifest, sessions {backbone, refiner, classifier}, the sensor rig and the rig at
    model resolution, its refiner inputs (K (1,2,3,3) px, dist (1,2,5), R (1,3,3), T (1,3) mm)."""

    root: Path
    manifest: dict
    sessions: dict
    rig: calibration.StereoRig
    model_rig: calibration.StereoRig
    rig_inputs: dict

    @property
    def width(self) -> int:
        return int(self.manifest["input"]["width"])

    @property
    def height(self) -> int:
        return int(self.manifest["input"]["height"])

    @property
    def lnes_mode(self) -> str:
        return str(self.manifest["input"]["lnes"]["mode"])

    @property
    def lnes_dt_us(self) -> int:
        return int(self.manifest["input"]["lnes"]["dt_us"])

    @property
    def gate_shapes(self) -> tuple[tuple, tuple]:
        ins = {i["name"]: tuple(i["shape"]) for i in self.manifest["graphs"]["backbone"]["inputs"]}
        return ins["gate_buffer"], ins["gate_mask"]

    @property
    def classifier_max_frames(self) -> int:
        return int(self.manifest["model"]["config"]["classifier"]["max_frames"])


def open_bundle(folder: str | Path, threads: int = 1) -> Bundle:
    root = Path(folder)
    mpath = root / "manifest.json"
    try:
        manifest = json.loads(mpath.read_text())
    except FileNotFoundError:
        raise BundleError(f"{mpath}: missing (not a bundle folder)") from None
    except json.JSONDecodeError as err:
        raise BundleError(f"{mpath}: not JSON ({err})") from None
    for key in ("input.width", "input.height", "input.lnes.mode", "input.lnes.dt_us", "calibration.file",
                "graphs.backbone.file", "graphs.refiner.file", "graphs.classifier.file"):
        _get(manifest, key, mpath)
    sessions = {name: make_session(root / manifest["graphs"][name]["file"], threads)
                for name in ("backbone", "refiner", "classifier")}
    cal = root / manifest["calibration"]["file"]
    rig = calibration.load_rig(cal)
    w, h = int(manifest["input"]["width"]), int(manifest["input"]["height"])
    model_rig = rig.scaled(w, h)
    arrays = model_rig.to_torch_inputs()
    rig_inputs = {k: np.ascontiguousarray(np.asarray(arrays[k], dtype=np.float32)[None]) for k in ("K", "dist", "R", "T")}
    return Bundle(root, manifest, sessions, rig, model_rig, rig_inputs)
