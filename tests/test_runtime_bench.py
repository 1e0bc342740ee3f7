"""`runtime bench`: KEYFRAME judged against ALWAYS-FULL on the same sequences, and the paired
statistics it uses."""
import numpy as np
import pytest

from hands import stats
from runtime.bench import format_bench, judge, run_bench


def test_flips_by_hand():
    assert stats.flips([True, True, False, False], [True, False, True, False]) == (1, 1)
    assert stats.mcnemar_exact(5, 0)["p_worse"] == pytest.approx(1 / 32)


def test_bootstrap_ratio_bounds_contain_the_ratio_and_shrink_with_data():
    rng = np.random.default_rng(1)
    den = rng.uniform(50, 70, 40)
    num = den * 1.1 + rng.normal(0, 2, 40)
    lo, hi = stats.bootstrap_ratio_bounds(num, den)
    assert lo < num.sum() / den.sum() < hi and hi - lo < 0.05
    lo4, hi4 = stats.bootstrap_ratio_bounds(num[:4], den[:4])
    assert hi4 - lo4 > hi - lo
    assert stats.bootstrap_ratio_bounds(num, den) == (lo, hi)  # fixed seed: reproducible


def _mode(fps, errors, correct):
    joints = [10] * len(errors)
    return {"fps": fps, "mpjpe_mm": sum(errors) / sum(joints),
            "per_sequence": {"error_sum_mm": errors, "joints": joints, "correct": correct}}


def test_judge_counts_flips_and_gives_verdicts():
    full = _mode(30.0, [600.0] * 50, [True] * 40 + [False] * 10)
    same = judge(full, _mode(100.0, [610.0] * 50, [True] * 40 + [False] * 10), 30)
    assert same["fps"] == "PASS" and same["mpjpe"] == "PASS" and same["top1"] == "PASS"
    assert (same["top1_lost"], same["top1_gained"]) == (0, 0)
    worse = judge(full, _mode(60.0, [700.0] * 50, [False] * 8 + [True] * 32 + [False] * 10), 30)
    assert worse["fps"] == "FAIL" and worse["mpjpe"] == "FAIL"
    assert worse["top1_lost"] == 8 and worse["top1_drop_points"] == pytest.approx(16.0)
    assert worse["top1"] == "FAIL" and worse["top1_p_worse"] == pytest.approx(1 / 256)
    assert worse["top1_drop_upper_points"] > worse["top1_drop_upper_score_points"] > worse["top1_drop_points"]
    # one flip of 50 is 2 points but no evidence of harm: not significantly worse
    one = judge(full, _mode(100.0, [600.0] * 50, [False] + [True] * 39 + [False] * 10), 30)
    assert one["top1_drop_points"] == pytest.approx(2.0) and one["top1"] == "PASS"
    # ... but 50 sequences cannot bound a drop under 3 points, even with no flip at all
    assert one["top1_bound"] == "FAIL" and same["top1_bound"] == "FAIL"
    big = judge(_mode(30.0, [600.0] * 2000, [True] * 2000), _mode(100.0, [600.0] * 2000, [True] * 1999 + [False]), 30)
    assert big["top1_drop_upper_points"] < 3.0 and big["top1_bound"] == "PASS"


def test_bench_runs_both_modes_on_the_same_sequences(tiny_bundle, tiny_dataset):
    report = run_bench(tiny_bundle[0], tiny_dataset, sequences=2, rates=(30.0,))
    r = report["rates"]["30"]
    assert set(r["variants"]) == {"fp32"}
    for mode in ("full", "keyframe"):
        assert r[mode]["sequences"] == 2 and len(r[mode]["per_sequence"]["correct"]) == 2
    assert r["sequences"] == 2 and r["mpjpe"] in ("PASS", "FAIL") and r["fps"] in ("PASS", "FAIL")
    text = format_bench(report)
    assert "McNemar" in text and "fp32 KEYFRAME / FULL" in text


def test_sweep_judges_each_setting_against_one_full_run(tiny_bundle, tiny_dataset, tmp_path):
    from runtime import ConfigError
    from runtime.bench import format_sweep, load_grid, run_sweep

    grid_file = tmp_path / "grid.yaml"
    grid_file.write_text("defaults: {}\nevery_frame:\n  scheduler: {max_refine_interval_ms: 1.0, model_interval_ms: 0.0}\n")
    grid = load_grid(grid_file)
    report = run_sweep(tiny_bundle[0], tiny_dataset, grid, sequences=2, rates=(30.0,), split="test")
    r = report["rates"]["30"]
    assert list(r["settings"]) == ["defaults", "every_frame"]
    # A REFINE every frame is ALWAYS-FULL: the same poses, so the same MPJPE and no flip.
    every = r["settings"]["every_frame"]
    assert every["keyframe"]["tiers"]["REFINE"] > 0.9
    assert every["keyframe"]["mpjpe_mm"] == pytest.approx(r["full"]["mpjpe_mm"])
    assert every["top1_lost"] == every["top1_gained"] == 0
    assert "every_frame" in format_sweep(report)
    grid_file.write_text("bad:\n  scheduler: {refine_speed_mm_s: -1}\n")
    with pytest.raises(ConfigError, match=r"grid.yaml: bad\.scheduler\.refine_speed_mm_s: expected a value > 0"):
        load_grid(grid_file)


def test_spread_picks_with_an_offset_under_the_spacing_are_other_sequences():
    from runtime.bench import spread_names

    names = [f"s{i:03d}" for i in range(456)]
    a, b = spread_names(names, 24), spread_names(names, 24, offset=10)
    assert len(a) == len(b) == 24 and not set(a) & set(b)
    assert spread_names(names, 0) == names and spread_names(names[:5], 24, offset=3) == names[3:5] + names[:3]


def test_every_shipped_runtime_config_and_grid_loads():
    """The configs and grids in runtime/ validate: a misspelt key in one fails here, not in a
    user's run."""
    from pathlib import Path

    from runtime import load_config
    from runtime.bench import load_grid

    folder = Path(__file__).resolve().parents[1] / "runtime"
    configs = {name: load_config(folder / name) for name in
               ("default.yaml", "refine_every_100ms.yaml", "refine_on_speed.yaml", "refine_on_activity.yaml")}
    # Each option file overrides the defaults' trigger as its name says.
    assert (configs["default.yaml"].scheduler["refine_activity"], configs["default.yaml"].motion["activity_finger_gain"]) == (14.0, 0.5)
    for name in ("refine_every_100ms.yaml", "refine_on_speed.yaml"):
        assert configs[name].scheduler["refine_activity"] is None
        assert configs[name].scheduler["max_refine_interval_ms"] == 100.0
    assert configs["refine_on_activity.yaml"].motion["activity_finger_gain"] is None
    for name in ("sweep.yaml", "plan.yaml"):
        grid = load_grid(folder / name)
        assert len(grid) >= 5
        for row, over in grid.items():
            configs["default.yaml"].replace(**over)
            # A clock row must not inherit the defaults' activity trigger.
            if "every_" in row and "activity" not in row:
                assert over["scheduler"].get("refine_activity", 14.0) is None, row
