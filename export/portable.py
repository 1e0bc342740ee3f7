"""Exported graphs in the operators mobile accelerators take, with static shapes.

ONNX Runtime's NNAPI and CoreML (ML Program) providers each take a subset of ONNX, and a
node outside it splits the graph into partitions that bounce between the accelerator and
the CPU. Their op lists (`onnxruntime/tools/mobile_helpers/*_supported_ops.md`) differ:
NNAPI has no Erf, Cos, Softplus, Reciprocal, ReduceSum, LayerNormalization, GridSample,
Where or Greater; ML Program has no Abs, Neg, Min, Log, Gather or Pad. Three steps close
the gap, each exact or within float32 rounding (the parity gate checks the result against
PyTorch):

- `mobile_forms` (torch, before export): GridSample becomes two small matrix products
  of separable bilinear weights (`BilinearSampleByMatmul`).
- `fold_constants` (ONNX): every node that does not depend on a graph input becomes an
  initializer, Shape of a static tensor included, so shape arithmetic and kernels computed
  from weights disappear and every tensor has a static shape.
- `rewrite_for_mobile` (ONNX): each operator one of the providers lacks is spelled with
  operators both take (`REWRITES`).
"""
from __future__ import annotations

import copy
import math

import numpy as np
import onnx
import torch
from onnx import helper, numpy_helper
from torch import nn

__all__ = ["mobile_forms", "fold_constants", "rewrite_for_mobile", "static_shape", "BilinearSampleByMatmul",
           "target_operators", "TARGETS"]

# `export bundle --target`: `mobile` spells out every operator NNAPI or ML Program lacks;
# another target names an operator list of device_profiles/operators/ and keeps native each
# operator on it (a QNN NPU runs GridSample, LayerNormalization or Erf's GELU itself, and the
# spelled-out forms only add nodes there).
TARGETS = ("mobile", "qnn_ep", "coreml_mlprogram")


def target_operators(target: str) -> frozenset:
    """The op types a target runs natively (empty for `mobile`: rewrite all it can)."""
    if target not in TARGETS:
        raise ValueError(f"export target '{target}': expected one of {', '.join(TARGETS)}")
    if target == "mobile":
        return frozenset()
    import yaml

    from device_profiles.schema import OPERATOR_DIR

    return frozenset(yaml.safe_load((OPERATOR_DIR / f"{target}.yaml").read_text())["ops"])


# ---------------------------------------------------------------------------- torch forms

class BilinearSampleByMatmul(nn.Module):
    """`model.keypoint_bev.ViewSampler` without GridSample: the bilinear weight of map
    column i for a point at map x is relu(1 - |x - i|) (zero outside the map, as
    GridSample's zero padding), so sampling is weights_y^T F weights_x, two matrix
    products per view."""

    def forward(self, features: torch.Tensor, uv: torch.Tensor, image_size: tuple[int, int]) -> torch.Tensor:
        from model.geometry import pixel_to_grid

        b, v, c, h, w = features.shape
        grid = pixel_to_grid(uv, image_size[1], image_size[0]).reshape(b * v, -1, 2)  # (BV, J, 2)
        # GridSample's unnormalisation with align_corners=False: map px = ((g + 1) * size - 1) / 2
        x = ((grid[..., 0:1] + 1.0) * w - 1.0) / 2.0  # (BV, J, 1)
        y = ((grid[..., 1:2] + 1.0) * h - 1.0) / 2.0
        dx = x - torch.arange(w, dtype=uv.dtype)
        dy = y - torch.arange(h, dtype=uv.dtype)
        wx = torch.relu(1.0 - torch.maximum(dx, dx * -1.0))  # (BV, J, w)
        wy = torch.relu(1.0 - torch.maximum(dy, dy * -1.0))  # (BV, J, h)
        rows = features.reshape(b * v, c * h, w) @ wx.transpose(1, 2)  # (BV, C*h, J)
        rows = rows.reshape(b * v, c, h, -1).permute(0, 3, 1, 2)  # (BV, J, C, h)
        sampled = rows @ wy.unsqueeze(-1)  # (BV, J, C, 1)
        return sampled.reshape(b, v, -1, c)


def mobile_forms(module: nn.Module, native: frozenset = frozenset()) -> nn.Module:
    """A copy of `module` with each ViewSampler replaced by its GridSample-free form
    (unless GridSample is in `native`)."""
    from model.keypoint_bev import ViewSampler

    module = copy.deepcopy(module)
    if "GridSample" in native:
        return module
    for child in list(module.modules()):
        for attr, sub in list(child.named_children()):
            if isinstance(sub, ViewSampler):
                setattr(child, attr, BilinearSampleByMatmul())
    return module


# ---------------------------------------------------------------------------- constant folding

def static_shape(vi: onnx.ValueInfoProto) -> list[int] | None:
    t = vi.type.tensor_type
    if not t.HasField("shape") or not all(d.HasField("dim_value") for d in t.shape.dim):
        return None
    return [d.dim_value for d in t.shape.dim]


