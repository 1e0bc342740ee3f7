"""device_profiles: measurements database, zoo graphs, the fit and its held-out split, error
bands and MARGINAL verdicts, `profile` on plain ONNX files, the host check. Tiny graphs only."""
import copy
import csv
import json

import numpy as np
import onnx
import pytest
import yaml
from onnx import TensorProto, helper

from device_profiles import measured, zoo
from device_profiles.__main__ import main
from device_profiles.fit import (
    FitError,
    apply_fit,
    as_precision,
    fit_profile,
    fit_unit,
    measurement_cost,
    select,
    split_models,
)
from device_profiles.profiler import (
    cost_model,
    estimate_graph,
    format_report,
    profile_pipeline,
    verdict,
)
from device_profiles.schema import PROFILE_DIR, load_profile, parse_profile

# --- synthetic measurements with known efficiencies --------------------------------------------
TRUTH = {"conv": 0.5, "matmul": 0.3, "memory": 0.8, "weights": 0.6, "dispatch_us": 5.0, "call_us": 40.0}


def tiny_net(name, size, channels, layers, tokens_out):
    """Convs (compute-bound for large size x channels) then a MatMul over the pixels."""
    n = zoo.Net(name, (1, 3, size, size), weights=True, normalize=False)
    x = n.x0
    for _ in range(layers):
        x = n.conv(x, channels, 3, act=None)
    c, h, w = n.shapes[x]
    x = n.transpose(n.reshape(x, (c, h * w)), (0, 2, 1))
    x = n.linear(x, tokens_out, bias=False)
    return n.model(x)


def _fact(v, src="test"):
    return {"value": float(v), "provenance": "estimate", "source": src}


def npu_profile(truth: bool) -> dict:
    """xr2_gen2 with its NPU unit replaced: the truth (memory measured apart) or a guess."""
    d = yaml.safe_load((PROFILE_DIR / "xr2_gen2.yaml").read_text())
    u = d["compute_units"]["npu"]
    for k in ("memory_efficiency", "weight_memory_efficiency", "precision_overheads", "precision_efficiency",
              "latency_error_band", "fit", "inference_overhead_us", "schedule", "runtime", "runtimes",
              "input_ns_per_byte", "fusion"):
        u.pop(k, None)
    for c in u["efficiency"]:
        u["efficiency"][c] = _fact(0.25)
    if truth:
        u["efficiency"]["conv"] = _fact(TRUTH["conv"])
        u["efficiency"]["matmul"] = _fact(TRUTH["matmul"])
        u["memory_efficiency"] = {"fp16": _fact(TRUTH["memory"])}
        u["weight_memory_efficiency"] = {"fp16": _fact(TRUTH["weights"])}
        u["dispatch_overhead_us"] = _fact(TRUTH["dispatch_us"])
        u["inference_overhead_us"] = _fact(TRUTH["call_us"])
    else:
        u["dispatch_overhead_us"] = _fact(1.0)
    return d


@pytest.fixture(scope="module")
def synthetic(tmp_path_factory):
    """(folder, csv path, guess-profile path): 10 tiny models 'measured' on the truth profile."""
    root = tmp_path_factory.mktemp("synthetic")
    truth = parse_profile(npu_profile(True), "truth.yaml")
    guess = root / "guess.yaml"
    guess.write_text(yaml.safe_dump(npu_profile(False), sort_keys=False))
    rows = []
    specs = [(16, 8, 1, 16), (96, 96, 2, 32), (128, 64, 3, 64), (48, 16, 8, 8), (112, 128, 1, 128), (32, 64, 4, 2048),
             (16, 128, 2, 4096), (80, 24, 2, 48), (8, 256, 1, 8192), (20, 96, 12, 1024)]
    for k, spec in enumerate(specs):
        name = f"m{k}"
        path = root / f"{name}.onnx"
        onnx.save(tiny_net(name, *spec), str(path))
        cost = as_precision(cost_model(path)["model"][0], "fp16")
        ms = estimate_graph(cost, truth, "npu", "fp16").latency_s * 1e3
        rows.append({"model": name, "onnx": path.name, "device": "synthetic NPU", "profile": "xr2_gen2", "unit": "npu",
                     "runtime": "test", "published_precision": "float", "precision": "fp16", "latency_ms": f"{ms:.9g}",
                     "statistic": "exact", "source_repo": "tests", "source_path": "synthetic"})
    table = root / "m.csv"
    with open(table, "w", newline="") as f:
        w = csv.DictWriter(f, ["model", "onnx", "device", "profile", "unit", "runtime", "published_precision",
                               "precision", "latency_ms", "statistic", "source_repo", "source_path"])
        w.writeheader()
        w.writerows(rows)
    return root, table, guess


def test_fit_recovers_known_efficiencies(synthetic):
    _, table, guess = synthetic
    data, fits = fit_profile("xr2_gen2", measured.read(table), [str(table)], fraction=0, profile_path=guess,
                             log=lambda *_: None)
    f = fits["npu"]
    want = {("fp16", "conv"): 1 / TRUTH["conv"], ("fp16", "matmul"): 1 / TRUTH["matmul"],
            ("memory", "fp16"): 1 / TRUTH["memory"], ("weights", "fp16"): 1 / TRUTH["weights"],
            ("dispatch", "fp16"): TRUTH["dispatch_us"] * 1e-6, ("call",): TRUTH["call_us"] * 1e-6}
    for k, v in want.items():
        if f.fitted.get(k):
            assert f.values[k] == pytest.approx(v, rel=0.03), k
    assert f.fitted[("fp16", "conv")] and f.fitted[("call",)]
    assert max(abs(r["error_pct"]) for r in f.rows_train) < 1.0
    # the written profile predicts what the fit predicted, with the measured provenance and a source
    prof = parse_profile(data, "fitted.yaml")
    unit = prof.units["npu"]
    assert unit.efficiency["conv"].provenance == "measured" and "fitted" in unit.efficiency["conv"].source
    for r, m in zip(f.rows_train, measured.read(table)):
        assert estimate_graph(measurement_cost(m), prof, "npu", "fp16").latency_s * 1e3 == pytest.approx(
            r["predicted_ms"], rel=1e-3)  # the profile keeps 4 significant digits


