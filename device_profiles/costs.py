"""Static cost of an ONNX graph, node by node.
(Over 600 lines as one concern: one counting convention, from ONNX nodes to costed nodes.)

Counting convention (what a node costs at run time):
- FLOPs: 2 per multiply-accumulate for Conv, ConvTranspose, MatMul, Gemm and their
  integer / QLinear forms (so GMACs = GFLOPs / 2, the convention of model/complexity.py);
  GridSample (bilinear) 8 per output element for the 4 taps plus 12 per output location for
  the tap weights; elementwise ops 1 per output element (transcendentals and norms: the
  per-element figures in ELEMENTWISE_FLOPS); pools and resizes per tap; data movement 0.
- Bytes: every input read once (weights included) plus every output written once, per
  node. View ops (Reshape, Squeeze, Unsqueeze, Flatten, Identity) move nothing. Ops that
  pick from their data input (GridSample, Gather*, Slice) read at most what they pick:
  the output's bytes times the taps per output element.
- Folded nodes cost nothing: a node whose inputs are all constants (initialisers,
  Constant outputs, folded outputs), and a Shape/Size of a statically shaped tensor, is
  folded by ONNX Runtime's constant folding (and by any device compiler) before run time.
- Broadcast restarts: a binary elementwise op whose operands broadcast (BROADCAST_OPS)
  counts how often it restarts an operand (broadcast_restarts); ONNX Runtime's CPU kernels
  pay a fixed time for each, which a profile may charge (`broadcast_restart_ns`).
- Scale runs: a Quantize/DequantizeLinear with one scale per channel (per-axis) counts the
  contiguous runs that share one scale (scale_runs); ONNX Runtime's CPU kernel pays a fixed
  time for each (per output element where the axis is the last), which a profile may charge
  (`scale_run_ns`).
- Output positions: a convolution counts its output's batch x spatial positions
  (output_pixels); a profile may give a least time per position (`pixel_floor_ns`).
- Fused nodes cost their FLOPs but no bytes and no dispatch: an activation or
  constant-bias Add right after its only producer Conv/MatMul/Gemm (in a QDQ graph, after
  the Quantize/DequantizeLinear pair on that producer's output), and Quantize/
  DequantizeLinear next to an INT8 compute node (they become QLinear kernels). So in a
  QDQ graph an INT8 node reads the integer tensors behind its DequantizeLinear inputs
  (a weight's per-channel scales are free) and, where its output only feeds fused
  QuantizeLinear nodes, writes the integer tensor; the QuantizeLinear of a graph input and
  the DequantizeLinear of a graph output are the call's own conversions (as for a float
  graph compiled at int8): a QDQ graph costs what the same float graph costs at int8.
- Precision of a node: int8 for integer/QLinear ops and for any node fed by a
  DequantizeLinear of an int8/uint8 tensor (except GridSample, which has no integer
  kernel); fp16 when a float16 tensor goes in or out; fp32 otherwise.
- A graph as a runtime runs it (`as_run`, the graph after the runtime's own fusions and
  constant folding, e.g. ONNX Runtime's optimised graph): its integer kernels and
  Quantize/DequantizeLinear are int8 and every other node is float (a DequantizeLinear left
  standing hands its consumer floats); nothing is fused or folded further: each node left is
  a kernel of its own that runs at every call, a DequantizeLinear of a weight included.
- Peak activation memory: tensors live from their producer to their last consumer (graph
  inputs from the start, graph outputs to the end), in the graph's node order.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np
import onnx
from onnx import helper

OP_CLASSES = ("conv", "depthwise_conv", "matmul", "grid_sample", "elementwise", "reduction", "data_movement")
PRECISIONS = ("fp32", "fp16", "int8")

CONV_OPS = {"Conv", "ConvInteger", "QLinearConv", "ConvTranspose", "FusedConv"}
MATMUL_OPS = {"MatMul", "Gemm", "MatMulInteger", "QLinearMatMul", "DynamicQuantizeMatMul", "MatMulIntegerToFloat",
              "FusedMatMul", "Einsum", "QGemm", "FusedGemm",
              "MatMulNBits"}  # ONNX Runtime's float MatMul on block-quantised weights
INTEGER_OPS = {"ConvInteger", "QLinearConv", "MatMulInteger", "QLinearMatMul", "DynamicQuantizeMatMul",
               "MatMulIntegerToFloat",
               # ONNX Runtime's own integer kernels (com.microsoft), in the graphs it runs
               "QGemm", "QLinearAdd", "QLinearMul", "QLinearSigmoid", "QLinearLeakyRelu", "QLinearConcat",
               "QLinearSoftmax", "QLinearAveragePool", "QLinearGlobalAveragePool", "QLinearReduceMean",
               "QLinearWhere"}
# integer kernels that give float tensors (dynamic quantisation; DynamicQuantizeMatMul also
# takes them): charged at the float memory efficiencies
FLOAT_IO_OPS = {"DynamicQuantizeMatMul", "MatMulIntegerToFloat"}
VIEW_OPS = {"Reshape", "Squeeze", "Unsqueeze", "Flatten", "Identity", "Dropout"}
DATA_OPS = VIEW_OPS | {"Transpose", "Concat", "Slice", "Gather", "GatherElements", "GatherND", "Pad", "Split",
                       "Expand", "Tile", "Cast", "Shape", "Size", "ConstantOfShape", "Range", "ScatterND",
                       "ScatterElements", "DepthToSpace", "SpaceToDepth", "NonZero", "Constant",
                       "QLinearConcat", "ReorderInput", "ReorderOutput"}  # Where selects per element: elementwise
REDUCTION_OPS = {"Softmax", "LogSoftmax", "LayerNormalization", "BatchNormalization", "InstanceNormalization",
                 "ReduceSum", "ReduceMean", "ReduceMax", "ReduceMin", "ReduceProd", "ReduceL2", "ReduceSumSquare",
                 "ArgMax", "ArgMin", "MaxPool", "AveragePool", "GlobalAveragePool", "GlobalMaxPool", "TopK",
                 "CumSum", "Resize", "Upsample", "LRN", "QLinearSoftmax", "QLinearAveragePool",
                 "QLinearGlobalAveragePool", "QLinearReduceMean", "NhwcMaxPool"}
# FLOPs per output element; anything elementwise not listed costs 1.
ELEMENTWISE_FLOPS = {"Sigmoid": 4, "Tanh": 6, "Erf": 8, "Exp": 4, "Log": 4, "Sin": 6, "Cos": 6, "Softplus": 6,
                     "Gelu": 10, "Sqrt": 2, "Reciprocal": 2, "Div": 2, "Pow": 4, "HardSigmoid": 3,
                     "HardSwish": 4, "LeakyRelu": 2, "Clip": 2, "QuantizeLinear": 3, "DequantizeLinear": 2,
                     "DynamicQuantizeLinear": 5, "QuickGelu": 6}  # QuickGelu: x * sigmoid(a x), ONNX Runtime's
# FLOPs per input element of a normalisation / softmax (mean, variance, scale, shift).
REDUCTION_FLOPS = {"Softmax": 5, "LogSoftmax": 5, "LayerNormalization": 8, "BatchNormalization": 2,
                   "InstanceNormalization": 8, "LRN": 20}  # LRN: 5-channel sum of squares, pow, scale
ACTIVATIONS = {"Relu", "Clip", "Sigmoid", "LeakyRelu", "HardSigmoid", "HardSwish", "Tanh", "Gelu", "Erf"}
GRID_TAPS = {"bilinear": 4, "linear": 4, "nearest": 1, "bicubic": 16, "cubic": 16}
PICKING_OPS = {"GridSample", "Gather", "GatherElements", "GatherND", "Slice"}
# binary elementwise ops that broadcast their operands: (operand input indices)
BROADCAST_OPS = {op: (0, 1) for op in ("Add", "Sub", "Mul", "Div", "Pow", "Max", "Min", "Mod", "PRelu", "Equal", "Less",
                                       "Greater", "LessOrEqual", "GreaterOrEqual", "And", "Or", "Xor")}
BROADCAST_OPS.update(QLinearAdd=(0, 3), QLinearMul=(0, 3))


class GraphCostError(ValueError):
    """A graph the profiler cannot cost (unknown shape, bad dimension binding)."""


@dataclass
class NodeCost:
    """One node's run-time cost. flops (ops), bytes (B read + written), precision, class."""
    name: str
    op_type: str
    op_class: str
    precision: str
    flops: int
    macs: int
    weight_bytes: int
    activation_bytes: int
    folded: bool = False
    fused: bool = False
    after: tuple = ()   # indices (in GraphCost.nodes) of the nodes whose outputs this one reads
    restarts: int = 0   # broadcast_restarts of its operands (BROADCAST_OPS), else 0
    scale_runs: int = 0  # scale_runs of a per-axis Quantize/DequantizeLinear, else 0
    pixels: int = 0      # output_pixels of a convolution, else 0
    output_bytes: int = 0  # of activation_bytes, what it writes
    taps: int = 0        # a convolution's kernel taps (kh x kw), else 0

    @property
    def bytes(self) -> int:
        return 0 if (self.folded or self.fused) else self.weight_bytes + self.activation_bytes

    @property
    def runtime(self) -> bool:
        return not self.folded

    @property
    def traffic(self) -> str:
        """The precision its bytes are charged at: its own, but fp32 for FLOAT_IO_OPS."""
        return "fp32" if self.op_type in FLOAT_IO_OPS else self.precision


