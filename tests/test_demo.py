"""The demo's report pieces: speeds, figures and tables from real stage outputs."""
import sys

import numpy as np
import pytest

from demo.report import (as_array, budget_figure, device_rows, hand_speed_mm_s, read_jsonl, skeleton_figure,
                         timeline_figure)
from demo.steps import Step, StepError, run_step, run_steps
from sim.dataset import load_dataset

PNG = b"\x89PNG\r\n\x1a\n"


def test_hand_speed_is_the_faster_hands_mean_joint_speed():
    t = np.arange(5, dtype=np.int64) * 100_000  # 10 Hz
    joints = np.zeros((5, 42, 3))
    joints[:, :21, 0] = np.arange(5)[:, None] * 10.0  # left hand: 10 mm per 0.1 s
    joints[:, 21:, 1] = np.arange(5)[:, None] * 30.0  # right hand: 30 mm per 0.1 s
    np.testing.assert_allclose(hand_speed_mm_s(t, joints), 300.0)


def test_as_array_turns_nulls_into_nan():
    a = as_array([[1.0, None], [None, 4.0]], (2, 2))
    assert np.isnan(a[0, 1]) and np.isnan(a[1, 0]) and a[1, 1] == 4.0


def test_read_jsonl_names_the_bad_line(tmp_path):
    path = tmp_path / "p.jsonl"
    path.write_text('{"t_us": 1}\n{"t_us": 2\n')
    with pytest.raises(ValueError, match=r"p\.jsonl:2"):
        read_jsonl(path)


@pytest.fixture(scope="module")
def sequence(tiny_dataset):
    ds = load_dataset(tiny_dataset)
    return ds.sequence(ds.list("heter", "test")[0])


def _records(labels, rng, speed=100.0):
    """Runtime-like records at twice the label rate: ground truth plus 2 px noise; `speed`
    None: the scheduler did not estimate it."""
    out = []
    for k, t in enumerate(labels["t_us"]):
        for dt, tier in ((-16_000, "TRACK"), (0, "REFINE" if k % 3 == 0 else "TRACK")):
            uv = labels["joints_2d"][k] + rng.normal(0, 2, (2, 42, 2))
            out.append({"t_us": int(t + dt), "tier": tier, "speed_mm_s": None if speed is None else speed * k,
                        "keypoints_2d": uv.tolist(), "joints_3d": labels["joints_3d"][k].tolist()})
    return out


@pytest.mark.parametrize("speed", [100.0, None])
def test_figures_are_written_as_png(sequence, tmp_path, speed):
    labels = sequence.labels
    records = _records(labels, np.random.default_rng(0), speed)
    timeline = timeline_figure(records, labels, tmp_path / "timeline.png")
    skeletons = skeleton_figure(records, labels, sequence.left, sequence.right, tmp_path / "sk.png", frames=2)
    for path in (timeline, skeletons):
        assert path.read_bytes()[:8] == PNG
    assert not list(tmp_path.glob(".*"))  # no temporary files left behind


def test_device_table_and_chart_from_real_profiler_reports(tiny_bundle, tmp_path):
    from device_profiles import cost_bundle, load_profile, profile_pipeline

    bundle, _ = tiny_bundle
    costs = cost_bundle(bundle)
    reports = {name: profile_pipeline(costs, load_profile(name), duty_cycle=(0.3, 0.2))
               for name in ("raspberry_pi_5", "jetson_orin_nano_8gb")}
    rows = device_rows(reports)
    assert len(rows) == 2 + len(reports)
    for row, report in zip(rows[2:], reports.values()):
        assert report["display_name"] in row
        assert sum(row.count(s) for s in ("PASS", "FAIL", "MARGINAL")) == 4
    assert budget_figure(reports, tmp_path / "budgets.png").read_bytes()[:8] == PNG


def test_a_step_that_fails_names_itself_and_shows_its_output(tmp_path):
    ok = run_step(Step("ok", [sys.executable, "-c", "print('fine')"]), tmp_path, echo=lambda *_: None)
    assert ok.code == 0 and ok.stdout.read_text() == "fine\n"
    allowed = run_step(Step("gate", [sys.executable, "-c", "raise SystemExit(1)"], allowed_codes=(0, 1)), tmp_path,
                       echo=lambda *_: None)
    assert allowed.code == 1
    with pytest.raises(StepError, match=r"(?s)step .bad. failed with exit code 3.*boom"):
        run_step(Step("bad", [sys.executable, "-c", "import sys; print('boom'); sys.exit(3)"]), tmp_path,
                 echo=lambda *_: None)


def _wait_for(name: str, mine: str) -> list[str]:
    """A step that marks itself started, then waits (up to 20 s) for the step `name`."""
    code = (f"import pathlib, sys, time; pathlib.Path('{mine}').touch(); end = time.time() + 20\n"
            f"while not pathlib.Path('{name}').exists():\n"
            f"    time.sleep(0.01)\n    if time.time() > end: sys.exit(4)")
    return [sys.executable, "-c", code]