def fold_constants(proto: onnx.ModelProto, max_growth_bytes: int = 16 << 20) -> onnx.ModelProto:
    """Replace each node that does not depend on a graph input by an initializer, and each
    Shape of a statically shaped tensor by its value; repeat until nothing changes.

    A node whose folded output would be much larger than its inputs (over
    `max_growth_bytes` and 4x) is left to compute at run time."""
    from onnx.reference import ReferenceEvaluator

    while True:
        proto = onnx.shape_inference.infer_shapes(proto, data_prop=True)
        g = proto.graph
        shapes = {vi.name: static_shape(vi) for vi in list(g.value_info) + list(g.input) + list(g.output)}
        known = {i.name: numpy_helper.to_array(i) for i in g.initializer}
        keep, changed = [], False
        for node in g.node:
            if node.op_type == "Shape" and not node.attribute and shapes.get(node.input[0]) is not None:
                known[node.output[0]] = np.array(shapes[node.input[0]], np.int64)
                changed = True
                continue
            if not all(not i or i in known for i in node.input):
                keep.append(node)
                continue
            args = [numpy_helper.from_array(known[i], i) for i in node.input if i]
            single = helper.make_model(helper.make_graph(
                [node], "fold", [], [helper.make_tensor_value_info(o, onnx.TensorProto.UNDEFINED, None) for o in node.output],
                initializer=args), opset_imports=proto.opset_import)
            values = [np.asarray(v) for v in ReferenceEvaluator(single).run(None, {})]
            grown = sum(v.nbytes for v in values)
            if grown > max_growth_bytes and grown > 4 * sum(known[i].nbytes for i in node.input if i):
                keep.append(node)
                continue
            known.update(zip(node.output, values))
            changed = True
        if not changed:
            return proto
        used = {i for n in keep for i in n.input} | {o.name for o in g.output}
        del g.node[:]
        g.node.extend(keep)
        del g.initializer[:]
        g.initializer.extend(numpy_helper.from_array(v, k) for k, v in known.items() if k in used)
        del g.value_info[:]


# ---------------------------------------------------------------------------- operator rewrites

# log1p(t) on [0, 1] as a degree-10 polynomial (Chebyshev fit; |error| ~1e-7, float32's own):
# softplus(x) = relu(x) + log1p(exp(-|x|)) without Log, which ML Program lacks.
_T = np.linspace(0.0, 1.0, 4001)
LOG1P_POLY = np.polynomial.Chebyshev.fit(_T, np.log1p(_T), 10, domain=[0, 1]).convert(
    kind=np.polynomial.Polynomial, domain=[0, 1], window=[0, 1]).coef
# Abramowitz and Stegun 7.1.26: erf(z) = 1 - t (a1 + a2 t + ... + a5 t^4) exp(-z^2),
# t = 1 / (1 + p z), z >= 0, |error| <= 1.5e-7.
ERF_P, ERF_A = 0.3275911, (0.254829592, -0.284496736, 1.421413741, -1.453152027, 1.061405429)
# Multiplies a float32 value that is not 0 to at least 1 in magnitude: a sign by clipping.
_SIGN_SCALE = 2.0 ** 40


class _Builder:
    """Nodes and constants that replace one node, named after it."""

    def __init__(self, node: onnx.NodeProto, consts: dict):
        self.node, self.consts, self.nodes, self.k = node, consts, [], 0

    def const(self, value, dtype=np.float32) -> str:
        arr = np.asarray(value, dtype)
        key = (arr.dtype.str, arr.shape, arr.tobytes())
        if key not in self.consts:
            name = f"mobile_const_{len(self.consts)}"
            self.consts[key] = numpy_helper.from_array(arr, name)
        return self.consts[key].name

    def op(self, op_type: str, *inputs: str, out: str | None = None, **attrs) -> str:
        self.k += 1
        out = out or f"{self.node.name}/mobile_{self.k}"
        self.nodes.append(helper.make_node(op_type, list(inputs), [out], name=f"{self.node.name}/mobile_{op_type}_{self.k}", **attrs))
        return out

    def poly(self, t: str, coefs) -> str:
        """sum_k coefs[k] t^k by Horner's rule."""
        acc = self.const(coefs[-1])
        for c in coefs[-2::-1]:
            acc = self.op("Add", self.op("Mul", acc, t), self.const(c))
        return acc


def _attr(node, name, default=None):
    for a in node.attribute:
        if a.name == name:
            return helper.get_attribute_value(a)
    return default


def _reciprocal(b, x, *, out):
    b.op("Div", b.const(1.0), x, out=out)


def _neg(b, x, *, out=None):
    return b.op("Mul", x, b.const(-1.0), out=out)


def _abs(b, x, *, out=None):
    return b.op("Max", x, _neg(b, x), out=out)