@dataclass
class GraphCost:
    """All nodes of one graph plus its memory figures (bytes)."""
    name: str
    nodes: list[NodeCost]
    weight_bytes: int
    peak_activation_bytes: int
    bindings: dict = field(default_factory=dict)
    input_bytes: int = 0   # the graph's inputs as the caller hands them over (B)
    converted_input_bytes: int = 0  # of those, the inputs a non-convolution node reads first (B; input_converted)
    scaled_input_bytes: int = 0  # of those, the inputs only scaled on the way to a convolution (B; input_scales)
    input_scales: tuple = ()  # indices (in nodes) of the Mul / Div nodes that scale those inputs
    output_nodes: tuple = ()  # indices of the nodes that write a graph output

    def total(self, what: str = "flops", precision: str | None = None) -> int:
        return sum(getattr(n, what) for n in self.nodes if n.runtime and (precision is None or n.precision == precision))

    @property
    def macs(self) -> int:
        return sum(n.macs for n in self.nodes if n.runtime)

    @property
    def precision(self) -> str:
        """The precision that carries most of the graph's FLOPs."""
        by = {p: self.total("flops", p) for p in PRECISIONS}
        return max(by, key=by.get)


def _dtype_size(elem_type: int) -> int:
    return np.dtype(helper.tensor_dtype_to_np_dtype(elem_type)).itemsize


def bind_dims(model: onnx.ModelProto, bindings: dict[str, int]) -> onnx.ModelProto:
    """A copy with symbolic input dims (e.g. `frames`) replaced by the given sizes."""
    model = onnx.ModelProto.FromString(model.SerializeToString())
    for vi in model.graph.input:
        for d in vi.type.tensor_type.shape.dim:
            if d.HasField("dim_param") and d.dim_param in bindings:
                d.dim_value = int(bindings[d.dim_param])
    return model


