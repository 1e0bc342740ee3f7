"""device_profiles: op-count formulas, profile validation, roofline, verdicts, CLI."""
import copy
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml
from onnx import TensorProto, helper, numpy_helper

from bundle import BundleError
from device_profiles import (ProfileError, cost_bundle, cost_model, estimate_graph, graph_cost, load_all, load_profile,
                             parse_profile, profile_pipeline)
from device_profiles.__main__ import main
from device_profiles.costs import (broadcast_restarts, compiled, concat_in_place, fold_input_scale, fuse_depthwise_pointwise,
                                   fuse_elementwise, fuse_residual)
from device_profiles.profiler import format_report, node_time_s
from device_profiles.schema import OPERATOR_DIR, PROFILE_DIR

ROOT = Path(__file__).resolve().parents[1]


def one_node(op, inputs, output, inits=(), **attrs):
    """A one-node model: inputs [(name, dtype, shape)], output (name, dtype, shape)."""
    node = helper.make_node(op, [i[0] for i in inputs] + [t.name for t in inits], [output[0]], **attrs)
    g = helper.make_graph([node], "t", [helper.make_tensor_value_info(*i) for i in inputs],
                          [helper.make_tensor_value_info(*output)], list(inits))
    return helper.make_model(g, opset_imports=[helper.make_opsetid("", 17)])


def weight(name, shape, dtype=np.float32):
    return numpy_helper.from_array(np.ones(shape, dtype), name)


def test_conv_with_groups_counts():
    # x (1, 8, 10, 12), 16 filters over 8 / 4 = 2 channels each, 3x3, same padding
    m = one_node("Conv", [("x", TensorProto.FLOAT, (1, 8, 10, 12))], ("y", TensorProto.FLOAT, None),
                 [weight("w", (16, 2, 3, 3)), weight("b", (16,))], group=4, pads=[1, 1, 1, 1], kernel_shape=[3, 3])
    n = graph_cost(m).nodes[0]
    assert n.macs == 16 * 10 * 12 * (2 * 3 * 3) == 34560
    assert n.flops == 2 * 34560 + 16 * 10 * 12  # + one bias add per output
    assert n.op_class == "conv" and n.precision == "fp32"
    assert n.weight_bytes == (16 * 2 * 9 + 16) * 4
    assert n.activation_bytes == (8 * 10 * 12 + 16 * 10 * 12) * 4


def test_depthwise_and_strided_conv():
    m = one_node("Conv", [("x", TensorProto.FLOAT, (2, 8, 10, 12))], ("y", TensorProto.FLOAT, None),
                 [weight("w", (8, 1, 5, 5))], group=8, pads=[2, 2, 2, 2], strides=[2, 2], kernel_shape=[5, 5])
    n = graph_cost(m).nodes[0]
    assert n.op_class == "depthwise_conv"
    assert n.macs == 2 * 8 * 5 * 6 * 25  # output 5 x 6 at stride 2
    assert n.flops == 2 * n.macs


def test_conv_transpose_counts():
    m = one_node("ConvTranspose", [("x", TensorProto.FLOAT, (1, 4, 5, 5))], ("y", TensorProto.FLOAT, None),
                 [weight("w", (4, 6, 2, 2))], strides=[2, 2], kernel_shape=[2, 2])
    n = graph_cost(m).nodes[0]
    assert n.macs == 4 * 5 * 5 * 6 * 2 * 2  # every input pixel scatters into Cout x k x k


def test_matmul_broadcast_and_gemm():
    m = one_node("MatMul", [("a", TensorProto.FLOAT, (2, 3, 4, 5))], ("y", TensorProto.FLOAT, None),
                 [weight("b", (5, 6))])
    n = graph_cost(m).nodes[0]
    assert n.macs == 2 * 3 * 4 * 6 * 5 == 720 and n.flops == 1440 and n.op_class == "matmul"
    g = one_node("Gemm", [("a", TensorProto.FLOAT, (7, 3))], ("y", TensorProto.FLOAT, None),
                 [weight("b", (9, 3)), weight("c", (9,))], transB=1)
    n = graph_cost(g).nodes[0]
    assert n.macs == 7 * 3 * 9 and n.flops == 2 * 7 * 3 * 9 + 7 * 9


@pytest.mark.parametrize("mode,taps", [("linear", 4), ("nearest", 1)])
def test_grid_sample_counts(mode, taps):
    m = one_node("GridSample", [("x", TensorProto.FLOAT, (1, 4, 8, 8)), ("g", TensorProto.FLOAT, (1, 5, 7, 2))],
                 ("y", TensorProto.FLOAT, None), mode=mode)
    n = graph_cost(m).nodes[0]
    # taps MACs per output element (4 x 35) + 12 ops per sampling location for the tap weights
    assert n.flops == 2 * taps * (4 * 5 * 7) + 12 * 35
    assert n.op_class == "grid_sample"


def test_picking_ops_read_what_they_pick():
    """GridSample of 3 points from a 64 x 64 map reads 4 taps per output element, not the
    map; a Gather of 2 rows of a 1000-row table reads 2 rows; a small map is read whole."""
    big = one_node("GridSample", [("x", TensorProto.FLOAT, (1, 8, 64, 64)), ("g", TensorProto.FLOAT, (1, 1, 3, 2))],
                   ("y", TensorProto.FLOAT, None))
    n = graph_cost(big).nodes[0]
    assert n.activation_bytes == (4 * 8 * 3 + 3 * 2 + 8 * 3) * 4  # taps of x, the grid, the output
    small = one_node("GridSample", [("x", TensorProto.FLOAT, (1, 2, 2, 2)), ("g", TensorProto.FLOAT, (1, 4, 4, 2))],
                     ("y", TensorProto.FLOAT, None))
    assert graph_cost(small).nodes[0].activation_bytes == (8 + 32 + 32) * 4
    idx = numpy_helper.from_array(np.array([3, 7], np.int64), "i")
    gather = one_node("Gather", [("t", TensorProto.FLOAT, (1000, 16))], ("y", TensorProto.FLOAT, None), [idx])
    n = graph_cost(gather).nodes[0]
    assert n.activation_bytes == 2 * 16 * 4 * 2 and n.weight_bytes == 2 * 8  # rows read and written, indices


def test_where_selects_per_element():
    m = one_node("Where", [("c", TensorProto.BOOL, (2, 1, 5)), ("x", TensorProto.FLOAT, (2, 3, 5)),
                           ("y", TensorProto.FLOAT, (1, 3, 5))], ("z", TensorProto.FLOAT, None))
    n = graph_cost(m).nodes[0]
    assert n.op_class == "elementwise" and n.flops == 30
    assert n.activation_bytes == 10 + 30 * 4 + 15 * 4 + 30 * 4


def test_folding_and_fusion():
    """An initialiser-only Add and a Shape of a static tensor fold; Relu after Conv fuses."""
    nodes = [helper.make_node("Add", ["w0", "w1"], ["w"]),
             helper.make_node("Conv", ["x", "w"], ["c"]),
             helper.make_node("Relu", ["c"], ["r"]),
             helper.make_node("Shape", ["r"], ["s"]),
             helper.make_node("Reshape", ["r", "s"], ["y"])]
    g = helper.make_graph(nodes, "t", [helper.make_tensor_value_info("x", TensorProto.FLOAT, (1, 2, 4, 4))],
                          [helper.make_tensor_value_info("y", TensorProto.FLOAT, None)],
                          [weight("w0", (3, 2, 1, 1)), weight("w1", (3, 2, 1, 1))])
    cost = graph_cost(helper.make_model(g, opset_imports=[helper.make_opsetid("", 17)]))
    by = {n.op_type: n for n in cost.nodes}
    assert by["Add"].folded and by["Shape"].folded and by["Add"].flops == 0
    assert not by["Conv"].folded and by["Relu"].fused and by["Relu"].bytes == 0 and by["Relu"].flops == 48
    assert by["Reshape"].bytes == 0  # a view
    assert cost.total("flops") == 2 * 3 * 16 * 2 + 48


