"""The deployment bundle: graphs, calibration, manifest and conformance vectors.

Layout of a bundle folder:
    manifest.json              schema 2 (the `bundle` package owns it; README "Bundle format")
    backbone.onnx refiner.onnx classifier.onnx
    calibration.yaml           the stereo rig at sensor resolution (Kalibr camchain)
    conformance/<graph>.npz    `in.<name>` / `out.<name>` arrays, one row per sample
    conformance/recording/     left/right event files + expected.npz: PyTorch's pose for every frame

Tolerances. Conformance vectors of the refiner graph hold, next to each output
`out.<name>` (samples, ...), an array `tol.<name>` of the same shape, and the recording's
expected.npz holds `tol.<name>` beside each `<name>` (F, ...): absolute tolerances per
element, derived as export.parity describes (the parity gate's base plus a safety factor
times the element's sensitivity to float32-sized changes of the 2D input). A joint whose
second view is barely confident gets a wide tolerance; every other element stays at the
gate. Backbone and classifier outputs use the gate's scalar. The manifest keeps the base
per output (`tolerances`) and the rule (`tolerance_rule`).

The bundle is assembled in a temporary sibling folder and renamed into place, so an
interrupted export leaves no half bundle.
"""
from __future__ import annotations

import platform
from pathlib import Path

import numpy as np
import onnx
import onnxruntime
import torch

import bundle as fmt
import calibration
import events
from common.atomic import atomic_path, file_sha256
from common.outputs import check_output_folder, folder_output
from hands import FRAME_FEATURES
from model.egoev import EgoEVHandPose

from .graphs import OPSET, RefinerGraph, export_graph, graph_specs
from .parity import (ParityError, compare, format_parity, lift_sensitivity, parity_inputs, run_onnx, run_torch,
                     sensitivity_tolerances)

REFINER_OUTPUTS = ("joints_3d_init", "joints_3d_iters", "joints_3d", "keypoints_2d_refined", "keypoints_2d_iters")
# The recording's expected outputs (their keys, in this order) and units.
RECORDING_UNITS = {"keypoints_2d": "px", "confidence": "[0, 1]", "joints_3d_init": "mm", "joints_3d": "mm",
                   "keypoints_2d_refined": "px"}


def preprocessing(model: EgoEVHandPose) -> "fmt.Preprocessing":
    """The model config's input settings as the bundle records them."""
    i = model.cfg.input
    return fmt.Preprocessing(i.height, i.width, i.channels, i.lnes_mode, i.lnes_dt_us)


def rig_tensors(rig: "calibration.StereoRig", height: int, width: int) -> tuple[torch.Tensor, ...]:
    """The rig at the model's input resolution as (1, ...) float32 tensors K, dist, R, T."""
    arrays = rig.scaled(width, height).to_torch_inputs()
    return tuple(torch.as_tensor(np.asarray(arrays[k]), dtype=torch.float32)[None] for k in ("K", "dist", "R", "T"))


def recording_lnes(left: "events.EventArray", right: "events.EventArray", t_end_us: int,
                   pre: "fmt.Preprocessing") -> np.ndarray:
    """(2 views, C, H, W) float32 LNES of the window ending at t_end_us, at model resolution."""
    return pre.lnes([ev.rescaled(pre.width, pre.height) for ev in (left, right)], t_end_us)


