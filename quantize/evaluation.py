"""Task metrics of an engine over held-out recordings, and the evaluator the gate and the repair
loop share (FP32 measured once, each variant on the same sequences)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

import bundle as fmt
from bundle import Engine, SequenceRun
from bundle import make_session as session
from common.atomic import file_sha256
from hands import stats

from . import gate as G
from .errors import QuantizeError
from .options import GRAPHS
from .pipeline import classify, run_sequences


def task_metrics(engine: Engine, recordings: list, workers: int | None = None) -> dict:
    """MPJPE, PA-MPJPE (mm) and Top-1 (fraction) of one set of graphs over recordings."""
    runs = run_sequences(engine.bundle, engine.sessions, recordings, workers=workers)
    return G.pooled(G.sequence_figures(runs, recordings))


def gate_order(names: list[str], seed: int = 0) -> list[str]:
    """The held-out sequences in the order the gate takes them: a fixed-seed random
    permutation, so the first n of them (every look) are a random sample of the split."""
    order = np.random.Generator(np.random.PCG64(seed)).permutation(len(names))
    return [names[i] for i in order]


class Evaluator:
    """FP32 and mixes of graphs (graph -> ONNX path; missing graphs run FP32) on the same
    held-out sequences, and the sequential gate over them.

    `names` is the whole held-out split in gate order; the first look runs `first` of them
    and each INCONCLUSIVE verdict doubles the count, up to all (`stats.looks`). Recordings
    and FP32 runs are loaded when a look first needs them and kept (poses and refined
    keypoints only, a few kB per sequence), so a mix that changes only the classifier
    re-runs only the classifier; a graph whose file is byte-equal to FP32's counts as FP32;
    per-sequence figures of a mix are cached by its files' sha256. The first FP32 run also
    keeps its graph feeds (`fp32_runs[0].feeds`), the inputs the layer diagnosis replays.
    """

    def __init__(self, fp32: fmt.Bundle, names: list[str], load, first: int, gate: G.Gate,
                 workers: int | None = None):
        if not names:
            raise QuantizeError("gate: no held-out sequences")
        self.fp32, self.names, self.load, self.gate = fp32, list(names), load, gate
        self.workers = workers
        self.looks = stats.looks(first, len(self.names))
        self.alpha = (1.0 - gate.confidence) / len(self.looks)
        # open_bundle checked the files against these
        self.fp32_sha = {g: fmt.graph_entry(fp32.manifest, fmt.FP32, g)["sha256"] for g in GRAPHS}
        self.recordings, self.fp32_runs, self._fp32 = [], [], None
        self._cache: dict = {}
        self.runs_made = 0  # sequences run through a variant (for the log)
        self._ensure(self.looks[0])

    def _ensure(self, n: int) -> None:
        if len(self.recordings) >= n:
            return
        recs = [self.load(name) for name in self.names[len(self.recordings):n]]
        runs = run_sequences(self.fp32, None, recs, keep_first_feeds=not self.fp32_runs, workers=self.workers)
        part = G.sequence_figures(runs, recs)
        self.recordings += recs
        self.fp32_runs += runs
        self._fp32 = part if self._fp32 is None else G.concat([self._fp32, part])

    @property
    def fp32_metrics(self) -> dict:
        """Pooled FP32 figures over every sequence run so far."""
        return G.pooled(self._fp32)

    def figures(self, paths: dict, n: int) -> dict:
        """Per-sequence gate figures of a mix over the first n sequences."""
        self._ensure(n)
        digests = {g: file_sha256(p) for g, p in paths.items()}
        paths = {g: Path(p) for g, p in paths.items() if digests[g] != self.fp32_sha[g]}
        if not paths:
            return G.take(self._fp32, n)
        key = tuple(sorted((g, digests[g]) for g in paths))
        have = self._cache.get(key)
        done = 0 if have is None else len(have["correct"])
        if done < n:
            recs, base = self.recordings[done:n], self.fp32_runs[done:n]
            sessions = {g: session(p) for g, p in paths.items()}
            engine = Engine(self.fp32, sessions)
            if set(paths) <= {"classifier"}:
                runs = [SequenceRun(r.joints_3d, r.keypoints_2d_refined, r.confidence,
                                    classify(engine, r.keypoints_2d_refined, r.confidence)) for r in base]
            else:
                runs = run_sequences(self.fp32, sessions, recs, workers=self.workers)
                self.runs_made += len(recs)
            part = G.sequence_figures(runs, recs)
            have = part if have is None else G.concat([have, part])
            self._cache[key] = have
        return G.take(have, n)

    def top1_attainable(self) -> bool:
        """Whether a variant with no flip at all passes Top-1 on the whole split."""
        return self.gate.best_top1_bound(len(self.names), len(self.looks)) <= self.gate.max_top1_drop

    def check(self, paths: dict) -> dict:
        """The gate's verdict on a mix: look after look until it is not INCONCLUSIVE or every
        held-out sequence is in; each look's bounds at alpha / (planned looks)."""
        for k, n in enumerate(self.looks):
            result = self.gate.check(G.take(self._fp32_upto(n), n), self.figures(paths, n), self.alpha)
            if result["verdict"] != G.INCONCLUSIVE:
                break
        result.update(look=k + 1, looks=list(self.looks), of_sequences=len(self.names))
        if result["verdict"] == G.INCONCLUSIVE:
            result["reason"] += (f"; still inconclusive on all {len(self.names)} held-out sequences: "
                                 "non-inferiority not shown")
        return result

    def _fp32_upto(self, n: int) -> dict:
        self._ensure(n)
        return self._fp32