def test_residual_fusion_folds_the_add_and_its_activation_into_the_convolution():
    """fuse_residual: Conv -> Add(shortcut) -> Relu becomes one node that also reads the
    shortcut; an Add whose inputs are both still read elsewhere stays; a unit with
    `fusion: residual` charges the fused graph, and a bad value names its key."""
    nodes = [helper.make_node("Relu", ["x"], ["x0"]),
             helper.make_node("Conv", ["x0", "w"], ["c"], pads=[1, 1, 1, 1]),
             helper.make_node("Add", ["c", "x0"], ["a"]),
             helper.make_node("Relu", ["a"], ["r"]),
             helper.make_node("Conv", ["r", "w"], ["d"], pads=[1, 1, 1, 1]),
             helper.make_node("Add", ["d", "r"], ["e"]),
             helper.make_node("Mul", ["d", "e"], ["y"])]
    g = helper.make_graph(nodes, "t", [helper.make_tensor_value_info("x", TensorProto.FLOAT, (1, 8, 16, 16))],
                          [helper.make_tensor_value_info("y", TensorProto.FLOAT, (1, 8, 16, 16))], [weight("w", (8, 8, 3, 3))])
    cost = graph_cost(helper.make_model(g, opset_imports=[helper.make_opsetid("", 17)]))
    fused = fuse_residual(cost)
    tensor = 8 * 16 * 16 * 4
    (_, c1, a1, r1, c2, a2, m), (_, f1, fa1, fr1, f2, fa2, fm) = cost.nodes, fused.nodes
    assert fa1.fused and fr1.fused and fa1.bytes == fr1.bytes == 0 and fa1.flops == a1.flops
    assert f1.activation_bytes == c1.activation_bytes + tensor  # the shortcut read
    assert not fa2.fused and f2 == c2 and fm == m  # the second conv's output is read by the Mul too
    assert fused.total("flops") == cost.total("flops")
    assert fused.total("bytes") == cost.total("bytes") + tensor - a1.bytes - r1.bytes
    data = yaml.safe_load((PROFILE_DIR / "xr2_gen2.yaml").read_text())
    assert "residual" in data["compute_units"]["npu"]["fusion"]["value"]
    on, off = copy.deepcopy(data), copy.deepcopy(data)
    on["compute_units"]["npu"]["fusion"]["value"] = ["residual"]
    del off["compute_units"]["npu"]["fusion"]
    t_on, t_off = (estimate_graph(cost, parse_profile(d), "npu", "fp16").latency_s for d in (on, off))
    assert t_on == pytest.approx(estimate_graph(fused, parse_profile(off), "npu", "fp16").latency_s) and t_on < t_off
    on["compute_units"]["npu"]["fusion"]["value"] = "residual"
    with pytest.raises(ProfileError, match=r"npu\.fusion\.value: expected a list"):
        parse_profile(on)
    on["compute_units"]["npu"]["fusion"]["value"] = ["residual", "all"]
    with pytest.raises(ProfileError, match=r"npu\.fusion\.value\[1\]: 'all'"):
        parse_profile(on)


def _graph(nodes, x_shape, y_shape, inits, outputs=("y",)):
    g = helper.make_graph(nodes, "t", [helper.make_tensor_value_info("x", TensorProto.FLOAT, x_shape)],
                          [helper.make_tensor_value_info(o, TensorProto.FLOAT, y_shape) for o in outputs], inits)
    return graph_cost(helper.make_model(g, opset_imports=[helper.make_opsetid("", 17)]))


def test_a_depthwise_output_read_by_one_pointwise_convolution_stays_on_chip():
    """fuse_depthwise_pointwise: depthwise -> ReLU -> 1x1 neither writes nor reads the
    tensor between them (each keeps its FLOPs and dispatch); a depthwise output that a 3x3
    convolution reads, or that two nodes read, still goes through memory."""
    tensor = 8 * 16 * 16 * 4
    dw = helper.make_node("Conv", ["x", "wd"], ["d"], group=8, pads=[1, 1, 1, 1])
    inits = [weight("wd", (8, 1, 3, 3)), weight("wp", (8, 8, 1, 1)), weight("w3", (8, 8, 3, 3))]
    cost = _graph([dw, helper.make_node("Relu", ["d"], ["r"]), helper.make_node("Conv", ["r", "wp"], ["y"])],
                  (1, 8, 16, 16), (1, 8, 16, 16), inits)
    d, r, p = cost.nodes
    assert d.output_bytes == tensor and p.taps == 1 and d.taps == 9 and r.fused
    fd, fr, fp = fuse_depthwise_pointwise(cost).nodes
    assert (fd.activation_bytes, fp.activation_bytes) == (d.activation_bytes - tensor, p.activation_bytes - tensor)
    assert not (fd.fused or fp.fused) and fd.flops == d.flops and fp.flops == p.flops
    three = _graph([dw, helper.make_node("Conv", ["d", "w3"], ["y"], pads=[1, 1, 1, 1])], (1, 8, 16, 16),
                   (1, 8, 16, 16), inits)
    both = _graph([dw, helper.make_node("Conv", ["d", "wp"], ["p"]), helper.make_node("Add", ["p", "d"], ["y"])],
                  (1, 8, 16, 16), (1, 8, 16, 16), inits)
    shown = _graph([dw, helper.make_node("Conv", ["d", "wp"], ["y"])], (1, 8, 16, 16), (1, 8, 16, 16), inits,
                   outputs=("y", "d"))  # the depthwise output is also the graph's
    for c in (three, both, shown):
        assert fuse_depthwise_pointwise(c).nodes == c.nodes


def test_a_chain_of_elementwise_nodes_runs_as_one_kernel():
    """fuse_elementwise: SiLU after a convolution (Sigmoid, then Mul of the convolution's
    output and the Sigmoid's) reads the convolution's output once and writes once, with one
    dispatch; a chain member whose output a node outside reads still writes it."""
    tensor = 8 * 16 * 16 * 4
    inits = [weight("w", (8, 8, 1, 1))]
    silu = [helper.make_node("Conv", ["x", "w"], ["c"]), helper.make_node("Sigmoid", ["c"], ["s"]),
            helper.make_node("Mul", ["c", "s"], ["m"])]
    cost = _graph(silu + [helper.make_node("Conv", ["m", "w"], ["y"])], (1, 8, 16, 16), (1, 8, 16, 16), inits)
    c, s, m, c2 = fuse_elementwise(cost).nodes
    assert s.fused and not m.fused and m.activation_bytes == 2 * tensor and m.bytes == 2 * tensor
    assert (c, c2) == (cost.nodes[0], cost.nodes[3]) and s.flops == cost.nodes[1].flops
    assert fuse_elementwise(cost).total("bytes") == cost.total("bytes") - 3 * tensor
    leak = _graph(silu + [helper.make_node("Conv", ["s", "w"], ["t"]), helper.make_node("Add", ["m", "t"], ["y"])],
                  (1, 8, 16, 16), (1, 8, 16, 16), inits)
    fs, fm, _, add = fuse_elementwise(leak).nodes[1:5]
    # the Add reads t, which depends on the chain: it stays out; the chain reads c once and
    # writes the Sigmoid's output (t's input) and its own (the Add's)
    assert fs.fused and not add.fused and fm.activation_bytes == 3 * tensor and add == leak.nodes[4]
    # squeeze-and-excite after a SiLU: the gate's Mul reads the SiLU through a pooling branch
    se = _graph(silu + [helper.make_node("GlobalAveragePool", ["m"], ["g"]), helper.make_node("Conv", ["g", "w"], ["q"]),
                        helper.make_node("Sigmoid", ["q"], ["s2"]), helper.make_node("Mul", ["m", "s2"], ["y"])],
                (1, 8, 16, 16), (1, 8, 16, 16), inits)
    fused = fuse_elementwise(se).nodes
    assert fused[1].fused and fused[2].activation_bytes == 2 * tensor and fused[6:] == se.nodes[6:]
    # a view between is no second tensor, nor is one tensor read twice; a graph output is written
    view = _graph([helper.make_node("Conv", ["x", "w"], ["c"]), helper.make_node("Reshape", ["c", "shape"], ["r"]),
                   helper.make_node("Sigmoid", ["r"], ["s"]), helper.make_node("Mul", ["r", "s"], ["y"])],
                  (1, 8, 16, 16), (1, 8, 256), inits + [numpy_helper.from_array(np.array([1, 8, 256]), "shape")])
    assert fuse_elementwise(view).nodes[3].activation_bytes == 2 * tensor
    twice = _graph([helper.make_node("Conv", ["x", "w"], ["c"]), helper.make_node("Mul", ["c", "c"], ["m"]),
                    helper.make_node("Relu", ["m"], ["y"])], (1, 8, 16, 16), (1, 8, 16, 16), inits, outputs=("y", "m"))
    assert fuse_elementwise(twice).nodes[2].activation_bytes == 3 * tensor  # reads c once, writes m and y


