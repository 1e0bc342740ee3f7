"""Paired statistics for judging one configuration against another on the same sequences
(the quantization gate, `runtime bench`): pure functions, numpy and the standard library only.

The gate compares FP32 and a variant on the same held-out sequences (a paired design) and
asks a non-inferiority question: is the variant's cost (extra MPJPE / PA-MPJPE in mm, lost
Top-1 points) inside the allowance, with confidence 1 - alpha?

- MPJPE / PA-MPJPE: per sequence, the sum of joint errors of FP32 and of the variant over
  the same valid joints. The cost is the paired mean difference per joint (each sequence's
  mean difference weighted by its joint count, which is the difference of the pooled
  figures); its confidence bounds come from a percentile bootstrap that resamples whole
  sequences (frames of one sequence are not independent), with a fixed seed.
- Top-1: per sequence, whether each graph set names the right gesture. Flips are counted
  both ways: `lost` (FP32 right, variant wrong) and `gained` (FP32 wrong, variant right).
  An exact McNemar test (two-sided, and one-sided for "the variant is worse") tests whether
  the flips are balanced; the confidence bounds on the paired drop (lost - gained) / n come
  from exact Clopper-Pearson bounds on the lost and gained rates, combined by Bonferroni
  (alpha / 2 each): drop <= U_lost - L_gained and drop >= L_lost - U_gained. They are
  conservative but exact: with no flip at all among n sequences the upper bound is still
  1 - (alpha / 2) ** (1 / n) (4.7 points at n = 76), because n sequences cannot show more.

No scipy: the binomial tail is summed here (exact rational arithmetic for p = 1/2, the
McNemar case; log-space floats otherwise) and tested against hand-computed cases.
"""
from __future__ import annotations

import math
import statistics
from fractions import Fraction

import numpy as np

PASS, FAIL, INCONCLUSIVE = "PASS", "FAIL", "INCONCLUSIVE"


# ------------------------------------------------------------------ binomial

def binom_pmf(k: int, n: int, p: float) -> float:
    """P(X = k) for X ~ Binomial(n, p)."""
    if k < 0 or k > n:
        return 0.0
    if p <= 0.0:
        return 1.0 if k == 0 else 0.0
    if p >= 1.0:
        return 1.0 if k == n else 0.0
    log = (math.lgamma(n + 1) - math.lgamma(k + 1) - math.lgamma(n - k + 1)
           + k * math.log(p) + (n - k) * math.log1p(-p))
    return math.exp(log)


def binom_cdf(k: int, n: int, p: float) -> float:
    """P(X <= k) for X ~ Binomial(n, p), summed over the shorter side of the distribution."""
    if k < 0:
        return 0.0
    if k >= n:
        return 1.0
    if k < n * p:
        return min(1.0, math.fsum(binom_pmf(i, n, p) for i in range(k + 1)))
    return max(0.0, 1.0 - math.fsum(binom_pmf(i, n, p) for i in range(k + 1, n + 1)))


def binom_sf(k: int, n: int, p: float) -> float:
    """P(X >= k) for X ~ Binomial(n, p)."""
    return 1.0 - binom_cdf(k - 1, n, p) if k > 0 else 1.0


def half_tail(k: int, m: int) -> Fraction:
    """P(X >= k) for X ~ Binomial(m, 1/2), exactly: sum_{i >= k} C(m, i) / 2^m."""
    if k <= 0:
        return Fraction(1)
    if k > m:
        return Fraction(0)
    return Fraction(sum(math.comb(m, i) for i in range(k, m + 1)), 2 ** m)


def mcnemar_exact(lost: int, gained: int) -> dict:
    """Exact McNemar test on the discordant pairs: under "no change", lost ~ Binomial(lost +
    gained, 1/2). Returns the two-sided p-value (min(1, 2 P(X >= max))) and the one-sided
    p-value of "the variant loses more than it gains" (P(X >= lost))."""
    m = lost + gained
    if m == 0:
        return {"p_two_sided": 1.0, "p_worse": 1.0, "discordant": 0}
    two = min(Fraction(1), 2 * half_tail(max(lost, gained), m))
    return {"p_two_sided": float(two), "p_worse": float(half_tail(lost, m)), "discordant": m}