def _symbolic_dims(model: onnx.ModelProto) -> set[str]:
    return {d.dim_param for vi in model.graph.input for d in vi.type.tensor_type.shape.dim
            if d.HasField("dim_param") or not d.HasField("dim_value")}


def _static(vi) -> tuple[int, list[int] | None]:
    t = vi.type.tensor_type
    if not t.HasField("shape") or not all(d.HasField("dim_value") for d in t.shape.dim):
        return t.elem_type, None
    return t.elem_type, [d.dim_value for d in t.shape.dim]


def tensor_types(model: onnx.ModelProto, feeds: dict[str, np.ndarray] | None = None) -> dict[str, tuple]:
    """name -> (elem_type, shape) for every tensor of a graph with static inputs.

    ONNX shape inference (with data propagation) first; tensors it leaves unshaped (e.g. a
    Pad whose pads are computed) are shaped by one ONNX Runtime run, optimisations off,
    with `feeds` (zeros of the input shapes when None)."""
    types = {}
    for init in model.graph.initializer:
        types[init.name] = (init.data_type, list(init.dims))
    inferred = onnx.shape_inference.infer_shapes(model, data_prop=True)
    for vi in list(inferred.graph.input) + list(inferred.graph.value_info) + list(inferred.graph.output):
        et, shape = _static(vi)
        if shape is not None or vi.name not in types:
            types[vi.name] = (et, shape)
    for node in model.graph.node:
        if node.op_type == "Constant":
            for a in node.attribute:
                if a.name == "value":
                    types[node.output[0]] = (a.t.data_type, list(a.t.dims))
    missing = [o for n in model.graph.node for o in n.output if o and types.get(o, (0, None))[1] is None]
    if missing:
        types.update(_shapes_by_running(model, missing, types, feeds))
    return types


def _shapes_by_running(model, names, types, feeds) -> dict[str, tuple]:
    import onnxruntime as ort

    probe = onnx.ModelProto.FromString(model.SerializeToString())
    have = {o.name for o in probe.graph.output}
    for n in names:
        if n not in have:
            et = types.get(n, (0, None))[0]
            # ONNX's inference knows no com.microsoft Q/DQ types (16-bit QDQ): an output left
            # untyped is typed by ONNX Runtime itself, which knows those operators.
            probe.graph.output.append(helper.make_tensor_value_info(n, et, None) if et else onnx.ValueInfoProto(name=n))
    so = ort.SessionOptions()
    so.graph_optimization_level = ort.GraphOptimizationLevel.ORT_DISABLE_ALL
    so.intra_op_num_threads = 1
    so.log_severity_level = 3
    sess = ort.InferenceSession(probe.SerializeToString(), so, providers=["CPUExecutionProvider"])
    if feeds is None:
        feeds = {}
    run_feeds = {}
    for i in model.graph.input:
        et, shape = _static(i)
        if shape is None:
            raise GraphCostError(f"graph input '{i.name}' has a dynamic shape: bind it (e.g. --frames)")
        run_feeds[i.name] = np.asarray(feeds[i.name]) if i.name in feeds else \
            np.zeros(shape, dtype=helper.tensor_dtype_to_np_dtype(et))
    outs = sess.run(names, run_feeds)
    return {n: (helper.np_dtype_to_tensor_dtype(np.asarray(v).dtype), list(np.shape(v))) for n, v in zip(names, outs)}


def _attr(node, name, default=None):
    for a in node.attribute:
        if a.name == name:
            return helper.get_attribute_value(a)
    return default


def _numel(shape) -> int:
    return int(math.prod(shape)) if shape is not None else 0


def node_macs(node, shapes: dict[str, list[int]]) -> int:
    """Multiply-accumulates of a Conv / ConvTranspose / MatMul / Gemm-like node (0 otherwise)."""
    op = node.op_type
    if op in ("Conv", "ConvInteger", "QLinearConv", "FusedConv"):
        out = shapes[node.output[0]]
        wshape = shapes[node.input[3] if op == "QLinearConv" else node.input[1]]  # (Cout, Cin / groups, k...)
        return _numel(out) * int(math.prod(wshape[1:]))
    if op == "ConvTranspose":
        x, wshape = shapes[node.input[0]], shapes[node.input[1]]  # w: (Cin, Cout / groups, k...)
        return _numel(x) * int(math.prod(wshape[1:]))
    if op in MATMUL_OPS - {"Gemm", "Einsum"}:
        a, b = (node.input[0], node.input[3]) if op == "QLinearMatMul" else (node.input[0], node.input[1])
        sa, sb, so = shapes[a], shapes[b], shapes[node.output[0]]
        k = sa[-1] if len(sa) >= 1 else 1
        return _numel(so) * k
    if op == "Gemm":
        sa = shapes[node.input[0]]
        k = sa[0] if _attr(node, "transA", 0) else sa[-1]
        return _numel(shapes[node.output[0]]) * k
    return 0


def grid_taps(node) -> int:
    mode = _attr(node, "mode", b"linear")
    return GRID_TAPS[mode.decode() if isinstance(mode, bytes) else mode]


def picked_bytes(node, out_bytes: int) -> int | None:
    """The most a PICKING_OPS node reads of its data input (input 0): each output
    element's taps (GridSample) or the element itself; None for other ops."""
    if node.op_type not in PICKING_OPS:
        return None
    return out_bytes * (grid_taps(node) if node.op_type == "GridSample" else 1)