def test_a_constant_scale_of_the_input_folds_into_the_convolution_and_an_offset_does_not():
    """fold_input_scale: an image scaled by a constant on its way to a convolution is read by
    the convolution (no longer a converted input, the Mul costs nothing); an image offset
    first (ImageNet's mean) stays converted, as does one the Mul hands to a non-convolution."""
    inits = [weight("w", (8, 3, 3, 3)), numpy_helper.from_array(np.array(255.0, np.float32), "k")]
    x = (1, 3, 16, 16)
    image = 3 * 16 * 16 * 4

    def first(op, then="Conv"):
        return _graph([helper.make_node(op, ["x", "k"], ["s"]),
                       helper.make_node(then, ["s", "w"] if then == "Conv" else ["s"], ["y"], **(
                           {"pads": [1, 1, 1, 1]} if then == "Conv" else {}))], x, None, inits)

    scaled = first("Mul")
    assert scaled.converted_input_bytes == scaled.scaled_input_bytes == image
    folded = fold_input_scale(scaled)
    assert folded.converted_input_bytes == 0 and folded.nodes[0].fused and folded.nodes[1] == scaled.nodes[1]
    for c in (first("Sub"), first("Mul", "Relu")):
        assert c.converted_input_bytes == image and c.scaled_input_bytes == 0 and fold_input_scale(c) == c
    # a Div into the constant (a reciprocal) and a per-pixel constant are no scale a convolution takes
    into = _graph([helper.make_node("Div", ["k", "x"], ["s"]), helper.make_node("Conv", ["s", "w"], ["y"])], x, None, inits)
    mask = _graph([helper.make_node("Mul", ["x", "m"], ["s"]), helper.make_node("Conv", ["s", "w"], ["y"])], x, None,
                  inits + [weight("m", (1, 3, 16, 16))])
    per_channel = _graph([helper.make_node("Mul", ["x", "c"], ["s"]), helper.make_node("Conv", ["s", "w"], ["y"])], x,
                         None, inits + [weight("c", (1, 3, 1, 1))])
    assert into.scaled_input_bytes == mask.scaled_input_bytes == 0 and per_channel.input_scales == (0,)
    # the QDQ form: the input's QuantizeLinear reads no node, the scale folds as in the float form
    q = [numpy_helper.from_array(np.array(0.02, np.float32), "qs"), numpy_helper.from_array(np.array(0, np.uint8), "qz")]
    qdq = _graph([helper.make_node("QuantizeLinear", ["x", "qs", "qz"], ["xq"]),
                  helper.make_node("DequantizeLinear", ["xq", "qs", "qz"], ["xd"]), helper.make_node("Mul", ["xd", "k"], ["s"]),
                  helper.make_node("QuantizeLinear", ["s", "qs", "qz"], ["sq"]),
                  helper.make_node("DequantizeLinear", ["sq", "qs", "qz"], ["sd"]),
                  helper.make_node("Conv", ["sd", "w"], ["y"], pads=[1, 1, 1, 1])], x, None, inits + q)
    folded = fold_input_scale(qdq)
    assert qdq.input_scales == (2,) and folded.nodes[2].fused and folded.converted_input_bytes == 0


def test_the_call_term_is_named_as_the_fit_names_it():
    """A unit with `call: shared` has one call term for every precision, others one per
    precision (the names `profile` looks up in the fit record's intervals)."""
    from device_profiles.fit import key_name

    cost = _graph([helper.make_node("Relu", ["x"], ["y"])], (1, 8, 4, 4), (1, 8, 4, 4), [])
    xr2, pi = load_profile("xr2_gen2"), load_profile("raspberry_pi_5")
    assert xr2.units["npu"].call == "shared" and pi.units["cpu"].call == "per_precision"
    assert key_name(("call",)) in estimate_graph(cost, xr2, "npu", "fp16").terms_s
    assert key_name(("call", "fp32")) in estimate_graph(cost, pi, "cpu", "fp32").terms_s


def test_a_float_concat_is_written_in_place_and_an_int8_one_runs():
    """concat_in_place: a float Concat moves and dispatches nothing; at int8 it requantises
    and stays; `compiled` applies a unit's fusions by name."""
    nodes = [helper.make_node("Relu", ["x"], ["a"]), helper.make_node("Sigmoid", ["x"], ["b"]),
             helper.make_node("Concat", ["a", "b"], ["y"], axis=1)]
    cost = _graph(nodes, (1, 8, 4, 4), (1, 16, 4, 4), [])
    cat = concat_in_place(cost).nodes[2]
    assert cat.fused and cat.bytes == 0 and compiled(cost, ("concat",)).nodes[2] == cat
    from device_profiles.costs import as_precision
    int8 = as_precision(cost, "int8")
    assert not concat_in_place(int8).nodes[2].fused and compiled(cost, ()).nodes == cost.nodes
    # a graph input, or one tensor twice, is copied in
    for ins in (["a", "x"], ["a", "a"]):
        copied = _graph(nodes[:2] + [helper.make_node("Concat", ins, ["y"], axis=1)], (1, 8, 4, 4), (1, 16, 4, 4), [])
        assert not concat_in_place(copied).nodes[2].fused


def test_qdq_precision_and_int8_weight_bytes():
    s = numpy_helper.from_array(np.array(0.1, np.float32), "s")
    zp = numpy_helper.from_array(np.array(128, np.uint8), "zp")
    wq = numpy_helper.from_array(np.ones((4, 3, 3, 3), np.int8), "wq")
    wzp = numpy_helper.from_array(np.array(0, np.int8), "wzp")
    nodes = [helper.make_node("QuantizeLinear", ["x", "s", "zp"], ["xq"]),
             helper.make_node("DequantizeLinear", ["xq", "s", "zp"], ["xd"]),
             helper.make_node("DequantizeLinear", ["wq", "s", "wzp"], ["wd"]),
             helper.make_node("Conv", ["xd", "wd"], ["y"], pads=[1, 1, 1, 1])]
    g = helper.make_graph(nodes, "t", [helper.make_tensor_value_info("x", TensorProto.FLOAT, (1, 3, 6, 6))],
                          [helper.make_tensor_value_info("y", TensorProto.FLOAT, None)], [s, zp, wq, wzp])
    cost = graph_cost(helper.make_model(g, opset_imports=[helper.make_opsetid("", 17)]))
    conv = cost.nodes[3]
    assert conv.precision == "int8" and cost.precision == "int8"
    assert conv.weight_bytes == 4 * 3 * 9  # the int8 tensor behind DequantizeLinear, 1 B each
    assert conv.activation_bytes == 3 * 36 + 4 * 36 * 4  # u8 input, fp32 output
    # the input's Q is the call's own conversion (as for a float graph compiled at int8), its DQ joins the conv
    assert cost.nodes[0].fused and cost.nodes[1].fused
    assert cost.nodes[2].folded  # weight DQ: constant in, folded into the int8 kernel
    # as a runtime that left the Q/DQ standing runs it: a float conv on float weights, the
    # Q and DQ kernels of their own, the weight's DQ too (the runtime did not fold it)
    run = graph_cost(helper.make_model(g, opset_imports=[helper.make_opsetid("", 17)]), as_run=True)
    assert [n.precision for n in run.nodes if n.runtime] == ["int8", "int8", "int8", "fp32"]
    assert run.nodes[2].weight_bytes == 4 * 3 * 9 + 4 + 1 and run.nodes[2].activation_bytes == 4 * 3 * 9 * 4
    assert not any(n.fused for n in run.nodes)
    # the conv reads a float weight its DQ writes at every call: activation traffic, not a weight's
    assert run.nodes[3].weight_bytes == 0 and run.nodes[3].activation_bytes == 3 * 36 * 4 + 4 * 3 * 9 * 4 + 4 * 36 * 4
    assert run.nodes[1].activation_bytes == 3 * 36 * (1 + 4) and run.nodes[1].weight_bytes == 4 + 1  # scale, zero point