def _bisect(f, lo: float, hi: float, iterations: int = 100) -> float:
    """The root of an increasing f on [lo, hi] (f(lo) <= 0 <= f(hi)), to float precision."""
    for _ in range(iterations):
        mid = 0.5 * (lo + hi)
        if mid in (lo, hi):
            break
        if f(mid) < 0:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def clopper_pearson_upper(x: int, n: int, alpha: float) -> float:
    """One-sided exact upper bound U on p from x successes in n trials: P(X <= x; U) = alpha
    (1 when x = n; 1 - alpha ** (1 / n) when x = 0)."""
    if n <= 0 or x >= n:
        return 1.0
    if x == 0:
        return 1.0 - alpha ** (1.0 / n)
    return _bisect(lambda p: alpha - binom_cdf(x, n, p), 0.0, 1.0)


def clopper_pearson_lower(x: int, n: int, alpha: float) -> float:
    """One-sided exact lower bound L on p: P(X >= x; L) = alpha (0 when x = 0)."""
    if n <= 0 or x <= 0:
        return 0.0
    if x == n:
        return alpha ** (1.0 / n)
    return _bisect(lambda p: binom_sf(x, n, p) - alpha, 0.0, 1.0)


def paired_drop_bounds(lost: int, gained: int, n: int, alpha: float) -> tuple[float, float]:
    """(lower, upper) one-sided 1 - alpha bounds on the paired accuracy drop (lost - gained) / n
    (a fraction): each combines exact bounds on both flip rates at alpha / 2 (Bonferroni)."""
    if n <= 0:
        return -1.0, 1.0
    a = alpha / 2.0
    upper = clopper_pearson_upper(lost, n, a) - clopper_pearson_lower(gained, n, a)
    lower = clopper_pearson_lower(lost, n, a) - clopper_pearson_upper(gained, n, a)
    return lower, upper


def normal_quantile(p: float) -> float:
    """z with Phi(z) = p (0 < p < 1)."""
    return statistics.NormalDist().inv_cdf(p)


def tango_z(lost: int, gained: int, n: int, delta: float) -> float:
    """Tango's score statistic for H0: drop = delta (paired proportions; the gained rate at its
    constrained maximum-likelihood value): (lost - gained - n delta) / sqrt(n (2 q + delta (1 - delta)))."""
    a = 2.0 * n
    b = -lost - gained + (2.0 * n - lost + gained) * delta
    c = -gained * delta * (1.0 - delta)
    q = (math.sqrt(max(b * b - 4.0 * a * c, 0.0)) - b) / (2.0 * a)
    v = n * (2.0 * q + delta * (1.0 - delta))
    num = lost - gained - n * delta
    if v <= 0.0:
        return math.inf if num > 0 else (-math.inf if num < 0 else 0.0)
    return num / math.sqrt(v)


def paired_drop_bounds_score(lost: int, gained: int, n: int, alpha: float) -> tuple[float, float]:
    """(lower, upper) one-sided 1 - alpha bounds on the paired drop by inverting Tango's score
    test (the interval Fagerland, Lydersen and Laake 2013 recommend for paired proportions):
    not exact, near-nominal coverage, and tighter than the exact Bonferroni bounds; with no
    flip at all the upper bound is z^2 / (n + z^2)."""
    if n <= 0:
        return -1.0, 1.0
    z = normal_quantile(1.0 - alpha)
    d = (lost - gained) / n
    eps = 1e-12
    upper = _bisect(lambda x: -(tango_z(lost, gained, n, x) + z), d, 1.0 - eps) if d < 1.0 - eps else 1.0
    lower = _bisect(lambda x: z - tango_z(lost, gained, n, x), -1.0 + eps, d) if d > -1.0 + eps else -1.0
    return lower, upper