def reference_poses(model: EgoEVHandPose, rig: tuple[torch.Tensor, ...], left, right,
                    t_ends_us: np.ndarray) -> dict[str, np.ndarray]:
    """PyTorch's outputs frame by frame (full backbone + refiner every frame, gate carried),
    and `tol.<name>` per-element tolerances (see the module docstring). The model's own
    3D outputs are the unperturbed lift of the sensitivity, so the refiner runs only for the
    perturbations."""
    pre = preprocessing(model)
    refiner = RefinerGraph(model)
    buffer = mask = None
    frames = {k: [] for k in RECORDING_UNITS}
    sens = {k: [] for k in RECORDING_UNITS if k in REFINER_OUTPUTS}
    model.eval()
    with torch.no_grad():
        for t in t_ends_us:
            lnes = torch.from_numpy(recording_lnes(left, right, int(t), pre))[None]
            out = model(lnes, *rig, buffer, mask)
            buffer, mask = out["gate_buffer"], out["gate_mask"]
            for k in RECORDING_UNITS:
                frames[k].append(out[k][0].numpy())
            lifted = lift_sensitivity(refiner, (out["features"], out["keypoints_2d"], out["confidence"], *rig),
                                      [out[k] for k in REFINER_OUTPUTS])
            for k, v in zip(REFINER_OUTPUTS, lifted):
                if k in sens:
                    sens[k].append(v[0])
    result = {k: np.stack(v) for k, v in frames.items()}
    for k, unit in RECORDING_UNITS.items():
        base = fmt.output_tolerance(unit, result[k])[1]
        extra = fmt.SENSITIVITY_SAFETY * np.stack(sens[k]) if k in sens else 0.0
        result[f"tol.{k}"] = (base + extra + np.zeros(result[k].shape)).astype(np.float32)
    return result


def _write_vectors(path: Path, specs: dict, inputs: list[tuple], outputs: list[list[np.ndarray]],
                   per_element: list[np.ndarray] | None = None) -> dict:
    arrays = {}
    for k, s in enumerate(specs["inputs"]):
        arrays[f"in.{s.name}"] = np.stack([np.asarray(a[k]) for a in inputs]).astype(np.float32)
    tolerances = {}
    for k, s in enumerate(specs["outputs"]):
        ref = np.stack([o[k] for o in outputs])
        arrays[f"out.{s.name}"] = ref
        tolerances[s.name] = fmt.output_tolerance(s.unit, ref)[1]
        if per_element is not None:
            arrays[f"tol.{s.name}"] = per_element[k]
    fmt.write_vectors(path, arrays)
    return tolerances


