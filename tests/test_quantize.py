"""Quantization: gated INT8 variants of the tiny bundle, their conformance, the gate, the diagnosis."""
import json
import shutil
import subprocess
import sys

import numpy as np
import onnx
import pytest
from onnx import TensorProto, helper, numpy_helper

from bundle import read_manifest, write_manifest
from quantize import CalibrationDataError, Gate, Options, quantize_bundle
from quantize.calib import FeedReader
from quantize.diagnose import blame
from runtime.conformance import run_conformance

LOOSE = Gate(max_mpjpe_increase_mm=1e6, max_top1_drop=100.0)  # random tiny weights: accuracy is meaningless
FP32_FILES = ("backbone.onnx", "refiner.onnx", "classifier.onnx", "conformance/backbone.npz",
              "conformance/refiner.npz", "conformance/classifier.npz", "calibration.yaml")


@pytest.fixture(scope="module")
def quantized(tiny_bundle, tiny_dataset, tmp_path_factory):
    src, _ = tiny_bundle
    out = tmp_path_factory.mktemp("q") / "bundle"
    shutil.copytree(src, out)
    options = Options(precision="int8", data=str(tiny_dataset), calibration_sequences=2, gate_sequences=2,
                      gate=LOOSE, runs=50, warmup=2, workers=1, progress=False)
    manifest = quantize_bundle(out, options, log=lambda *_: None)
    return out, manifest


def test_int8_variants_pass_their_own_conformance_and_verify(quantized):
    from bundle import verify

    out, manifest = quantized
    verify(out)  # every new file listed with its sha256
    rows = run_conformance(out)
    by_variant = {}
    for r in rows:
        by_variant.setdefault(r.variant, []).append(r)
    assert set(by_variant) == {"fp32", "int8_static", "int8_dynamic"}
    assert all(r.passed for r in rows), [r for r in rows if not r.passed]
    assert {r.graph for r in by_variant["int8_static"]} == {"int8_static/backbone", "int8_static/refiner",
                                                            "int8_static/classifier"}
    # the variant graphs really are INT8
    ops = {n.op_type for n in onnx.load(str(out / "int8_static" / "backbone.onnx")).graph.node}
    assert {"QuantizeLinear", "DequantizeLinear"} <= ops
    dyn_ops = {n.op_type for n in onnx.load(str(out / "int8_dynamic" / "classifier.onnx")).graph.node}
    assert dyn_ops & {"DynamicQuantizeLinear", "MatMulInteger", "DynamicQuantizeMatMul"}


def test_variant_conformance_catches_a_changed_output(quantized, tmp_path):
    out, manifest = quantized
    b = tmp_path / "b"
    shutil.copytree(out, b)
    rel = manifest["variants"]["int8_static"]["graphs"]["refiner"]["conformance"]["file"]
    with np.load(b / rel) as z:
        arrays = {k: z[k] for k in z.files}
    arrays["out.joints_3d"] = arrays["out.joints_3d"] + 1.0  # 1 mm, beyond the 0.05 mm tolerance
    np.savez_compressed(b / rel, **arrays)
    # Re-hashed, as a bundle whose vectors were rewritten on purpose would be.
    write_manifest(b, read_manifest(b))
    failed = [r for r in run_conformance(b) if not r.passed]
    assert [(r.graph, r.output) for r in failed] == [("int8_static/refiner", "joints_3d")]
    cli = subprocess.run([sys.executable, "-m", "runtime", "conformance", str(b)], capture_output=True, text=True)
    assert cli.returncode == 1 and "int8_static/refiner" in cli.stdout
    assert all(r.passed for r in run_conformance(b, variants=False))  # FP32 behaviour unchanged


def test_fp32_graphs_unchanged_byte_for_byte(tiny_bundle, quantized):
    src, original = tiny_bundle
    out, manifest = quantized
    for rel in FP32_FILES:
        assert (out / rel).read_bytes() == (src / rel).read_bytes(), rel
        assert manifest["files"][rel] == original["files"][rel]
    assert manifest["graphs"] == original["graphs"]


