"""The deployment bundle: graphs, calibration, manifest and conformance vectors.

Layout of a bundle folder:
    manifest.json              schema, model, graphs (inputs/outputs with units), versions, sha256 of every file
    backbone.onnx refiner.onnx classifier.onnx
    calibration.yaml           the stereo rig at sensor resolution (Kalibr camchain)
    conformance/<graph>.npz    `in.<name>` / `out.<name>` arrays, one row per sample
    conformance/recording/     left/right event files + expected.npz: PyTorch's pose for every frame

Recording tolerances. expected.npz holds, next to each output `<name>` (F, ...), an
array `tol.<name>` of the same shape: the absolute tolerance of every element, in the
output's unit. It is derived, not chosen: base + RECORDING_SAFETY x sensitivity, where
base is the graph parity gate (0.05 mm for 3D, 1e-4 x scale otherwise) and sensitivity
is how far that element moves when the 3D lift (triangulation + refiner) is run again on
2D keypoints perturbed by RECORDING_PERTURB_PX (~ a few float32 ulps at a few hundred
px, the size of the backbone's ONNX-vs-PyTorch rounding) and confidences perturbed by
RECORDING_PERTURB_CONF. One coordinate group at a time (view x {u, v, confidence}), the
absolute changes summed: for the per-joint triangulation this is the exact worst case
over perturbations of that size. A joint whose second view is barely confident gets a
wide tolerance (triangulation amplifies rounding thousands of times there); every other
element stays at the gate. keypoints_2d and confidence (backbone outputs) get the base
only. The manifest's conformance.recording.tolerances keeps the base per output and
conformance.recording.tolerance_rule records the constants.

The bundle is assembled in a temporary sibling folder and renamed into place, so an
interrupted export leaves no half bundle.
"""
from __future__ import annotations

import json
import os
import platform
import shutil
import tempfile
from pathlib import Path

import numpy as np
import onnx
import onnxruntime
import torch

import calibration
import events
from model.checkpoint import file_sha256
from model.egoev import EgoEVHandPose, lift_3d

from .graphs import OPSET, graph_specs, export_graph
from .parity import (ParityError, compare, format_parity, onnx_session, output_tolerance,
                     parity_inputs, run_onnx, run_torch)

SCHEMA_VERSION = 1
LNES_MODE, LNES_DT_US = "newest", 33_000
RECORDING_OUTPUTS = ("keypoints_2d", "confidence", "joints_3d_init", "joints_3d", "keypoints_2d_refined")
RECORDING_PERTURB_PX = 1e-4
RECORDING_PERTURB_CONF = 1e-5
RECORDING_SAFETY = 3.0
LIFTED_OUTPUTS = ("joints_3d_init", "joints_3d", "keypoints_2d_refined")
RECORDING_UNITS = {"keypoints_2d": "px", "confidence": "[0, 1]", "joints_3d_init": "mm", "joints_3d": "mm",
                   "keypoints_2d_refined": "px"}


def rig_tensors(rig: "calibration.StereoRig", height: int, width: int) -> tuple[torch.Tensor, ...]:
    """The rig at the model's input resolution as (1, ...) float32 tensors K, dist, R, T."""
    arrays = rig.scaled(width, height).to_torch_inputs()
    return tuple(torch.as_tensor(np.asarray(arrays[k]), dtype=torch.float32)[None] for k in ("K", "dist", "R", "T"))


def recording_lnes(left: "events.EventArray", right: "events.EventArray", t_end_us: int, height: int,
                   width: int) -> np.ndarray:
    """(2 views, 2, H, W) float32 LNES of the window ending at t_end_us, at model resolution."""
    return np.stack([events.lnes(ev.rescaled(width, height), t_end_us, LNES_DT_US, mode=LNES_MODE)
                     for ev in (left, right)])


