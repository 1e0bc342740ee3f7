"""Building quantized graphs: pre-processing, the operations kept float, static / dynamic INT8, FP16.

Kept float on purpose, whatever the precision:
- bilinear sampling at sub-pixel positions (GridSample, which has no INT8 kernel in ONNX
  Runtime, or the two MatMuls that replace it in exported graphs, `/refiner/sample/`);
- everything outside the graph's own module scope (`/backbone/...`, `/refiner/...`,
  `/classifier/...`): the soft-argmax in the backbone graph, the undistortion and
  triangulation in the refiner graph, where 8 bits over a metre-sized range would cost
  millimetres before the network sees anything;
- in the refiner, MatMuls between two activations outside attention blocks (moving the
  current 3D estimate through the rig to sample the views), for the same reason;
- for FP16 also the refiner's top-level arithmetic on mm values (squares overflow FP16).
Static INT8 quantizes every operation ONNX Runtime's QDQ quantizer knows (the graph is
integer from input to output but for the nodes above); dynamic INT8 only MatMul and Gemm.
FP16: ONNX Runtime's float16 converter puts a float32 -> float16 -> float32 Cast pair
between two adjacent kept nodes, so values of a kept float32 region beyond 65504 (squared
mm distances in the triangulation) still overflowed to inf; `drop_fp16_round_trips` removes
those pairs, which is what makes the FP16 refiner finite.
"""
from __future__ import annotations

import re
from pathlib import Path

import numpy as np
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
        if node.op_type == "GridSample" or node.name.startswith("/refiner/sample/"):
            kept[node.name] = "bilinear sampling at sub-pixel positions (GridSample, or its MatMul form)"
        elif not node.name.startswith(scope):
            kept[node.name] = {"backbone": "soft-argmax (heatmap -> px coordinates)",
                               "refiner": "undistortion + triangulation (px -> mm)"}.get(graph, "outside the network")
        elif (graph == "refiner" and node.op_type == "MatMul" and "attn" not in node.name
              and not any(i in consts for i in node.input)):
            kept[node.name] = "rig transform of the 3D estimate (mm)"
        elif precision == "fp16" and graph == "refiner" and _TOP_LEVEL.match(node.name):
            kept[node.name] = "refiner pose arithmetic in mm (beyond FP16 range)"
    return kept


def is_pose_arithmetic(node: onnx.NodeProto, graph: str) -> bool:
    """The refiner's own top-level arithmetic (pose normalisation, the refinement steps'
    updates, projection maths): mm-scale values."""
    return graph == "refiner" and bool(_TOP_LEVEL.match(node.name))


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


_METHODS = {"minmax": "MinMax", "entropy": "Entropy", "percentile": "Percentile"}


def _float_tensor_names(model: onnx.ModelProto) -> list[str]:
    """Graph inputs and node outputs (Constant ones too) of float type: every tensor a QDQ
    quantizer may need a range for."""
    inferred = onnx.shape_inference.infer_shapes(model)
    types = {v.name: v.type.tensor_type.elem_type
             for v in list(inferred.graph.value_info) + list(inferred.graph.output) + list(inferred.graph.input)}
    weights = {i.name for i in model.graph.initializer}
    names = [i.name for i in model.graph.input]
    names += [o for n in model.graph.node for o in n.output if o]
    return [t for t in dict.fromkeys(names) if t not in weights and types.get(t) == onnx.TensorProto.FLOAT]