def broadcast_restarts(shapes: list) -> int:
    """How often a broadcasting elementwise op restarts one of its operands: the output's
    contiguous runs (its trailing dims over which each operand is either whole or repeated
    alike) times the operands that broadcast (shaped neither as the output nor as a single
    value). 0 when nothing broadcasts. shapes: each operand's dims (numpy broadcasting).

    (R, 1) with (R, L): R runs of L, one operand broadcast: R. (R, 1) with (1, L): 2 R."""
    if len(shapes) < 2 or any(s is None for s in shapes):
        return 0
    rank = max(len(s) for s in shapes)
    dims = [(1,) * (rank - len(s)) + tuple(s) for s in shapes]
    out = tuple(max(d) for d in zip(*dims))
    broadcast = [d for d in dims if d != out and math.prod(d) > 1]
    if not broadcast or math.prod(out) == 0:
        return 0
    run, pattern = 1, None
    for i in reversed(range(rank)):
        if out[i] == 1:
            continue
        here = tuple(d[i] == out[i] for d in dims)
        if pattern not in (None, here):
            break
        pattern, run = here, run * out[i]
    return math.prod(out) // run * len(broadcast)


def scale_runs(node, shapes: dict[str, list[int]]) -> int:
    """The contiguous runs of a Quantize/DequantizeLinear's input that share one scale when
    its scale is per-axis (one per channel along `axis`): the elements over the product of
    the dims after `axis`. 0 for a per-tensor scale and for other ops.

    (K, N) with N scales on axis 1: K N runs of 1. (C, K) with C scales on axis 0: C runs."""
    if node.op_type not in ("QuantizeLinear", "DequantizeLinear") or len(node.input) < 2:
        return 0
    data, scale = shapes.get(node.input[0]), shapes.get(node.input[1])
    if data is None or scale is None or math.prod(scale) <= 1:
        return 0
    axis = _attr(node, "axis", 1) % len(data)
    return math.prod(data) // math.prod(data[axis + 1:])


def output_pixels(node, shapes: dict[str, list[int]]) -> int:
    """The output positions of a convolution (CONV_OPS): batch times spatial positions, its
    output's elements over its channels (the last dim for ONNX Runtime's NHWC int8 kernels).
    0 for other ops."""
    out = shapes.get(node.output[0]) if node.output else None
    if node.op_type not in CONV_OPS or not out or len(out) < 3:
        return 0
    return math.prod(out) // (out[-1] if _attr(node, "channels_last", 0) else out[1])


def conv_taps(node, shapes: dict[str, list[int]]) -> int:
    """A Conv's kernel taps (kh x kw; 1 for a pointwise convolution), else 0."""
    if node.op_type not in ("Conv", "ConvInteger", "QLinearConv", "FusedConv"):
        return 0
    w = shapes.get(node.input[3] if node.op_type == "QLinearConv" else node.input[1])
    return int(math.prod(w[2:])) if w else 0


def node_flops(node, shapes: dict[str, list[int]], macs: int) -> int:
    """FLOPs (ops) of one node at run time, per the module's convention."""
    op = node.op_type
    out = _numel(shapes.get(node.output[0])) if node.output else 0
    if macs:
        bias = out if (op == "Gemm" and len(node.input) > 2) or (op in ("Conv", "ConvTranspose", "FusedConv") and len(node.input) > 2) else 0
        return 2 * macs + bias
    if op == "GridSample":
        ys = shapes[node.output[0]]  # (N, C, Ho, Wo)
        taps = grid_taps(node)
        locations = ys[0] * int(math.prod(ys[2:]))
        return 2 * taps * _numel(ys) + 12 * locations
    if op in ("MaxPool", "AveragePool"):
        return out * int(math.prod(_attr(node, "kernel_shape", [1])))
    if op in ("GlobalAveragePool", "GlobalMaxPool") or op.startswith("Reduce") or op in ("ArgMax", "ArgMin", "CumSum"):
        return _numel(shapes.get(node.input[0]))
    if op in REDUCTION_FLOPS:
        return REDUCTION_FLOPS[op] * _numel(shapes.get(node.input[0]))
    if op in ("Resize", "Upsample"):
        mode = _attr(node, "mode", b"nearest")
        mode = mode.decode() if isinstance(mode, bytes) else mode
        return out * (1 if mode == "nearest" else 8)
    if op in DATA_OPS or op == "TopK":
        return 0
    return ELEMENTWISE_FLOPS.get(op, 1) * out


def op_class(node, shapes: dict[str, list[int]]) -> str:
    op = node.op_type
    if op in CONV_OPS:
        group = _attr(node, "group", 1)
        x = shapes[node.input[0]]
        channels = x[-1] if _attr(node, "channels_last", 0) else x[1]  # ONNX Runtime's NHWC int8 convs
        return "depthwise_conv" if group > 1 and group == channels else "conv"
    if op in MATMUL_OPS:
        return "matmul"
    if op == "GridSample":
        return "grid_sample"
    if op in REDUCTION_OPS:
        return "reduction"
    if op in DATA_OPS:
        return "data_movement"
    return "elementwise"