def test_manifest_records_variants_gate_kept_float_and_latency(quantized):
    out, manifest = quantized
    q = manifest["quantization"]
    assert q["gate"]["sequences"] == 2 and q["gate"]["of_sequences"] == 6 and q["calibration"]["sequences"] == 2
    assert q["gate"]["looks"] == [2, 4, 6] and q["gate"]["confidence"] == 0.95 and len(q["gate"]["sequence_names"]) == 2
    assert q["calibration"]["samples"]["backbone"] > 0
    fp32_p50 = q["fp32"]["latency_ms"]["frame"]["p50"]
    for name in ("int8_static", "int8_dynamic"):
        v = manifest["variants"][name]
        assert set(v["graphs"]) == {"backbone", "refiner", "classifier"}
        assert v["size_bytes"] == sum((out / g["file"]).stat().st_size for g in v["graphs"].values())
        refiner_kept = v["graphs"]["refiner"]["kept_float"]
        assert any("bilinear sampling" in reason for reason in refiner_kept)
        assert any("triangulation" in reason for reason in refiner_kept)
        assert any("soft-argmax" in reason for reason in v["graphs"]["backbone"]["kept_float"])
        assert v["graphs"]["backbone"]["precision"] == "int8"
        assert all(g["sha256"] == manifest["files"][g["file"]] for g in v["graphs"].values())
        for key in ("mpjpe_mm", "pa_mpjpe_mm", "top1", "mpjpe_increase_mm", "top1_drop_points"):
            assert np.isfinite(v["gate"][key]), key
        g = v["gate"]
        assert g["passed"] and g["verdict"] == "PASS" and g["sequences"] == 2 and g["look"] == 1
        assert g["looks"] == [2, 4, 6] and g["alpha"] == pytest.approx(0.05 / 3, abs=1e-6)
        for metric in ("mpjpe", "pa_mpjpe"):
            m = g["metrics"][metric]
            assert m["lower"] <= m["increase_mm"] <= m["upper"] <= m["allowance"], m
        t = g["metrics"]["top1"]
        assert {"lost", "gained", "p_two_sided", "p_worse", "lower", "upper"} <= set(t) and t["verdict"] == "PASS"
        assert g["fp32"]["mpjpe_mm"] == pytest.approx(q["fp32"]["gate"]["mpjpe_mm"])
        for part in ("backbone", "refiner", "classifier", "frame"):
            lat = v["latency_ms"][part]
            assert 0 < lat["p50"] <= lat["p90"] <= lat["p99"] and lat["runs"] >= 50
        assert v["slower_than_fp32_per_graph"]["frame"] == (v["latency_ms"]["frame"]["p50"] > fp32_p50)
        if v["slower_than_fp32"]:
            assert manifest["choice"]["cpu"] != name
    assert manifest["choice"]["cpu"] in manifest["variants"]
    # Every graph of int8_static is static INT8 and it passed: the NPU runs it.
    assert manifest["choice"]["npu"] == "int8_static" and "static integer QDQ" in manifest["choice_reasons"]["npu"]
    on_disk = json.loads((out / "manifest.json").read_text())
    assert on_disk["variants"].keys() == manifest["variants"].keys()


def test_sequences_on_two_threads_give_what_one_thread_gives(tiny_bundle, tiny_dataset):
    import bundle as fmt
    from dataset import load_dataset
    from quantize.pipeline import load_recording, run_sequences

    b = fmt.open_bundle(tiny_bundle[0])
    ds = load_dataset(tiny_dataset)
    recs = [load_recording(ds, n, b.preprocessing) for n in ds.list("heter", "test")[:3]]
    one, two = run_sequences(b, None, recs, workers=1), run_sequences(b, None, recs, workers=2)
    for a, c in zip(one, two):
        np.testing.assert_array_equal(a.joints_3d, c.joints_3d)
        np.testing.assert_array_equal(a.logits, c.logits)