@pytest.mark.parametrize("shapes, restarts", [
    (((8, 1), (8, 16)), 8),            # 8 runs of 16, one operand broadcast
    (((8, 1), (1, 16)), 16),           # an outer product: both operands restart at each of 8 runs
    (((2, 64, 4, 1), (5,)), 1024),     # 512 runs of 5, both broadcast
    (((2, 2, 3, 64), (1, 1, 1, 64)), 12),
    (((3, 4), (3, 4)), 0), (((3, 4), ()), 0), (((3, 4), (1,)), 0),  # same shape, or a single value
    (((0, 4), (1, 4)), 0), (((3, 4),), 0)])
def test_broadcast_restarts(shapes, restarts):
    assert broadcast_restarts(list(shapes)) == restarts
    if len(shapes) == 2 and 0 not in shapes[0]:  # the graph's nodes carry the count
        a, b = (helper.make_tensor_value_info(k, TensorProto.FLOAT, s) for k, s in zip("ab", shapes))
        g = helper.make_graph([helper.make_node("Mul", ["a", "b"], ["y"])], "t", [a, b],
                              [helper.make_tensor_value_info("y", TensorProto.FLOAT, None)])
        assert graph_cost(helper.make_model(g, opset_imports=[helper.make_opsetid("", 17)])).nodes[0].restarts == restarts


def host_units(field, table):
    """(the host profile's cpu unit without `field`, the unit with `field` = table, the
    profile mapping with it) for tests of one measured-apart cost."""
    d = yaml.safe_load((PROFILE_DIR / "host.yaml").read_text())
    d["compute_units"]["cpu"].pop(field, None)
    plain = parse_profile(copy.deepcopy(d), "h").units["cpu"]
    d["compute_units"]["cpu"][field] = table
    return plain, parse_profile(copy.deepcopy(d), "h").units["cpu"], d


@pytest.mark.parametrize("op, data, scale, axis, runs", [
    ("DequantizeLinear", (256, 128), (128,), 1, 256 * 128),   # a MatMul weight per column: a run per element
    ("DequantizeLinear", (16, 8, 3, 3), (16,), 0, 16),       # a conv weight per output channel
    ("DequantizeLinear", (2, 16, 5, 5), (16,), 1, 32),
    ("QuantizeLinear", (4, 6), (4,), 0, 4),
    ("DequantizeLinear", (256, 128), (), 1, 0), ("DequantizeLinear", (256, 128), (1,), 1, 0)])  # per tensor
def test_scale_runs_of_per_axis_quantisation(op, data, scale, axis, runs):
    from device_profiles.costs import scale_runs

    q = op == "QuantizeLinear"
    inits = [numpy_helper.from_array(np.full(scale, 0.1, np.float32), "s"),
             numpy_helper.from_array(np.zeros(scale, np.int8), "z")]
    x = helper.make_tensor_value_info("x", TensorProto.FLOAT if q else TensorProto.INT8, data)
    node = helper.make_node(op, ["x", "s", "z"], ["y"], axis=axis)
    g = helper.make_graph([node], "t", [x], [helper.make_tensor_value_info("y", TensorProto.INT8 if q else TensorProto.FLOAT, None)], inits)
    assert scale_runs(node, {"x": list(data), "s": list(scale)}) == runs
    assert graph_cost(helper.make_model(g, opset_imports=[helper.make_opsetid("", 17)])).nodes[0].scale_runs == runs


def test_scale_runs_are_charged_where_measured():
    """A profile's scale_run_ns adds runs x ns to a per-axis DequantizeLinear; a profile
    without it charges none; a bad value names its key."""
    inits = [numpy_helper.from_array(np.full(64, 0.1, np.float32), "s"), numpy_helper.from_array(np.zeros(64, np.int8), "z")]
    g = helper.make_graph([helper.make_node("DequantizeLinear", ["x", "s", "z"], ["y"], axis=1)], "t",
                          [helper.make_tensor_value_info("x", TensorProto.INT8, (32, 64))],
                          [helper.make_tensor_value_info("y", TensorProto.FLOAT, None)], inits)
    node = graph_cost(helper.make_model(g, opset_imports=[helper.make_opsetid("", 17)])).nodes[0]
    plain, unit, d = host_units("scale_run_ns", {"int8": {"value": 1.5, "provenance": "measured", "source": "t"}})
    assert node_time_s(node, unit, 1e10)[0] == pytest.approx(node_time_s(node, plain, 1e10)[0] + 32 * 64 * 1.5e-9)
    d["compute_units"]["cpu"]["scale_run_ns"] = {"int8": {"value": "fast", "provenance": "measured", "source": "t"}}
    with pytest.raises(ProfileError, match=r"compute_units\.cpu\.scale_run_ns\.int8"):
        parse_profile(d, "h")


def test_a_convolution_takes_at_least_its_output_positions_at_the_floor():
    """pixel_floor_ns: a convolution's time is at least output positions x floor (NCHW, and
    ONNX Runtime's NHWC kernels, whose channels are last); it does not add to a convolution
    whose work takes longer; a bad class names its key."""
    from device_profiles.costs import output_pixels

    nhwc = helper.make_node("QLinearConv", list("xabwcdef"), ["y"], domain="com.microsoft", channels_last=1)
    assert output_pixels(nhwc, {"y": [2, 8, 12, 16]}) == 2 * 8 * 12
    assert output_pixels(helper.make_node("Relu", ["x"], ["y"]), {"y": [2, 8, 12, 16]}) == 0

    def conv(cin, cout, size):
        g = helper.make_graph([helper.make_node("Conv", ["x", "w"], ["y"], pads=[1, 1, 1, 1], strides=[2, 2])], "t",
                              [helper.make_tensor_value_info("x", TensorProto.FLOAT, (1, cin, size, size))],
                              [helper.make_tensor_value_info("y", TensorProto.FLOAT, None)],
                              [numpy_helper.from_array(np.ones((cout, cin, 3, 3), np.float32), "w")])
        return graph_cost(helper.make_model(g, opset_imports=[helper.make_opsetid("", 17)])).nodes[0]

    few, many = conv(2, 4, 64), conv(256, 256, 8)
    assert few.pixels == 32 * 32 and many.pixels == 16
    plain, unit, d = host_units("pixel_floor_ns", {"fp32": {"conv": {"value": 50.0, "provenance": "measured", "source": "t"}}})
    cpu = d["compute_units"]["cpu"]
    dispatch = plain.class_dispatch("fp32", "conv").value * 1e-6 if plain.class_dispatch("fp32", "conv") else (
        plain.dispatch_us("fp32") * 1e-6)
    assert node_time_s(few, plain, 1e10)[0] < 1024 * 50e-9
    assert node_time_s(few, unit, 1e10)[0] == pytest.approx(1024 * 50e-9 + dispatch)
    assert node_time_s(many, unit, 1e10)[0] == node_time_s(many, plain, 1e10)[0]
    cpu["pixel_floor_ns"]["fp32"]["pool"] = cpu["pixel_floor_ns"]["fp32"]["conv"]
    with pytest.raises(ProfileError, match=r"compute_units\.cpu\.pixel_floor_ns\.fp32\.pool: unknown op class"):
        parse_profile(d, "h")


def test_broadcast_restarts_are_charged_where_measured():
    """A profile's broadcast_restart_ns adds restarts x ns to a node, like its dispatch; a
    profile without it charges none; a bad value names its key."""
    a, b = helper.make_tensor_value_info("a", TensorProto.FLOAT, (512, 1)), helper.make_tensor_value_info("b", TensorProto.FLOAT, (512, 8))
    g = helper.make_graph([helper.make_node("Add", ["a", "b"], ["y"])], "t", [a, b],
                          [helper.make_tensor_value_info("y", TensorProto.FLOAT, None)])
    cost = graph_cost(helper.make_model(g, opset_imports=[helper.make_opsetid("", 17)]))
    plain, unit, d = host_units("broadcast_restart_ns", {"fp32": {"value": 20.0, "provenance": "measured", "source": "t"}})
    assert node_time_s(cost.nodes[0], unit, 1e10)[0] == pytest.approx(node_time_s(cost.nodes[0], plain, 1e10)[0] + 512 * 20e-9)
    d["compute_units"]["cpu"]["broadcast_restart_ns"] = {"fp64": {"value": 20.0, "provenance": "measured", "source": "t"}}
    with pytest.raises(ProfileError, match=r"compute_units\.cpu\.broadcast_restart_ns\.fp64: unknown precision"):
        parse_profile(d, "h")