def graph_cost(model: onnx.ModelProto | str | Path, name: str = "graph", *, bindings: dict[str, int] | None = None,
               feeds: dict[str, np.ndarray] | None = None, as_run: bool = False) -> GraphCost:
    """Per-node cost of a graph. bindings: sizes for symbolic input dims, e.g. {"frames": 16}.
    as_run: the graph is what a runtime executes (module docstring)."""
    if not isinstance(model, onnx.ModelProto):
        model = onnx.load(str(model))
    bindings = dict(bindings or {})
    model = bind_dims(model, bindings)
    unbound = _symbolic_dims(model)
    if unbound:
        raise GraphCostError(f"{name}: input dims {sorted(unbound)} are dynamic: bind them (e.g. --frames N)")
    types = tensor_types(model, feeds)
    shapes = {k: v[1] for k, v in types.items()}
    nbytes = {k: _numel(s) * _dtype_size(et) for k, (et, s) in types.items() if s is not None and et}
    graph = model.graph
    producer = {o: n for n in graph.node for o in n.output}
    consumers: dict[str, list] = {}
    for n in graph.node:
        for i in n.input:
            if i:
                consumers.setdefault(i, []).append(n)
    constant = {i.name for i in graph.initializer}
    folded_nodes = set()
    for n in graph.node:  # node order is topological in a valid ONNX graph
        ins = [i for i in n.input if i]
        static_shape_query = n.op_type in ("Shape", "Size") and shapes.get(n.input[0]) is not None
        # a runtime's optimised graph is already folded: what it kept of constants, it runs
        if n.op_type == "Constant" or static_shape_query or (not as_run and ins and all(i in constant for i in ins)):
            folded_nodes.add(n.name or id(n))
            constant.update(o for o in n.output if o)

    def quant_source(t):  # int8/uint8 tensor behind a DequantizeLinear, else None
        if as_run:  # the runtime left that DequantizeLinear standing: its consumer reads floats
            return None
        p = producer.get(t)
        if p is not None and p.op_type == "DequantizeLinear" and types.get(p.input[0], (0,))[0] in (
                onnx.TensorProto.INT8, onnx.TensorProto.UINT8):
            return p.input[0]
        return None

    precision = {}
    for n in graph.node:
        dtypes = {types.get(t, (0,))[0] for t in list(n.input) + list(n.output) if t}
        if n.op_type in INTEGER_OPS or (n.op_type != "GridSample" and any(quant_source(i) for i in n.input if i)):
            precision[id(n)] = "int8"
        elif n.op_type in ("QuantizeLinear", "DequantizeLinear", "DynamicQuantizeLinear"):
            precision[id(n)] = "int8"
        elif onnx.TensorProto.FLOAT16 in dtypes:
            precision[id(n)] = "fp16"
        else:
            precision[id(n)] = "fp32"

    def is_int8_compute(n):
        return n is not None and precision[id(n)] == "int8" and n.op_type not in (
            "QuantizeLinear", "DequantizeLinear", "DynamicQuantizeLinear")

    def only_output_of_compute(t) -> bool:
        """Whether `t` is read once and is a Conv / MatMul-like node's output, directly or
        through one Quantize/DequantizeLinear pair, each read once (a QDQ graph's int8 kernel)."""
        if len(consumers.get(t, [])) != 1:
            return False
        p = producer.get(t)
        if p is not None and p.op_type == "DequantizeLinear" and len(consumers.get(p.input[0], [])) == 1:
            q = producer.get(p.input[0])
            if q is not None and q.op_type == "QuantizeLinear" and len(consumers.get(q.input[0], [])) == 1:
                p = producer.get(q.input[0])
        return p is not None and p.op_type in CONV_OPS | MATMUL_OPS

    fused = set()
    graph_inputs, graph_outputs = {v.name for v in graph.input}, {v.name for v in graph.output}
    for n in [] if as_run else graph.node:
        if (n.name or id(n)) in folded_nodes:
            continue
        if n.op_type == "DequantizeLinear" and consumers.get(n.output[0]) and all(
                is_int8_compute(c) for c in consumers[n.output[0]]):
            fused.add(id(n))
        elif n.op_type == "QuantizeLinear" and is_int8_compute(producer.get(n.input[0])):
            fused.add(id(n))
        elif (n.op_type == "QuantizeLinear" and n.input[0] in graph_inputs and consumers.get(n.output[0])
              and all(c.op_type == "DequantizeLinear" for c in consumers[n.output[0]])) or (
                n.op_type == "DequantizeLinear" and n.output[0] in graph_outputs):
            # converting the float input and output at the boundary is part of a call (as for a float graph compiled at int8)
            fused.add(id(n))
        elif n.op_type in ACTIVATIONS or (n.op_type == "Add" and any(i in constant for i in n.input)):
            data_in = [i for i in n.input if i and i not in constant]
            if len(data_in) == 1 and only_output_of_compute(data_in[0]):
                fused.add(id(n))

    def eff_bytes(t, reader):
        src = quant_source(t)
        if src is not None and is_int8_compute(reader):
            return nbytes.get(src, 0)
        return nbytes.get(t, 0)

    def out_width_bytes(t, writer):
        """An integer kernel whose output only feeds fused QuantizeLinear nodes writes the
        quantized tensor (the QuantizeLinear runs inside it), not floats."""
        quantizers = consumers.get(t, [])
        if (is_int8_compute(writer) and quantizers
                and all(c.op_type == "QuantizeLinear" and id(c) in fused for c in quantizers)):
            return nbytes.get(quantizers[0].output[0], 0)
        return nbytes.get(t, 0)

    nodes, index = [], {}
    for n in graph.node:
        folded = (n.name or id(n)) in folded_nodes
        cls = op_class(n, shapes)
        try:
            macs = 0 if folded else node_macs(n, shapes)
            flops = 0 if folded else node_flops(n, shapes, macs)
        except (KeyError, TypeError) as err:
            raise GraphCostError(f"{name}: node '{n.name}' ({n.op_type}): no shape for {err}") from None
        w_bytes = a_bytes = out_bytes = 0
        if not folded and n.op_type not in VIEW_OPS:
            out_bytes = sum(out_width_bytes(o, n) for o in n.output if o)
            cap = picked_bytes(n, out_bytes)
            for k, i in enumerate(n.input):
                if not i:
                    continue
                src = quant_source(i)
                is_weight = i in constant or (src is not None and src in constant)
                b = eff_bytes(i, n) if k or cap is None else min(eff_bytes(i, n), cap)
                if is_weight:
                    w_bytes += b
                else:
                    a_bytes += b
            a_bytes += out_bytes
        # a folded node's outputs are known before run time: nothing waits on its inputs' producers
        after = () if folded else tuple(sorted({index[i] for i in n.input if i in index}))
        if not folded:
            for o in n.output:
                index[o] = len(nodes)
        restarts = runs = pixels = taps = 0
        if not folded:
            operands = BROADCAST_OPS.get(n.op_type, ())
            restarts = broadcast_restarts([shapes.get(n.input[k]) for k in operands if k < len(n.input)])
            runs, pixels, taps = scale_runs(n, shapes), output_pixels(n, shapes), conv_taps(n, shapes)
        nodes.append(NodeCost(n.name or f"{n.op_type}_{len(nodes)}", n.op_type, cls, precision[id(n)], int(flops),
                              int(macs), int(w_bytes), int(a_bytes), folded=folded, fused=id(n) in fused, after=after,
                              restarts=restarts, scale_runs=runs, pixels=pixels,
                              output_bytes=int(out_bytes), taps=taps))
    weight_bytes = sum(nbytes.get(i.name, 0) for i in graph.initializer) + sum(
        nbytes.get(n.output[0], 0) for n in graph.node if n.op_type == "Constant")
    inputs = [v.name for v in graph.input if v.name not in constant]
    converted = sum(nbytes.get(v, 0) for v in inputs if input_converted(v, consumers))
    position = {id(n): k for k, n in enumerate(graph.node)}  # nodes[k] is graph.node[k]
    scales = {v: input_scales(v, consumers, constant, shapes) for v in inputs}
    scaled = sum(nbytes.get(v, 0) for v, by in scales.items() if by)
    outputs = tuple(k for k, n in enumerate(graph.node) if not nodes[k].folded and any(o in graph_outputs for o in n.output))
    return GraphCost(name, nodes, int(weight_bytes), peak_activation_bytes(model, nbytes, constant), bindings,
                     int(sum(nbytes.get(v, 0) for v in inputs)), int(converted), int(scaled),
                     tuple(sorted(position[id(c)] for by in scales.values() for c in by)), outputs)