def test_impossible_gate_fails_with_figures(tiny_bundle, tiny_dataset, tmp_path):
    """An allowance below zero: even FP32 itself (cost exactly 0) fails it, so the repair
    gates each graph alone, tries a layer, keeps graphs FP32 and ends with no variant."""
    b = tmp_path / "b"
    shutil.copytree(tiny_bundle[0], b)
    cli = subprocess.run([sys.executable, "-m", "quantize", str(b), "--precision", "static", "--data", str(tiny_dataset),
                          "--calibration-sequences", "1", "--gate-sequences", "1", "--max-mpjpe-increase-mm", "-1",
                          "--max-top1-drop", "100", "--max-float-layers", "1", "--quantize-ops", "conv",
                          "--workers", "1", "--no-progress"],
                         capture_output=True, text=True)
    assert cli.returncode == 1, cli.stderr[-2000:]
    assert "gate not passed" in cli.stderr and "int8_static: FAIL" in cli.stderr
    # a static INT8 graph gets 16-bit activations before any layer goes to float
    assert "every activation to 16 bits (W8A16) before any layer goes to float" in cli.stdout
    # the diagnosis gated each graph alone, tried a layer, then fell back to FP32 graphs
    assert "backbone alone" in cli.stderr and "graphs kept FP32: backbone" in cli.stderr
    assert "lower bound" in cli.stderr and "allowance -1.00" in cli.stderr
    manifest = json.loads((b / "manifest.json").read_text())
    assert set(manifest["quantization"]["rejected"]) == {"int8_static"}
    rej = manifest["quantization"]["rejected"]["int8_static"]
    assert set(rej["attribution"]) == {"backbone", "refiner", "classifier"}
    assert all(a["verdict"] == "FAIL" and "lower bound" in a["reason"] for a in rej["attribution"].values())
    assert rej["gate"]["note"].startswith("every graph had to stay FP32") and rej["files"].startswith("not written")
    assert set(manifest["variants"]) == {"fp32"} and not (b / "int8_static").exists()
    assert manifest["choice"]["npu"] is None


def test_unattainable_top1_allowance_is_said_and_not_repaired(tmp_path):
    """76 held-out sequences cannot show a 1-point Top-1 drop: nothing is mended (no layer can
    help), and the failure message says how many sequences it would take."""
    from quantize.record import _gate_message
    from quantize.repair import _gate_and_fix

    w2 = np.eye(4, dtype=np.float32)
    fp32 = {g: _chain(tmp_path / f"{g}.onnx", w2) for g in ("backbone", "refiner", "classifier")}
    builder = _FakeBuilder({**fp32, "refiner": _chain(tmp_path / "rq.onnx", w2 + 0.5)}, fp32)
    evaluator = _FakeEvaluator(fp32, Gate(1.0, 1.0))
    evaluator.N, evaluator.top1_attainable = 76, lambda: False
    evaluator.fp32 = evaluator._figures(0.0)
    logs = []
    result, blamed, attribution = _gate_and_fix(builder, evaluator, {}, 4, logs.append)
    assert result["verdict"] == "FAIL" and (blamed, attribution, builder.extra["refiner"]) == ([], {}, [])
    assert any("no layer can make the Top-1 allowance attainable" in line for line in logs)
    msg = _gate_message({"int8_static": {"gate": result, "blamed": [], "builder": builder, "attribution": {}}},
                        Gate(1.0, 1.0), {"mpjpe_mm": 10.0, "top1": 0.5, "sequences": 76}, 76, 1)
    assert "cannot be shown on 76 held-out sequences" in msg and ">= 368 held-out sequences" in msg
    assert "upper bound is still 4.74 points" in msg and "int8_static: FAIL" in msg


def test_inconclusive_without_harm_is_not_mended(tmp_path):
    """Top-1 inconclusive with its mean drop inside the allowance (the flips of a fragile
    classifier), MPJPE within its allowance: not mended, more sequences would decide."""
    from quantize.repair import _gate_and_fix

    w2 = np.eye(4, dtype=np.float32)
    fp32 = {g: _chain(tmp_path / f"{g}.onnx", w2) for g in ("backbone", "refiner", "classifier")}
    builder = _FakeBuilder({**fp32, "backbone": _chain(tmp_path / "bq.onnx", w2 * 1.001)}, fp32)
    evaluator = _FakeEvaluator(fp32, Gate(1.0, 5.0))
    evaluator.N = 76
    evaluator.fp32 = evaluator._figures(0.0)
    flipped = evaluator._figures
    evaluator._figures = lambda err: {**flipped(err), "correct": np.arange(76) % 2 == (np.arange(76) % 19 == 0)}
    logs = []
    result, blamed, attribution = _gate_and_fix(builder, evaluator, {}, 4, logs.append)
    t = result["metrics"]["top1"]
    assert result["verdict"] == "INCONCLUSIVE" and t["lost"] == t["gained"] == 2 and t["upper"] > 5.0
    assert (blamed, attribution, builder.fp32_graphs) == ([], {}, {})
    assert any("more held-out sequences would decide" in line for line in logs)


