"""Export of the three graphs, parity with PyTorch, the bundle, verify, and CPU conformance."""
import json
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import onnx
import pytest
import torch

import calibration
from export.bundle import write_bundle
from export.graphs import export_graph, graph_specs
from bundle import make_session as onnx_session
from export.parity import ParityError, compare, parity_inputs, run_onnx, run_torch
from bundle import BundleError, verify as verify_bundle
from model import create_model
from model.classifier import FRAME_FEATURES
from model.geometry import example_rig
from runtime.conformance import run_conformance

from conftest import make_tiny_rig

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def tiny():
    return create_model("tiny", seed=0).eval()


@pytest.fixture(scope="module")
def exported(tiny, tmp_path_factory):
    folder = tmp_path_factory.mktemp("graphs")
    inputs = parity_inputs(tiny, example_rig(1, 64, 96), samples=8)
    protos = {}
    for name, spec in graph_specs(tiny).items():
        protos[name] = export_graph(spec["module"], inputs[name][0], spec["inputs"], spec["outputs"], folder / f"{name}.onnx")
    return folder, protos, inputs


@pytest.fixture(scope="module")
def bundle(tiny_bundle):
    return tiny_bundle


def test_graphs_pass_the_checker_and_keep_module_paths(exported):
    _, protos, _ = exported
    for name, proto in protos.items():
        assert proto.opset_import[0].version >= 17
        # Layers with weights sit under their module path; the geometry between modules
        # (triangulation) is plain functions and may sit at the top level.
        weights = {t.name for t in proto.graph.initializer if len(t.dims) == 2 and min(t.dims) > 3}
        weighted = [n for n in proto.graph.node if n.op_type in ("Conv", "Gemm")
                    or (n.op_type == "MatMul" and any(i in weights for i in n.input))]
        assert weighted
        prefix = f"/{name}/"
        assert all(n.name.startswith(prefix) for n in weighted), [n.name for n in weighted if not n.name.startswith(prefix)][:3]
    assert any(n.name.startswith("/backbone/stages.1/") for n in protos["backbone"].graph.node)


def test_graphs_run_whole_on_mobile_accelerators(exported, tmp_path):
    """ONNX Runtime's usability checker: NNAPI and CoreML ML Program take every node of each
    graph in one partition, in float32 and after the FP16 conversion the quantize stage makes."""
    from export.mobile import mobile_usability
    from quantize.variants import float_kept_nodes, fp16

    folder, protos, _ = exported
    for name in protos:
        half = tmp_path / f"{name}_fp16.onnx"
        fp16(folder / f"{name}.onnx", half, set(float_kept_nodes(protos[name], name, "fp16")))
        for path in (folder / f"{name}.onnx", half):
            for ep, m in mobile_usability(path).items():
                assert (m["partitions"], m["suitability"], m["cpu_nodes"]) == (1, "YES", []), (path.name, ep, m)


def test_refiner_is_unrolled(exported, tiny):
    _, protos, _ = exported
    ops = [n.op_type for n in protos["refiner"].graph.node]
    assert not {"Loop", "If", "Scan"} & set(ops)
    # Sampling is two MatMuls (no GridSample); each iteration's Fourier encoding (sin and
    # cos, both as Sin) is in the graph once per iteration: the loop is in the graph N times.
    assert "GridSample" not in ops
    assert ops.count("Sin") == 2 * tiny.cfg.refiner.iterations
    outputs = {o.name: [d.dim_value for d in o.type.tensor_type.shape.dim] for o in protos["refiner"].graph.output}
    assert outputs["joints_3d_iters"][1] == tiny.cfg.refiner.iterations


def test_parity_on_eight_inputs_for_every_output(exported, tiny):
    folder, _, inputs = exported
    for name, spec in graph_specs(tiny).items():
        assert len(inputs[name]) >= 8
        expected = run_torch(spec["module"], inputs[name])
        got = run_onnx(onnx_session(folder / f"{name}.onnx"), inputs[name])
        rows = compare(name, spec["outputs"], expected, got)
        assert all(r.passed for r in rows), rows
        if name == "refiner":
            # Each exported iteration equals the PyTorch iteration, not only the final pose.
            k = [s.name for s in spec["outputs"]].index("joints_3d_iters")
            for e, g in zip(expected, got):
                for it in range(tiny.cfg.refiner.iterations):
                    assert np.abs(e[k][:, it] - g[k][:, it]).max() < 0.05


