"""Building quantized graphs: pre-processing, the operations kept float, static / dynamic INT8, FP16.

Kept float on purpose, whatever the precision:
- GridSample (bilinear sampling at sub-pixel positions; ONNX Runtime has no INT8 kernel);
- everything outside the graph's own module scope (`/backbone/...`, `/refiner/...`,
  `/classifier/...`): the soft-argmax in the backbone graph, the undistortion and
  triangulation in the refiner graph, where 8 bits over a metre-sized range would cost
  millimetres before the network sees anything;
- in the refiner, MatMuls between two activations outside attention blocks (moving the
  current 3D estimate through the rig to sample the views), for the same reason;
- for FP16 also the refiner's top-level arithmetic on mm values (squares overflow FP16).
INT8 quantizes only Conv, MatMul and Gemm; every other operation runs float between them.
FP16: ONNX Runtime's float16 converter puts a float32 -> float16 -> float32 Cast pair
between two adjacent kept nodes, so values of a kept float32 region beyond 65504 (squared
mm distances in the triangulation) still overflowed to inf; `drop_fp16_round_trips` removes
those pairs, which is what makes the FP16 refiner finite.
"""
from __future__ import annotations

import re
from pathlib import Path

import onnx

from bundle import BundleError, make_session

from .errors import QuantizeError

QUANTIZED_OP_TYPES = ("Conv", "MatMul", "Gemm")
METHODS = ("minmax", "entropy", "percentile")


def _initializer_names(model: onnx.ModelProto) -> set[str]:
    names = {i.name for i in model.graph.initializer}
    names |= {n.output[0] for n in model.graph.node if n.op_type == "Constant"}
    return names


_TOP_LEVEL = re.compile(r"^/refiner/[A-Za-z]+(_\d+)?$")


def float_kept_nodes(model: onnx.ModelProto, graph: str, precision: str = "int8") -> dict[str, str]:
    """Node name -> reason, for the nodes of `graph` that must stay float (module docstring).

    For FP16 the refiner's own top-level arithmetic (pose normalisation, projection and
    sampling-grid maths on mm values, whose squares pass FP16's 65504) stays float as well.
    """
    scope = f"/{graph}/"
    consts = _initializer_names(model)
    kept = {}
    for node in model.graph.node:
        if node.op_type == "Constant":
            continue
        if node.op_type == "GridSample":
            kept[node.name] = "GridSample: sub-pixel sampling, no INT8 kernel in ONNX Runtime"
        elif not node.name.startswith(scope):
            kept[node.name] = {"backbone": "soft-argmax (heatmap -> px coordinates)",
                               "refiner": "undistortion + triangulation (px -> mm)"}.get(graph, "outside the network")
        elif (graph == "refiner" and node.op_type == "MatMul" and "attn" not in node.name
              and not any(i in consts for i in node.input)):
            kept[node.name] = "rig transform of the 3D estimate (mm)"
        elif precision == "fp16" and graph == "refiner" and _TOP_LEVEL.match(node.name):
            kept[node.name] = "refiner pose arithmetic in mm (beyond FP16 range)"
    return kept


def summarize_kept(kept: dict[str, str], model: onnx.ModelProto, list_limit: int = 40) -> dict:
    """Manifest form: per reason, the op types, a count and (up to `list_limit`) the node names;
    the longest groups (hundreds of unrolled nodes) are named by count only."""
    op_of = {n.name: n.op_type for n in model.graph.node}
    out = {}
    for name, reason in kept.items():
        entry = out.setdefault(reason, {"nodes": 0, "op_types": [], "names": []})
        entry["nodes"] += 1
        entry["names"].append(name)
        if op_of.get(name) not in entry["op_types"]:
            entry["op_types"].append(op_of.get(name))
    for entry in out.values():
        if len(entry["names"]) > list_limit:
            del entry["names"]
    return out


def preprocess(src: Path, dst: Path) -> Path:
    """ONNX Runtime's quantization pre-processing without the symbolic shape pass (it
    crashes on TorchScript-exported Reshapes; the graphs are exported at static shapes)."""
    from onnxruntime.quantization.shape_inference import quant_pre_process

    quant_pre_process(str(src), str(dst), skip_optimization=True, skip_symbolic_shape=True)
    return dst