def test_run_steps_runs_steps_side_by_side_but_an_exclusive_one_alone(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    quiet = dict(echo=lambda *_: None)
    # Each waits for the other: they pass only if both run at once.
    steps = run_steps([Step("a", _wait_for("b", "a")), Step("b", _wait_for("a", "b"))], tmp_path / "logs", 2, **quiet)
    assert [s.code for s in steps] == [0, 0]
    # The exclusive step holds a marker while it runs; the step after it fails if it sees it.
    hold = "import pathlib, time; m = pathlib.Path('busy'); m.touch(); time.sleep(0.5); m.unlink()"
    check = "import pathlib, sys; sys.exit(5 if pathlib.Path('busy').exists() else 0)"
    steps = run_steps([Step("host", [sys.executable, "-c", hold], exclusive=True),
                       Step("after", [sys.executable, "-c", check])], tmp_path / "logs", 2, **quiet)
    assert [s.code for s in steps] == [0, 0]
    # After a failure nothing more starts, and the error names the failed step.
    never = Step("never", [sys.executable, "-c", "open('ran', 'w')"])
    with pytest.raises(StepError, match=r"step .bad. failed with exit code 3"):
        run_steps([Step("bad", [sys.executable, "-c", "raise SystemExit(3)"]), never], tmp_path / "logs", 1, **quiet)
    assert not (tmp_path / "ran").exists() and never.code is None


def test_the_variant_run_beside_fp32_is_the_npu_choice_else_the_cpu_choice_else_none():
    from demo.__main__ import bench_rows, chosen_precision

    variants = {"fp32": {"precision": "fp32"}, "int8_static": {"precision": "int8"}, "fp16": {"precision": "fp16"}}
    assert chosen_precision({"variants": variants, "choice": {"cpu": "fp32", "npu": "int8_static"}}) == \
        ("int8", "int8_static")
    assert chosen_precision({"variants": variants, "choice": {"cpu": "fp16", "npu": None}}) == ("fp16", "fp16")
    assert chosen_precision({"variants": {"fp32": {}}, "choice": {"cpu": "fp32"}}) == ("fp32", None)
    mode = {"mpjpe_mm": 60.0, "top1": 0.8, "fps": 30.0}
    bench = {"sequences": 8, "rates": {"60": {"variants": {v: {"full": mode, "keyframe": mode}
                                                          for v in ("fp32", "int8_static")}}}}
    rows = bench_rows(bench)
    assert sum("| int8_static |" in r for r in rows) == 2 and sum("| fp32 |" in r for r in rows) == 2
    assert "FP32 only" in bench_rows(None)[0]


def test_devices_with_no_unit_for_the_variants_precision_are_not_profiled_at_it(tmp_path):
    # the quantize stage may choose fp16 for the NPU: the CPU-only host has no unit for it,
    # and `profile` refuses such a call (exit 2), which would end the demo
    from demo.steps import Plan, profile_steps

    plan = Plan(tmp_path, tmp_path / "c.pt", ["host", "xr2_gen2"])
    assert [s.name for s in profile_steps(plan, 0.2, 0.2)] == ["profile:host", "profile:xr2_gen2"]
    assert [s.name for s in profile_steps(plan, 0.2, 0.2, variant="fp16", precision="fp16")] == \
        ["profile:xr2_gen2@fp16"]
    assert len(profile_steps(plan, 0.2, 0.2, variant="npu_qdq", precision="int8")) == 2


def test_a_profile_of_another_machine_reads_unknown_and_its_warnings_reach_the_report(tiny_bundle, tmp_path):
    from demo.__main__ import step_warnings
    from device_profiles import cost_bundle, load_profile, profile_pipeline
    from device_profiles.profiler import format_report, mark_unknown

    report = profile_pipeline(cost_bundle(tiny_bundle[0]), load_profile("host"), duty_cycle=(0.3, 0.2))
    report["warnings"] = ["the host profile describes another machine: CPU 'X' is not the profile's"]
    mark_unknown(report, "the host profile describes another machine")
    status = {v["metric"]: v["status"] for v in report["verdicts"]}
    assert status["latency"] == status["fps"] == status["power"] == "UNKNOWN" and status["memory"] != "UNKNOWN"
    assert "warning: latency, FPS and power verdicts UNKNOWN" in format_report(report)
    rows = device_rows({"host": report})
    assert rows[2].count("UNKNOWN") == 3 and any("describes another machine" in r for r in rows[3:])
    assert budget_figure({"host": report}, tmp_path / "budgets.png").read_bytes()[:8] == PNG

    step = run_step(Step("profile:host", [sys.executable, "-c", "import sys; print('warning: slow spell'); "
                                          "print('warning: another machine', file=sys.stderr)"]),
                    tmp_path, echo=lambda *_: None)
    lines = step_warnings([step])
    assert "- profile:host: warning: another machine" in lines and "- profile:host: warning: slow spell" in lines