def test_every_exported_tensor_has_a_static_shape(exported, tiny):
    folder, _, _ = exported
    for name in ("backbone", "refiner", "classifier"):
        proto = onnx.shape_inference.infer_shapes(onnx.load(folder / f"{name}.onnx"), strict_mode=True)
        g = proto.graph
        for vi in list(g.input) + list(g.output) + list(g.value_info):
            dims = vi.type.tensor_type.shape.dim
            assert all(d.HasField("dim_value") for d in dims), (name, vi.name, dims)
    session = onnx_session(folder / "classifier.onnx")
    frames = session.get_inputs()[0].shape[1]
    assert frames == min(24, tiny.cfg.classifier.max_frames)
    window = np.random.default_rng(frames).normal(size=(1, frames, FRAME_FEATURES)).astype(np.float32)
    with torch.no_grad():
        want = tiny.classifier(torch.from_numpy(window)).numpy()
    np.testing.assert_allclose(session.run(None, {"window": window})[0], want, atol=1e-4)
    with pytest.raises(Exception):
        session.run(None, {"window": window[:, :4]})


def test_bundle_manifest_verify_and_conformance(bundle):
    out, manifest = bundle
    assert verify_bundle(out)["schema_version"] == manifest["schema_version"]
    assert set(manifest["graphs"]) == {"backbone", "refiner", "classifier"}
    assert {"onnx", "onnxruntime", "torch"} <= set(manifest["versions"])
    io = manifest["graphs"]["refiner"]["inputs"]
    assert [i["name"] for i in io] == ["features", "keypoints_2d", "confidence", "K", "dist", "R", "T"]
    assert all(i["unit"] and i["dtype"] == "float32" for i in io)
    assert manifest["conformance"]["recording"]["frames"] == 4
    rows = run_conformance(out)
    assert rows and all(r.passed for r in rows)
    assert not list(out.parent.glob(".tiny.partial-*"))


def _copy(bundle_dir: Path, tmp_path: Path) -> Path:
    dst = tmp_path / "b"
    shutil.copytree(bundle_dir, dst)
    return dst


def test_verify_names_an_altered_missing_or_unlisted_file(bundle, tmp_path):
    out, _ = bundle
    b = _copy(out, tmp_path)
    with open(b / "conformance" / "classifier.npz", "ab") as f:
        f.write(b"\0")
    with pytest.raises(BundleError, match=r"classifier\.npz.*altered"):
        verify_bundle(b)
    shutil.rmtree(b)
    b = _copy(out, tmp_path)
    (b / "calibration.yaml").unlink()
    with pytest.raises(BundleError, match=r"calibration\.yaml.*missing"):
        verify_bundle(b)
    shutil.rmtree(b)
    b = _copy(out, tmp_path)
    (b / "notes.txt").write_text("x")
    with pytest.raises(BundleError, match=r"notes\.txt.*not listed"):
        verify_bundle(b)


def test_verify_refuses_external_data_outside_the_bundle(bundle, tmp_path):
    out, _ = bundle
    b = _copy(out, tmp_path)
    proto = onnx.load(str(b / "classifier.onnx"))
    init = max(proto.graph.initializer, key=lambda t: len(t.raw_data))
    init.data_location = onnx.TensorProto.EXTERNAL
    entry = init.external_data.add()
    entry.key, entry.value = "location", "../../outside.bin"
    init.ClearField("raw_data")
    onnx.save(proto, str(b / "classifier.onnx"))
    manifest = json.loads((b / "manifest.json").read_text())
    from common.atomic import file_sha256
    manifest["files"]["classifier.onnx"] = file_sha256(b / "classifier.onnx")
    manifest["variants"]["fp32"]["graphs"]["classifier"]["sha256"] = manifest["files"]["classifier.onnx"]
    (b / "manifest.json").write_text(json.dumps(manifest))
    with pytest.raises(BundleError, match="outside the bundle"):
        verify_bundle(b)