def lift_sensitivity(model: EgoEVHandPose, rig: tuple[torch.Tensor, ...], out: dict[str, torch.Tensor]
                     ) -> dict[str, np.ndarray]:
    """Per element of the lifted outputs (joints_3d_init, joints_3d (42, 3) mm,
    keypoints_2d_refined (2, 42, 2) px): the summed |change| over six perturbations of the
    2D input, one group at a time (view 0/1 x u, v by RECORDING_PERTURB_PX; view 0/1
    confidence by RECORDING_PERTURB_CONF, towards 0.5 so it stays in [0, 1])."""
    kp, conf = out["keypoints_2d"], out["confidence"]
    base = {k: out[k][0].numpy().astype(np.float64) for k in LIFTED_OUTPUTS}
    sens = {k: np.zeros_like(v) for k, v in base.items()}
    cfg = model.cfg
    for view in range(2):
        for axis in range(3):
            kp2, conf2 = kp.clone(), conf.clone()
            if axis < 2:
                kp2[:, view, :, axis] += RECORDING_PERTURB_PX
            else:
                c = conf2[:, view]
                conf2[:, view] = c + torch.where(c < 0.5, 1.0, -1.0) * RECORDING_PERTURB_CONF
            lifted = lift_3d(model.refiner, out["features"], kp2, conf2, *rig, model.image_size,
                             cfg.undistort_iterations, model.workspace_mm)
            for k in LIFTED_OUTPUTS:
                sens[k] += np.abs(lifted[k][0].numpy().astype(np.float64) - base[k])
    return sens


def reference_poses(model: EgoEVHandPose, rig: tuple[torch.Tensor, ...], left, right,
                    t_ends_us: np.ndarray) -> dict[str, np.ndarray]:
    """PyTorch's outputs frame by frame (full backbone + refiner every frame, gate carried),
    and `tol.<name>` per-element tolerances (see the module docstring)."""
    h, w = model.image_size
    buffer = mask = None
    frames = {k: [] for k in RECORDING_OUTPUTS}
    sens = {k: [] for k in LIFTED_OUTPUTS}
    model.eval()
    with torch.no_grad():
        for t in t_ends_us:
            lnes = torch.from_numpy(recording_lnes(left, right, int(t), h, w))[None]
            out = model(lnes, *rig, buffer, mask)
            buffer, mask = out["gate_buffer"], out["gate_mask"]
            for k in RECORDING_OUTPUTS:
                frames[k].append(out[k][0].numpy())
            for k, v in lift_sensitivity(model, rig, out).items():
                sens[k].append(v)
    result = {k: np.stack(v) for k, v in frames.items()}
    for k in RECORDING_OUTPUTS:
        base = output_tolerance(RECORDING_UNITS[k], result[k])[1]
        extra = RECORDING_SAFETY * np.stack(sens[k]) if k in sens else 0.0
        result[f"tol.{k}"] = (base + extra + np.zeros(result[k].shape)).astype(np.float32)
    return result


def _sha256_tree(root: Path) -> dict[str, str]:
    return {p.relative_to(root).as_posix(): file_sha256(p)
            for p in sorted(root.rglob("*")) if p.is_file() and p.name != "manifest.json"}


def _write_vectors(path: Path, specs: dict, inputs: list[tuple], outputs: list[list[np.ndarray]]) -> dict:
    arrays = {}
    for k, s in enumerate(specs["inputs"]):
        arrays[f"in.{s.name}"] = np.stack([np.asarray(a[k]) for a in inputs]).astype(np.float32)
    tolerances = {}
    for k, s in enumerate(specs["outputs"]):
        ref = np.stack([o[k] for o in outputs])
        arrays[f"out.{s.name}"] = ref
        tolerances[s.name] = output_tolerance(s.unit, ref)[1]
    np.savez_compressed(path, **arrays)
    return tolerances