def test_held_out_models_never_enter_the_fit(synthetic, tmp_path):
    _, table, guess = synthetic
    rows = measured.read(table)
    for m in rows:
        m.file = str(table)  # onnx paths stay relative to the original table
    spoiled = [m for m in rows]
    for m in spoiled:
        if m.model == "m3":
            m.latency_ms *= 100  # a wildly wrong figure: must not move the fit when held out
    prof = parse_profile(yaml.safe_load(guess.read_text()), str(guess))
    held = fit_unit(spoiled, prof, "npu", holdout=["m3"])
    without = fit_unit([m for m in rows if m.model != "m3"], prof, "npu", fraction=0)
    assert held.held_out == ["m3"] and "m3" not in held.train
    for k in without.keys:
        assert held.values[k] == pytest.approx(without.values[k], rel=1e-9), k
    assert held.rows_held[0]["model"] == "m3" and held.rows_held[0]["ratio"] == pytest.approx(100, rel=0.05)
    train, out = split_models([f"m{k}" for k in range(10)], 0.3, seed=0)
    assert len(out) == 3 and not set(train) & set(out)
    assert split_models([f"m{k}" for k in range(10)], 0.3, seed=0) == (train, out)  # deterministic


def _noisy_rows(table, keep=None):
    """The synthetic rows with a deterministic +-5 % disturbance (a fit to exact figures has
    no residual, so no spread), only the models of `keep` when given."""
    rows = [m for m in measured.read(table) if keep is None or m.model in keep]
    for k, m in enumerate(rows):
        m.file = str(table)
        m.latency_ms *= 1.05 if k % 2 else 0.95
    return rows


def test_fit_reports_each_terms_interval_and_profile_names_what_the_data_leave_loose(synthetic):
    _, table, guess = synthetic
    prof = parse_profile(yaml.safe_load(guess.read_text()), str(guess))
    rows = measured.read(table)
    small = min(rows, key=lambda m: m.latency_ms)
    costs = cost_model(table.parent / small.onnx, "fp16")

    def profile_small(fit):
        data = apply_fit(yaml.safe_load(guess.read_text()), fit, [str(table)], "synthetic")
        fitted = parse_profile(data, "fitted.yaml")
        report = profile_pipeline(costs, fitted, unit="npu", precision="fp16")
        return report["graphs"]["model"]["fit_uncertainty"], format_report(report)

    every = fit_unit(_noisy_rows(table), prof, "npu", fraction=0)
    call = ("call",)
    assert every.fitted[call] and 1.0 < every.x95(call) < 2.0  # the small models pin the per-call time
    record = every.uncertainty_record()
    n = len(record["terms"])
    assert len(record["x95"]) == n and len(record["correlation"]) == n
    assert all(record["correlation"][i][i] == pytest.approx(1.0, abs=1e-3) for i in range(n))
    u, text = profile_small(every)
    assert u["x95"] is not None and u["x95"] < 2.0 and "uncertain:" not in text

    # without the fast models the per-call and per-node times trade against each other
    slow = sorted(rows, key=lambda m: m.latency_ms)[-4:]
    loose = fit_unit(_noisy_rows(table, {m.model for m in slow}), prof, "npu", fraction=0)
    u, text = profile_small(loose)
    flagged = [t for t in u["terms"] if not t["pinned"]]
    assert flagged and "uncertain: model: the term" in text
    assert all(t["term"].startswith(("call", "dispatch")) or "prior" in t["why"] for t in flagged)


def test_leave_one_family_out_holds_each_family_out_whole(synthetic):
    """Grouped cross-validation: each group's models are predicted by a fit that saw none of
    them (a wrong figure inside a group moves no other group's predictions), per-group table."""
    from device_profiles.fit import cross_validate, format_groups

    _, table, guess = synthetic
    rows = measured.read(table)
    for m in rows:
        m.file = str(table)
    prof = parse_profile(yaml.safe_load(guess.read_text()), str(guess))
    family = {f"m{k}": ("small", "small", "mid", "mid", "mid", "big", "big", "mid", "big", "small")[k] for k in range(10)}
    cv = cross_validate(rows, prof, "npu", group=family.get)
    assert sorted(r["model"] for r in cv) == sorted(m.model for m in rows)
    assert all(r["group"] == family[r["model"]] for r in cv)
    for m in rows:
        if family[m.model] == "big":
            m.latency_ms *= 50
    spoiled = cross_validate(rows, prof, "npu", group=family.get)
    for a, b in zip(cv, spoiled):
        assert a["model"] == b["model"]
        if a["group"] != "big":  # fitted on the spoiled family: these move
            continue
        assert b["predicted_ms"] == pytest.approx(a["predicted_ms"], rel=1e-9)  # never saw its own figures
    assert any(b["predicted_ms"] != pytest.approx(a["predicted_ms"], rel=1e-6)
               for a, b in zip(cv, spoiled) if a["group"] != "big")  # the others did see them
    table_md = format_groups(cv)
    off = sum(max(r["ratio"], 1 / r["ratio"]) > 1.5 for r in cv)
    assert table_md.count("\n") == 1 + 3 + off and "| big | m5, m6, m8 | 3 |" in table_md
    listed = [line for line in format_groups(spoiled).splitlines() if line.startswith("outside 1.5x")]
    assert {f"m{k}" for k in (5, 6, 8)} <= {line.split(": ")[1].split()[0] for line in listed}  # 50x their prediction
    with pytest.raises(FitError, match="holds every model"):
        cross_validate(rows, prof, "npu", group=lambda model: "all")