def test_class_dispatch_is_measured_apart_and_kept_by_the_fit():
    """class_dispatch_us replaces the dispatch of its class's nodes; the fit takes it as
    fixed time (no dispatch unknown for those nodes); a bad class names its key."""
    from device_profiles.fit import sample
    from device_profiles.measured import Measurement

    nodes = [helper.make_node("Conv", ["x", "w"], ["c"], pads=[1, 1, 1, 1]), helper.make_node("Relu", ["c"], ["r"]),
             helper.make_node("Add", ["r", "x"], ["y"])]
    g = helper.make_graph(nodes, "t", [helper.make_tensor_value_info("x", TensorProto.FLOAT, (1, 4, 6, 6))],
                          [helper.make_tensor_value_info("y", TensorProto.FLOAT, None)],
                          [numpy_helper.from_array(np.ones((4, 4, 3, 3), np.float32), "w")])
    cost = graph_cost(helper.make_model(g, opset_imports=[helper.make_opsetid("", 17)]))
    plain, unit, d = host_units("class_dispatch_us", {"fp32": {"conv": {"value": 5.0, "provenance": "measured", "source": "t"}}})
    cpu = d["compute_units"]["cpu"]
    conv, add = cost.nodes[0], cost.nodes[2]
    assert node_time_s(conv, unit, 1e10)[0] - node_time_s(conv, plain, 1e10)[0] == pytest.approx(
        (5.0 - plain.dispatch_us("fp32")) * 1e-6)
    assert node_time_s(add, unit, 1e10)[0] == node_time_s(add, plain, 1e10)[0]
    m = Measurement(model="t", device="d", unit="cpu", runtime="r", latency_ms=1.0, source_repo="s", source_path="p",
                    precision="fp32")
    s = sample(m, cost, unit, lambda b, p: 1e10)
    runtime = [n for n in cost.nodes if n.runtime]
    assert s.dispatch_keys[0] is None and s.fixed[0] == pytest.approx(5e-6)
    assert s.dispatch_keys[runtime.index(add)] == ("dispatch", "fp32")
    cpu["class_dispatch_us"]["fp32"]["convolution"] = cpu["class_dispatch_us"]["fp32"]["conv"]
    with pytest.raises(ProfileError, match=r"compute_units\.cpu\.class_dispatch_us\.fp32\.convolution: unknown op class"):
        parse_profile(d, "h")


def test_16bit_qdq_of_the_microsoft_domain_is_costed():
    """QNN's w8a16 QDQ uses com.microsoft Q/DQ, whose outputs ONNX's own inference leaves
    untyped: ONNX Runtime shapes and types them."""
    s = numpy_helper.from_array(np.array(0.01, np.float32), "s")
    zp = numpy_helper.from_array(np.array(32768, np.uint16), "zp")
    ms = "com.microsoft"
    nodes = [helper.make_node("QuantizeLinear", ["x", "s", "zp"], ["xq"], domain=ms),
             helper.make_node("DequantizeLinear", ["xq", "s", "zp"], ["xd"], domain=ms),
             helper.make_node("Relu", ["xd"], ["y"])]
    g = helper.make_graph(nodes, "t", [helper.make_tensor_value_info("x", TensorProto.FLOAT, (1, 3, 6, 6))],
                          [helper.make_tensor_value_info("y", TensorProto.FLOAT, None)], [s, zp])
    model = helper.make_model(g, opset_imports=[helper.make_opsetid("", 17), helper.make_opsetid(ms, 1)])
    cost = graph_cost(model)
    assert cost.nodes[0].activation_bytes == 3 * 36 * (4 + 2)  # fp32 in, u16 out
    assert cost.nodes[2].activation_bytes == 3 * 36 * 4 * 2


def test_peak_activation_from_lifetimes():
    # x (100 floats) -> a (200) -> b (50) -> y (10); x dies after a, a after b
    nodes = [helper.make_node("Tile", ["x", "r"], ["a"]), helper.make_node("Slice", ["a", "st", "en"], ["b"]),
             helper.make_node("Slice", ["b", "st", "e2"], ["y"])]
    inits = [numpy_helper.from_array(np.array([2], np.int64), "r"), numpy_helper.from_array(np.array([0], np.int64), "st"),
             numpy_helper.from_array(np.array([50], np.int64), "en"), numpy_helper.from_array(np.array([10], np.int64), "e2")]
    g = helper.make_graph(nodes, "t", [helper.make_tensor_value_info("x", TensorProto.FLOAT, (100,))],
                          [helper.make_tensor_value_info("y", TensorProto.FLOAT, None)], inits)
    cost = graph_cost(helper.make_model(g, opset_imports=[helper.make_opsetid("", 17)]))
    assert cost.peak_activation_bytes == (100 + 200) * 4  # x and a live together; later steps are smaller


def _profile_dict(name="xr2_gen2"):
    return yaml.safe_load((PROFILE_DIR / f"{name}.yaml").read_text())


def test_shipped_profiles_load_with_provenance():
    names = {p.name for p in load_all()}
    assert {"xr2_gen2", "xr2_plus_gen2", "ar1_gen1", "ar2_gen1", "apple_m2_r1", "magic_leap_2", "hololens_2",
            "jetson_orin_nano_8gb", "raspberry_pi_5", "host"} <= names
    for p in load_all():
        for f in list(p.facts.values()) + list(p.energy_per_op_pj.values()):
            assert f.provenance in ("official", "press", "estimate", "measured") and f.source
    host = load_profile("host")
    assert host.units["cpu"].peak_ops_per_s["fp32"].provenance == "measured"


@pytest.mark.parametrize("path,key", [
    (("power_budget_w",), "power_budget_w"),
    (("compute_units", "npu", "efficiency", "grid_sample"), "grid_sample"),
    (("energy", "per_byte_pj", "source"), "source"),
    (("latency_budget_ms", "provenance"), "provenance"),
])
def test_missing_field_is_named(path, key):
    d = _profile_dict()
    node = d
    for k in path[:-1]:
        node = node[k]
    del node[path[-1]]
    with pytest.raises(ProfileError, match=key):
        parse_profile(d, "bad.yaml")


def test_mistyped_fields_are_named():
    d = _profile_dict()
    d["memory_bandwidth_gb_s"]["value"] = "fast"
    with pytest.raises(ProfileError, match=r"memory_bandwidth_gb_s\.value"):
        parse_profile(d, "bad.yaml")
    d = _profile_dict()
    d["target_pose_rate_hz"]["provenance"] = "rumour"
    with pytest.raises(ProfileError, match=r"target_pose_rate_hz\.provenance"):
        parse_profile(d, "bad.yaml")
    d = _profile_dict()
    d["sustained_thermal_factor"]["value"] = 1.5
    with pytest.raises(ProfileError, match="sustained_thermal_factor"):
        parse_profile(d, "bad.yaml")
    d = _profile_dict()
    d["default_unit"]["int8"] = "dsp"
    with pytest.raises(ProfileError, match=r"default_unit\.int8"):
        parse_profile(d, "bad.yaml")
    d = _profile_dict()
    unit = next(iter(d["compute_units"]))
    d["compute_units"][unit]["schedule"] = {"value": "parallel", "provenance": "estimate", "source": "test"}
    with pytest.raises(ProfileError, match=rf"compute_units\.{unit}\.schedule\.value: 'parallel'"):
        parse_profile(d, "bad.yaml")