def write_bundle(model: EgoEVHandPose, rig: "calibration.StereoRig", out_dir: str | Path, *,
                 checkpoint: str | Path | None = None, recording: tuple | None = None, samples: int = 8,
                 window_frames: int = 16, seed: int = 0, log=print) -> dict:
    """Export, prove parity, write vectors and the manifest; return the manifest.

    recording: optional (left EventArray, right EventArray, frame end times (F,) us) at the
    rig's sensor resolution. Raises ParityError (nothing written) when a graph fails the gate.
    """
    out_dir = Path(out_dir)
    cfg = model.cfg
    h, w = model.image_size
    if (rig.cam0.resolution[0], rig.cam0.resolution[1]) != (rig.cam1.resolution[0], rig.cam1.resolution[1]):
        raise ValueError("calibration: both cameras must have the same resolution")
    rig_in = rig_tensors(rig, h, w)
    out_dir.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(dir=out_dir.parent, prefix=f".{out_dir.name}.partial-"))
    try:
        (tmp / "conformance").mkdir()
        lnes_frames = None
        if recording is not None:
            left, right, t_ends = recording
            lnes_frames = [torch.from_numpy(recording_lnes(left, right, int(t), h, w)) for t in t_ends[:samples // 2]]
        inputs = parity_inputs(model, rig_in, samples, seed, window_frames, lnes_frames)
        specs = graph_specs(model, window_frames)
        graphs, parity, conformance = {}, [], {}
        for name, spec in specs.items():
            log(f"export {name} ...")
            proto = export_graph(spec["module"], inputs[name][0], spec["inputs"], spec["outputs"], tmp / f"{name}.onnx")
            expected = run_torch(spec["module"], inputs[name])
            rows = compare(name, spec["outputs"], expected, run_onnx(onnx_session(tmp / f"{name}.onnx"), inputs[name]))
            parity += rows
            tolerances = _write_vectors(tmp / "conformance" / f"{name}.npz", spec, inputs[name], expected)
            ops = [n.op_type for n in proto.graph.node]
            graphs[name] = {"file": f"{name}.onnx", "inputs": [s.as_dict() for s in spec["inputs"]],
                            "outputs": [s.as_dict() for s in spec["outputs"]], "nodes": len(ops)}
            if name == "refiner":
                graphs[name]["iterations"] = cfg.refiner.iterations
                graphs[name]["grid_sample_nodes"] = ops.count("GridSample")
            conformance[name] = {"file": f"conformance/{name}.npz", "samples": len(inputs[name]),
                                 "tolerances": tolerances}
        log(format_parity(parity))
        failed = [r for r in parity if not r.passed]
        if failed:
            raise ParityError("ONNX Runtime disagrees with PyTorch beyond the gate:\n" + format_parity(parity))
        calibration.save_rig(rig, tmp / "calibration.yaml", format="kalibr")
        recording_entry = None
        if recording is not None:
            recording_entry = _write_recording(model, rig_in, recording, tmp / "conformance" / "recording")
        manifest = {
            "schema_version": SCHEMA_VERSION,
            "model": {"name": cfg.name, "config": cfg.to_dict(),
                      "checkpoint_sha256": file_sha256(checkpoint) if checkpoint else None,
                      "checkpoint": Path(checkpoint).name if checkpoint else None},
            "input": {"height": h, "width": w, "channels": cfg.input.channels,
                      "lnes": {"mode": LNES_MODE, "dt_us": LNES_DT_US}},
            "opset": OPSET,
            "versions": {"onnx": onnx.__version__, "onnxruntime": onnxruntime.__version__,
                         "torch": torch.__version__, "numpy": np.__version__, "python": platform.python_version()},
            "graphs": graphs,
            "calibration": {"file": "calibration.yaml", "format": "kalibr",
                            "sensor_resolution": list(rig.cam0.resolution)},
            "parity": {f"{r.graph}.{r.output}": r.max_abs for r in parity},
            "conformance": {"graphs": conformance, "recording": recording_entry},
            "files": _sha256_tree(tmp),
        }
        (tmp / "manifest.json").write_text(json.dumps(manifest, indent=2) + "\n")
        if out_dir.exists():
            old = out_dir.with_name(f".{out_dir.name}.old-{os.getpid()}")
            os.replace(out_dir, old)
            os.replace(tmp, out_dir)
            shutil.rmtree(old)
        else:
            os.replace(tmp, out_dir)
        return manifest
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise


def _write_recording(model, rig_in, recording, folder: Path) -> dict:
    left, right, t_ends = recording
    folder.mkdir()
    events.write_events(folder / "left.raw", left)
    events.write_events(folder / "right.raw", right)
    expected = reference_poses(model, rig_in, left, right, np.asarray(t_ends))
    np.savez_compressed(folder / "expected.npz", t_us=np.asarray(t_ends, dtype=np.int64), **expected)
    return {"left": "conformance/recording/left.raw", "right": "conformance/recording/right.raw",
            "expected": "conformance/recording/expected.npz", "frames": len(t_ends), "mode": "ALWAYS_FULL",
            "units": RECORDING_UNITS,
            "tolerances": {k: output_tolerance(RECORDING_UNITS[k], expected[k])[1] for k in RECORDING_OUTPUTS},
            "tolerance_rule": {"per_element": "expected.npz tol.<output>", "perturb_px": RECORDING_PERTURB_PX,
                               "perturb_confidence": RECORDING_PERTURB_CONF, "safety": RECORDING_SAFETY,
                               "formula": "tolerances[output] + safety * sum over (view x u|v|confidence) "
                                          "of |lift(perturbed 2D) - lift(2D)|"},
            "max_tolerances": {k: float(expected[f"tol.{k}"].max()) for k in RECORDING_OUTPUTS}}