def test_a_refit_of_the_same_rows_gives_the_same_profile(synthetic, tmp_path):
    """A fit records the priors it started from and the next one starts there, not from the
    numbers the last fit wrote (which would count the same rows again as a prior)."""
    _, table, guess = synthetic
    quiet = {"log": lambda *_: None}
    first, f1 = fit_profile("xr2_gen2", _noisy_rows(table), [str(table)], fraction=0, profile_path=guess, **quiet)
    assert first["compute_units"]["npu"]["fit"]["priors"]["fp16/conv"] == 0.25  # the guess's own number
    path = tmp_path / "fitted.yaml"
    path.write_text(yaml.safe_dump(first, sort_keys=False))
    _, f2 = fit_profile("xr2_gen2", _noisy_rows(table), [str(table)], fraction=0, profile_path=path, **quiet)
    assert f2["npu"].values == pytest.approx(f1["npu"].values, rel=1e-9)
    del first["compute_units"]["npu"]["fit"]["priors"]  # without the record: a prior of the last fit's numbers
    path.write_text(yaml.safe_dump(first, sort_keys=False))
    _, f3 = fit_profile("xr2_gen2", _noisy_rows(table), [str(table)], fraction=0, profile_path=path, **quiet)
    assert f3["npu"].values != pytest.approx(f1["npu"].values, rel=1e-6)


def test_a_second_runtime_is_fitted_apart_and_chosen_by_name(synthetic, tmp_path):
    """`fit --runtime` on rows of another runtime writes units.<u>.runtimes.<name>, leaving
    the unit's own numbers as they were; `for_runtime` (profile --runtime) predicts with them."""
    from device_profiles.schema import ProfileError

    _, table, guess = synthetic
    first, _ = fit_profile("xr2_gen2", measured.read(table), [str(table)], fraction=0, profile_path=guess,
                           log=lambda *_: None)
    assert first["compute_units"]["npu"]["runtime"] == "test"
    path = tmp_path / "fitted.yaml"
    path.write_text(yaml.safe_dump(first, sort_keys=False))
    slower = measured.read(table)
    for m in slower:
        m.runtime, m.latency_ms = "other", m.latency_ms * 2
        m.file = str(table)
    both, _ = fit_profile("xr2_gen2", slower, [str(table)], runtime="other", fraction=0, profile_path=path,
                          log=lambda *_: None)
    npu = both["compute_units"]["npu"]
    assert set(npu["runtimes"]) == {"other"} and npu["runtime"] == "test"
    assert {k: v for k, v in npu.items() if k != "runtimes"} == first["compute_units"]["npu"]
    prof = parse_profile(both, "both.yaml")
    assert prof.runtimes()["npu"] == ["test", "other"]
    cost = measurement_cost(slower[0])
    t_own = estimate_graph(cost, prof, "npu", "fp16").latency_s
    t_other = estimate_graph(cost, prof.for_runtime("other"), "npu", "fp16").latency_s
    assert t_other == pytest.approx(2 * t_own, rel=0.05)
    assert prof.for_runtime("test") is not prof and estimate_graph(cost, prof.for_runtime("test"), "npu",
                                                                   "fp16").latency_s == t_own
    with pytest.raises(ProfileError, match="no numbers for runtime 'tflite'.*npu: test, other"):
        prof.for_runtime("tflite")
    # the shipped XR2 Gen 2 profile: `profile --runtime` names the runtime in its report
    root = synthetic[0]
    for runtime in ("tflite", "qnn_dlc"):
        out = tmp_path / f"{runtime}.json"
        assert main(["profile", str(root / "m1.onnx"), "--device", "xr2_gen2", "--unit", "npu", "--precision", "fp16",
                     "--runtime", runtime, "--json", str(out)]) == 0
        assert json.loads(out.read_text())["runtimes"] == {"npu": runtime}


def test_marginal_when_the_budget_lies_in_the_band():
    assert verdict("latency", 10.0, 12.0, "ms", band=(8.0, 14.0))["status"] == "MARGINAL"
    assert verdict("latency", 10.0, 15.0, "ms", band=(8.0, 14.0))["status"] == "PASS"
    assert verdict("latency", 10.0, 7.0, "ms", band=(8.0, 14.0))["status"] == "FAIL"
    assert verdict("fps", 100.0, 90.0, "Hz", True, band=(80.0, 120.0))["status"] == "MARGINAL"
    assert verdict("fps", 100.0, 70.0, "Hz", True, band=(80.0, 120.0))["status"] == "PASS"
    v = verdict("latency", 10.0, 12.0, "ms")
    assert v["status"] == "PASS" and v["band"] == [10.0, 10.0]


def test_pipeline_band_comes_from_the_measured_unit():
    prof = load_profile("xr2_gen2")
    band = prof.band("npu")
    assert band.high.provenance == "measured" and band.low.value < 1 < band.high.value
    costs = cost_model_of("squeezenet1_1", "int8")
    rep = profile_pipeline(costs, prof, precision="int8")
    lat = rep["verdicts"][0]
    assert lat["band"] == pytest.approx([lat["value"] * band.low.value, lat["value"] * band.high.value])
    budget = lat["value"] * (band.low.value + 1) / 2 + lat["value"] * 0  # inside the band, below the estimate
    rep = profile_pipeline(costs, prof, precision="int8", overrides={"latency_budget_ms": budget})
    assert rep["verdicts"][0]["status"] == "MARGINAL"
    assert rep["power_band"]["provenance"] == "estimate" and "estimate" in rep["power_reference"]["summary"]


def cost_model_of(name, precision):
    cost = zoo_cost(name)
    return {"model": (as_precision(cost, precision), f"{name}.onnx")}


_ZC = {}


def zoo_cost(name):
    if name not in _ZC:
        _ZC[name] = graph_cost_of(zoo.build(name))
    return _ZC[name]


