"""Building static QDQ graphs: the shared calibration (ranges as ONNX Runtime's MinMax finds
them), the 8-bit noise ranking, mixed 8/16-bit activations, 7-bit weights, the QNN
configuration; small hand-made graphs, no bundle."""
import numpy as np
import onnx
import onnxruntime as ort
import pytest
from onnx import TensorProto, helper, numpy_helper

from quantize import variants as V
from quantize.calib import FeedReader
from quantize.core import variant_names
from quantize.errors import QuantizeError


def _net(path):
    """x (1, 2, 8, 8) -> Conv 3x3 (4 ch) -> Relu -> Conv 1x1 (4 ch) -> Add x-broadcast mean -> y."""
    rng = np.random.default_rng(0)
    w1 = rng.normal(0, 0.5, (4, 2, 3, 3)).astype(np.float32)
    w1[1] *= 0.01  # a weak channel: per-channel scaling spreads it over the full range
    w2 = rng.normal(0, 0.5, (4, 4, 1, 1)).astype(np.float32)
    nodes = [helper.make_node("Conv", ["x", "w1", "b1"], ["c1"], name="conv1", pads=[1, 1, 1, 1]),
             helper.make_node("Relu", ["c1"], ["r1"], name="relu1"),
             helper.make_node("Conv", ["r1", "w2"], ["c2"], name="conv2"),
             helper.make_node("ReduceMean", ["x"], ["m"], name="mean", keepdims=1, axes=[1]),
             helper.make_node("Add", ["c2", "m"], ["y"], name="add")]
    graph = helper.make_graph(nodes, "net", [helper.make_tensor_value_info("x", TensorProto.FLOAT, [1, 2, 8, 8])],
                              [helper.make_tensor_value_info("y", TensorProto.FLOAT, [1, 4, 8, 8])],
                              [numpy_helper.from_array(w1, "w1"), numpy_helper.from_array(np.ones(4, np.float32), "b1"),
                               numpy_helper.from_array(w2, "w2")])
    onnx.save(helper.make_model(graph, opset_imports=[helper.make_opsetid("", 17)]), str(path))
    return path


def _feeds(n=6):
    rng = np.random.default_rng(1)
    return [{"x": (rng.random((1, 2, 8, 8)) * (rng.random((1, 2, 8, 8)) < 0.1) * 3).astype(np.float32)}
            for _ in range(n)]


def _run(path, feed):
    return ort.InferenceSession(str(path), providers=["CPUExecutionProvider"]).run(None, feed)[0]


def _qtypes(path):
    """Activation tensor -> the element type its QuantizeLinear produces."""
    m = onnx.load(str(path))
    init = {i.name: i for i in m.graph.initializer}
    return {n.input[0]: init[n.input[2]].data_type for n in m.graph.node
            if n.op_type == "QuantizeLinear" and n.input[0] not in init}


def test_shared_calibration_matches_onnx_runtime_minmax(tmp_path):
    from onnxruntime.quantization import CalibrationMethod, create_calibrator

    src = _net(tmp_path / "net.onnx")
    feeds = _feeds()
    cal = V.Calibration(onnx.load(str(src)), FeedReader("net", feeds, ["x"], progress=False), "minmax",
                        tmp_path / "cal.json")
    calibrator = create_calibrator(str(src), calibrate_method=CalibrationMethod.MinMax,
                                   augmented_model_path=str(tmp_path / "aug.onnx"))
    calibrator.collect_data(FeedReader("net", feeds, ["x"], progress=False))
    theirs = calibrator.compute_data()
    for name in ("x", "c1", "r1", "c2", "m", "y"):
        lo, hi = (float(np.asarray(v).ravel()[0]) for v in theirs[name].range_value)
        assert cal.stats[name][:2] == pytest.approx((lo, hi), abs=1e-6), name
    # the graph quantized from the shared cache equals one quantized by ONNX Runtime's own calibration
    V.static_int8(src, tmp_path / "a.onnx", cal, set())
    assert cal.cache.is_file()
    from onnxruntime.quantization import QuantFormat, QuantType, quantize_static
    quantize_static(str(src), str(tmp_path / "b.onnx"), FeedReader("net", feeds, ["x"], progress=False),
                    quant_format=QuantFormat.QDQ, per_channel=True, reduce_range=True,
                    activation_type=QuantType.QUInt8, weight_type=QuantType.QInt8,
                    extra_options={"WeightSymmetric": True})
    np.testing.assert_array_equal(_run(tmp_path / "a.onnx", feeds[0]), _run(tmp_path / "b.onnx", feeds[0]))