def test_calibration_with_no_samples_fails_clearly(tiny_bundle, tiny_dataset, tmp_path):
    b = tmp_path / "b"
    shutil.copytree(tiny_bundle[0], b)
    before = (b / "manifest.json").read_bytes()
    with pytest.raises(CalibrationDataError, match="no samples"):
        quantize_bundle(b, Options(precision="int8", data=str(tiny_dataset), calibration_sequences=0, progress=False),
                        log=lambda *_: None)
    with pytest.raises(CalibrationDataError, match="calibration of backbone: no samples"):
        FeedReader("backbone", [], ["lnes"])
    assert (b / "manifest.json").read_bytes() == before


def _chain(path, w2):
    """x (1, 4) -> MatMul W1 -> Relu -> MatMul W2 -> y."""
    w1 = np.arange(16, dtype=np.float32).reshape(4, 4) / 10
    graph = helper.make_graph(
        [helper.make_node("MatMul", ["x", "w1"], ["h"], name="mm1"), helper.make_node("Relu", ["h"], ["r"], name="relu"),
         helper.make_node("MatMul", ["r", "w2"], ["y"], name="mm2")], "g",
        [helper.make_tensor_value_info("x", TensorProto.FLOAT, [1, 4])],
        [helper.make_tensor_value_info("y", TensorProto.FLOAT, [1, 4])],
        [numpy_helper.from_array(w1, "w1"), numpy_helper.from_array(w2, "w2")])
    onnx.save(helper.make_model(graph, opset_imports=[helper.make_opsetid("", 17)]), str(path))
    return path


def test_blame_charges_the_layer_that_adds_the_error(tmp_path):
    w2 = np.eye(4, dtype=np.float32)
    ref = _chain(tmp_path / "f.onnx", w2)
    bad = _chain(tmp_path / "q.onnx", w2 + 0.3)  # only the second layer is wrong
    feeds = [{"x": np.ones((1, 4), np.float32)}, {"x": np.full((1, 4), 2.0, np.float32)}]
    ranked = blame("g", ref, bad, feeds, {"mm1", "mm2"})
    assert ranked[0].node == "mm2" and ranked[0].added > 0.1
    assert next(b for b in ranked if b.node == "mm1").added == 0.0


def test_quantize_and_runtime_never_import_torch():
    code = ("import sys, quantize, quantize.__main__, runtime.conformance; "
            "bad = [m for m in sys.modules if m.split('.')[0] in ('torch', 'model', 'export')]; "
            "assert not bad, bad")
    subprocess.run([sys.executable, "-c", code], check=True)


def test_fp16_refiner_stays_finite_and_close(tiny_bundle, tiny_dataset, tmp_path):
    """The FP16 refiner (kept-float mm arithmetic, no float16 round trips inside it) gives
    finite poses within a few mm of FP32 on recorded inputs."""
    from bundle import Engine, open_bundle, run_full
    from bundle import make_session as session
    from dataset import load_dataset
    from quantize import variants as V
    from quantize.pipeline import load_recording

    src, manifest = tiny_bundle
    fp32 = open_bundle(src)
    ds = load_dataset(tiny_dataset)
    rec = load_recording(ds, ds.names("heter", "test")[0], fp32.preprocessing)
    run = run_full(Engine(fp32), (rec.left, rec.right), rec.t_us[:4], window=fp32.classifier_window, keep_feeds=True)
    pre = V.preprocess(src / "refiner.onnx", tmp_path / "pre.onnx")
    kept = V.float_kept_nodes(onnx.load(str(pre)), "refiner", "fp16")
    assert any("FP16" in r for r in kept.values())
    V.fp16(pre, tmp_path / "half.onnx", set(kept))
    half = onnx.load(str(tmp_path / "half.onnx"))
    assert any(i.data_type == TensorProto.FLOAT16 for i in half.graph.initializer)  # really FP16 inside
    names = {n.output[0]: n for n in half.graph.node}
    round_trips = [n.name for n in half.graph.node if n.op_type == "Cast" and n.input[0] in names
                   and names[n.input[0]].op_type == "Cast"]
    assert not round_trips
    a, b = session(pre), session(tmp_path / "half.onnx")
    for feed in run.feeds["refiner"]:
        want, got = a.run(["joints_3d"], feed)[0], b.run(["joints_3d"], feed)[0]
        assert np.isfinite(got).all()
        assert np.abs(got - want).max() < 5.0  # mm