def test_a_perturbed_weight_fails_conformance(bundle, tmp_path):
    out, _ = bundle
    b = _copy(out, tmp_path)
    proto = onnx.load(str(b / "refiner.onnx"))
    init = max((t for t in proto.graph.initializer if t.name.startswith("refiner.")), key=lambda t: len(t.raw_data))
    w = onnx.numpy_helper.to_array(init).copy()
    w.flat[0] += 0.5
    init.CopyFrom(onnx.numpy_helper.from_array(w, init.name))
    onnx.save(proto, str(b / "refiner.onnx"))
    with pytest.raises(BundleError, match=r"refiner\.onnx: sha256 differs"):
        run_conformance(b)
    # Past the hash check, the vectors catch the change in that graph alone.
    rows = run_conformance(b, verify_files=False)
    assert not all(r.passed for r in rows)
    assert all(r.passed for r in rows if r.graph != "refiner")
    cli = subprocess.run([sys.executable, "-m", "runtime", "conformance", str(b), "--no-verify",
                          "--json", str(tmp_path / "c.json")], cwd=ROOT, capture_output=True, text=True)
    assert cli.returncode == 1 and "FAIL" in cli.stdout and "not verified" in cli.stderr
    assert json.loads((tmp_path / "c.json").read_text())["passed"] is False


def test_conformance_never_imports_torch(bundle):
    out, _ = bundle
    code = ("import sys, runtime; rows = runtime.run_conformance(sys.argv[1]); "
            "assert all(r.passed for r in rows); print('torch' in sys.modules)")
    result = subprocess.run([sys.executable, "-c", code, str(out)], cwd=ROOT, capture_output=True, text=True, check=True)
    assert result.stdout.strip() == "False"
    cli = subprocess.run([sys.executable, "-m", "runtime", "conformance", str(out)], cwd=ROOT, capture_output=True,
                         text=True)
    assert cli.returncode == 0 and "PASS" in cli.stdout


def test_failed_parity_leaves_no_bundle(tiny, tmp_path, monkeypatch):
    import export.bundle as bundle_module

    real = bundle_module.export_graph

    def broken(module, args, inputs, outputs, path, target="mobile"):
        proto = real(module, args, inputs, outputs, path, target)
        if Path(path).stem == "classifier":  # scale every weight matrix: the graph no longer matches
            for init in proto.graph.initializer:
                w = onnx.numpy_helper.to_array(init)
                if w.ndim == 2:
                    init.CopyFrom(onnx.numpy_helper.from_array(w * 1.1, init.name))
            onnx.save(proto, str(path))
        return proto

    monkeypatch.setattr(bundle_module, "export_graph", broken)
    with pytest.raises(ParityError, match="classifier"):
        write_bundle(tiny, make_tiny_rig(), tmp_path / "out", log=lambda *_: None)
    assert list(tmp_path.iterdir()) == []


def test_bundle_cli_end_to_end(tmp_path):
    rig_path = tmp_path / "rig.yaml"
    calibration.save_rig(make_tiny_rig(), rig_path, format="kalibr")
    out = tmp_path / "bundle"
    result = subprocess.run([sys.executable, "-m", "export", "bundle", "--config", "tiny", "--calibration", str(rig_path),
                             "--out", str(out), "--recording-frames", "3", "--samples", "8"],
                            cwd=ROOT, capture_output=True, text=True)
    assert result.returncode == 0, result.stderr[-2000:]
    verify = subprocess.run([sys.executable, "-m", "export", "verify", str(out)], cwd=ROOT, capture_output=True, text=True)
    assert verify.returncode == 0 and verify.stdout.startswith("OK")


def test_bundle_cli_refuses_a_folder_that_is_not_a_bundle_and_writes_ordinary_folders(tmp_path):
    rig_path = tmp_path / "rig.yaml"
    calibration.save_rig(make_tiny_rig(), rig_path, format="kalibr")
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "notes.txt").write_text("keep me")
    args = [sys.executable, "-m", "export", "bundle", "--config", "tiny", "--calibration", str(rig_path),
            "--recording-frames", "2", "--samples", "2"]
    result = subprocess.run(args + ["--out", str(mine)], cwd=ROOT, capture_output=True, text=True)
    assert result.returncode == 2 and "not a bundle" in result.stderr and "Traceback" not in result.stderr
    assert (mine / "notes.txt").read_text() == "keep me" and (mine.stat().st_mode & 0o777) != 0o700
    fresh = tmp_path / "fresh"
    assert subprocess.run(args + ["--out", str(fresh)], cwd=ROOT, capture_output=True).returncode == 0
    assert fresh.stat().st_mode & 0o777 == 0o777 & ~_umask()
    bad_rig = tmp_path / "bad.yaml"
    bad_rig.write_text("cam0: {camera_model: pinhole}\n")
    result = subprocess.run(args + ["--out", str(tmp_path / "b2"), "--calibration", str(bad_rig)], cwd=ROOT,
                            capture_output=True, text=True)
    assert result.returncode == 2 and "bad.yaml" in result.stderr and "Traceback" not in result.stderr