def _min(b, *xs, out):
    _neg(b, b.op("Max", *[_neg(b, x) for x in xs]), out=out)


def _cos(b, x, *, out):
    b.op("Sin", b.op("Add", x, b.const(math.pi / 2)), out=out)


def _softplus(b, x, *, out):
    tail = b.poly(b.op("Exp", _neg(b, _abs(b, x))), LOG1P_POLY)
    b.op("Add", b.op("Relu", x), tail, out=out)


def _erf(b, z, *, out):
    a = _abs(b, z)
    t = b.op("Div", b.const(1.0), b.op("Add", b.const(1.0), b.op("Mul", a, b.const(ERF_P))))
    tail = b.op("Mul", b.op("Mul", t, b.poly(t, ERF_A)), b.op("Exp", _neg(b, b.op("Mul", a, a))))
    sign = b.op("Clip", b.op("Mul", z, b.const(_SIGN_SCALE)), b.const(-1.0), b.const(1.0))
    b.op("Mul", sign, b.op("Sub", b.const(1.0), tail), out=out)


def _layer_norm(b, x, scale, bias="", *, out):
    axis = _attr(b.node, "axis", -1)
    eps = _attr(b.node, "epsilon", 1e-5)
    if axis != -1 or len(b.node.output) > 1 and any(b.node.output[1:]):
        raise _Keep
    d = b.op("Sub", x, b.op("ReduceMean", x, axes=[-1], keepdims=1))
    var = b.op("ReduceMean", b.op("Mul", d, d), axes=[-1], keepdims=1)
    y = b.op("Mul", b.op("Div", d, b.op("Sqrt", b.op("Add", var, b.const(eps)))), scale)
    if bias:
        b.op("Add", y, bias, out=out)
    else:
        b.op("Identity", y, out=out)


class _Keep(Exception):
    """A node this rewrite does not cover: left as it is."""


REWRITES = {"Reciprocal": _reciprocal, "Neg": _neg, "Abs": _abs, "Min": _min, "Cos": _cos,
            "Softplus": _softplus, "Erf": _erf, "LayerNormalization": _layer_norm}


def _gather_as_slice(b, data, index, *, out, known, shapes):
    """Gather of one constant index (a scalar: the axis drops) as Slice (+ Squeeze)."""
    idx = known.get(index)
    shape = shapes.get(data)
    if idx is None or idx.size != 1 or idx.ndim > 1 or shape is None:
        raise _Keep
    axis = _attr(b.node, "axis", 0) % len(shape)
    i = int(idx.reshape(())) % shape[axis]
    sliced = b.op("Slice", data, b.const([i], np.int64), b.const([i + 1], np.int64), b.const([axis], np.int64),
                  out=None if idx.ndim == 0 else out)
    if idx.ndim == 0:
        b.op("Squeeze", sliced, b.const([axis], np.int64), out=out)


def rewrite_for_mobile(proto: onnx.ModelProto, native: frozenset = frozenset()) -> onnx.ModelProto:
    """Each node in `REWRITES` (and each Gather of one constant index) spelled with
    operators both NNAPI and ML Program take. Omitted optional inputs are given (Resize's
    roi and scales as empty tensors, Clip's bounds as -inf / inf): ONNX Runtime's mobile
    checker counts an unnamed input as a dynamic shape. Op types in `native` stay as they are."""
    g = proto.graph
    inferred = onnx.shape_inference.infer_shapes(proto)
    shapes = {vi.name: static_shape(vi) for vi in list(inferred.graph.value_info) + list(g.input) + list(g.output)}
    known = {i.name: numpy_helper.to_array(i) for i in g.initializer}
    consts, nodes = {}, []
    for node in g.node:
        b = _Builder(node, consts)
        try:
            if node.op_type in native:
                raise _Keep
            if node.op_type in REWRITES and node.domain in ("", "ai.onnx"):
                REWRITES[node.op_type](b, *node.input, out=node.output[0])
            elif node.op_type == "Gather":
                _gather_as_slice(b, *node.input, out=node.output[0], known=known, shapes=shapes)
            else:
                raise _Keep
        except _Keep:
            if node.op_type == "Resize" and "" in node.input[1:3]:
                node.input[1:3] = [i or b.const(np.zeros(0)) for i in node.input[1:3]]
            if node.op_type == "Clip" and len(node.input) > 1 and "" in node.input[1:]:
                bounds = list(node.input[1:]) + [""] * (3 - len(node.input))
                node.input[1:] = [bounds[0] or b.const(-np.inf), bounds[1] or b.const(np.inf)]
            nodes.append(node)
            continue
        nodes.extend(b.nodes)
    del g.node[:]
    g.node.extend(nodes)
    used = {i for n in nodes for i in n.input} | {o.name for o in g.output}
    kept = [i for i in g.initializer if i.name in used] + list(consts.values())
    del g.initializer[:]
    g.initializer.extend(kept)
    return proto