class Calibration:
    """The calibration of one graph, made once and shared by every build of every variant.

    For MinMax the ranges come from one run of the graph with every float tensor exposed,
    written as ONNX Runtime's calibration cache (quantize_static's calibration_cache_path):
    ONNX Runtime's own MinMax calibrator gives the same ranges but inserts its ReduceMin /
    ReduceMax nodes in time quadratic in the graph size (40 s for the tiny refiner's 2,705
    nodes, every tensor). Entropy and Percentile come from ONNX Runtime's histogram
    calibrator, run once into the same cache. The same run gives each tensor's RMS for `noise_ranking`."""

    def __init__(self, model: onnx.ModelProto, reader, method: str, cache: Path):
        from onnxruntime.quantization import CalibrationMethod

        if method not in _METHODS:
            raise QuantizeError(f"--calibration-method: {method!r} is not one of {', '.join(METHODS)}")
        self.model, self.reader, self.method, self.cache = model, reader, method, Path(cache)
        self.calibrate_method = getattr(CalibrationMethod, _METHODS[method])
        self.stats = self._run()
        if method == "minmax":
            self._write_minmax()
        else:
            self._write_histogram()

    def _run(self) -> dict:
        """tensor -> (min, max, sum of squares, count) over the reader's samples."""
        import numpy as np

        from bundle import make_session

        m = onnx.ModelProto()
        m.CopyFrom(self.model)
        names = _float_tensor_names(m)
        existing = {o.name for o in m.graph.output}
        for t in names:
            if t not in existing:
                m.graph.output.append(onnx.ValueInfoProto(name=t))
        sess = make_session(m.SerializeToString(), optimize=False)
        stats = {}
        for f in self.reader.feeds:
            for t, v in zip(names, sess.run(names, f)):
                v = np.asarray(v)
                if not v.size:
                    continue
                lo, hi = float(v.min()), float(v.max())
                sq = float(np.square(v, dtype=np.float64).sum())
                if t in stats:
                    a, b, c, d = stats[t]
                    stats[t] = (min(a, lo), max(b, hi), c + sq, d + v.size)
                else:
                    stats[t] = (lo, hi, sq, v.size)
        return stats

    def _write_minmax(self) -> None:
        import numpy as np
        from onnxruntime.quantization.calibrate import (
            TensorData,
            TensorsData,
            save_tensors_data,
        )

        data = {t: TensorData(lowest=np.array(lo, np.float32), highest=np.array(hi, np.float32))
                for t, (lo, hi, _, _) in self.stats.items()}
        save_tensors_data(TensorsData(self.calibrate_method, data), self.cache)

    def _write_histogram(self) -> None:
        """Entropy / Percentile ranges from ONNX Runtime's histogram calibrator, run once.
        quantize_static would build it with 128 histogram bins for 128 quantized bins, which
        leaves Entropy no threshold to choose (its ranges came out equal to MinMax's on the
        demo backbone); 2048 bins here, as TensorRT uses."""
        import tempfile

        from onnxruntime.quantization.calibrate import (
            create_calibrator,
            save_tensors_data,
        )

        with tempfile.TemporaryDirectory(prefix="quantize-calibration-") as tmp:
            src = Path(tmp) / "model.onnx"
            onnx.save(self.model, str(src))
            calibrator = create_calibrator(str(src), None, augmented_model_path=str(Path(tmp) / "augmented.onnx"),
                                           calibrate_method=self.calibrate_method, providers=["CPUExecutionProvider"],
                                           extra_options={"symmetric": False, "num_bins": 2048,
                                                          "num_quantized_bins": 128, "percentile": 99.99})
            self.reader.rewind()
            calibrator.collect_data(self.reader)
            save_tensors_data(calibrator.compute_data(), self.cache)

    def arguments(self) -> dict:
        """quantize_static keyword arguments: the reader (rewound), method and cache."""
        self.reader.rewind()
        return {"calibration_data_reader": self.reader, "calibrate_method": self.calibrate_method,
                "calibration_cache_path": str(self.cache)}

    def noise_ranking(self, tensors) -> list[tuple[str, float]]:
        """Activation tensors ranked by their 8-bit noise-to-signal ratio on the calibration
        samples: the step of an unsigned 8-bit grid over the tensor's [min, max] (with 0), as
        noise (step / sqrt(12)), over the tensor's RMS. The tensors 8 bits hurt most first:
        a wide range with small typical values (sparse event input gives exactly that)."""
        rows = []
        for t in tensors:
            if t not in self.stats:
                continue
            lo, hi, sq, n = self.stats[t]
            rms = (sq / max(n, 1)) ** 0.5
            rows.append((t, (max(hi, 0.0) - min(lo, 0.0)) / 255.0 / 12 ** 0.5 / max(rms, 1e-12)))
        rows.sort(key=lambda r: r[1], reverse=True)
        return rows


def static_int8(src: Path, dst: Path, calibration: Calibration, exclude: set[str], wide=(), *,
                activation: str = "u8", all_ops: bool = True, per_channel: bool = True,
                reduce_range: bool = True) -> None:
    """Static QDQ: signed INT8 weights (per channel, symmetric), unsigned INT8 activations, and
    unsigned INT16 on the `wide` activation tensors (every activation with activation="u16":
    W8A16). all_ops quantizes every operation ONNX Runtime's QDQ quantizer knows (Add, Mul,
    Relu, MaxPool, Resize, Sigmoid, Softmax, LayerNormalization, ...: the graph is integer
    from input to output but for the `exclude`d nodes); otherwise only Conv, MatMul and Gemm.

    reduce_range keeps weights in 7 bits: ONNX Runtime's x86 U8S8 kernels without VNNI
    (AVX2) add pairs of u8 x s8 products in 16 bits, which saturate once per-channel scaling
    spreads a weight channel over the full +-127 (measured: the demo backbone's
    stages.0.0/pw Conv broke its mask, +600 mm MPJPE, at full range; correct at 7 bits, and
    with optimizations off). NPUs and the 16-bit parts compute in wider accumulators."""
    from onnxruntime.quantization import QuantFormat, QuantType, quantize_static

    act = {"u8": QuantType.QUInt8, "u16": QuantType.QUInt16}[activation]
    extra = {"CalibTensorRangeSymmetric": False, "CalibPercentile": 99.99, "WeightSymmetric": True}
    if wide and activation == "u8":
        extra["TensorQuantOverrides"] = {t: [{"quant_type": QuantType.QUInt16}] for t in sorted(wide)}
    quantize_static(str(src), str(dst), quant_format=QuantFormat.QDQ,
                    op_types_to_quantize=None if all_ops else list(QUANTIZED_OP_TYPES), per_channel=per_channel,
                    reduce_range=reduce_range, activation_type=act, weight_type=QuantType.QInt8,
                    nodes_to_exclude=sorted(exclude), calibration_providers=["CPUExecutionProvider"],
                    extra_options=extra, use_external_data_format=False, **calibration.arguments())