def _past_qdq_nodes(name: str, consumers: dict) -> list:
    """The nodes that read tensor `name`, looking through Quantize/DequantizeLinear."""
    out = []
    for c in consumers.get(name, []):
        out += _past_qdq_nodes(c.output[0], consumers) if c.op_type in ("QuantizeLinear", "DequantizeLinear") else [c]
    return out


def input_converted(name: str, consumers: dict) -> bool:
    """Whether a graph input reaches a node other than a convolution or matrix product
    (through Quantize/DequantizeLinear, which an accelerator applies as it takes the input in).
    Published accelerator figures put a cost on such inputs that they do not put on an image
    a convolution reads directly: AI Hub's ImageNet classifiers, which normalise the image
    first, pay about 1 ms more at fp16 on the XR2 Gen 2 proxy than MediaPipe's networks of
    the same size, whose first node is a convolution (device_profiles/measurements)."""
    return any(c.op_type not in CONV_OPS | MATMUL_OPS for c in _past_qdq_nodes(name, consumers))


def _per_channel(shape) -> bool:
    """Whether a constant of this shape scales an NCHW tensor by channel at most (a scalar, or
    (C, 1, 1) / (1, C, 1, 1)): a scale a convolution's weights can take."""
    return shape is not None and (_numel(shape) == 1 or (len(shape) >= 3 and _numel(shape) == shape[-3]))


def input_scales(name: str, consumers: dict, constant: set, shapes: dict) -> list:
    """The Mul / Div nodes (by a per-channel constant; a Div by it, not into it) through which
    alone a graph input reaches a convolution, each read by that one convolution only: a
    scale a compiler can fold into the convolution's weights. [] where the input goes
    anywhere else."""
    first = _past_qdq_nodes(name, consumers)

    def scale(c) -> bool:
        ks = [i for k, i in enumerate(c.input) if i in constant and (c.op_type == "Mul" or k == 1)]
        return (c.op_type in ("Mul", "Div") and len(ks) == 1 and _per_channel(shapes.get(ks[0]))
                and [r.op_type in CONV_OPS for r in _past_qdq_nodes(c.output[0], consumers)] == [True])

    return first if first and all(scale(c) for c in first) else []


# --- what a device compiler fuses beyond the fusions every graph gets (a unit's `fusion`) ---
OUT = -1  # the reader of a graph output: outside every fusion


def _readers(cost: GraphCost) -> dict[int, list[int]]:
    """node index -> the indices of the nodes that read its output (OUT for a graph output)."""
    readers: dict[int, list[int]] = {j: [OUT] for j in cost.output_nodes}
    for i, n in enumerate(cost.nodes):
        for j in n.after:
            readers.setdefault(j, []).append(i)
    return readers


def _is_qdq(n: NodeCost) -> bool:
    """A Quantize/DequantizeLinear that runs inside its neighbours (a QDQ graph's integer kernels)."""
    return n.fused and n.op_type in ("QuantizeLinear", "DequantizeLinear") and len(n.after) == 1