def test_roofline_compute_and_memory_bound():
    prof = load_profile("raspberry_pi_5")
    unit = prof.units["cpu"]
    bw = prof.fact("memory_bandwidth_gb_s") * 1e9
    m = one_node("MatMul", [("a", TensorProto.FLOAT, (256, 256))], ("y", TensorProto.FLOAT, None),
                 [weight("b", (256, 256))])
    n = graph_cost(m).nodes[0]
    t, bound = node_time_s(n, unit, bw)
    expected = max(n.flops / unit.peak_ops_per_s["fp32"].value, n.bytes / bw) / unit.eff("matmul", "fp32") + \
        unit.dispatch_overhead_us.value * 1e-6
    assert t == pytest.approx(expected) and bound == "compute"
    a = one_node("Add", [("a", TensorProto.FLOAT, (1 << 20,))], ("y", TensorProto.FLOAT, None), [weight("b", (1 << 20,))])
    n = graph_cost(a).nodes[0]
    t, bound = node_time_s(n, unit, bw)
    assert bound == "memory"
    assert t == pytest.approx(3 * 4 * (1 << 20) / bw / unit.eff("elementwise", "fp32") + unit.dispatch_overhead_us.value * 1e-6)


def test_cache_bandwidth_by_working_set():
    """A profile's cache_bandwidth gives a node the bandwidth of its working set (log-log
    between points, the ends beyond them) for the precisions it names; other traffic and
    profiles without one get memory_bandwidth_gb_s; a bad curve is named."""
    import copy

    d = yaml.safe_load((PROFILE_DIR / "raspberry_pi_5.yaml").read_text())
    dram = d["memory_bandwidth_gb_s"]["value"] * 1e9
    d["cache_bandwidth"] = {"provenance": "measured", "source": "test", "precisions": ["fp32"],
                            "points": [{"bytes": 1 << 20, "gb_s": 80.0}, {"bytes": 1 << 24, "gb_s": 20.0}]}
    prof = parse_profile(copy.deepcopy(d), "curve.yaml")
    assert prof.bandwidth_b_s(1 << 10) == pytest.approx(80e9) and prof.bandwidth_b_s(1 << 30) == pytest.approx(20e9)
    assert prof.bandwidth_b_s(1 << 22) == pytest.approx(40e9)  # halfway in log bytes: the geometric mean
    assert prof.bandwidth_b_s(1 << 22, "int8") == pytest.approx(dram)
    assert load_profile("raspberry_pi_5").bandwidth_b_s(1 << 10) == pytest.approx(dram)
    # an Add whose 1.5 MiB fits the cache runs at the cache's figure, one of 48 MiB at the DRAM end
    small = graph_cost(one_node("Add", [("a", TensorProto.FLOAT, (1 << 17,))], ("y", TensorProto.FLOAT, None),
                                [weight("b", (1 << 17,))]))
    big = graph_cost(one_node("Add", [("a", TensorProto.FLOAT, (1 << 22,))], ("y", TensorProto.FLOAT, None),
                              [weight("b", (1 << 22,))]))
    from device_profiles.profiler import estimate_graph

    unit = prof.units["cpu"]
    call = unit.call_us("fp32") * 1e-6
    t_small, t_big = (estimate_graph(c, prof, "cpu").latency_s - call for c in (small, big))
    assert t_small == pytest.approx(node_time_s(small.nodes[0], unit, prof.bandwidth_b_s(3 << 19))[0])
    assert t_big == pytest.approx(node_time_s(big.nodes[0], unit, 20e9)[0])
    for bad, key in (({"precisions": ["fp64"]}, "precisions"),
                     ({"points": [{"bytes": 2, "gb_s": 1}, {"bytes": 1, "gb_s": 1}]}, r"points\[1\]\.bytes"),
                     ({"points": [{"bytes": 2, "gb_s": -1}, {"bytes": 3, "gb_s": 1}]}, r"points\[0\]\.gb_s")):
        e = copy.deepcopy(d)
        e["cache_bandwidth"].update(bad)
        with pytest.raises(ProfileError, match=rf"bad\.yaml: cache_bandwidth\.{key}"):
            parse_profile(e, "bad.yaml")


def test_memory_efficiency_per_op_class():
    """memory_class_efficiency overrides memory_efficiency for one class's activation
    traffic at one precision; other classes keep the precision's; a bad class is named."""
    import copy

    d = yaml.safe_load((PROFILE_DIR / "raspberry_pi_5.yaml").read_text())
    unit = next(iter(d["compute_units"]))
    d["compute_units"][unit]["memory_efficiency"] = {"fp32": {"value": 0.5, "provenance": "measured", "source": "t"}}
    d["compute_units"][unit]["memory_class_efficiency"] = {
        "fp32": {"data_movement": {"value": 0.1, "provenance": "measured", "source": "t"}}}
    prof = parse_profile(copy.deepcopy(d), "classes.yaml")
    u, bw = prof.units[unit], prof.fact("memory_bandwidth_gb_s") * 1e9
    x = [("a", TensorProto.FLOAT, (1 << 20,))]
    add = graph_cost(one_node("Add", x, ("y", TensorProto.FLOAT, None), [weight("b", (1 << 20,))])).nodes[0]
    tr = graph_cost(one_node("Transpose", [("a", TensorProto.FLOAT, (1024, 1024))], ("y", TensorProto.FLOAT, None),
                             perm=[1, 0])).nodes[0]
    dispatch = u.dispatch_us("fp32") * 1e-6
    assert node_time_s(add, u, bw)[0] - dispatch == pytest.approx(add.bytes / bw / 0.5, rel=1e-6)
    assert node_time_s(tr, u, bw)[0] - dispatch == pytest.approx(tr.bytes / bw / 0.1, rel=1e-6)
    d["compute_units"][unit]["memory_class_efficiency"]["fp32"]["copy"] = {"value": 1, "provenance": "measured",
                                                                          "source": "t"}
    with pytest.raises(ProfileError, match=rf"compute_units\.{unit}\.memory_class_efficiency\.fp32\.copy: unknown"):
        parse_profile(d, "bad.yaml")


def test_onnx_runtime_convolutions_are_costed_as_convolutions():
    """The kernels ONNX Runtime puts in the graphs it runs: FusedConv (a conv with its
    activation) and NHWC QLinearConv (channels last), classed and counted as convs."""
    from device_profiles.costs import node_macs, op_class

    fused = helper.make_node("FusedConv", ["x", "w", "b"], ["y"], domain="com.microsoft", group=8,
                             activation="Relu")
    shapes = {"x": [1, 8, 16, 16], "w": [8, 1, 3, 3], "b": [8], "y": [1, 8, 16, 16]}
    assert op_class(fused, shapes) == "depthwise_conv" and node_macs(fused, shapes) == 8 * 16 * 16 * 9
    nhwc = helper.make_node("QLinearConv", ["x", "xs", "xz", "w", "ws", "wz", "ys", "yz"], ["y"],
                            domain="com.microsoft", group=32, channels_last=1)
    shapes = {"x": [1, 16, 16, 32], "w": [32, 1, 3, 3], "y": [1, 16, 16, 32]}
    assert op_class(nhwc, shapes) == "depthwise_conv" and node_macs(nhwc, shapes) == 32 * 16 * 16 * 9


def test_a_folded_node_holds_up_no_chain():
    """A Shape of a statically shaped tensor is known before run time: the Reshape that reads
    it waits for its data input only."""
    x = helper.make_tensor_value_info("x", TensorProto.FLOAT, (2, 8))
    g = helper.make_graph([helper.make_node("Relu", ["x"], ["r"]), helper.make_node("Shape", ["r"], ["s"]),
                           helper.make_node("Reshape", ["x", "s"], ["y"])], "g", [x],
                          [helper.make_tensor_value_info("y", TensorProto.FLOAT, None)])
    nodes = graph_cost(helper.make_model(g, opset_imports=[helper.make_opsetid("", 17)])).nodes
    assert [(n.op_type, n.folded, n.after) for n in nodes] == [("Relu", False, ()), ("Shape", True, ()),
                                                               ("Reshape", False, ())]