# --- profile on a plain ONNX file and its errors -----------------------------------------------
def small_onnx(path, symbolic=False):
    x = helper.make_tensor_value_info("x", TensorProto.FLOAT, ["batch" if symbolic else 1, 8])
    w = onnx.numpy_helper.from_array(np.ones((8, 4), np.float32), "w")
    g = helper.make_graph([helper.make_node("MatMul", ["x", "w"], ["y"]), helper.make_node("Relu", ["y"], ["z"])], "g",
                          [x], [helper.make_tensor_value_info("z", TensorProto.FLOAT, None)], [w])
    onnx.save(helper.make_model(g, opset_imports=[helper.make_opsetid("", 17)]), str(path))
    return path


def test_profile_plain_onnx_report_json_charts(tmp_path, capsys):
    model = small_onnx(tmp_path / "tiny.onnx")
    out = tmp_path / "r.json"
    rc = main(["profile", str(model), "--device", "xr2_gen2", "--precision", "int8", "--json", str(out), "--charts",
               str(tmp_path / "charts")])
    assert rc == 0
    rep = json.loads(out.read_text())
    assert list(rep["graphs"]) == ["model"] and rep["graphs"]["model"]["unit"] == "npu"
    assert rep["graphs"]["model"]["precision"] == "int8" and rep["model"] == str(model)
    assert {v["status"] for v in rep["verdicts"]} <= {"PASS", "FAIL", "MARGINAL"}
    assert all(len(v["band"]) == 2 for v in rep["verdicts"])
    for png in ("latency_by_op.png", "budgets.png"):
        assert (tmp_path / "charts" / png).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    text = capsys.readouterr().out
    assert "latency band" in text and "power band" in text
    sym = small_onnx(tmp_path / "sym.onnx", symbolic=True)
    assert main(["profile", str(sym), "--device", "raspberry_pi_5", "--dims", "batch=4"]) == 0
    assert "fp32" in capsys.readouterr().out
    # on the host the file is costed as ONNX Runtime runs it (host.ort_cost)
    assert main(["profile", str(model), "--device", "host", "--no-host-check", "--json", str(out)]) == 0
    assert json.loads(out.read_text())["graphs"]["model"]["unit"] == "cpu"