def _umask() -> int:
    import os

    mask = os.umask(0)
    os.umask(mask)
    return mask


def test_each_mobile_rewrite_computes_the_operator_it_replaces():
    """export.portable.rewrite_for_mobile, operator by operator, against ONNX Runtime's own
    kernel of the original on values from -30 to 30 (0 included): within float32 rounding,
    and none of the replaced operators left."""
    from onnx import TensorProto, helper, numpy_helper

    from export.portable import REWRITES, rewrite_for_mobile

    x = np.concatenate([np.linspace(-30, 30, 601), [0.0, 1e-8, -1e-8]]).astype(np.float32).reshape(4, -1)
    cases = {op: helper.make_node(op, ["x"], ["y"], name=f"/{op}") for op in ("Reciprocal", "Neg", "Abs", "Cos", "Softplus", "Erf")}
    cases["Min"] = helper.make_node("Min", ["x", "c"], ["y"], name="/Min")
    cases["LayerNormalization"] = helper.make_node("LayerNormalization", ["x", "scale", "bias"], ["y"], name="/LN", axis=-1,
                                                   epsilon=1e-5)
    cases["Gather"] = helper.make_node("Gather", ["x", "index"], ["y"], name="/Gather", axis=1)
    assert set(REWRITES) <= set(cases)
    inits = [numpy_helper.from_array(np.float32(0.25) * np.ones((1, x.shape[1]), np.float32), "c"),
             numpy_helper.from_array(np.linspace(0.5, 2, x.shape[1]).astype(np.float32), "scale"),
             numpy_helper.from_array(np.linspace(-1, 1, x.shape[1]).astype(np.float32), "bias"),
             numpy_helper.from_array(np.array(-3, np.int64), "index")]
    for op, node in cases.items():
        out_shape = [4] if op == "Gather" else list(x.shape)
        graph = helper.make_graph([node], op, [helper.make_tensor_value_info("x", TensorProto.FLOAT, list(x.shape))],
                                  [helper.make_tensor_value_info("y", TensorProto.FLOAT, out_shape)],
                                  initializer=[i for i in inits if i.name in node.input])
        model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 17)])
        want = onnx_session(model.SerializeToString()).run(None, {"x": x})[0]
        rewritten = rewrite_for_mobile(onnx.ModelProto.FromString(model.SerializeToString()))
        onnx.checker.check_model(rewritten, full_check=True)
        assert op not in {n.op_type for n in rewritten.graph.node}, op
        got = onnx_session(rewritten.SerializeToString()).run(None, {"x": x})[0]
        # cos(x) = sin(x + pi/2) rounds the sum: up to half a float32 step of |x| <= 30; a
        # layer norm's outputs reach ~3 and sum their rounding over the row's mean and variance
        atol = {"Cos": 30 * 2.0 ** -23, "LayerNormalization": 1e-6}.get(op, 3e-7)
        np.testing.assert_allclose(got, want, rtol=2e-6, atol=atol, err_msg=op)


def test_an_accelerator_target_keeps_its_native_operators(tiny, exported, tmp_path):
    """`--target qnn_ep`: the operators on QNN's list stay as they are (GridSample,
    LayerNormalization, Erf), every node is on the list, and the graph still equals PyTorch."""
    import yaml

    from device_profiles.schema import OPERATOR_DIR

    _, _, inputs = exported
    qnn = set(yaml.safe_load((OPERATOR_DIR / "qnn_ep.yaml").read_text())["ops"])
    for name in ("refiner", "classifier"):
        spec = graph_specs(tiny)[name]
        proto = export_graph(spec["module"], inputs[name][0], spec["inputs"], spec["outputs"], tmp_path / f"{name}.onnx",
                             target="qnn_ep")
        ops = {n.op_type for n in proto.graph.node}
        assert ops <= qnn, ops - qnn
        assert ({"GridSample", "LayerNormalization", "Softplus"} if name == "refiner" else {"Erf"}) <= ops
        rows = compare(name, spec["outputs"], run_torch(spec["module"], inputs[name]),
                       run_onnx(onnx_session(tmp_path / f"{name}.onnx"), inputs[name]))
        assert all(r.passed for r in rows), rows
    with pytest.raises(ValueError, match="export target 'nnapi': expected one of mobile, qnn_ep, coreml_mlprogram"):
        export_graph(spec["module"], inputs[name][0], spec["inputs"], spec["outputs"], tmp_path / "x.onnx", target="nnapi")
