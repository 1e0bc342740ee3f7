"""Parity between PyTorch eager and ONNX Runtime CPU, output by output, under the
bundle's tolerance rule (`bundle.vectors`); this module measures the 3D lift's
sensitivity that the rule's per-element part needs (`lift_sensitivity`).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import onnxruntime as ort
import torch

from bundle import PERTURB_CONF, PERTURB_PX, SENSITIVITY_SAFETY, agreement, output_tolerance

from model.classifier import frame_features
from model.egoev import EgoEVHandPose, detect_2d
from model.geometry import project_stereo


class ParityError(RuntimeError):
    """An exported graph disagrees with PyTorch beyond the gate; the message holds the table."""


@dataclass(frozen=True)
class OutputParity:
    graph: str
    output: str
    max_abs: float
    scale: float
    tolerance: float  # absolute, in the output's unit, at the element nearest its tolerance
    ratio: float  # worst |error| / tolerance over all elements

    @property
    def passed(self) -> bool:
        return self.ratio <= 1.0


def lift_sensitivity(lift, args: tuple, base: list | None = None, keypoints_index: int = 1,
                     confidence_index: int = 2) -> list[np.ndarray]:
    """Per output of `lift(*args)` (e.g. the refiner graph: features, keypoints (B, 2, J, 2)
    px, confidence (B, 2, J), rig...): the summed |change| over six perturbations of the 2D
    input, one group at a time (view 0/1 x u, v by PERTURB_PX; view 0/1 confidence by
    PERTURB_CONF, towards 0.5 so it stays in [0, 1]). Same shapes as the outputs.

    base: the outputs of `lift(*args)` when the caller already has them (arrays or
    tensors, in output order); otherwise they are computed here."""
    with torch.no_grad():
        if base is None:
            base = lift(*args)
        base = [np.asarray(o, dtype=np.float64) for o in base]
        sens = [np.zeros_like(b) for b in base]
        for view in range(2):
            for axis in range(3):
                moved = list(args)
                if axis < 2:
                    kp = moved[keypoints_index].clone()
                    kp[:, view, :, axis] += PERTURB_PX
                    moved[keypoints_index] = kp
                else:
                    conf = moved[confidence_index].clone()
                    c = conf[:, view]
                    conf[:, view] = c + torch.where(c < 0.5, 1.0, -1.0) * PERTURB_CONF
                    moved[confidence_index] = conf
                for k, o in enumerate(lift(*moved)):
                    sens[k] += np.abs(o.numpy().astype(np.float64) - base[k])
    return sens


def sensitivity_tolerances(module, specs, inputs: list[tuple], expected: list[list[np.ndarray]]) -> list[np.ndarray]:
    """Per output, (samples, ...) float32 absolute tolerances: the gate's base plus
    SENSITIVITY_SAFETY x `lift_sensitivity` of every sample; `expected` holds
    `module(*args)` per sample (run_torch's result), reused as the unperturbed outputs."""
    sens = [lift_sensitivity(module, args, base) for args, base in zip(inputs, expected)]
    out = []
    for k, spec in enumerate(specs):
        base = output_tolerance(spec.unit, np.stack([e[k] for e in expected]))[1]
        out.append((base + SENSITIVITY_SAFETY * np.stack([s[k] for s in sens])).astype(np.float32))
    return out


def _sparse_lnes(shape, generator: torch.Generator, density: float = 0.05) -> torch.Tensor:
    """LNES-like input: most pixels empty, the rest in (0, 1]."""
    values = torch.rand(shape, generator=generator)
    return torch.where(torch.rand(shape, generator=generator) < density, values, torch.zeros(()))


def _random_hands(batch: int, joints: int, generator: torch.Generator) -> torch.Tensor:
    """(B, J, 3) mm: two hand-sized clouds 250-550 mm in front of camera 0."""
    centre = torch.tensor([0.0, 40.0, 400.0]) + (torch.rand(batch, 1, 3, generator=generator) - 0.5) * torch.tensor([200.0, 80.0, 300.0])
    side = torch.tensor([-70.0, 0.0, 0.0]).repeat(joints // 2, 1)
    side = torch.cat([side, -side])  # left hand to the left, right hand to the right
    return centre + side + torch.randn(batch, joints, 3, generator=generator) * 30.0


def parity_inputs(model: EgoEVHandPose, rig: tuple[torch.Tensor, ...], samples: int = 8, seed: int = 0,
                  window_frames: int = 24, lnes_frames: list[torch.Tensor] | None = None) -> dict[str, list[tuple]]:
    """Inputs for each graph, as tuples of float32 tensors in the graph's input order.

    Backbone inputs are LNES frames (given ones first, e.g. from a recording, then random
    sparse ones) with the gate state carried from the previous sample, as the runtime
    feeds it. Refiner inputs use the backbone's real features; half take its keypoints,
    half the reprojection of random hands (so triangulation sees plausible geometry).
    """
    window_frames = min(window_frames, model.cfg.classifier.max_frames)  # the graph's T (graphs.graph_specs)
    cfg = model.cfg
    g = torch.Generator().manual_seed(seed)
    h, w, c = cfg.input.height, cfg.input.width, cfg.input.channels
    K, dist, R, T = rig
    frames = list(lnes_frames or [])[:samples]
    frames += [_sparse_lnes((2, c, h, w), g) for _ in range(samples - len(frames))]
    buffer, mask = model.backbone.initial_state(2, h, w)
    backbone_in, refiner_in = [], []
    model.eval()
    with torch.no_grad():
        for i, lnes in enumerate(frames):
            backbone_in.append((lnes, buffer, mask))
            views = detect_2d(model.backbone, lnes, buffer, mask, cfg.softargmax_temperature)
            buffer, mask = views["gate_buffer"], views["gate_mask"]
            keypoints, conf = views["keypoints_2d"][None], views["confidence"][None]
            if i % 2:
                keypoints = project_stereo(_random_hands(1, cfg.backbone.num_joints, g), K, dist, R, T)
                keypoints = keypoints + torch.randn(keypoints.shape, generator=g)
                conf = 0.2 + 0.8 * torch.rand(conf.shape, generator=g)
            refiner_in.append((views["features"][None], keypoints, conf, K, dist, R, T))
        classifier_in = []
        for _ in range(samples):
            points = _random_hands(window_frames, cfg.backbone.num_joints, g)
            seq = project_stereo(points, K.expand(window_frames, -1, -1, -1), dist.expand(window_frames, -1, -1),
                                 R.expand(window_frames, -1, -1), T.expand(window_frames, -1))
            conf = 0.2 + 0.8 * torch.rand(seq.shape[:-1], generator=g)
            classifier_in.append((frame_features(seq, conf, w, h)[None],))
    return {"backbone": backbone_in, "refiner": refiner_in, "classifier": classifier_in}


def run_torch(module: torch.nn.Module, inputs: list[tuple]) -> list[list[np.ndarray]]:
    module.eval()
    with torch.no_grad():
        results = []
        for args in inputs:
            out = module(*args)
            out = out if isinstance(out, tuple) else (out,)
            results.append([o.numpy() for o in out])
    return results


def run_onnx(session: ort.InferenceSession, inputs: list[tuple]) -> list[list[np.ndarray]]:
    names = [i.name for i in session.get_inputs()]
    return [session.run(None, {n: a.numpy() if isinstance(a, torch.Tensor) else a for n, a in zip(names, args)})
            for args in inputs]


def compare(graph: str, specs, expected: list[list[np.ndarray]], got: list[list[np.ndarray]],
            tolerances: list[np.ndarray] | None = None) -> list[OutputParity]:
    """Max absolute error per output over all samples, against the gate's scalar tolerance
    or, when given, per-element tolerances (one (samples, ...) array per output)."""
    rows = []
    for k, spec in enumerate(specs):
        ref = np.stack([e[k] for e in expected])
        scale, tol = output_tolerance(spec.unit, ref)
        a = agreement(np.stack([g[k] for g in got]), ref, tol if tolerances is None else tolerances[k])
        rows.append(OutputParity(graph, spec.name, a.max_abs, scale, a.tolerance, a.ratio))
    return rows


def format_parity(rows: list[OutputParity]) -> str:
    lines = [f"{'graph':<11}{'output':<22}{'max |err|':>11}{'tolerance':>11}  result"]
    lines += [f"{r.graph:<11}{r.output:<22}{r.max_abs:>11.2e}{r.tolerance:>11.2e}  {'PASS' if r.passed else 'FAIL'}"
              for r in rows]
    return "\n".join(lines)