def test_noise_ranking_by_hand(tmp_path):
    src = _net(tmp_path / "net.onnx")
    cal = V.Calibration(onnx.load(str(src)), FeedReader("net", _feeds(), ["x"], progress=False), "minmax",
                        tmp_path / "cal.json")
    ranking = dict(cal.noise_ranking(["x", "r1", "nope"]))
    lo, hi, sq, n = cal.stats["x"]
    assert lo == 0.0 and set(ranking) == {"x", "r1"}
    assert ranking["x"] == pytest.approx(hi / 255 / np.sqrt(12) / np.sqrt(sq / n))
    # x is sparse (90 % zeros): its typical value is far below its range, so 8 bits hurt it most
    assert ranking["x"] > ranking["r1"]


def test_static_qdq_mixed_16_bit_activations_and_7_bit_weights(tmp_path):
    src = _net(tmp_path / "net.onnx")
    feeds = _feeds()
    cal = V.Calibration(onnx.load(str(src)), FeedReader("net", feeds, ["x"], progress=False), "minmax",
                        tmp_path / "cal.json")
    V.static_int8(src, tmp_path / "mixed.onnx", cal, set(), {"r1"})
    types = _qtypes(tmp_path / "mixed.onnx")
    assert types["r1"] == TensorProto.UINT16 and types["x"] == TensorProto.UINT8
    assert "m" in types  # every op quantized, not only Conv / MatMul / Gemm
    m = onnx.load(str(tmp_path / "mixed.onnx"))
    weights = [numpy_helper.to_array(i) for i in m.graph.initializer if i.data_type == TensorProto.INT8]
    assert weights and max(int(np.abs(w).max()) for w in weights) <= 64  # 7-bit range
    V.static_int8(src, tmp_path / "w8a16.onnx", cal, set(), activation="u16")
    assert set(_qtypes(tmp_path / "w8a16.onnx").values()) == {TensorProto.UINT16}
    want = _run(src, feeds[0])
    err8 = np.abs(_run(tmp_path / "mixed.onnx", feeds[0]) - want).max()
    err16 = np.abs(_run(tmp_path / "w8a16.onnx", feeds[0]) - want).max()
    assert err16 < err8 and err16 < 0.05 * np.abs(want).max()
    # excluded nodes stay float
    V.static_int8(src, tmp_path / "ex.onnx", cal, {"add"})
    assert "y" not in _qtypes(tmp_path / "ex.onnx")


@pytest.mark.skipif(not V.qnn_available(), reason="this ONNX Runtime has no QNN quantization configuration")
def test_qnn_configuration_runs_on_the_cpu_provider(tmp_path):
    src = _net(tmp_path / "net.onnx")
    feeds = _feeds()
    cal = V.Calibration(onnx.load(str(src)), FeedReader("net", feeds, ["x"], progress=False), "minmax",
                        tmp_path / "cal.json")
    V.qnn_qdq(src, tmp_path / "qnn.onnx", cal, set())
    types = _qtypes(tmp_path / "qnn.onnx")
    assert types and set(types.values()) == {TensorProto.UINT16}
    want = _run(src, feeds[0])
    assert np.abs(_run(tmp_path / "qnn.onnx", feeds[0]) - want).max() < 0.05 * np.abs(want).max()


def test_precision_lists():
    assert variant_names("int8") == ["int8_static", "int8_dynamic"]
    assert variant_names("fp16,int8,fp16") == ["fp16", "int8_static", "int8_dynamic"]
    assert "npu_qdq" in variant_names("all") or not V.qnn_available()
    with pytest.raises(QuantizeError, match="'int4' is not one of"):
        variant_names("int8,int4")