def test_dynamic_quantisation_moves_float_tensors():
    """An integer kernel that takes and gives float tensors is charged float traffic."""
    from device_profiles.costs import NodeCost

    prof = load_profile("host")
    unit = prof.units["cpu"]
    bw = prof.fact("memory_bandwidth_gb_s") * 1e9
    args = dict(op_class="matmul", precision="int8", flops=0, macs=0, weight_bytes=0, activation_bytes=1 << 20)
    dq, q = NodeCost("a", "DynamicQuantizeMatMul", **args), NodeCost("b", "QLinearMatMul", **args)
    assert (dq.traffic, q.traffic) == ("fp32", "int8")
    mem = {p: unit.memory_eff("matmul", p).value for p in ("fp32", "int8")}
    assert mem["fp32"] != mem["int8"]
    for node, p in ((dq, "fp32"), (q, "int8")):
        assert node_time_s(node, unit, bw)[0] == pytest.approx((1 << 20) / bw / mem[p] + unit.dispatch_us("int8") * 1e-6)


@pytest.fixture(scope="module")
def tiny_costs(tiny_bundle):
    return cost_bundle(tiny_bundle[0])


def test_onnx_macs_match_torch_counts(tiny_bundle, tiny_costs):
    """The backbone graph runs both views: twice model/complexity.py's per-view MACs (its
    layers; the soft-argmax after them is a few small MatMuls the torch counter leaves out)."""
    import torch  # noqa: F401  (test side only)
    from model import create_model
    from model.complexity import complexity_report

    report = complexity_report(create_model("tiny", seed=0), frames=16)
    backbone = tiny_costs["backbone"][0]
    assert sum(n.macs for n in backbone.nodes if n.name.startswith("/backbone/")) == report["modules"]["egoblaze_stereo"]["macs"]
    assert 0 < backbone.macs - report["modules"]["egoblaze_stereo"]["macs"] < 0.1 * backbone.macs
    cls = tiny_costs["classifier"][0]
    assert cls.bindings == {}  # a static window: nothing to bind
    # the ONNX count is a little higher: it also counts attention's score and value products
    # as MatMuls (about 2 T^2 D), which the torch-side counter scores differently
    assert report["modules"]["classifier"]["macs"] <= cls.macs <= 1.1 * report["modules"]["classifier"]["macs"]


def test_verdicts_flip_when_budget_below_estimate(tiny_costs):
    """PASS above the whole error band, FAIL below it, MARGINAL inside; headroom is against the
    point estimate either way."""
    prof = load_profile("jetson_orin_nano_8gb")
    base = profile_pipeline(tiny_costs, prof)
    v = {x["metric"]: x for x in base["verdicts"]}
    for metric, key in (("latency", "latency_budget_ms"), ("power", "power_budget_w"), ("memory", "ram_for_model_mb")):
        lo, hi = v[metric]["band"]
        cases = ((hi * 1.01, "PASS"), (lo * 0.99, "FAIL"), (v[metric]["value"] * 1.1, "MARGINAL" if hi > lo else "PASS"),
                 (v[metric]["value"] * 0.9, "MARGINAL" if hi > lo else "FAIL"))
        for budget, status in cases:
            got = {x["metric"]: x for x in profile_pipeline(tiny_costs, prof, overrides={key: budget})["verdicts"]}[metric]
            assert got["status"] == status, (metric, budget, got)
            assert got["headroom_pct"] == pytest.approx((budget - got["value"]) / budget * 100, rel=1e-6)
    assert v["memory"]["band"][0] == v["memory"]["band"][1]  # counted, no band
    fps = v["fps"]
    # power scales with the pose rate; pin the power budget so only the FPS verdict moves
    over = {"power_budget_w": 1e9}
    for target, status in ((fps["band"][1] * 1.01, "FAIL"), (fps["band"][0] * 0.99, "PASS"), (fps["value"], "MARGINAL")):
        got = {x["metric"]: x for x in profile_pipeline(tiny_costs, prof, overrides={**over, "target_pose_rate_hz": target})
               ["verdicts"]}["fps"]
        assert got["status"] == status


def test_duty_cycle_and_power_definition(tiny_costs):
    prof = load_profile("xr2_gen2")
    full = profile_pipeline(tiny_costs, prof)
    half = profile_pipeline(tiny_costs, prof, duty_cycle=(0.5, 0.25), classifier_stride=4)
    g = full["graphs"]
    e = 0.5 * g["backbone"]["energy_mj"] + 0.25 * g["refiner"]["energy_mj"] + g["classifier"]["energy_mj"] / 4
    assert half["pipeline"]["energy_per_frame_mj"] == pytest.approx(e)
    assert half["pipeline"]["power_w"] == pytest.approx(e * 1e-3 * prof.fact("target_pose_rate_hz"))
    assert half["pipeline"]["latency_ms"] == pytest.approx(full["pipeline"]["latency_ms"])  # a keyframe is a keyframe
    assert half["pipeline"]["fps"] > full["pipeline"]["fps"]


def test_cli_profile_json_charts_and_errors(tiny_bundle, tmp_path, capsys):
    out = tmp_path / "r.json"
    rc = main(["profile", str(tiny_bundle[0]), "--device", "raspberry_pi_5", "--duty-cycle", "0.5,0.5",
               "--json", str(out), "--charts", str(tmp_path / "charts")])
    assert rc == 0
    report = json.loads(out.read_text())
    assert [v["metric"] for v in report["verdicts"]] == ["latency", "fps", "power", "memory"]
    assert report["duty_cycle"] == {"keyframe": 0.5, "refine": 0.5}
    for png in ("latency_by_op.png", "budgets.png"):
        assert (tmp_path / "charts" / png).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    text = capsys.readouterr().out
    assert "PASS" in text or "FAIL" in text
    assert main(["profile", str(tiny_bundle[0]), "--device", "raspberry_pi_5", "--precision", "int8"]) == 2
    assert "manifest.json: variants: no int8 variant" in capsys.readouterr().err
    assert main(["profile", str(tiny_bundle[0]), "--device", "no_such_device"]) == 2
    assert "no device profile 'no_such_device'" in capsys.readouterr().err
    assert main(["list"]) == 0
    assert "jetson_orin_nano_8gb" in capsys.readouterr().out


def test_int8_variant_is_profiled_at_int8(tiny_bundle, tmp_path):
    from device_profiles.variants import make_int8_bundle

    b = make_int8_bundle(tiny_bundle[0], tmp_path / "b8", samples=2)
    costs = cost_bundle(b, "int8")
    assert costs["backbone"][0].precision == "int8" and costs["backbone"][1] == "int8/backbone.onnx"
    assert costs["backbone"][0].weight_bytes < cost_bundle(b, "fp32")["backbone"][0].weight_bytes
    rep = profile_pipeline(costs, load_profile("xr2_gen2"), precision="int8")
    assert rep["graphs"]["backbone"]["unit"] == "npu"
    # on the host each graph is costed as ONNX Runtime runs it: its integer kernels at int8,
    # no Q/DQ pair left where a QLinear kernel took it in, activations fused into convolutions
    from device_profiles.host import ort_cost

    here = cost_bundle(b, "int8", cost_fn=ort_cost)
    qdq = lambda c: sum(n.op_type in ("QuantizeLinear", "DequantizeLinear") for n in c.nodes)  # noqa: E731
    assert "QLinearConv" in {n.op_type for n in here["backbone"][0].nodes}
    assert qdq(here["backbone"][0]) < qdq(costs["backbone"][0])
    assert {n.precision for n in here["backbone"][0].nodes if n.op_type.startswith("QLinear")} == {"int8"}
    assert here["backbone"][0].macs == costs["backbone"][0].macs
    f32 = cost_bundle(b, "fp32", cost_fn=ort_cost)["backbone"][0]
    assert not {"Relu", "Sigmoid"} & {n.op_type for n in f32.nodes if n.after and f32.nodes[n.after[0]].op_type == "Conv"}
    # the host is timed on every variant at a measured precision, each under its own name
    from device_profiles.host import bundle_graphs, graph_label

    manifest = json.loads((Path(b) / "manifest.json").read_text())
    manifest["variants"]["npu_qdq"] = manifest["variants"]["int8"]
    manifest["variants"]["half"] = dict(manifest["variants"]["fp32"], precision="fp16")
    (Path(b) / "manifest.json").write_text(json.dumps(manifest))
    said = []
    labels = [graph_label(it) for it in bundle_graphs([b], log=said.append) if it["graph"] == "backbone"]
    assert labels == ["b8/fp32/backbone", "b8/int8/backbone", "b8/npu_qdq/backbone"]
    assert said and "half" in said[0]