def test_profile_errors_are_one_line_naming_the_file(tmp_path, capsys):
    bad = tmp_path / "notes.onnx"
    bad.write_text("this is not a model\n")
    assert main(["profile", str(bad), "--device", "xr2_gen2"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and str(bad) in err and "not an ONNX model" in err and err.count("\n") == 1
    sym = small_onnx(tmp_path / "sym.onnx", symbolic=True)
    assert main(["profile", str(sym), "--device", "xr2_gen2"]) == 2
    err = capsys.readouterr().err
    assert str(sym) in err and "batch" in err and "--dims" in err and err.count("\n") == 1
    assert main(["profile", str(tmp_path / "missing.onnx"), "--device", "xr2_gen2"]) == 2
    assert "missing.onnx" in capsys.readouterr().err
    assert main(["profile", str(sym), "--device", "no_such_device"]) == 2
    assert "no device profile 'no_such_device'" in capsys.readouterr().err
    table = tmp_path / "m.csv"
    table.write_text("model,latency_ms,colour\nx,1,red\n")
    assert main(["fit", "--device", "xr2_gen2", "--measurements", str(table), "--dry-run"]) == 2
    assert "m.csv" in capsys.readouterr().err


# --- measurements database ----------------------------------------------------------------------
def test_database_rows_carry_their_provenance():
    rows = measured.database()
    assert len(rows) > 300
    for m in rows:
        assert m.source_repo and m.source_path and m.device and m.runtime and m.unit and m.latency_ms > 0
        assert m.source_commit and m.source_date
    xr2 = [m for m in rows if m.profile == "xr2_gen2" and m.precision]
    assert {m.precision for m in xr2} == {"fp16", "int8"} and {m.device for m in xr2} == {"QCS8450 (Proxy)"}
    assert {m.model for m in xr2 if m.model in zoo.MODELS} >= {"resnet18", "resnet50", "mobilenet_v2"}
    r18 = [m for m in xr2 if m.model == "resnet18" and m.runtime == "qnn_dlc" and m.source_commit.startswith("52c080d2")]
    assert sorted(m.latency_ms for m in r18) == [0.743, 2.432]  # DESIGN.md section 9
    assert {m.profile for m in rows} >= {"xr2_gen2", "raspberry_pi_5", "jetson_orin_nano_8gb"}


def test_ort_profile_is_a_measurement(tmp_path):
    import onnxruntime as ort

    model = small_onnx(tmp_path / "tiny.onnx")
    so = ort.SessionOptions()
    so.enable_profiling = True
    so.profile_file_prefix = str(tmp_path / "prof")
    sess = ort.InferenceSession(str(model), so, providers=["CPUExecutionProvider"])
    for _ in range(5):
        sess.run(None, {"x": np.ones((1, 8), np.float32)})
    trace = sess.end_profiling()
    rows = measured.read_ort_profile(trace, model, "my board", "cpu", "fp32", profile="raspberry_pi_5")
    assert len(rows) == 1 and rows[0].latency_ms > 0 and rows[0].onnx == str(model.resolve())
    assert measurement_cost(rows[0]).total("macs") == 8 * 4
    with pytest.raises(measured.MeasurementError, match="--ort-onnx"):
        measured.read(trace)


# --- zoo -----------------------------------------------------------------------------------------
def test_zoo_graphs_match_published_parameter_counts():
    for name, spec in zoo.MODELS.items():
        m = zoo.build(name)
        assert zoo.parameters(m) == pytest.approx(spec["params"], rel=0.005), name
    cost = zoo_cost("resnet50")
    assert cost.macs / 1e9 == pytest.approx(4.09, rel=0.01)  # torchvision's published 4.09 GMACs


def test_zoo_graph_with_weights_runs():
    import onnxruntime as ort

    # every builder's op forms run (calibrate-host times them), e.g. ReduceMean at opset 17
    for name in ("mobilenet_v3_small", "shufflenet_v2", "mnasnet05", "densenet121", "inception_v3"):
        size = 96 if name == "inception_v3" else 64
        m = zoo.build(name, weights=True, input_size=size)
        sess = ort.InferenceSession(m.SerializeToString(), providers=["CPUExecutionProvider"])
        (y,) = sess.run(None, {"image": np.random.default_rng(0).random((1, 3, size, size), np.float32)})
        assert y.shape == (1, 1000) and np.isfinite(y).all(), name


def test_small_published_graphs_run_and_come_near_their_published_layer_counts():
    import onnxruntime as ort

    rng = np.random.default_rng(0)
    lm = zoo.build("mediapipe_hand_landmarks", weights=True)
    outs = ort.InferenceSession(lm.SerializeToString(), providers=["CPUExecutionProvider"]).run(
        None, {"image": rng.random((1, 3, 224, 224), np.float32)})
    assert [o.shape for o in outs] == [(1, 63), (1, 1), (1, 1), (1, 63)]
    # AI Hub's TFLite export of it has 63 layers, activations fused into their convolutions
    cost = graph_cost_of(zoo.build("mediapipe_hand_landmarks"))
    assert abs(sum(n.runtime and not n.fused for n in cost.nodes) - 63) <= 3
    assert cost.input_bytes == 3 * 224 * 224 * 4
    g = zoo.build("mediapipe_gesture_mlp", weights=True)
    (p,) = ort.InferenceSession(g.SerializeToString(), providers=["CPUExecutionProvider"]).run(
        None, {"image": rng.random((1, 64), np.float32), "mirrored_hand": rng.random((1, 64), np.float32)})
    assert p.shape == (1, 8) and p.sum() == pytest.approx(1.0, abs=1e-5)
    assert abs(len(g.graph.node) - 83) <= 3  # its QNN export: 83 layers
    assert zoo.family("mediapipe_gesture_mlp") == zoo.family("mediapipe_hand_landmarks")
    face = zoo.build("facemap_3dmm", weights=True)
    (y,) = ort.InferenceSession(face.SerializeToString(), providers=["CPUExecutionProvider"]).run(
        None, {"image": rng.random((1, 3, 128, 128), np.float32)})
    assert y.shape == (1, 265) and np.isfinite(y).all()


def test_blazeblock_networks_run_and_come_near_their_published_layer_counts():
    """MediaPipe's BlazeBlock networks: runnable, the outputs of their references, within 10 %
    of the layer counts AI Hub publishes for their QNN exports, and their image read in place
    by the first convolution (no converted input), unlike a normalising ImageNet classifier."""
    import onnxruntime as ort

    rng = np.random.default_rng(0)
    expect = {"mediapipe_palm_detector": (197, [(1, 2944, 18), (1, 2944, 1)]),
              "mediapipe_hand_landmarks_256": (211, [(1, 1, 1, 1), (1, 1, 1, 1), (1, 63, 1, 1)]),
              "mediapipe_face_landmarks": (107, [(1, 1, 1, 1), (1, 1404, 1, 1)]),
              "mediapipe_pose_detector": (140, [(1, 896, 12), (1, 896, 1)]),
              "mediapipe_pose_landmarks": (293, [(1, 1, 1, 1), (1, 124, 1, 1), (1, 1, 128, 128)])}
    for name, (layers, shapes) in expect.items():
        assert zoo.family(name) == "blazeblock"
        size = zoo.MODELS[name]["input"]
        m = zoo.build(name, weights=True)
        outs = ort.InferenceSession(m.SerializeToString(), providers=["CPUExecutionProvider"]).run(
            None, {"image": rng.random((1, 3, size, size), np.float32)})
        assert [o.shape for o in outs] == shapes and all(np.isfinite(o).all() for o in outs), name
        cost = graph_cost_of(zoo.build(name))
        assert abs(sum(n.runtime and not n.fused for n in cost.nodes) - layers) <= 0.1 * layers, name
        assert cost.input_bytes == 3 * size * size * 4 and cost.converted_input_bytes == 0, name
    resnet = graph_cost_of(zoo.build("resnet18"))
    assert resnet.converted_input_bytes == resnet.input_bytes == 3 * 224 * 224 * 4


# --- the committed fits --------------------------------------------------------------------------
def test_fitted_profiles_reproduce_their_held_out_record():
    for name, unit, runtime in (("xr2_gen2", "npu", None), ("xr2_gen2", "npu", "tflite"), ("raspberry_pi_5", "cpu", None),
                                ("jetson_orin_nano_8gb", "cpu", None)):
        prof = load_profile(name).for_runtime(runtime)
        u = prof.units[unit]
        assert runtime is None or (u.runtime == runtime and u.fit["selection"].startswith(f"{name}/{unit}, runtime {runtime}"))
        assert u.fit and u.latency_error_band and u.latency_error_band.high.provenance == "measured"
        rec = u.fit["held_out"]
        assert rec and not set(u.fit["held_out_models"]) & set(u.fit["train_models"])
        for r in rec:
            cost = as_precision(zoo_cost(r["model"]), r["precision"])
            got = estimate_graph(cost, prof, unit, r["precision"]).latency_s * 1e3
            assert got == pytest.approx(r["predicted_ms"], rel=2e-3), (name, r)
    xr2 = load_profile("xr2_gen2").units["npu"].fit
    assert xr2["held_out_error"]["median_abs_error_pct"] < 25


def test_select_picks_one_runtime_and_modelled_rows():
    rows = measured.database()
    sel = select(rows, "xr2_gen2", runtime="qnn_dlc", log=lambda *_: None)
    assert list(sel) == ["npu"]
    assert {m.runtime for m in sel["npu"]} == {"qnn_dlc"} and all(m.precision in ("fp16", "int8") for m in sel["npu"])


# --- host --------------------------------------------------------------------------------------------
def test_host_check_warns_and_refits(tmp_path):
    from device_profiles.host import check_host, format_check, refit_host

    src = PROFILE_DIR / "host.yaml"
    d = yaml.safe_load(src.read_text())
    cpu = d["compute_units"]["cpu"]
    same = {"cpu_model": d.get("host", {}).get("cpu_model") or d["display_name"], "seconds": 0.1,
            "fp32_ops_s": cpu["peak_ops_per_s"]["fp32"]["value"], "int8_ops_s": cpu["peak_ops_per_s"]["int8"]["value"],
            "bandwidth_b_s": d["memory_bandwidth_gb_s"]["value"] * 1e9, "load_average": "0 -> 0", "onnxruntime": "x",
            "when": "now"}
    assert check_host(src, same)["differs"] == []
    slow = dict(same, cpu_model="Some Other CPU", fp32_ops_s=same["fp32_ops_s"] / 3)
    check = check_host(src, slow)
    assert len(check["differs"]) == 2 and "warning" in format_check(check)
    out = tmp_path / "host.yaml"
    data = refit_host(check, out)
    prof = load_profile(out)
    assert prof.units["cpu"].peak_ops_per_s["fp32"].value == pytest.approx(slow["fp32_ops_s"])
    assert prof.units["cpu"].peak_ops_per_s["fp32"].provenance == "measured"
    assert data["host"]["cpu_model"] == "Some Other CPU"
    assert check_host(out, slow)["differs"] == []
    # a host in its slow state: the L2-resident bandwidth is off, the peaks are not
    first = d["cache_bandwidth"]["points"][0]["gb_s"] * 1e9
    assert check_host(src, dict(same, cache_b_s=first))["differs"] == []
    check = check_host(src, dict(same, cache_b_s=first / 2))
    assert check["differs"] == [] and "L2-resident bandwidth" in check["state"]
    assert "another state" in format_check(check)
    pts = refit_host(check, out)["cache_bandwidth"]["points"]
    was = d["cache_bandwidth"]["points"]
    assert [q["gb_s"] for q in pts[:-1]] == pytest.approx([q["gb_s"] / 2 for q in was[:-1]], rel=1e-3)
    assert pts[-1]["gb_s"] == pytest.approx(was[-1]["gb_s"], rel=1e-3)  # DRAM: the probe's own figure


def test_host_state_line_warns_when_the_host_ran_in_another_state():
    from device_profiles.host import state_line

    assert "warning" not in state_line({"before": 80e9, "after": 90e9}, 82e9)
    line = state_line({"before": 40e9, "after": 80e9}, 82e9)
    assert "40 GB/s before the timing" in line and "warning" in line and "x0.49" in line
    assert "no cache curve" in state_line({"after": 80e9}, None)
    kept = state_line({"before": 40e9, "after": 80e9}, 82e9, rounds_in_state=2)  # two rounds ran in the state
    assert "warning" not in kept and "2 rounds ran in that state" in kept
    assert "warning" in state_line({"before": 40e9, "after": 80e9}, 82e9, rounds_in_state=1)


def test_host_check_tells_cpus_of_one_model_name_apart_where_the_profile_records_them(tmp_path):
    from device_profiles.host import check_host

    d = yaml.safe_load((PROFILE_DIR / "host.yaml").read_text())
    d.pop("host", None)
    d["display_name"] = "development host (AMD EPYC, ONNX Runtime CPU)"
    cpu = d["compute_units"]["cpu"]
    probe = {"cpu_model": "AMD EPYC (family 25 model 17; features avx2 avx512_vnni)", "seconds": 0.1,
             "fp32_ops_s": cpu["peak_ops_per_s"]["fp32"]["value"], "int8_ops_s": cpu["peak_ops_per_s"]["int8"]["value"],
             "bandwidth_b_s": d["memory_bandwidth_gb_s"]["value"] * 1e9, "load_average": "0 -> 0", "onnxruntime": "x",
             "when": "now"}
    old = tmp_path / "old.yaml"
    old.write_text(yaml.safe_dump(d))
    assert check_host(old, probe)["differs"] == []  # a profile that names the model alone
    d["host"] = {"cpu_model": "AMD EPYC (family 25 model 1; features avx2)"}
    new = tmp_path / "new.yaml"
    new.write_text(yaml.safe_dump(d))
    differs = check_host(new, probe)["differs"]
    assert len(differs) == 1 and "family 25 model 17" in differs[0]
    d["host"] = {"cpu_model": probe["cpu_model"]}
    new.write_text(yaml.safe_dump(d))
    assert check_host(new, probe)["differs"] == []


def test_host_band_is_written_and_only_widened(tmp_path):
    from device_profiles.host import write_host_band

    out = tmp_path / "host.yaml"
    d = yaml.safe_load((PROFILE_DIR / "host.yaml").read_text())
    d["compute_units"]["cpu"].pop("latency_error_band", None)
    out.write_text("# test\n" + yaml.safe_dump(d))
    row = lambda measured, predicted: {"bundle": "b/x", "measured_ms": measured, "predicted_ms": predicted}  # noqa: E731
    write_host_band([row(1.0, 1.25), row(1.5, 1.0)], out)
    band = load_profile(out).band("cpu")
    assert (band.low.value, band.high.value) == (0.8, 1.5) and band.low.provenance == "measured"
    write_host_band([row(1.0, 1.0), row(3.0, 1.0)], out)  # a slower spell widens the top only
    band = load_profile(out).band("cpu")
    assert (band.low.value, band.high.value) == (0.8, 3.0)
    assert out.read_text().startswith("# test\n")


def test_host_fit_to_wall_times_recovers_the_machine(tmp_path):
    """calibrate-host's fit: graph wall times 'measured' on a known host are fitted back."""
    from device_profiles.host import fit_host, host_measurements
    from device_profiles.profiler import floor_s, node_time_s

    truth = yaml.safe_load((PROFILE_DIR / "host.yaml").read_text())
    cpu = truth["compute_units"]["cpu"]
    for k in ("fit", "latency_error_band", "schedule", "memory_efficiency", "weight_memory_efficiency",
              "precision_overheads"):
        cpu.pop(k, None)
    cpu["efficiency"]["conv"] = _fact(0.4)
    cpu["efficiency"]["matmul"] = _fact(0.7)
    cpu["dispatch_overhead_us"], cpu["inference_overhead_us"] = _fact(3.0), _fact(20.0)
    # a floor that holds the few-channel convolutions of the small models up: the fit keeps it
    cpu["pixel_floor_ns"] = {"fp32": {"conv": _fact(100.0)}}
    truth["compute_units"] = {"cpu": cpu}
    prof = parse_profile(truth, "truth.yaml")
    items = []
    for k, spec in enumerate([(16, 8, 1, 16), (96, 96, 2, 32), (48, 16, 8, 8), (112, 128, 1, 128), (32, 64, 4, 2048),
                              (8, 256, 1, 8192)]):
        cost = graph_cost_of(tiny_net(f"h{k}", *spec))
        wall = estimate_graph(cost, prof, "cpu", "fp32").latency_s
        items.append({"bundle": f"b{k}", "variant": "fp32", "graph": "model", "precision": "fp32", "file": "model.onnx", "cost": cost,
                      "runs": [[wall * 1.3, wall * 2], [wall * 1.2, wall], [wall * 1.1]]})  # busy spells only slow runs
    floored = [n for it in items for n in it["cost"].nodes if n.pixels and
               floor_s(n, prof.units["cpu"], "fp32") > node_time_s(n, prof.units["cpu"], 1e30)[0] * 0.9]
    assert floored and len(floored) < sum(n.op_class == "conv" for it in items for n in it["cost"].nodes)
    rows, costs = host_measurements(items, "test CPU", "synthetic")
    assert [r.latency_ms for r in rows] == pytest.approx([it["runs"][1][1] * 1e3 for it in items])
    guess = copy.deepcopy(truth)
    guess["compute_units"]["cpu"]["efficiency"]["conv"] = _fact(0.1)
    guess["compute_units"]["cpu"]["dispatch_overhead_us"] = _fact(1.0)
    fit = fit_host(guess, rows, costs, "host/cpu, synthetic", log=lambda *_: None)
    assert fit.schedule == "sequential" and max(abs(r["error_pct"]) for r in fit.rows_train) < 3.0
    unit = parse_profile(guess, "fitted.yaml").units["cpu"]
    assert unit.efficiency["conv"].provenance == "measured" and "calibrate-host" in unit.efficiency["conv"].source
    assert unit.efficiency["conv"].value == pytest.approx(0.4, rel=0.1)
    assert guess["compute_units"]["cpu"]["schedule"]["source"].startswith("the only schedule tried")


def graph_cost_of(model):
    from device_profiles import graph_cost

    return graph_cost(model, model.graph.name)


# --- branches that run side by side ---------------------------------------------------------------
def two_branch_net(wide: int, narrow: int, size: int = 32):
    """A stem conv, then two convs of the stem's output (one `wide`, one `narrow` channels)
    joined by a Concat: the narrow branch is off the longest chain."""
    n = zoo.Net(f"branches_{wide}_{narrow}_{size}", (1, 3, size, size), weights=True, normalize=False)
    x = n.conv(n.x0, 16, 3, act=None)
    return n.model(n.concat([n.conv(x, wide, 3, act=None), n.conv(x, narrow, 3, act=None)]))


def test_critical_path_follows_the_slowest_branch():
    from device_profiles.costs import critical_path

    # 0 -> {1, 2} -> 3: the chain through the slower of 1 and 2
    after = [(), (0,), (0,), (1, 2)]
    assert critical_path(after, [1.0, 5.0, 2.0, 1.0]).tolist() == [True, True, False, True]
    assert critical_path(after, [1.0, 2.0, 5.0, 1.0]).tolist() == [True, False, True, True]
    assert critical_path([(), ()], [1.0, 3.0]).tolist() == [False, True]  # two graphs apart: the longer
    cost = graph_cost_of(two_branch_net(64, 4))
    ops = [(n.op_type, n.after) for n in cost.nodes]
    assert ops == [("Conv", ()), ("Conv", (0,)), ("Conv", (0,)), ("Concat", (1, 2))]


def test_a_critical_path_unit_waits_only_for_the_longest_branch():
    from device_profiles.profiler import node_time_s

    seq = parse_profile(npu_profile(True), "truth.yaml")
    d = npu_profile(True)
    d["compute_units"]["npu"]["schedule"] = {"value": "critical_path", "provenance": "estimate", "source": "test"}
    par = parse_profile(d, "truth.yaml")
    cost = as_precision(graph_cost_of(two_branch_net(64, 4)), "fp16")
    bw = seq.fact("memory_bandwidth_gb_s") * 1e9
    t = [node_time_s(n, seq.units["npu"], bw)[0] for n in cost.nodes]
    call = seq.units["npu"].call_us("fp16") * 1e-6
    assert estimate_graph(cost, seq, "npu", "fp16").latency_s == pytest.approx(sum(t) + call)
    e = estimate_graph(cost, par, "npu", "fp16")
    assert t[1] > t[2] and e.latency_s == pytest.approx(t[0] + t[1] + t[3] + call)
    assert sum(e.by_class_s.values()) + call == pytest.approx(e.latency_s)
    assert e.serial_latency_s == pytest.approx(sum(t) + call)
    # the verdict band reaches up to no overlap where that lies beyond the unit's measured band
    d["compute_units"]["npu"]["latency_error_band"] = {"low": _fact(0.95), "high": _fact(1.02)}
    par = parse_profile(d, "truth.yaml")
    rep = profile_pipeline({"model": (cost, "branches.onnx")}, par, unit="npu", precision="fp16")
    lat, fps = rep["verdicts"][0], rep["verdicts"][1]
    r = e.serial_latency_s / e.latency_s
    assert r > 1.02 and lat["band"][1] == pytest.approx(lat["value"] * r) and fps["band"][0] == pytest.approx(fps["value"] / r)
    assert "overlap" in lat["band_source"]
    assert profile_pipeline({"model": (cost, "b.onnx")}, seq, unit="npu", precision="fp16")["verdicts"][0]["band"][1] == \
        pytest.approx(estimate_graph(cost, seq, "npu", "fp16").latency_s * 1e3 / seq.fact("sustained_thermal_factor") * 3.0)


@pytest.mark.parametrize("truth", ["sequential", "critical_path"])
def test_fit_chooses_the_schedule_the_measurements_follow(truth, tmp_path, monkeypatch):
    from device_profiles import fit

    monkeypatch.setattr(fit, "PRIOR_WEIGHTS", (1e-3,))  # one prior weight: the choice is the schedule's
    d = npu_profile(True)
    d["compute_units"]["npu"]["schedule"] = {"value": truth, "provenance": "estimate", "source": "test"}
    prof = parse_profile(d, "truth.yaml")
    guess = parse_profile(npu_profile(False), "guess.yaml")
    rows = []
    for k, (wide, narrow, size) in enumerate([(64, 64, 96), (128, 16, 96), (32, 96, 128), (96, 96, 64),
                                              (160, 32, 80), (48, 48, 160)]):
        path = tmp_path / f"b{k}.onnx"
        onnx.save(two_branch_net(wide, narrow, size), str(path))
        cost = as_precision(cost_model(path)["model"][0], "fp16")
        ms = estimate_graph(cost, prof, "npu", "fp16").latency_s * 1e3
        rows.append(measured.from_row({"model": f"b{k}", "onnx": str(path), "device": "synthetic NPU", "unit": "npu",
                                       "runtime": "test", "precision": "fp16", "latency_ms": f"{ms:.9g}",
                                       "source_repo": "tests", "source_path": "synthetic"}))
    f = fit_unit(rows, guess, "npu", fraction=0, tune=True)
    assert f.schedule == truth and set(f.tuning) == {"sequential 0.001", "critical_path 0.001"}
    assert max(abs(r["error_pct"]) for r in f.rows_train) < 5.0
    data = fit.apply_fit(npu_profile(False), f, ["synthetic"], "test")
    assert data["compute_units"]["npu"]["schedule"]["value"] == truth
    assert "leave-one-model-out" in data["compute_units"]["npu"]["schedule"]["source"]


def test_time_graphs_times_more_rounds_until_two_ran_in_the_profiled_state(monkeypatch):
    """A host in its slow state between rounds gets up to as many rounds again, until two
    rounds began and ended in the state the profile describes; without a reference, the
    rounds asked for."""
    from device_profiles import host

    states = iter([40e9, 40e9, 80e9, 80e9, 82e9, 40e9])  # before round 1, then after each round
    monkeypatch.setattr(host, "measure_cache_state_b_s", lambda: next(states))
    monkeypatch.setattr(host, "session", lambda path: None)
    monkeypatch.setattr(host, "run_times_s", lambda *a: [1.0])
    items = [{"bundle": "b", "file": "f.onnx", "feeds": {}, "cost": None}]
    monkeypatch.setattr(host, "runs_for", lambda cost: 1)
    assert host.time_graphs(items, rounds=2, ref_b_s=82e9) == {"rounds": 4, "in_state": 2,
                                                               "states": {"before": 40e9, "after": 82e9}}
    assert len(items[0]["runs"]) == 4
    assert host.time_graphs(items, rounds=2) == {"rounds": 2, "in_state": None, "states": {}}
    # calibrate-host's probe without a reference: the fastest state it measured is the one
    # (the rounds first judged in 40 GB/s are judged again once 80 GB/s turns up)
    probed = iter([40e9, 40e9, 80e9, 80e9, 80e9])
    assert host.time_graphs(items, rounds=2, probe=lambda: next(probed)) == {
        "rounds": 4, "in_state": 2, "states": {"before": 40e9, "after": 80e9}}


def test_micro_benchmarks_are_taken_at_their_fastest_pass():
    """Times at their least, rates at their highest, figure by figure and point by point."""
    from device_profiles import host

    a = {"peaks": {"fp32": 100.0}, "dispatch": 0.5, "restart": {"int8": 30.0}, "scale_run": 1.5,
         "conv_dispatch": {"int8": {"conv": 1.0}}, "cache": [{"bytes": 1, "gb_s": 40.0}, {"bytes": 9, "gb_s": 20.0}]}
    b = {"peaks": {"fp32": 120.0}, "dispatch": 0.25, "restart": {"int8": 35.0}, "scale_run": 3.0,
         "conv_dispatch": {"int8": {"conv": 1.8}}, "cache": [{"bytes": 1, "gb_s": 80.0}, {"bytes": 9, "gb_s": 19.0}]}
    assert host.fastest_figures([a, b]) == {
        "peaks": {"fp32": 120.0}, "dispatch": 0.25, "restart": {"int8": 30.0}, "scale_run": 1.5,
        "conv_dispatch": {"int8": {"conv": 1.0}}, "cache": [{"bytes": 1, "gb_s": 80.0}, {"bytes": 9, "gb_s": 20.0}]}


def test_a_graph_compiled_at_another_precision_keeps_its_shape_counts():
    # the pixel floor and broadcast terms of the latency model read these counts: a float
    # graph profiled at fp16 or int8 must be charged them as at fp32
    base = graph_cost_of(two_branch_net(64, 4))
    for precision in ("fp16", "int8"):
        cost = as_precision(base, precision)
        assert [n.pixels for n in cost.nodes] == [n.pixels for n in base.nodes]
        assert [n.restarts for n in cost.nodes] == [n.restarts for n in base.nodes]
        assert sum(n.pixels for n in cost.nodes) > 0
        assert {n.precision for n in cost.nodes} == {precision}
        assert cost.total("activation_bytes") < base.total("activation_bytes")
