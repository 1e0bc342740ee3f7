"""The quantization gate's statistics (pure functions, hand-computed cases) and its verdicts
on hand-made per-sequence figures; no bundle, no dataset."""
import math
from fractions import Fraction

import numpy as np
import pytest

from hands import stats
from quantize.gate import Gate, cost, for_manifest, pooled


def _exact_cdf(k, n, p):
    p = Fraction(p)
    return sum(math.comb(n, i) * p ** i * (1 - p) ** (n - i) for i in range(k + 1))


# ------------------------------------------------------------------ binomial tail

def test_binomial_tail_matches_exact_small_cases():
    assert stats.binom_cdf(0, 5, 0.5) == pytest.approx(1 / 32, abs=1e-15)
    assert stats.binom_sf(5, 5, 0.5) == pytest.approx(1 / 32, abs=1e-15)
    assert stats.binom_sf(3, 5, 0.5) == pytest.approx(16 / 32, abs=1e-15)  # (10 + 5 + 1) / 32
    assert stats.binom_cdf(-1, 5, 0.3) == 0.0 and stats.binom_cdf(5, 5, 0.3) == 1.0
    for n, p in ((5, "3/10"), (12, "1/7"), (30, "9/10")):
        for k in range(n + 1):
            want = float(_exact_cdf(k, n, p))
            assert stats.binom_cdf(k, n, float(Fraction(p))) == pytest.approx(want, rel=1e-12, abs=1e-15), (n, p, k)
    assert stats.binom_pmf(2, 4, 0.5) == pytest.approx(6 / 16)
    assert stats.binom_pmf(0, 3, 0.0) == 1.0 and stats.binom_pmf(3, 3, 1.0) == 1.0


def test_half_tail_is_exact():
    assert stats.half_tail(3, 4) == Fraction(5, 16)  # C(4,3) + C(4,4) over 16
    assert stats.half_tail(0, 7) == 1 and stats.half_tail(8, 7) == 0
    assert stats.half_tail(6, 7) == Fraction(8, 128)


def test_mcnemar_exact_hand_cases():
    r = stats.mcnemar_exact(5, 0)  # five flips, all lost: 2 / 32 two-sided
    assert r["p_two_sided"] == 1 / 16 and r["p_worse"] == 1 / 32 and r["discordant"] == 5
    r = stats.mcnemar_exact(1, 6)  # P(X >= 6 | 7) = 8 / 128; gained more than lost: p_worse = P(X >= 1)
    assert r["p_two_sided"] == 1 / 8 and r["p_worse"] == pytest.approx(127 / 128)
    assert stats.mcnemar_exact(1, 1)["p_two_sided"] == 1.0  # capped
    assert stats.mcnemar_exact(0, 0) == {"p_two_sided": 1.0, "p_worse": 1.0, "discordant": 0}


def test_clopper_pearson_bounds():
    # closed forms at the edges
    assert stats.clopper_pearson_upper(0, 76, 0.05) == pytest.approx(1 - 0.05 ** (1 / 76))
    assert stats.clopper_pearson_lower(10, 10, 0.05) == pytest.approx(0.05 ** 0.1)
    assert stats.clopper_pearson_lower(0, 10, 0.05) == 0.0 and stats.clopper_pearson_upper(10, 10, 0.05) == 1.0
    # the textbook exact 95 % interval of 2 / 10: 0.0252 .. 0.5561
    assert stats.clopper_pearson_lower(2, 10, 0.025) == pytest.approx(0.02521, abs=5e-5)
    assert stats.clopper_pearson_upper(2, 10, 0.025) == pytest.approx(0.55610, abs=5e-5)
    # defining equations
    u = stats.clopper_pearson_upper(3, 40, 0.05)
    assert float(_exact_cdf(3, 40, u)) == pytest.approx(0.05, rel=1e-9)
    lo = stats.clopper_pearson_lower(3, 40, 0.05)
    assert 1 - float(_exact_cdf(2, 40, lo)) == pytest.approx(0.05, rel=1e-9)


