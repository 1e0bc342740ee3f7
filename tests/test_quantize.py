"""Quantization: gated INT8 variants of the tiny bundle, their conformance, the gate, the diagnosis."""
import json
import shutil
import subprocess
import sys

import numpy as np
import onnx
import pytest
from onnx import TensorProto, helper, numpy_helper

from quantize import CalibrationDataError, Gate, Options, normalize_keypoints, quantize_bundle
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
                      gate=LOOSE, runs=50, warmup=2, progress=False)
    manifest = quantize_bundle(out, options, log=lambda *_: None)
    return out, manifest


def test_int8_variants_pass_their_own_conformance_and_verify(quantized):
    from export.verify import verify_bundle

    out, manifest = quantized
    verify_bundle(out)  # every new file listed with its sha256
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
    rel = manifest["variants"]["int8_static"]["conformance"]["refiner"]["file"]
    with np.load(b / rel) as z:
        arrays = {k: z[k] for k in z.files}
    arrays["out.joints_3d"] = arrays["out.joints_3d"] + 1.0  # 1 mm, beyond the 0.05 mm tolerance
    np.savez_compressed(b / rel, **arrays)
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
    assert q["calibration"]["samples"]["backbone"] > 0
    fp32_p50 = q["fp32"]["latency_ms"]["frame"]["p50"]
    for name in ("int8_static", "int8_dynamic"):
        v = manifest["variants"][name]
        assert set(v["graphs"]) == {"backbone", "refiner", "classifier"}
        assert v["size_bytes"] == sum((out / g["file"]).stat().st_size for g in v["graphs"].values())
        refiner_kept = v["graphs"]["refiner"]["kept_float"]
        assert any("GridSample" in reason for reason in refiner_kept)
        assert any("triangulation" in reason for reason in refiner_kept)
        assert any("soft-argmax" in reason for reason in v["graphs"]["backbone"]["kept_float"])
        assert "int8" in v["graphs"]["backbone"]["precision"]
        for key in ("mpjpe_mm", "pa_mpjpe_mm", "top1", "mpjpe_increase_mm", "top1_drop_points"):
            assert np.isfinite(v["gate"][key]), key
        assert v["gate"]["passed"] and v["gate"]["sequences"] == 2
        for part in ("backbone", "refiner", "classifier", "frame"):
            lat = v["latency_ms"][part]
            assert 0 < lat["p50"] <= lat["p90"] <= lat["p99"] and lat["runs"] >= 50
        assert v["slower_than_fp32_per_graph"]["frame"] == (v["latency_ms"]["frame"]["p50"] > fp32_p50)
        if v["slower_than_fp32"]:
            assert not v["chosen_for_cpu"]
    chosen = [n for n, v in manifest["variants"].items() if v["chosen_for_cpu"]]
    assert chosen == ([] if q["cpu_choice"] == "fp32" else [q["cpu_choice"]])
    on_disk = json.loads((out / "manifest.json").read_text())
    assert on_disk["variants"].keys() == manifest["variants"].keys()


def test_impossible_gate_fails_with_figures(tiny_bundle, tiny_dataset, tmp_path):
    b = tmp_path / "b"
    shutil.copytree(tiny_bundle[0], b)
    cli = subprocess.run([sys.executable, "-m", "quantize", str(b), "--precision", "int8", "--data", str(tiny_dataset),
                          "--calibration-sequences", "1", "--gate-sequences", "1", "--max-mpjpe-increase-mm", "-1",
                          "--max-float-layers", "1", "--no-progress"], capture_output=True, text=True)
    assert cli.returncode == 1, cli.stderr[-2000:]
    assert "gate failed" in cli.stderr and "int8_static: MPJPE" in cli.stderr and "int8_dynamic: MPJPE" in cli.stderr
    assert "layers returned to float: 1" in cli.stderr  # the diagnosis tried before giving up
    manifest = json.loads((b / "manifest.json").read_text())
    assert set(manifest["quantization"]["rejected"]) == {"int8_static", "int8_dynamic"}
    assert not manifest.get("variants") and not (b / "int8_static").exists()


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


def test_normalize_keypoints_matches_the_model():
    import torch

    from model.classifier import normalize_keypoints as reference

    kp = np.random.default_rng(0).normal(50, 20, (3, 5, 2, 42, 2)).astype(np.float32)
    np.testing.assert_allclose(normalize_keypoints(kp), reference(torch.from_numpy(kp)).numpy(), rtol=1e-5, atol=1e-5)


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
