"""`runtime headroom`: the best REFINE-and-hold schedule at a frames/s ratio, found exactly."""
import itertools
from types import SimpleNamespace

import numpy as np

from runtime.headroom import format_headroom, hold_deviation, hold_schedule, run_headroom, sequence_floor


def _cost(dev, holds):
    return sum(dev[h, i] for i, h in enumerate(holds))


def test_hold_schedule_is_the_least_deviation_of_every_schedule():
    rng = np.random.default_rng(3)
    for _ in range(25):
        n, budget = int(rng.integers(1, 8)), int(rng.integers(1, 5))
        poses = rng.normal(size=(n, 42, 3)).cumsum(0)
        dev = hold_deviation(poses, rng.random(n) < 0.7)
        holds = hold_schedule(dev, budget)
        assert holds[0] == 0 and len(set(holds.tolist())) <= budget
        assert all(holds[i] <= i for i in range(n))
        brute = min(_cost(dev, [max([0] + [s for s in starts if s <= i]) for i in range(n)])
                    for r in range(min(budget, n)) for starts in itertools.combinations(range(1, n), r))
        assert abs(_cost(dev, holds) - brute) < 1e-9


def test_a_single_model_frame_goes_where_the_pose_jumps():
    poses = np.zeros((6, 42, 3))
    poses[4:] += 50.0                      # the hands move once, at frame 4
    assert hold_schedule(hold_deviation(poses, np.ones(6, bool)), 2).tolist() == [0, 0, 0, 0, 4, 4]


def _frames(poses, t_us):
    return [SimpleNamespace(joints_3d=p, t_us=int(t)) for p, t in zip(poses, t_us)]


def test_sequence_floor_scores_label_frames_and_is_never_worse_than_periodic():
    rng = np.random.default_rng(0)
    n = 24
    truth = rng.normal(0, 20, (n, 42, 3)).cumsum(0)
    poses = truth.copy()                    # a model without error: its deviation is its error
    poses[0] = np.nan                       # a warm-up frame: no pose in any schedule
    t_us = np.arange(n) * 16667
    labels = {"t_us": t_us[::2], "joints_3d": truth[::2], "status": np.zeros((n // 2, 42), int)}
    out = sequence_floor(_frames(poses, t_us), labels, (1.0, 3.0, 5.0))
    assert out["frames"] == n - 1 and out["joints"] == 42 * n // 2
    assert out["ratios"][1.0]["floor"] == out["full"]                 # every frame a model frame
    assert out["ratios"][3.0]["model_frames"] <= (n - 1) // 3
    for r in (3.0, 5.0):
        assert out["full"] < out["ratios"][r]["floor"] <= out["ratios"][r]["periodic"]
    assert out["ratios"][3.0]["floor"] <= out["ratios"][5.0]["floor"]


def test_headroom_runs_always_full_once_per_sequence(tiny_bundle, tiny_dataset):
    report = run_headroom(tiny_bundle[0], tiny_dataset, sequences=2, rates=(30.0,), ratios=(1.0, 3.0))
    rows = report["rates"]["30"]
    assert rows["1"]["floor"]["mpjpe_ratio"] == 1.0
    # (a held pose may by chance be nearer the truth than the model's own: nothing to
    # assert between the floor, x1 and the periodic schedule on a real model's error)
    assert rows["3"]["model_frame_fraction"] <= 1 / 3
    assert "30 Hz, x3" in format_headroom(report)