def test_drop_fp16_round_trips_keeps_large_values():
    """A float32 -> float16 -> float32 pair between two kept nodes overflows at 7e4; removed, it does not."""
    import onnxruntime as ort

    from quantize.variants import drop_fp16_round_trips

    nodes = [helper.make_node("Mul", ["x", "x"], ["sq"], name="sq"),
             helper.make_node("Cast", ["sq"], ["sq16"], name="c16", to=TensorProto.FLOAT16),
             helper.make_node("Cast", ["sq16"], ["sq32"], name="c32", to=TensorProto.FLOAT),
             helper.make_node("Sqrt", ["sq32"], ["y"], name="root")]
    graph = helper.make_graph(nodes, "g", [helper.make_tensor_value_info("x", TensorProto.FLOAT, [2])],
                              [helper.make_tensor_value_info("y", TensorProto.FLOAT, [2])])
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 17)])
    x = {"x": np.array([300.0, 3.0], np.float32)}
    before = ort.InferenceSession(model.SerializeToString(), providers=["CPUExecutionProvider"]).run(None, x)[0]
    assert np.isinf(before[0])
    assert drop_fp16_round_trips(model) == 1
    assert "c16" not in {n.name for n in model.graph.node}
    after = ort.InferenceSession(model.SerializeToString(), providers=["CPUExecutionProvider"]).run(None, x)[0]
    np.testing.assert_allclose(after, [300.0, 3.0], rtol=1e-6)


class _FakeBuilder:
    """A variant whose graphs are files in a folder; 'quantized' means a given perturbed copy."""

    name = "int8_static"

    def __init__(self, paths, fp32_paths):
        self.paths, self.fp32_paths = dict(paths), fp32_paths
        self.pre = fp32_paths
        self.extra = {g: [] for g in paths}
        self.fp32_graphs = {}

    def path(self, g):
        return self.paths[g]

    def recipe(self, g):
        return "fp32" if g in self.fp32_graphs else "int8_static"

    def candidates(self, g, model):
        return {n.name for n in model.graph.node if n.op_type == "MatMul" and n.name not in self.extra[g]}

    def build(self, g):  # returning a layer to float: here the only bad layer is repaired
        pass

    def widen(self, g):  # no 16-bit activations to give
        return False

    def keep_fp32(self, g, reason):
        self.fp32_graphs[g] = reason
        self.paths[g] = self.fp32_paths[g]


class _FakeEvaluator:
    """400 sequences whose MPJPE grows, on every sequence alike, with the output error of
    each graph's file on a fixed input (no dataset needed); Top-1 never flips, so with 400
    sequences the 1-point Top-1 allowance can pass."""

    N = 400

    def __init__(self, fp32_paths, gate):
        import onnxruntime as ort
        self.ort, self.fp32_paths, self.gate = ort, fp32_paths, gate
        self.fp32 = self._figures(0.0)

    def _out(self, path):
        return self.ort.InferenceSession(str(path), providers=["CPUExecutionProvider"]).run(
            None, {"x": np.ones((1, 4), np.float32)})[0]

    def _figures(self, err):
        n, base = self.N, 10.0 + np.arange(self.N) % 5
        return {"mpjpe_sum": (base + err) * 10, "mpjpe_count": np.full(n, 10), "pa_sum": (base / 2 + err) * 10,
                "pa_count": np.full(n, 10), "correct": np.arange(n) % 2 == 0, "frames": np.full(n, 30)}

    def top1_attainable(self):
        return True

    def check(self, paths):
        paths = {**self.fp32_paths, **paths}
        err = sum(float(np.abs(self._out(paths[g]) - self._out(self.fp32_paths[g])).sum()) for g in paths)
        return self.gate.check(self.fp32, self._figures(err))