def write_bundle(model: EgoEVHandPose, rig: "calibration.StereoRig", out_dir: str | Path, *,
                 checkpoint: str | Path | None = None, recording: tuple | None = None, samples: int = 8,
                 window_frames: int = 24, seed: int = 0, target: str = "mobile", log=print) -> dict:
    """Export, prove parity, write vectors and the manifest; return the manifest.

    recording: optional (left EventArray, right EventArray, frame end times (F,) us) at the
    rig's sensor resolution. Raises ParityError (nothing written) when a graph fails the gate.
    """
    out_dir = check_output_folder(out_dir, "bundle", inputs=(checkpoint,), recognise=fmt.is_bundle)
    for name, tensor in model.state_dict().items():
        if tensor.is_floating_point() and not torch.isfinite(tensor).all():
            raise ValueError(f"{checkpoint or 'model'}: weight '{name}' holds NaN or infinity; not exported")
    cfg = model.cfg
    pre = preprocessing(model)
    h, w = pre.height, pre.width
    if (rig.cam0.resolution[0], rig.cam0.resolution[1]) != (rig.cam1.resolution[0], rig.cam1.resolution[1]):
        raise ValueError("calibration: both cameras must have the same resolution")
    rig_in = rig_tensors(rig, h, w)
    with folder_output(out_dir, "bundle", inputs=(checkpoint,), recognise=fmt.is_bundle, mark=False) as tmp:
        (tmp / "conformance").mkdir()
        lnes_frames = None
        if recording is not None:
            left, right, t_ends = recording
            lnes_frames = [torch.from_numpy(recording_lnes(left, right, int(t), pre)) for t in t_ends[:samples // 2]]
        inputs = parity_inputs(model, rig_in, samples, seed, window_frames, lnes_frames)
        specs = graph_specs(model, window_frames)
        graphs, parity, fp32 = {}, [], {}
        for name, spec in specs.items():
            log(f"export {name} ...")
            proto = export_graph(spec["module"], inputs[name][0], spec["inputs"], spec["outputs"], tmp / f"{name}.onnx",
                                 target)
            expected = run_torch(spec["module"], inputs[name])
            per_element = (sensitivity_tolerances(spec["module"], spec["outputs"], inputs[name], expected)
                           if name == "refiner" else None)
            got = run_onnx(fmt.make_session(tmp / f"{name}.onnx"), inputs[name])
            rows = compare(name, spec["outputs"], expected, got, per_element)
            parity += rows
            tolerances = _write_vectors(tmp / "conformance" / f"{name}.npz", spec, inputs[name], expected, per_element)
            ops = [n.op_type for n in proto.graph.node]
            graphs[name] = {"inputs": [s.as_dict() for s in spec["inputs"]],
                            "outputs": [s.as_dict() for s in spec["outputs"]], "nodes": len(ops)}
            if name == "refiner":
                graphs[name]["iterations"] = cfg.refiner.iterations
            vectors = {"file": f"conformance/{name}.npz", "samples": len(inputs[name]), "tolerances": tolerances}
            if per_element is not None:
                vectors["tolerance_rule"] = {"per_element": "tol.<output>", **fmt.TOLERANCE_RULE}
            fp32[name] = {"file": f"{name}.onnx", "precision": fmt.FP32, "sha256": "", "conformance": vectors}
        log(format_parity(parity))
        failed = [r for r in parity if not r.passed]
        if failed:
            raise ParityError("ONNX Runtime disagrees with PyTorch beyond the gate:\n" + format_parity(parity))
        calibration.save_rig(rig, tmp / "calibration.yaml", format="kalibr")
        recording_entry = None
        if recording is not None:
            recording_entry = _write_recording(model, rig_in, recording, tmp / "conformance" / "recording")
        manifest = {
            "schema_version": fmt.SCHEMA_VERSION,
            "model": {"name": cfg.name, "config": cfg.to_dict(),
                      "checkpoint_sha256": file_sha256(checkpoint) if checkpoint else None,
                      "checkpoint": Path(checkpoint).name if checkpoint else None},
            "input": {"height": h, "width": w, "channels": pre.channels,
                      "lnes": {"mode": pre.lnes_mode, "dt_us": pre.lnes_dt_us},
                      "frame_features": {"size": FRAME_FEATURES, "function": "hands.frame_features"}},
            "opset": OPSET,
            "export_target": target,
            "versions": {"onnx": onnx.__version__, "onnxruntime": onnxruntime.__version__,
                         "torch": torch.__version__, "numpy": np.__version__, "python": platform.python_version()},
            "graphs": graphs,
            "variants": {fmt.FP32: {"precision": fmt.FP32, "graphs": fp32, "gate": None}},
            # Until the quantize stage chooses, every unit runs the export; an integer-only
            # NPU has no choice yet.
            "choice": {"cpu": fmt.FP32, "gpu": fmt.FP32, "npu": None},
            "calibration": {"file": "calibration.yaml", "format": "kalibr",
                            "sensor_resolution": list(rig.cam0.resolution)},
            "parity": {f"{r.graph}.{r.output}": r.max_abs for r in parity},
            "conformance": {"recording": recording_entry},
            "files": {},
        }
        manifest = fmt.write_manifest(tmp, manifest)
    return manifest


def _write_recording(model, rig_in, recording, folder: Path) -> dict:
    left, right, t_ends = recording
    folder.mkdir()
    events.write_events(folder / "left.raw", left)
    events.write_events(folder / "right.raw", right)
    expected = reference_poses(model, rig_in, left, right, np.asarray(t_ends))
    with atomic_path(folder / "expected.npz") as tmp:
        np.savez_compressed(tmp, t_us=np.asarray(t_ends, dtype=np.int64), **expected)
    return {"left": "conformance/recording/left.raw", "right": "conformance/recording/right.raw",
            "expected": "conformance/recording/expected.npz", "frames": len(t_ends), "mode": "ALWAYS_FULL",
            "units": RECORDING_UNITS,
            "tolerances": {k: fmt.output_tolerance(unit, expected[k])[1] for k, unit in RECORDING_UNITS.items()},
            "tolerance_rule": {"per_element": "expected.npz tol.<output>", **fmt.TOLERANCE_RULE},
            "max_tolerances": {k: float(expected[f"tol.{k}"].max()) for k in RECORDING_UNITS}}