def static_int8(src: Path, dst: Path, reader, method: str, exclude: set[str]) -> None:
    """QDQ, per-channel signed INT8 weights, unsigned INT8 activations (the faster kind on x86)."""
    from onnxruntime.quantization import CalibrationMethod, QuantFormat, QuantType, quantize_static

    methods = {"minmax": CalibrationMethod.MinMax, "entropy": CalibrationMethod.Entropy,
               "percentile": CalibrationMethod.Percentile}
    if method not in methods:
        raise QuantizeError(f"--calibration-method: {method!r} is not one of {', '.join(METHODS)}")
    reader.rewind()
    # Ranges are merged every `chunk` samples to bound memory; ORT's calibrator finds "no data"
    # when the sample count is a multiple of the chunk, so pick a chunk that does not divide it.
    chunk = next(k for k in range(16, 1, -1) if len(reader) % k) if len(reader) > 1 else 16
    quantize_static(str(src), str(dst), reader, quant_format=QuantFormat.QDQ,
                    op_types_to_quantize=list(QUANTIZED_OP_TYPES), per_channel=True,
                    activation_type=QuantType.QUInt8, weight_type=QuantType.QInt8,
                    nodes_to_exclude=sorted(exclude), calibrate_method=methods[method],
                    calibration_providers=["CPUExecutionProvider"],
                    extra_options={"CalibTensorRangeSymmetric": False, "CalibMaxIntermediateOutputs": chunk,
                                   "CalibPercentile": 99.99, "WeightSymmetric": True},
                    use_external_data_format=False)


def dynamic_int8(src: Path, dst: Path, exclude: set[str]) -> None:
    """Weights INT8 per channel, activations quantized at run time: the transformer MatMuls."""
    from onnxruntime.quantization import QuantType, quantize_dynamic

    quantize_dynamic(str(src), str(dst), op_types_to_quantize=["MatMul", "Gemm"], per_channel=False,
                     weight_type=QuantType.QInt8, nodes_to_exclude=sorted(exclude))


def drop_fp16_round_trips(model: onnx.ModelProto) -> int:
    """Remove float32 -> float16 -> float32 Cast pairs in place; returns how many.

    The float16 converter casts every output of a float32-kept node to float16, also when
    the consumer is another kept node, which then casts it back: a kept float32 region is
    split by float16 round trips, and mm-scale values (or their squares) beyond 65504 turn
    into inf there. The second Cast becomes an Identity of the float32 value; the first goes
    when nothing else reads it.
    """
    fp16_cast = {n.output[0]: n for n in model.graph.node if n.op_type == "Cast"
                 and any(a.name == "to" and a.i == onnx.TensorProto.FLOAT16 for a in n.attribute)}
    dropped = 0
    for node in model.graph.node:
        if node.op_type != "Cast" or node.input[0] not in fp16_cast:
            continue
        if not any(a.name == "to" and a.i == onnx.TensorProto.FLOAT for a in node.attribute):
            continue
        first = fp16_cast[node.input[0]]
        node.op_type = "Identity"
        node.input[0] = first.input[0]
        del node.attribute[:]
        dropped += 1
    read = {i for n in model.graph.node for i in n.input} | {o.name for o in model.graph.output}
    unused = [n for n in fp16_cast.values() if n.output[0] not in read]
    for n in unused:
        model.graph.node.remove(n)
    return dropped


_NO_KERNEL = re.compile(r"Could not find an implementation for (\w+)\(")


def fp16(src: Path, dst: Path, exclude: set[str], max_tries: int = 40) -> list[str]:
    """FP16 weights and compute, float32 inputs / outputs; returns the op types kept float
    because ONNX Runtime's CPU provider has no FP16 kernel for them (found by trying)."""
    from onnxruntime.transformers.float16 import DEFAULT_OP_BLOCK_LIST, convert_float_to_float16

    blocked: list[str] = []
    for _ in range(max_tries):
        model = onnx.load(str(src))
        half = convert_float_to_float16(model, keep_io_types=True,
                                        op_block_list=list(DEFAULT_OP_BLOCK_LIST) + ["GridSample"] + blocked,
                                        node_block_list=sorted(exclude))
        drop_fp16_round_trips(half)
        onnx.save(half, str(dst))
        try:
            make_session(dst)
            return blocked
        except BundleError as err:
            match = _NO_KERNEL.search(str(err))
            if not match or match.group(1) in blocked:
                raise QuantizeError(f"{dst}: FP16 graph does not load in ONNX Runtime: {err}") from None
            blocked.append(match.group(1))
    raise QuantizeError(f"{dst}: FP16 conversion kept failing after blocking {blocked}")