def test_paired_drop_bounds():
    lo, hi = stats.paired_drop_bounds(0, 0, 76, 0.05)  # no flip: still 4.74 points either way
    assert hi == pytest.approx(1 - 0.025 ** (1 / 76)) and lo == pytest.approx(-hi)
    lo, hi = stats.paired_drop_bounds(5, 1, 76, 0.05)
    assert hi == pytest.approx(stats.clopper_pearson_upper(5, 76, 0.025) - stats.clopper_pearson_lower(1, 76, 0.025))
    assert lo == pytest.approx(stats.clopper_pearson_lower(5, 76, 0.025) - stats.clopper_pearson_upper(1, 76, 0.025))
    assert lo < 4 / 76 < hi


# ------------------------------------------------------------------ bootstrap

def test_paired_bootstrap_hand_cases():
    # every sequence 2 mm worse: the bound is the difference itself
    assert stats.paired_mean_bounds([10, 20, 30], [12, 22, 32], [1, 1, 1], 0.05) == (2.0, 2.0, 2.0)
    # two sequences, differences 0 and 1 per joint: resampled means are 0, 0.5 or 1 with
    # probabilities 1/4, 1/2, 1/4, so the 5 % and 95 % quantiles are 0 and 1
    mean, lo, hi = stats.paired_mean_bounds([0, 0], [0, 10], [10, 10], 0.05, resamples=4000)
    assert (mean, lo, hi) == (0.5, 0.0, 1.0)
    # per joint, not per sequence: 9 mm over 9 joints and 0 over 1 joint -> 0.9
    assert stats.paired_mean_bounds([0, 0], [9, 0], [9, 1], 0.05)[0] == pytest.approx(0.9)
    assert stats.paired_mean_bounds([1, 2], [1, math.inf], [1, 1], 0.05) == (math.inf, math.inf, math.inf)
    rng = np.random.default_rng(3)
    ref, var = rng.normal(50, 5, 40), rng.normal(51, 5, 40)
    a = stats.paired_mean_bounds(ref, var, np.ones(40), 0.05, 2000, seed=7)
    assert a == stats.paired_mean_bounds(ref, var, np.ones(40), 0.05, 2000, seed=7)  # deterministic
    assert a[1] < a[0] < a[2]


def test_verdicts_and_looks():
    assert stats.verdict(-0.2, 0.8, 1.0) == stats.PASS
    assert stats.verdict(1.2, 3.0, 1.0) == stats.FAIL
    assert stats.verdict(0.5, 1.5, 1.0) == stats.INCONCLUSIVE
    assert stats.verdict(math.inf, math.inf, 1.0) == stats.FAIL
    assert stats.verdict(math.nan, math.nan, 1.0) == stats.INCONCLUSIVE
    assert stats.combine(["PASS", "PASS"]) == "PASS"
    assert stats.combine(["PASS", "INCONCLUSIVE"]) == "INCONCLUSIVE"
    assert stats.combine(["INCONCLUSIVE", "FAIL"]) == "FAIL"
    assert stats.looks(100, 456) == [100, 200, 400, 456]
    assert stats.looks(76, 76) == [76] and stats.looks(500, 76) == [76] and stats.looks(2, 6) == [2, 4, 6]


# ------------------------------------------------------------------ the gate on figures

def _figures(n, mpjpe, correct, count=10, pa=None):
    mpjpe = np.broadcast_to(np.asarray(mpjpe, np.float64), (n,))
    pa = mpjpe / 2 if pa is None else np.broadcast_to(np.asarray(pa, np.float64), (n,))
    return {"mpjpe_sum": mpjpe * count, "mpjpe_count": np.full(n, count), "pa_sum": pa * count,
            "pa_count": np.full(n, count), "correct": np.asarray(correct, bool), "frames": np.full(n, 30)}