def test_attribution_blames_only_the_graph_that_breaks_the_gate(tmp_path):
    from quantize.repair import _gate_and_fix

    w2 = np.eye(4, dtype=np.float32)
    fp32 = {g: _chain(tmp_path / f"{g}.onnx", w2) for g in ("backbone", "refiner", "classifier")}
    quant = {"backbone": _chain(tmp_path / "bq.onnx", w2 + 0.001),  # small, harmless error
             "refiner": _chain(tmp_path / "rq.onnx", w2 + 0.5),     # breaks the gate
             "classifier": _chain(tmp_path / "cq.onnx", w2)}
    builder = _FakeBuilder(quant, fp32)
    feeds = {g: [{"x": np.ones((1, 4), np.float32)}] for g in fp32}
    logs = []
    result, blamed, attribution = _gate_and_fix(builder, _FakeEvaluator(fp32, Gate(1.0, 1.0)), feeds, 1, logs.append)
    assert attribution["backbone"]["passed"] and attribution["classifier"]["passed"]
    assert not attribution["refiner"]["passed"] and attribution["refiner"]["mpjpe_increase_mm"] > 1.0
    assert attribution["refiner"]["verdict"] == "FAIL" and attribution["refiner"]["mpjpe_increase_bounds_mm"][0] > 1.0
    # the layer search looked only inside the refiner, then kept it FP32 (its fake rebuild repairs nothing)
    assert builder.extra == {"backbone": [], "refiner": ["mm2"], "classifier": []}
    assert list(builder.fp32_graphs) == ["refiner"] and "alone does not pass the gate (FAIL: MPJPE increase lower bound" in builder.fp32_graphs["refiner"]
    assert result["passed"] and blamed == []  # the mixed variant: backbone and classifier INT8, refiner FP32
    assert any("refiner stays FP32" in line for line in logs)


def test_attribution_mends_graphs_that_only_fail_together(tmp_path):
    """Backbone and refiner each cost 0.6 mm alone (pass) and 1.2 mm together (fail): one of
    them goes back to FP32, the classifier (harmless) stays quantized."""
    from quantize.repair import _gate_and_fix

    w2 = np.eye(4, dtype=np.float32)
    fp32 = {g: _chain(tmp_path / f"{g}.onnx", w2) for g in ("backbone", "refiner", "classifier")}
    quant = {"backbone": _chain(tmp_path / "bq.onnx", w2 * 1.05),  # output sums 12 -> 0.6 mm
             "refiner": _chain(tmp_path / "rq.onnx", w2 * 1.05),
             "classifier": _chain(tmp_path / "cq.onnx", w2)}
    builder = _FakeBuilder(quant, fp32)
    feeds = {g: [{"x": np.ones((1, 4), np.float32)}] for g in fp32}
    result, _, attribution = _gate_and_fix(builder, _FakeEvaluator(fp32, Gate(1.0, 1.0)), feeds, 1, lambda *_: None)
    assert all(r["passed"] for r in attribution.values())
    assert len(builder.fp32_graphs) == 1 and set(builder.fp32_graphs) <= {"backbone", "refiner"}
    assert result["passed"] and 0.5 < result["mpjpe_increase_mm"] < 0.7


@pytest.fixture(scope="module")
def tiny_evaluator(tiny_bundle, tiny_dataset):
    """The real evaluator on the tiny bundle's 6 held-out sequences, first look 2 (looks 2, 4, 6);
    Top-1 may drop 60 points (6 sequences with no flip bound the drop at 55 points)."""
    from bundle import open_bundle
    from dataset import load_dataset
    from quantize.evaluation import Evaluator, gate_order
    from quantize.pipeline import load_recording

    fp32 = open_bundle(tiny_bundle[0])
    ds = load_dataset(tiny_dataset)
    names = gate_order(ds.names("heter", "test"))
    return Evaluator(fp32, names, lambda n: load_recording(ds, n, fp32.preprocessing), 2, Gate(1.0, 60.0))


def test_gate_fails_a_graph_with_a_corrupted_weight_by_the_bound_that_failed(tiny_bundle, tiny_evaluator, tmp_path):
    """The refiner's output-head bias set to 10 along depth (each of its steps moves every
    joint ~0.5 m back): the first look (2 sequences) already fails, on MPJPE's lower bound."""
    model = onnx.load(str(tiny_bundle[0] / "refiner.onnx"))
    init = next(i for i in model.graph.initializer if i.name == "refiner.head.1.bias")
    init.CopyFrom(numpy_helper.from_array(np.array([0.0, 0.0, 10.0], np.float32), init.name))
    onnx.save(model, str(tmp_path / "refiner.onnx"))
    r = tiny_evaluator.check({"refiner": tmp_path / "refiner.onnx"})
    m = r["metrics"]["mpjpe"]
    assert r["verdict"] == "FAIL" and not r["passed"] and r["look"] == 1 and r["sequences"] == 2
    assert m["verdict"] == "FAIL" and m["lower"] > 1.0 and r["reason"].startswith("MPJPE increase lower bound +")
    assert r["fp32"]["mpjpe_mm"] + m["increase_mm"] == pytest.approx(r["mpjpe_mm"], rel=1e-9)