def test_package_never_imports_torch():
    code = ("import sys, device_profiles, device_profiles.host, device_profiles.variants, device_profiles.charts, "
            "device_profiles.fit, device_profiles.zoo, device_profiles.measured, "
            "device_profiles.__main__; bad = [m for m in ('torch', 'model', 'export', 'runtime') if m in sys.modules]; "
            "sys.exit(1 if bad else 0)")
    assert subprocess.run([sys.executable, "-c", code], cwd=ROOT).returncode == 0


def test_precision_finds_the_variant_the_quantize_stage_chose():
    from device_profiles.profiler import variant_name

    manifest = {"variants": {"fp32": {"precision": "fp32"}, "int8_static": {"precision": "int8"},
                             "int8_dynamic": {"precision": "int8"}, "fp16": {"precision": "fp16"}},
                "choice": {"cpu": "int8_dynamic", "npu": None, "gpu": "fp32"}}
    assert variant_name(manifest, "int8") == "int8_dynamic"
    manifest["choice"] = {"cpu": "fp32", "npu": "int8_static", "gpu": "fp32"}
    assert variant_name(manifest, "int8") == "int8_static"
    assert variant_name(manifest, "fp16") == "fp16"
    assert variant_name(manifest, "fp32") == "fp32"
    with pytest.raises(BundleError, match="no int8 variant"):
        variant_name({"variants": {"fp32": {}}}, "int8")


def test_a_qdq_graph_costs_what_its_float_graph_costs_at_int8(tmp_path):
    """quantize_static's QDQ form of a small CNN (residual Add, depthwise then pointwise
    convolution, SiLU, Sigmoid) against the float
    graph profiled at int8: the Quantize/DequantizeLinear pairs fold into their neighbours,
    so latency and bytes agree within a few percent (they differed ~2x in bytes when an
    integer kernel's output was charged as float)."""
    import torch
    from onnxruntime.quantization import CalibrationDataReader, QuantFormat, QuantType, quantize_static
    from onnxruntime.quantization.shape_inference import quant_pre_process
    from torch import nn

    class Residual(nn.Module):
        def __init__(self, c):
            super().__init__()
            self.a, self.b, self.p = nn.Conv2d(c, c, 3, 1, 1), nn.Conv2d(c, c, 3, 1, 1, groups=c), nn.Conv2d(c, c, 1)

        def forward(self, x):
            return torch.relu(x + self.p(self.b(torch.relu(self.a(x)))))

    def block(i, o):
        return nn.Sequential(nn.Conv2d(i, o, 3, 2, 1), nn.BatchNorm2d(o), nn.ReLU())

    torch.manual_seed(0)
    net = nn.Sequential(block(3, 32), Residual(32), block(32, 64), nn.SiLU(), Residual(64), nn.Conv2d(64, 8, 1),
                        nn.Sigmoid()).eval()
    size = 128
    fp32, pre, qdq = tmp_path / "m.onnx", tmp_path / "m_pre.onnx", tmp_path / "m_qdq.onnx"
    torch.onnx.export(net, (torch.randn(1, 3, size, size),), str(fp32), opset_version=17, dynamo=False,
                      input_names=["x"], output_names=["y"])
    quant_pre_process(str(fp32), str(pre), skip_symbolic_shape=True)

    class Reader(CalibrationDataReader):
        def __init__(self):
            rng = np.random.default_rng(0)
            self.feeds = iter([{"x": rng.normal(size=(1, 3, size, size)).astype(np.float32)} for _ in range(3)])

        def get_next(self):
            return next(self.feeds, None)

    quantize_static(str(pre), str(qdq), Reader(), quant_format=QuantFormat.QDQ, per_channel=True,
                    activation_type=QuantType.QUInt8, weight_type=QuantType.QInt8)
    prof = load_profile("xr2_gen2")
    as_int8 = cost_model(fp32, precision="int8")["model"][0]
    quantized = cost_model(qdq)["model"][0]
    assert quantized.precision == "int8"
    t_float, t_qdq = (estimate_graph(c, prof, "npu", "int8").latency_s for c in (as_int8, quantized))
    assert t_qdq == pytest.approx(t_float, rel=0.05)
    # as the NPU runs them (its fusions; the QDQ form has no ReLU node, its QuantizeLinear
    # clamps instead), they move the same bytes
    npu = prof.units["npu"].fusion
    assert {"depthwise_pointwise", "elementwise"} <= set(npu)
    assert compiled(quantized, npu).total("bytes") == pytest.approx(compiled(as_int8, npu).total("bytes"), rel=0.02)
    assert compiled(as_int8, npu).total("bytes") < fuse_residual(as_int8).total("bytes")
    # a convolution reads the input in both forms (through the QDQ form's Quantize/DequantizeLinear)
    assert quantized.converted_input_bytes == as_int8.converted_input_bytes == 0


def test_nodes_a_unit_does_not_list_run_on_the_cpu_with_one_more_call_per_partition():
    """A unit's `operators`: the rest go to the CPU unit, and coming back costs the unit
    another call; the report names the partitions and the CPU's nodes."""
    from device_profiles.profiler import unit_precision

    x = helper.make_tensor_value_info("x", TensorProto.FLOAT, [1, 8, 32, 32])
    y = helper.make_tensor_value_info("y", TensorProto.FLOAT, [1, 8, 32, 32])
    w = numpy_helper.from_array(np.full((8, 8, 3, 3), 0.01, np.float32), "w")
    nodes = [helper.make_node("Conv", ["x", "w"], ["a"], name="c1", pads=[1, 1, 1, 1]),
             helper.make_node("Sigmoid", ["a"], ["b"], name="s"),
             helper.make_node("Conv", ["b", "w"], ["c"], name="c2", pads=[1, 1, 1, 1]),
             helper.make_node("Relu", ["c"], ["y"], name="r")]
    model = helper.make_model(helper.make_graph(nodes, "g", [x], [y], initializer=[w]),
                              opset_imports=[helper.make_opsetid("", 17)])
    cost = graph_cost(model)
    data = yaml.safe_load((PROFILE_DIR / "xr2_gen2.yaml").read_text())
    npu = data["compute_units"]["npu"]
    assert npu["operators"] == "qnn_ep"  # a shared list, device_profiles/operators/qnn_ep.yaml
    qnn = yaml.safe_load((OPERATOR_DIR / "qnn_ep.yaml").read_text())["ops"]
    npu["operators"] = {"source": "test", "ops": sorted(set(qnn) - {"Sigmoid"})}
    cut = parse_profile(data, "cut.yaml")
    whole = load_profile("xr2_gen2")
    a, b = (estimate_graph(cost, p, "npu", "fp16") for p in (whole, cut))
    assert (a.partitions, a.cpu_nodes) == (1, {}) and (b.partitions, b.cpu_nodes) == (2, {"Sigmoid": 1})
    sig = next(n for n in cost.nodes if n.op_type == "Sigmoid")
    on = {}
    for name, unit in (("npu", cut.units["npu"]), ("cpu", cut.cpu_unit)):
        on[name] = node_time_s(sig, unit, cut.bandwidth_b_s(sig.bytes, unit_precision(unit, sig.traffic)))[0]
    call = cut.units["npu"].call_us("fp16") * 1e-6
    assert b.latency_s - a.latency_s == pytest.approx(on["cpu"] - on["npu"] + call, rel=1e-6)
    report = profile_pipeline({"model": (cost, "g.onnx")}, cut, unit="npu", precision="fp16")
    assert report["graphs"]["model"]["partitions"] == 2 and report["graphs"]["model"]["cpu_nodes"] == {"Sigmoid": 1}
    assert "on the CPU: Sigmoid x1" in format_report(report)
    data["compute_units"]["npu"]["operators"] = {"ops": ["Conv"]}
    with pytest.raises(ProfileError, match=r"compute_units\.npu\.operators: expected"):
        parse_profile(data, "bad.yaml")
    data["compute_units"]["npu"]["operators"] = "qnn"
    with pytest.raises(ProfileError, match=r"no operator list 'qnn' \(known: coreml_mlprogram, qnn_ep\)"):
        parse_profile(data, "bad.yaml")
