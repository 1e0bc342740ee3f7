"""The bundle format (schema, older schemas, verification), the session factory, the engine,
and the runtime running a variant."""
import json
import logging
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import onnx
import pytest

from common.outputs import OutputError

import bundle as fmt

ROOT = Path(__file__).resolve().parents[1]


def _copy(src: Path, dst: Path) -> Path:
    shutil.copytree(src, dst)
    return dst


def _runtime(*args) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "runtime", *map(str, args)], cwd=ROOT, capture_output=True, text=True)


def _as_schema_1(manifest: dict) -> dict:
    """The same bundle as a schema-1 manifest described it (FP32 files under `graphs`,
    vectors under `conformance.graphs`, no variants or choice)."""
    m = json.loads(json.dumps(manifest))
    fp32 = m.pop("variants")["fp32"]["graphs"]
    m.pop("choice")
    m["schema_version"] = 1
    m["conformance"]["graphs"] = {g: e["conformance"] for g, e in fp32.items()}
    for g, e in fp32.items():
        m["graphs"][g]["file"] = e["file"]
    return m


def test_runtime_and_bundle_import_neither_torch_model_export_nor_sim():
    code = ("import sys, bundle, dataset, runtime, runtime.__main__, runtime.bench, runtime.replay, quantize, "
            "quantize.__main__; bad = [m for m in ('torch', 'model', 'export', 'sim') if m in sys.modules]; "
            "print(bad); sys.exit(1 if bad else 0)")
    result = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True)
    assert result.returncode == 0, result.stdout + result.stderr


def test_manifest_is_schema_2_with_fp32_variant_hashes_and_choice(tiny_bundle):
    root, manifest = tiny_bundle
    assert manifest["schema_version"] == fmt.SCHEMA_VERSION == 2
    for g in fmt.GRAPHS:
        e = fmt.graph_entry(manifest, "fp32", g)
        assert e["precision"] == "fp32" and e["sha256"] == manifest["files"][e["file"]]
        assert (root / e["conformance"]["file"]).is_file()
        assert "file" not in manifest["graphs"][g]  # the interface only; files live in the variants
    assert manifest["choice"] == {"cpu": "fp32", "gpu": "fp32", "npu": None}
    lnes = manifest["input"]["lnes"]
    assert lnes == {"mode": manifest["model"]["config"]["input"]["lnes_mode"],
                    "dt_us": manifest["model"]["config"]["input"]["lnes_dt_us"]}
    assert fmt.resolve_variant(manifest, "auto", "npu") == "fp32"  # nothing integer chosen yet


def test_a_schema_1_bundle_reads_verifies_and_runs(tiny_bundle, tmp_path):
    b = _copy(tiny_bundle[0], tmp_path / "v1")
    (b / "manifest.json").write_text(json.dumps(_as_schema_1(tiny_bundle[1])))
    m = fmt.read_manifest(b)
    assert m["schema_version"] == 2 and m["upgraded_from_schema"] == 1
    assert fmt.graph_entry(m, "fp32", "refiner") == fmt.graph_entry(tiny_bundle[1], "fp32", "refiner")
    fmt.verify(b, m)
    from runtime import replay_recording, run_conformance

    assert all(r.passed for r in run_conformance(b))
    assert all(r.passed for r in replay_recording(b))


@pytest.mark.parametrize("version, hint", [(3, "update the toolchain"), (0, "re-export the bundle")])
def test_an_unknown_schema_is_refused_naming_its_version(tiny_bundle, tmp_path, version, hint):
    b = _copy(tiny_bundle[0], tmp_path / "b")
    m = json.loads((b / "manifest.json").read_text())
    m["schema_version"] = version
    (b / "manifest.json").write_text(json.dumps(m))
    with pytest.raises(fmt.BundleError, match=rf"manifest\.json: schema_version: {version} is not one .*{hint}"):
        fmt.read_manifest(b)
    result = _runtime("conformance", b)
    assert result.returncode == 2 and f"schema_version: {version}" in result.stderr
    assert "Traceback" not in result.stderr