def test_gate_passes_the_fp32_graphs_copied_as_a_variant(tiny_bundle, tiny_evaluator, tmp_path):
    paths = {}
    for g in ("backbone", "refiner", "classifier"):
        model = onnx.load(str(tiny_bundle[0] / f"{g}.onnx"))
        model.producer_name += " (copy)"  # other bytes, the same graph: the evaluator runs it
        onnx.save(model, str(tmp_path / f"{g}.onnx"))
        paths[g] = tmp_path / f"{g}.onnx"
    before = tiny_evaluator.runs_made
    r = tiny_evaluator.check(paths)
    assert tiny_evaluator.runs_made - before == 6  # the variant really ran, on every look's new sequences
    assert r["verdict"] == "PASS" and r["passed"]
    # looks 2 and 4 cannot bound the Top-1 drop inside 60 points (91 and 70 with no flip): the third decides
    assert (r["look"], r["sequences"], r["looks"]) == (3, 6, [2, 4, 6])
    for metric in ("mpjpe", "pa_mpjpe"):
        assert r["metrics"][metric]["lower"] == r["metrics"][metric]["upper"] == 0.0
    t = r["metrics"]["top1"]
    assert (t["lost"], t["gained"], t["p_two_sided"]) == (0, 0, 1.0)
    assert t["upper"] == pytest.approx(100 * (1 - (0.05 / 3 / 2) ** (1 / 6)))


def test_mobile_package_ort_files_reproduce_the_vectors(quantized, tmp_path):
    """`.ort` files per variant (FP32, static INT8 QDQ, dynamic INT8) load in ONNX Runtime,
    reproduce the conformance vectors, are hashed in the manifest with their operator list
    and NNAPI / CoreML partitions, and `runtime conformance` checks them; a tampered one is
    refused."""
    from bundle import BundleError
    from export.mobile import package_mobile, read_operator_config

    b = tmp_path / "bundle"
    shutil.copytree(quantized[0], b)
    m = package_mobile(b, log=lambda *_: None)
    for name in ("fp32", "int8_static", "int8_dynamic"):
        ort = m["variants"][name]["ort"]
        ops = read_operator_config(b / ort["required_operators"])
        assert ort["operators"] == ops and ort["operator_count"] == sum(map(len, ops.values())) > 0
        for g in ("backbone", "refiner", "classifier"):
            assert ort["graphs"][g]["file"] in m["files"] and ort["graphs"][g]["conformance_ratio"] <= 1.0
            mobile = m["variants"][name]["graphs"][g]["mobile"]
            for ep in ("nnapi", "coreml_mlprogram"):
                assert 0 <= mobile[ep]["supported_nodes"] <= mobile[ep]["nodes"]
                assert mobile[ep]["suitability"] in ("YES", "MAYBE", "NO")
                assert len(mobile[ep]["cpu_nodes"]) == mobile[ep]["nodes"] - mobile[ep]["supported_nodes"]
                if name == "fp32":  # the export's graphs run whole on either accelerator
                    assert (mobile[ep]["partitions"], mobile[ep]["suitability"]) == (1, "YES"), (g, ep, mobile[ep])
    assert any("QLinear" in op or "Integer" in op
               for o in m["variants"]["int8_static"]["ort"]["operators"].values() for op in o)
    rows = run_conformance(b)
    assert {r.variant for r in rows} == {v + s for v in ("fp32", "int8_static", "int8_dynamic") for s in ("", ".ort")}
    assert all(r.passed for r in rows), [r for r in rows if not r.passed]
    ort_file = b / m["variants"]["int8_static"]["ort"]["graphs"]["refiner"]["file"]
    ort_file.write_bytes(ort_file.read_bytes()[:-8] + b"\0" * 8)
    with pytest.raises(BundleError, match="refiner.ort"):
        run_conformance(b)
