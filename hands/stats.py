"""Paired statistics for judging one configuration against another on the same sequences.

Sequences are the unit: frames of one sequence are not independent, so every interval
resamples whole sequences, with a fixed seed so a result is reproducible.
"""
from __future__ import annotations

import math

import numpy as np


def binomial_half_tail(k: int, m: int) -> float:
    """P(X >= k) for X ~ Binomial(m, 1/2), exactly (integer sums)."""
    if k <= 0:
        return 1.0
    if k > m:
        return 0.0
    return sum(math.comb(m, i) for i in range(k, m + 1)) / 2 ** m


def flips(reference: np.ndarray, candidate: np.ndarray) -> tuple[int, int]:
    """(lost, gained): sequences the reference gets right and the candidate wrong, and the
    other way round; reference, candidate (N,) bool, paired by sequence."""
    reference, candidate = np.asarray(reference, bool), np.asarray(candidate, bool)
    return int((reference & ~candidate).sum()), int((~reference & candidate).sum())


def mcnemar_worse_p(lost: int, gained: int) -> float:
    """One-sided exact McNemar p-value of "the candidate is worse": P(X >= lost) with
    X ~ Binomial(lost + gained, 1/2). 1.0 when no sequence flipped."""
    return binomial_half_tail(lost, lost + gained)


def bootstrap_ratio_bounds(numerator, denominator, alpha: float = 0.05, resamples: int = 4000,
                           seed: int = 0) -> tuple[float, float]:
    """Percentile bootstrap (over sequences) of sum(numerator) / sum(denominator), e.g. the
    candidate's and the reference's per-sequence error sums: ((alpha / 2), (1 - alpha / 2))
    quantiles."""
    num, den = np.asarray(numerator, np.float64), np.asarray(denominator, np.float64)
    idx = np.random.default_rng(seed).integers(0, len(num), (resamples, len(num)))
    ratios = num[idx].sum(1) / np.maximum(den[idx].sum(1), 1e-12)
    lo, hi = np.quantile(ratios, [alpha / 2, 1 - alpha / 2])
    return float(lo), float(hi)