def test_gate_passes_an_equal_variant_when_the_sequences_can_show_it():
    correct = np.arange(400) % 5 != 0
    fp32 = _figures(400, 60 + np.arange(400) % 7, correct)
    r = Gate().check(fp32, {k: v.copy() for k, v in fp32.items()})
    assert r["verdict"] == "PASS" and r["passed"]
    assert r["metrics"]["mpjpe"]["lower"] == r["metrics"]["mpjpe"]["upper"] == 0.0
    t = r["metrics"]["top1"]
    assert (t["lost"], t["gained"], t["p_two_sided"]) == (0, 0, 1.0)
    assert t["upper"] == pytest.approx(100 * (1 - 0.025 ** (1 / 400)))  # 0.92 points <= 1
    assert "Top-1 drop upper bound" in r["reason"]
    # the same at 76 sequences cannot show a drop below 1 point: 0 flips still bound it at 4.74
    r76 = Gate().check(_figures(76, 60.0, correct[:76]), _figures(76, 60.0, correct[:76]))
    assert r76["verdict"] == "INCONCLUSIVE" and "Top-1 drop bounds [-4.74, +4.74]" in r76["reason"]
    assert Gate().best_top1_bound(76) == pytest.approx(4.7379, abs=1e-4)
    need = Gate().sequences_needed_for_top1()
    assert Gate().best_top1_bound(need) <= 1.0 < Gate().best_top1_bound(need - 1)


def test_gate_fails_a_broken_variant_naming_the_bound():
    correct = np.ones(40, bool)
    fp32 = _figures(40, 60.0, correct)
    broken = _figures(40, 60.0 + 30 + np.arange(40) % 3, correct, pa=30.0)
    r = Gate(max_top1_drop=50).check(fp32, broken)
    assert r["verdict"] == "FAIL" and not r["passed"]
    assert r["reason"].startswith("MPJPE increase lower bound +30.")
    assert "allowance +1.00" in r["reason"] and r["metrics"]["mpjpe"]["lower"] > 1.0
    assert cost(r) > 30
    # a Top-1 loss the exact bounds can see: 20 of 40 sequences lost
    lost = _figures(40, 60.0, np.arange(40) % 2 == 0)
    r = Gate(max_top1_drop=10).check(fp32, lost)
    t = r["metrics"]["top1"]
    assert r["verdict"] == "FAIL" and (t["lost"], t["gained"]) == (20, 0) and t["drop_points"] == 50.0
    assert t["p_two_sided"] == pytest.approx(2 / 2 ** 20) and "Top-1 drop lower bound" in r["reason"]
    # a non-finite pose: infinite cost, a FAIL, and the manifest form is valid JSON
    inf = _figures(40, 60.0, correct)
    inf["mpjpe_sum"][3] = math.inf
    r = Gate().check(fp32, inf)
    assert r["verdict"] == "FAIL" and for_manifest(r)["metrics"]["mpjpe"]["lower"] == "inf"
    assert for_manifest(r)["mpjpe_mm"] == math.inf  # the top-level figure stays a number for older readers


def test_gate_is_inconclusive_between_and_refuses_unpaired_figures():
    fp32 = _figures(8, 60.0, np.ones(8, bool))
    d = 0.4 + np.where(np.arange(8) % 2, 1.0, -1.0)  # +1.4 / -0.6 mm: mean 0.4, wide bounds
    r = Gate(max_top1_drop=100).check(fp32, _figures(8, 60.0 + d, np.ones(8, bool)), alpha=0.0125)
    m = r["metrics"]["mpjpe"]
    assert r["verdict"] == "INCONCLUSIVE" and m["lower"] < 1.0 < m["upper"] and "MPJPE increase bounds" in r["reason"]
    with pytest.raises(ValueError, match="same sequences"):
        Gate().check(fp32, _figures(7, 60.0, np.ones(7, bool)))
    p = pooled(fp32)
    assert p["mpjpe_mm"] == 60.0 and p["pa_mpjpe_mm"] == 30.0 and p["top1"] == 1.0 and p["sequences"] == 8


