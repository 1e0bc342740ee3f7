"""Per-tensor divergence between a float graph and its quantized twin, and the layers to blame.

Both graphs are run on the same inputs with every shared intermediate tensor exposed as an
output. A tensor's error is its relative RMS difference ||q - f|| / ||f||; a node's blame is
how much it adds: its output's error minus the largest error of its inputs, so error carried
in from upstream is not charged to the node that merely passes it on. NaN or inf in the
quantized tensor counts as infinite error (an FP16 overflow), charged to the first node
that produces it.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import onnx

from bundle import make_session

SHAPE_OPS = {"Shape", "Gather", "Unsqueeze", "Squeeze", "Concat", "Constant", "ConstantOfShape", "Range",
             "Cast", "Identity", "Reshape", "Slice", "Expand", "Transpose"}


@dataclass(frozen=True)
class Blame:
    graph: str
    node: str
    op_type: str
    tensor: str
    error: float   # relative RMS error of the node's output
    added: float   # error added by this node (output error - worst input error)

    def as_dict(self) -> dict:
        return {"graph": self.graph, "node": self.node, "op_type": self.op_type, "tensor": self.tensor,
                "error": _finite(self.error), "added": _finite(self.added)}


def _finite(x: float):
    return x if math.isfinite(x) else "inf"


def _float_tensors(model: onnx.ModelProto) -> dict[str, onnx.NodeProto]:
    """Tensor name -> producing node, for outputs of compute nodes with float type."""
    inferred = onnx.shape_inference.infer_shapes(model)
    types = {v.name: v.type.tensor_type.elem_type for v in list(inferred.graph.value_info) + list(inferred.graph.output)}
    float_types = {onnx.TensorProto.FLOAT, onnx.TensorProto.FLOAT16}
    return {o: n for n in model.graph.node if n.op_type not in SHAPE_OPS
            for o in n.output if o and types.get(o) in float_types}


def _run_exposed(model: onnx.ModelProto, names: list[str], feeds: list[dict]) -> list[dict[str, np.ndarray]]:
    """Per feed, tensor name -> value of the `names` the model produces (added to its outputs in place)."""
    present = {o for n in model.graph.node for o in n.output}
    existing = {o.name for o in model.graph.output}
    names = [n for n in names if n in present]
    for name in names:
        if name not in existing:
            model.graph.output.append(onnx.ValueInfoProto(name=name))
    sess = make_session(model.SerializeToString(), optimize=False)  # unoptimized: every tensor stays
    return [dict(zip(names, sess.run(names, f))) for f in feeds]


def relative_error(float_value: np.ndarray, quant_value: np.ndarray) -> float:
    """||q - f|| / max(||f||, 1e-12); inf when q holds NaN or inf."""
    q = np.asarray(quant_value, np.float64)
    f = np.asarray(float_value, np.float64)
    if q.shape != f.shape or not np.isfinite(q).all():
        return math.inf
    return float(np.linalg.norm(q - f) / max(np.linalg.norm(f), 1e-12))


def tensor_errors(float_path: Path, quant_path: Path, feeds: list[dict]) -> tuple[dict[str, float], dict]:
    """Per shared float tensor, the worst relative error over the feeds; and tensor -> node."""
    float_model, quant_model = onnx.load(str(float_path)), onnx.load(str(quant_path))
    producers = _float_tensors(float_model)
    quant_names = {o for n in quant_model.graph.node for o in n.output}
    names = [t for t in producers if t in quant_names]
    ref = _run_exposed(float_model, names, feeds)
    got = _run_exposed(quant_model, names, feeds)
    errors = {}
    for name in names:
        if all(name in r and name in g for r, g in zip(ref, got)):
            errors[name] = max(relative_error(r[name], g[name]) for r, g in zip(ref, got))
    return errors, producers


def blame(graph: str, float_path: Path, quant_path: Path, feeds: list[dict], candidates: set[str]) -> list[Blame]:
    """Candidate nodes (names in the float graph) ranked by the error each adds, worst first."""
    errors, producers = tensor_errors(float_path, quant_path, feeds)
    rows = []
    for tensor, node in producers.items():
        if node.name not in candidates or tensor not in errors:
            continue
        upstream = [errors[i] for i in node.input if i in errors]
        worst_in = max(upstream, default=0.0)
        out = errors[tensor]
        if math.isinf(out):
            added = 0.0 if math.isinf(worst_in) else math.inf
        else:
            added = out - worst_in
        rows.append(Blame(graph, node.name, node.op_type, tensor, out, added))
    rows.sort(key=lambda b: (b.added, b.error), reverse=True)
    return rows