def test_errors_name_the_dotted_key(tiny_bundle, tmp_path):
    m = json.loads(json.dumps(tiny_bundle[1]))
    del m["variants"]["fp32"]["graphs"]["refiner"]["sha256"]
    with pytest.raises(fmt.BundleError, match=r"x\.json: variants\.fp32\.graphs\.refiner\.sha256: missing"):
        fmt.validate(m, Path("x.json"))
    m = json.loads(json.dumps(tiny_bundle[1]))
    m["choice"]["npu"] = "int4"
    with pytest.raises(fmt.BundleError, match=r"choice\.npu: names variant 'int4'"):
        fmt.validate(m, Path("x.json"))
    del m["input"]["lnes"]["dt_us"]
    with pytest.raises(fmt.BundleError, match=r"input\.lnes\.dt_us: missing"):
        fmt.validate(m, Path("x.json"))


def _flip_a_weight_byte(path: Path) -> None:
    """One byte of the largest initializer changed: the graph still loads and runs."""
    proto = onnx.load(str(path))
    init = max(proto.graph.initializer, key=lambda t: len(t.raw_data))
    raw = bytearray(init.raw_data)
    raw[len(raw) // 2] ^= 0x01
    init.raw_data = bytes(raw)
    onnx.save(proto, str(path))
    onnx.checker.check_model(str(path))


def test_a_tampered_graph_is_refused_by_run_replay_and_conformance(tiny_bundle, tmp_path):
    b = _copy(tiny_bundle[0], tmp_path / "b")
    _flip_a_weight_byte(b / "backbone.onnx")
    rec = b / "conformance" / "recording"
    runs = {"run": ("run", "--bundle", b, "--left", rec / "left.raw", "--right", rec / "right.raw", "--quiet"),
            "replay": ("replay", b), "conformance": ("conformance", b)}
    for verb, args in runs.items():
        result = _runtime(*args)
        assert result.returncode == 2, (verb, result.stderr)
        assert f"{b / 'backbone.onnx'}: sha256 differs" in result.stderr, (verb, result.stderr)
        assert "Traceback" not in result.stderr
    result = _runtime(*runs["run"], "--no-verify")
    assert result.returncode == 0 and "not verified" in result.stderr
    assert json.loads(result.stdout)["verified"] is False


def test_a_variant_runs_and_auto_follows_the_choice(tiny_bundle, tmp_path):
    """An FP32 copy written as a variant: runs under its own name, `auto` picks it once the
    manifest chooses it for the CPU, and its poses equal FP32's."""
    b = _copy(tiny_bundle[0], tmp_path / "b")
    m = fmt.read_manifest(b)
    (b / "copy").mkdir()
    graphs = {}
    for g in fmt.GRAPHS:
        e = fmt.graph_entry(m, "fp32", g)
        shutil.copyfile(b / e["file"], b / "copy" / f"{g}.onnx")
        graphs[g] = {**e, "file": f"copy/{g}.onnx"}
    m["variants"]["copy"] = {"precision": "fp32", "graphs": graphs, "gate": None}
    m["choice"]["cpu"] = "copy"
    fmt.write_manifest(b, m)
    fmt.verify(b)
    rec = b / "conformance" / "recording"
    outs = {}
    for variant in ("fp32", "auto"):
        out = tmp_path / f"{variant}.jsonl"
        result = _runtime("run", "--bundle", b, "--left", rec / "left.raw", "--right", rec / "right.raw", "--quiet",
                          "--mode", "full", "--variant", variant, "--out", out)
        assert result.returncode == 0, result.stderr
        summary = json.loads(result.stdout)
        assert summary["variant"] == ("copy" if variant == "auto" else "fp32")
        assert summary["execution_providers"] == ["CPUExecutionProvider"] and summary["unit"] == "cpu"
        outs[variant] = [{k: v for k, v in json.loads(line).items() if k not in ("latency_ms", "compute_ms")}
                         for line in out.read_text().splitlines()]
    assert outs["fp32"] and outs["auto"] == outs["fp32"]
    result = _runtime("conformance", b)
    assert result.returncode == 0 and "copy/refiner" in result.stdout
    bad = _runtime("run", "--bundle", b, "--left", rec / "left.raw", "--right", rec / "right.raw", "--variant", "int4")
    assert bad.returncode == 2 and "variants.int4: no such variant" in bad.stderr


def test_runtime_runs_int8_graphs(tiny_bundle, tmp_path):
    from device_profiles.variants import make_int8_bundle

    b = make_int8_bundle(tiny_bundle[0], tmp_path / "b8", samples=2)
    rec = b / "conformance" / "recording"
    result = _runtime("run", "--bundle", b, "--left", rec / "left.raw", "--right", rec / "right.raw", "--quiet",
                      "--mode", "full", "--variant", "int8", "--out", tmp_path / "p.jsonl")
    assert result.returncode == 0, result.stderr
    summary = json.loads(result.stdout)
    assert summary["variant"] == "int8" and set(summary["precision"].values()) == {"int8"}
    assert summary["frames"] == len((tmp_path / "p.jsonl").read_text().splitlines()) > 0
    ops = {n.op_type for n in onnx.load(str(b / "int8" / "backbone.onnx")).graph.node}
    assert "QuantizeLinear" in ops


def test_run_full_matches_the_recorded_pytorch_poses(tiny_bundle):
    """The engine the quantization gate uses reproduces the export's PyTorch frames."""
    root, manifest = tiny_bundle
    b = fmt.open_bundle(root)
    entry = manifest["conformance"]["recording"]
    expected = fmt.read_vectors(root / entry["expected"])
    import events

    views = [events.read_events(root / entry[v]).rescaled(b.width, b.height) for v in ("left", "right")]
    run = fmt.run_full(fmt.Engine(b), views, expected["t_us"], window=b.classifier_window)
    for key, got in (("joints_3d", run.joints_3d), ("keypoints_2d_refined", run.keypoints_2d_refined)):
        assert fmt.agreement(got, expected[key], expected[f"tol.{key}"]).passed, key
    assert run.logits.shape == (38,) and np.isfinite(run.logits).all()


def test_session_factory_names_providers_and_falls_back_to_cpu(tiny_bundle, caplog):
    path = tiny_bundle[0] / "classifier.onnx"
    with caplog.at_level(logging.WARNING):
        s = fmt.make_session(path, providers=("qnn", "cpu"))
    assert s.get_providers() == ["CPUExecutionProvider"]
    assert "QNNExecutionProvider: not in this ONNX Runtime build" in caplog.text
    with pytest.raises(fmt.BundleError, match="execution provider 'warp': unknown"):
        fmt.make_session(path, providers=("warp",))
    with pytest.raises(fmt.BundleError, match=r"notes\.onnx: cannot load the graph"):
        (tiny_bundle[0].parent / "notes.onnx").write_text("not a graph")
        fmt.make_session(tiny_bundle[0].parent / "notes.onnx")


def test_tolerance_rule_and_agreement():
    assert fmt.output_tolerance("mm", np.array([500.0]))[1] == fmt.MM_TOLERANCE
    assert fmt.output_tolerance("px", np.array([-300.0, 2.0]))[1] == pytest.approx(300 * fmt.NORMALIZED_TOLERANCE)
    a = fmt.agreement(np.array([1.0, 2.0, np.nan]), np.array([1.0, 2.1, 3.0]), 0.2)
    assert not a.passed and a.ratio == np.inf  # NaN where the reference is finite fails
    b = fmt.agreement(np.array([1.0, np.nan]), np.array([1.05, np.nan]), np.array([0.1, 0.1]))
    assert not b.passed  # NaN on both sides is no agreement: a graph computing NaN fails
    c = fmt.agreement(np.array([1.0, 2.0]), np.array([1.05, 2.0]), np.array([0.1, 0.1]))
    assert c.passed and c.max_abs == pytest.approx(0.05)


def test_export_refuses_to_replace_a_folder_that_is_not_a_bundle(tmp_path, tiny_rig):
    from export.bundle import write_bundle
    from model import create_model

    target = tmp_path / "mine"
    target.mkdir()
    (target / "thesis.tex").write_text("years of work")
    with pytest.raises(OutputError, match="not a bundle"):
        write_bundle(create_model("tiny", seed=0).eval(), tiny_rig, target, samples=2, log=lambda *_: None)
    assert (target / "thesis.tex").read_text() == "years of work"


def test_a_profile_unit_names_its_manifest_unit():
    assert [fmt.unit_kind(u) for u in ("cpu", "cpu_2t", "gpu_vulkan", "npu")] == ["cpu", "cpu", "gpu", "npu"]
    with pytest.raises(fmt.BundleError, match="'npux': not one of cpu, npu, gpu"):
        fmt.unit_kind("npux")