# ------------------------------------------------------------------ bootstrap

def bootstrap_indices(n: int, resamples: int, seed: int) -> np.ndarray:
    """(resamples, n) sequence indices drawn with replacement; the same for the same
    (n, resamples, seed), so every metric and every variant sees the same resamples."""
    return np.random.Generator(np.random.PCG64(seed)).integers(0, n, size=(resamples, n))


def paired_mean_bounds(reference_sum, variant_sum, count, alpha: float, resamples: int = 4000,
                       seed: int = 0) -> tuple[float, float, float]:
    """Mean paired difference per unit of `count` and its one-sided 1 - alpha bounds.

    reference_sum, variant_sum: (n,) per-sequence sums (e.g. of joint errors in mm) over the
    same `count` (n,) units. The estimate is sum(variant - reference) / sum(count): each
    sequence's mean difference weighted by its count. The bounds are the alpha and 1 - alpha
    quantiles of that ratio over bootstrap resamples of the sequences. A non-finite variant
    sum makes every figure +inf (a broken variant)."""
    ref = np.asarray(reference_sum, np.float64)
    var = np.asarray(variant_sum, np.float64)
    cnt = np.asarray(count, np.float64)
    if not np.isfinite(var).all() or not np.isfinite(ref).all():
        return math.inf, math.inf, math.inf
    diff = var - ref
    total = cnt.sum()
    if total <= 0:
        return math.nan, math.nan, math.nan
    mean = float(diff.sum() / total)
    if len(diff) == 1:
        return mean, mean, mean
    idx = bootstrap_indices(len(diff), resamples, seed)
    num, den = diff[idx].sum(1), cnt[idx].sum(1)
    keep = den > 0
    stats = num[keep] / den[keep]
    lower, upper = np.quantile(stats, [alpha, 1.0 - alpha])
    return mean, float(lower), float(upper)


def verdict(lower: float, upper: float, allowance: float) -> str:
    """PASS: the upper bound of the cost is inside the allowance; FAIL: the lower bound is
    outside it; INCONCLUSIVE otherwise (more sequences would decide)."""
    if upper <= allowance:
        return PASS
    if lower > allowance:
        return FAIL
    return INCONCLUSIVE


def combine(verdicts) -> str:
    """A variant passes when every metric passes and fails when any metric fails."""
    verdicts = list(verdicts)
    if any(v == FAIL for v in verdicts):
        return FAIL
    if verdicts and all(v == PASS for v in verdicts):
        return PASS
    return INCONCLUSIVE


def looks(first: int, total: int) -> list[int]:
    """The planned sequence counts of a sequential gate: `first`, doubled each time an
    inconclusive verdict asks for more, ending with all `total` sequences."""
    first = max(1, min(first, total))
    out = [first]
    while out[-1] < total:
        out.append(min(total, out[-1] * 2))
    return out


# ------------------------------------------------------------------ paired ratios and flips

def flips(reference, candidate) -> tuple[int, int]:
    """(lost, gained): sequences the reference gets right and the candidate wrong, and the
    other way round; reference, candidate (N,) bool, paired by sequence."""
    reference, candidate = np.asarray(reference, bool), np.asarray(candidate, bool)
    return int((reference & ~candidate).sum()), int((~reference & candidate).sum())


def bootstrap_ratio_bounds(numerator, denominator, alpha: float = 0.05, resamples: int = 4000,
                           seed: int = 0) -> tuple[float, float]:
    """Percentile bootstrap (whole sequences resampled) of sum(numerator) / sum(denominator),
    e.g. the candidate's and the reference's per-sequence error sums."""
    num, den = np.asarray(numerator, np.float64), np.asarray(denominator, np.float64)
    idx = bootstrap_indices(len(num), resamples, seed)
    ratios = num[idx].sum(1) / np.maximum(den[idx].sum(1), 1e-12)
    lo, hi = np.quantile(ratios, [alpha / 2, 1 - alpha / 2])
    return float(lo), float(hi)