def test_sequential_looks_resolve_an_inconclusive_verdict():
    """The evaluator's looks: inconclusive on 8 sequences, decided on 16, at alpha / 4 per look."""
    from quantize.evaluation import Evaluator

    n = 64
    fp32 = _figures(n, 60.0, np.ones(n, bool))
    d = 0.4 + np.where(np.arange(n) % 2, 1.0, -1.0)
    variant = _figures(n, 60.0 + d, np.ones(n, bool))

    class Stub(Evaluator):
        def __init__(self, gate):
            self.gate, self.names = gate, [f"s{i}" for i in range(n)]
            self.looks = stats.looks(8, n)
            self.alpha = (1 - gate.confidence) / len(self.looks)
            self.asked = []

        def _fp32_upto(self, k):
            return fp32

        def figures(self, paths, k):
            self.asked.append(k)
            return {key: v[:k] for key, v in variant.items()}

    ev = Stub(Gate(max_top1_drop=100))
    r = ev.check({})
    assert ev.looks == [8, 16, 32, 64] and r["alpha"] == pytest.approx(0.0125)
    assert r["verdict"] == "PASS" and r["sequences"] == ev.asked[-1] and ev.asked[0] == 8 and len(ev.asked) >= 2
    assert r["look"] == len(ev.asked) and r["looks"] == [8, 16, 32, 64] and r["of_sequences"] == n
    # an allowance the data can never show: inconclusive at every look, said so
    ev = Stub(Gate(max_mpjpe_increase_mm=0.45, max_top1_drop=100))
    r = ev.check({})
    assert r["verdict"] == "INCONCLUSIVE" and ev.asked == [8, 16, 32, 64]
    assert "still inconclusive on all 64 held-out sequences" in r["reason"]


def test_score_bounds_of_the_paired_drop():
    z = stats.normal_quantile(0.95)
    assert z == pytest.approx(1.6448536, abs=1e-6) and stats.normal_quantile(0.5) == pytest.approx(0.0, abs=1e-12)
    lo, hi = stats.paired_drop_bounds_score(0, 0, 76, 0.05)  # no flip: z^2 / (n + z^2)
    assert hi == pytest.approx(z * z / (76 + z * z)) and lo == pytest.approx(-hi)
    lo, hi = stats.paired_drop_bounds_score(4, 2, 76, 0.05)
    assert stats.tango_z(4, 2, 76, hi) == pytest.approx(-z, abs=1e-9)  # the bound inverts the score test
    assert stats.tango_z(4, 2, 76, lo) == pytest.approx(z, abs=1e-9)
    assert (lo, hi) == pytest.approx(tuple(-x for x in reversed(stats.paired_drop_bounds_score(2, 4, 76, 0.05))))
    elo, ehi = stats.paired_drop_bounds(4, 2, 76, 0.05)
    assert elo < lo < 2 / 76 < hi < ehi  # tighter than the exact Bonferroni bounds
    g = Gate(max_top1_drop=10, top1_bounds="score")
    assert g.sequences_needed_for_top1() == 25 and g.best_top1_bound(25) <= 10 < g.best_top1_bound(24)
    with pytest.raises(ValueError, match="top1-bounds"):
        Gate(top1_bounds="wald").check(_figures(4, 1.0, np.ones(4, bool)), _figures(4, 1.0, np.ones(4, bool)))


def test_repairable_only_on_harm():
    from quantize.gate import repairable

    fp32 = _figures(40, 60.0, np.ones(40, bool))
    assert repairable(Gate().check(fp32, _figures(40, 90.0, np.ones(40, bool))))  # MPJPE fails
    noisy = _figures(40, 60.0, np.arange(40) % 10 != 0)  # 4 lost flips: Top-1 mean drop 10 points
    assert repairable(Gate(max_top1_drop=5).check(fp32, noisy))  # inconclusive, mean beyond 5 points
    assert not repairable(Gate(max_top1_drop=15).check(fp32, noisy))  # inconclusive, mean inside 15
    assert not repairable(Gate(max_top1_drop=100).check(fp32, fp32))  # passes
