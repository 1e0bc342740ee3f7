"""`device_profiles plan`: from a device's budgets to a configuration, with the accuracy the
runtime measured and the verdicts of the profile at the measured duty cycle."""
import json

import pytest
import yaml

import bundle as fmt
from device_profiles import plan as P
from device_profiles.__main__ import main
from device_profiles.schema import PROFILE_DIR, load_profile
from runtime.config import load_config

GRID = {"always_full": {"mode": "full"}, "keyframe": {}}


@pytest.fixture(scope="module")
def measured(tiny_bundle, tiny_dataset):
    return P.measure(tiny_bundle[0], tiny_dataset, GRID, (30.0,), sequences=2, progress=False)


def _fact(v):
    return {"value": float(v), "provenance": "estimate", "source": "test: a fabricated device"}


def fabricated(tmp_path, name: str, power_w: float) -> str:
    """xr2_gen2 with generous latency and memory budgets, `power_w` of power and a narrow
    power band: what passes is decided by power alone."""
    d = yaml.safe_load((PROFILE_DIR / "xr2_gen2.yaml").read_text())
    d["name"] = name
    d["power_budget_w"], d["latency_budget_ms"], d["ram_for_model_mb"] = _fact(power_w), _fact(1e4), _fact(1e5)
    d["power_error_band"] = {"low": _fact(0.95), "high": _fact(1.05)}
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump(d, sort_keys=False))
    return str(path)


def test_measured_once_per_variant_setting_and_rate(measured):
    assert {(m.variant, m.setting, m.rate_hz) for m in measured} == {("fp32", "always_full", 30.0),
                                                                      ("fp32", "keyframe", 30.0)}
    by = {m.setting: m for m in measured}
    full, key = by["always_full"], by["keyframe"]
    assert full.duty_cycle == pytest.approx((1.0, 1.0), abs=0.1) and key.duty_cycle[0] < full.duty_cycle[0]
    for m in measured:
        lo, hi = m.mpjpe_interval
        assert m.sequences == 2 and lo <= m.mpjpe_mm <= hi and m.top1_interval[0] <= m.top1 <= m.top1_interval[1]
    # the reference is paired with itself: nothing lost, nothing gained
    assert full.paired["top1_lost"] == full.paired["top1_gained"] == 0 and full.paired["mpjpe_ratio"] == pytest.approx(1)


def test_a_budget_only_keyframe_meets_is_met_by_it(measured, tiny_bundle, tmp_path):
    bundle_dir = tiny_bundle[0]
    probe = P.evaluate_device(load_profile(fabricated(tmp_path, "probe", 1.0)), bundle_dir, measured)
    power = lambda s: min(c["pipeline"]["power_w"] for c in probe if c["setting"] == s)  # noqa: E731
    assert power("keyframe") * 1.05 < power("always_full") * 0.95
    budget = (power("keyframe") * 1.05 + power("always_full") * 0.95) / 2
    cands = P.evaluate_device(load_profile(fabricated(tmp_path, "fab", budget)), bundle_dir, measured)
    assert all(c["status"] != "PASS" for c in cands if c["setting"] == "always_full")
    chosen = P.choose(cands)
    assert chosen["status"] == "PASS" and chosen["choice"]["setting"] == "keyframe"
    assert chosen["choice"]["verdicts"]["power"]["status"] == "PASS"
    # the frontier against power: cheaper first, each more accurate than every cheaper one
    front = P.frontier(cands, "power")
    assert [c["pipeline"]["power_w"] for c in front] == sorted(c["pipeline"]["power_w"] for c in front)
    assert all(a["mpjpe_mm"] > b["mpjpe_mm"] for a, b in zip(front, front[1:]))


def test_plan_command_names_the_closest_miss_and_writes_the_choice(tiny_bundle, tiny_dataset, tmp_path, capsys):
    import shutil

    bundle_dir = tmp_path / "bundle"
    shutil.copytree(tiny_bundle[0], bundle_dir)
    grid = tmp_path / "grid.yaml"
    grid.write_text(yaml.safe_dump(GRID))
    ok, none = fabricated(tmp_path, "roomy", 100.0), fabricated(tmp_path, "starved", 1e-9)
    args = [str(bundle_dir), "--data", str(tiny_dataset), "--device", ok, "--device", none, "--rate", "30",
            "--sequences", "2", "--grid", str(grid), "--out", str(tmp_path / "plan")]
    assert main(["plan", *args]) == 1  # nothing fits the starved device
    text = capsys.readouterr().out
    assert "starved): MISS" in text and "closest: misses power by" in text and "roomy): PASS" in text
    plan = json.loads((tmp_path / "plan" / "plan.json").read_text())
    assert plan["devices"]["starved"]["choice"]["status"] == "MISS"
    assert (tmp_path / "plan" / "frontier.png").stat().st_size > 1000
    # a roomy budget: the most accurate candidate that keeps ALWAYS-FULL's Top-1, or the one of
    # least power among those the sequences cannot tell from it
    cands = plan["devices"]["roomy"]["candidates"]
    roomy = plan["devices"]["roomy"]["choice"]["choice"]
    best = min((c for c in cands if c["paired"]["top1"] == "PASS"), key=lambda c: c["mpjpe_mm"])
    assert roomy["paired"]["top1"] == "PASS" and P.indistinguishable(roomy, best)
    assert roomy["pipeline"]["power_w"] == min(c["pipeline"]["power_w"] for c in cands
                                                if c["paired"]["top1"] == "PASS" and P.indistinguishable(c, best))

    with pytest.raises(P.PlanError, match="nothing fits"):
        P.write_choice(bundle_dir, plan, "starved")
    assert fmt.planned_config(bundle_dir) is None
    lines = P.write_choice(bundle_dir, plan, "roomy")
    assert "recorded the plan for roomy" in lines[0]
    cfg_path = fmt.planned_config(bundle_dir)
    cfg = load_config(cfg_path)
    assert cfg.rate_hz == 30.0 and cfg.mode == plan["grid"][roomy["setting"]].get("mode", "keyframe")
    m = fmt.verify(bundle_dir)  # the bundle still verifies, runtime.yaml hashed in
    assert m["plan"]["setting"] == roomy["setting"] and fmt.PLAN_CONFIG in m["files"]


def test_plan_refuses_a_grid_without_always_full(tiny_bundle, tiny_dataset):
    with pytest.raises(P.PlanError, match="ALWAYS-FULL"):
        P.measure(tiny_bundle[0], tiny_dataset, {"keyframe": {}}, (30.0,), sequences=1, progress=False)