def _source(nodes, j: int) -> int:
    """The node whose tensor node j hands on unchanged: past fused Quantize/DequantizeLinear
    nodes and views (j itself otherwise)."""
    while _is_qdq(nodes[j]) or (nodes[j].op_type in VIEW_OPS and len(nodes[j].after) == 1):
        j = nodes[j].after[0]
    return j


def _past_qdq(nodes, readers, r: int) -> int:
    """The node that reads through fused Quantize/DequantizeLinear node r (r itself otherwise)."""
    while r != OUT and _is_qdq(nodes[r]) and len(readers.get(r, [])) == 1:
        r = readers[r][0]
    return r


def _only_reader(nodes, readers, j: int, through) -> int | None:
    """The one node that reads node j's output, past nodes for which through(node) holds
    (each read by that one node only), else None."""
    while True:
        r = readers.get(j, [])
        if len(r) != 1 or r[0] == OUT:
            return None
        if not through(nodes[r[0]]):
            return r[0]
        j = r[0]


def fuse_residual(cost: GraphCost) -> GraphCost:
    """The cost as a compiler that fuses residual additions runs the graph: an Add of two node
    outputs, one the only use of a Conv / ConvTranspose / MatMul / Gemm output, becomes part
    of that node (which then reads the other tensor too), and so does a ReLU-like activation
    whose only input is such an Add. In a QDQ graph both look through fused
    Quantize/DequantizeLinear pairs. Fused nodes keep their FLOPs but move no bytes and
    dispatch nothing (as costs.py's own fusions)."""
    nodes = list(cost.nodes)
    readers = _readers(cost)

    def producer(i: int, k: int) -> int | None:
        """The node behind node i's k-th producer through fused Quantize/DequantizeLinear pairs,
        if each link on the way feeds only the next."""
        j, reader = nodes[i].after[k], i
        while True:
            if readers.get(j) != [reader]:
                return None
            if not _is_qdq(nodes[j]):
                return j
            j, reader = nodes[j].after[0], j

    merged = set()
    for i, n in enumerate(nodes):
        if not n.runtime or n.fused:
            continue
        if n.op_type == "Add" and len(n.after) == 2:
            j = next((j for j in (producer(i, 0), producer(i, 1)) if j is not None
                      and nodes[j].op_type in CONV_OPS | MATMUL_OPS and not nodes[j].fused), None)
            if j is not None:  # the producer writes the sum and reads the shortcut: one of the Add's 3 tensors
                nodes[j] = replace(nodes[j], activation_bytes=nodes[j].activation_bytes + n.activation_bytes // 3)
                nodes[i] = replace(n, fused=True)
                merged.add(i)
        elif n.op_type in ACTIVATIONS | {"PRelu"} and len(n.after) == 1 and producer(i, 0) in merged:
            nodes[i] = replace(n, fused=True)
    return replace(cost, nodes=nodes)


def fuse_depthwise_pointwise(cost: GraphCost) -> GraphCost:
    """The cost as a compiler that runs a depthwise convolution and the pointwise (1x1) one
    that reads its output tile by tile on chip: where a depthwise Conv's output (past its
    fused activation or Quantize/DequantizeLinear pair) is read by one 1x1 Conv only, neither
    writes or reads that tensor. Each keeps its FLOPs and its dispatch."""
    nodes = list(cost.nodes)
    readers = _readers(cost)
    for i, n in enumerate(nodes):
        if not n.runtime or n.fused or n.op_class != "depthwise_conv":
            continue
        j = _only_reader(nodes, readers, i, lambda m: m.fused and len(m.after) == 1)
        if j is None or nodes[j].op_class != "conv" or nodes[j].taps != 1 or nodes[j].fused:
            continue
        kept = n.output_bytes
        nodes[i] = replace(n, activation_bytes=n.activation_bytes - kept, output_bytes=0)
        nodes[j] = replace(nodes[j], activation_bytes=nodes[j].activation_bytes - kept)
    return replace(cost, nodes=nodes)


def fuse_elementwise(cost: GraphCost) -> GraphCost:
    """The cost as a compiler that runs a chain of elementwise nodes as one kernel: a node
    whose elementwise producers (past fused Quantize/DequantizeLinear pairs and views) all
    belong to one chain joins it, unless another of its inputs depends on that chain (the
    kernel would wait on its own output). A chain of two or more reads each outside tensor
    once and writes only what a node outside it (or the graph's caller) reads; the last node
    carries those bytes and the one dispatch, the others keep their FLOPs (as costs.py's own
    fusions)."""
    nodes = list(cost.nodes)
    readers = _readers(cost)
    chain: dict[int, int] = {}
    upstream: list[set] = []  # per node: the chains its output depends on
    for i, n in enumerate(nodes):
        srcs = {_source(nodes, j) for j in n.after}
        up = set().union(*(upstream[j] for j in n.after)) if n.after else set()
        if n.runtime and not n.fused and n.op_class == "elementwise":
            heads = {chain[j] for j in srcs if j in chain}
            head = heads.pop() if len(heads) == 1 else None
            if head is not None and not any(head in upstream[j] for j in srcs if chain.get(j) != head):
                chain[i] = head
            else:
                chain[i] = i
            up = up | {chain[i]}
        upstream.append(up)
    members: dict[int, list[int]] = {}
    for i, head in chain.items():
        members.setdefault(head, []).append(i)
    for ms in members.values():
        if len(ms) < 2:
            continue
        inside = set(ms)
        reads = {}  # outside tensor -> bytes: each read once
        for i in ms:
            n = nodes[i]
            if not n.after:  # it reads graph inputs only
                reads[("input", i)] = n.activation_bytes - n.output_bytes
            for src in {_source(nodes, j) for j in n.after} - inside:
                reads[src] = nodes[src].output_bytes
        writes = sum(nodes[i].output_bytes for i in ms
                     if any(_past_qdq(nodes, readers, r) not in inside for r in readers.get(i, [OUT])))
        last = ms[-1]
        for i in ms:
            if i != last:
                nodes[i] = replace(nodes[i], fused=True)
        nodes[last] = replace(nodes[last], activation_bytes=int(sum(reads.values()) + writes),
                              weight_bytes=sum(nodes[i].weight_bytes for i in ms))
    return replace(cost, nodes=nodes)


def concat_in_place(cost: GraphCost) -> GraphCost:
    """The cost as a compiler that has each producer of a float Concat write into its slice
    of the output: the Concat moves nothing and dispatches nothing, where every input is a
    node's own output once (a graph input, a constant or one tensor twice is still copied).
    An int8 Concat still runs (it requantises its inputs to the output's one scale)."""
    nodes = cost.nodes

    def in_place(n: NodeCost) -> bool:
        written = sum(nodes[_source(nodes, j)].output_bytes for j in n.after)
        return (n.op_type == "Concat" and n.runtime and n.precision != "int8" and not n.weight_bytes
                and written == n.output_bytes)

    return replace(cost, nodes=[replace(n, fused=True) if in_place(n) else n for n in nodes])


def fold_input_scale(cost: GraphCost) -> GraphCost:
    """The cost as a compiler that folds a constant scale of a graph input into the
    convolution that reads it (a scale commutes with a convolution's zero padding, an offset
    does not): the inputs of GraphCost.scaled_input_bytes are no longer converted but read by
    that convolution, and the Mul or Div nodes that scaled them (GraphCost.input_scales) cost
    nothing."""
    if not cost.input_scales:
        return cost
    nodes = [replace(n, fused=True) if i in cost.input_scales else n for i, n in enumerate(cost.nodes)]
    return replace(cost, nodes=nodes, converted_input_bytes=cost.converted_input_bytes - cost.scaled_input_bytes,
                   scaled_input_bytes=0, input_scales=())


# a unit's `fusion` names, in the order they apply
FUSIONS = {"residual": fuse_residual, "depthwise_pointwise": fuse_depthwise_pointwise,
           "elementwise": fuse_elementwise, "concat": concat_in_place, "input_scale": fold_input_scale}


def compiled(cost: GraphCost, fusions) -> GraphCost:
    """The cost as a compiler with `fusions` (names of FUSIONS) runs the graph."""
    for name, fuse in FUSIONS.items():
        if name in fusions:
            cost = fuse(cost)
    return cost


def critical_path(after, times) -> np.ndarray:
    """(N,) bool: the nodes of the longest chain of data dependencies when node i takes
    times[i] s and independent branches run side by side. after[i]: the indices of the
    nodes whose outputs node i reads, all below i (graph order is topological). Ties go
    to the earlier producer."""
    finish = np.zeros(len(after))
    before = np.full(len(after), -1)
    for i, deps in enumerate(after):
        if deps:
            j = max(deps, key=lambda k: finish[k])
            finish[i], before[i] = finish[j], j
        finish[i] += times[i]
    on = np.zeros(len(after), dtype=bool)
    i = int(np.argmax(finish)) if len(after) else -1
    while i >= 0:
        on[i] = True
        i = before[i]
    return on


def peak_activation_bytes(model: onnx.ModelProto, nbytes: dict[str, int], constant: set[str]) -> int:
    """Largest sum of live non-constant tensors (B) over the graph's node order."""
    graph = model.graph
    last_use = {}
    for k, n in enumerate(graph.node):
        for i in n.input:
            if i:
                last_use[i] = k
    end = len(graph.node)
    for o in graph.output:
        last_use[o.name] = end
    live = {i.name: nbytes.get(i.name, 0) for i in graph.input if i.name not in constant}
    peak = current = sum(live.values())
    for k, n in enumerate(graph.node):
        for o in n.output:
            if o and o not in constant:
                live[o] = nbytes.get(o, 0)
                current += live[o]
        peak = max(peak, current)
        for t in [t for t in live if last_use.get(t, -1) <= k]:
            current -= live.pop(t)
    return int(peak)


# Bytes per element of each precision a graph is costed at.
BYTES = {"fp32": 4, "fp16": 2, "int8": 1}


def as_precision(cost: GraphCost, precision: str) -> GraphCost:
    """The cost of an fp32 graph compiled at `precision` (what a device compiler does with a
    float graph given fp16 or w8a8 settings): every fp32 node becomes `precision`, its bytes
    scaled by the element size. Nodes already at another precision stay as they are."""
    if precision not in PRECISIONS:
        raise ValueError(f"unknown precision '{precision}' (use {', '.join(PRECISIONS)})")
    if precision == "fp32":
        return cost
    f = BYTES[precision] / 4
    nodes = [replace(n, precision=precision, weight_bytes=int(n.weight_bytes * f),
                     activation_bytes=int(n.activation_bytes * f), output_bytes=int(n.output_bytes * f))
             if n.precision == "fp32" else n
             for n in cost.nodes]
    # the caller's tensors keep their type: the compiled graph converts them at its boundary
    return replace(cost, nodes=nodes, weight_bytes=int(cost.weight_bytes * f),
                   peak_activation_bytes=int(cost.peak_activation_bytes * f))