def qnn_available() -> bool:
    """Whether this ONNX Runtime build ships the QNN quantization configuration."""
    try:
        from onnxruntime.quantization.execution_providers.qnn import get_qnn_qdq_config  # noqa: F401
    except ImportError:
        return False
    return True


def qnn_qdq(src: Path, dst: Path, calibration: Calibration, exclude: set[str], wide=(), *,
            activation: str = "u16") -> None:
    """QDQ as ONNX Runtime's own QNN configuration makes it (`get_qnn_qdq_config`: every op
    quantized, the overrides QNN's HTP needs, 16-bit Q/DQ in the com.microsoft domain below
    opset 21): unsigned 8-bit per-channel weights and, by default, unsigned 16-bit
    activations (QNN's "w8a16"); activation="u8" gives w8a8 with the `wide` tensors 16-bit
    (the configuration inserts the type conversions a mixed graph needs). The configuration
    is applied as `quantize` would, with the shared calibration cache."""
    from onnxruntime.quantization import QuantType, quantize_static
    from onnxruntime.quantization.execution_providers.qnn import get_qnn_qdq_config

    act = {"u8": QuantType.QUInt8, "u16": QuantType.QUInt16}[activation]
    overrides = {t: [{"quant_type": QuantType.QUInt16}] for t in sorted(wide)} if wide and activation == "u8" else None
    args = calibration.arguments()
    c = get_qnn_qdq_config(str(src), args.pop("calibration_data_reader"), calibrate_method=args.pop("calibrate_method"),
                           activation_type=act, weight_type=QuantType.QUInt8, per_channel=True,
                           init_overrides=overrides, calibration_providers=["CPUExecutionProvider"],
                           nodes_to_exclude=sorted(exclude))
    quantize_static(str(src), str(dst), c.calibration_data_reader, calibrate_method=c.calibrate_method,
                    quant_format=c.quant_format, activation_type=c.activation_type, weight_type=c.weight_type,
                    op_types_to_quantize=c.op_types_to_quantize, nodes_to_quantize=c.nodes_to_quantize,
                    nodes_to_exclude=c.nodes_to_exclude, per_channel=c.per_channel, reduce_range=c.reduce_range,
                    use_external_data_format=False, calibration_providers=c.calibration_providers,
                    extra_options=c.extra_options, **args)


def activation_bits(quantized: onnx.ModelProto) -> dict[str, int]:
    """Activation tensor -> bits (8 / 16) of the QuantizeLinear that quantizes it in a QDQ graph
    (weights excluded)."""
    consts = _initializer_names(quantized)
    zero_points = {i.name: i.data_type for i in quantized.graph.initializer}
    bits = {onnx.TensorProto.UINT8: 8, onnx.TensorProto.INT8: 8, onnx.TensorProto.UINT16: 16,
            onnx.TensorProto.INT16: 16}
    out = {}
    for n in quantized.graph.node:
        if n.op_type == "QuantizeLinear" and n.input[0] not in consts and len(n.input) > 2:
            out.setdefault(n.input[0], bits.get(zero_points.get(n.input[2]), 0))
    return out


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


def _empty_resize_inputs_as_float32(model: onnx.ModelProto) -> None:
    """Resize's roi / scales given as empty tensors (export.portable) come out of the float16
    converter as a Cast of an empty float16 tensor, which ONNX Runtime's shape inference
    takes for scales given beside sizes: point them back at an empty float32 tensor."""
    g = model.graph
    empty = {i.name for i in g.initializer if 0 in i.dims}
    casts = {n.output[0]: n.input[0] for n in g.node if n.op_type == "Cast"}
    name = "resize_empty_float32"
    for node in g.node:
        if node.op_type != "Resize":
            continue
        for k in (1, 2):
            if k < len(node.input) and (node.input[k] in empty or casts.get(node.input[k]) in empty):
                node.input[k] = name
    if any(name in n.input for n in g.node) and name not in {i.name for i in g.initializer}:
        g.initializer.append(onnx.numpy_helper.from_array(np.zeros(0, np.float32), name))


def fp16(src: Path, dst: Path, exclude: set[str], max_tries: int = 40) -> list[str]:
    """FP16 weights and compute, float32 inputs / outputs; returns the op types kept float
    because ONNX Runtime's CPU provider has no FP16 kernel for them (found by trying)."""
    from onnxruntime.transformers.float16 import (
        DEFAULT_OP_BLOCK_LIST,
        convert_float_to_float16,
    )

    blocked: list[str] = []
    for _ in range(max_tries):
        model = onnx.load(str(src))
        half = convert_float_to_float16(model, keep_io_types=True,
                                        op_block_list=list(DEFAULT_OP_BLOCK_LIST) + ["GridSample", "Softmax"] + blocked,
                                        node_block_list=sorted(exclude))
        drop_fp16_round_trips(half)
        _empty_resize_inputs_as_float32(half)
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
