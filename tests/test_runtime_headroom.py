"""`runtime headroom`: the best REFINE-and-hold schedules at a frames/s ratio, found exactly."""
import itertools
from types import SimpleNamespace

import numpy as np
import pytest

from runtime.headroom import (SequenceRecord, allocate, format_headroom, hold_deviation, hold_schedule, pose_change,
                              run_headroom, score_schedules, sensor_holds, sensor_threshold, truth_at)


def _cost(dev, holds):
    return sum(dev[h, i] for i, h in enumerate(holds))


def test_hold_schedule_is_the_least_deviation_of_every_schedule():
    rng = np.random.default_rng(3)
    for _ in range(25):
        n, budget = int(rng.integers(1, 8)), int(rng.integers(1, 5))
        poses = rng.normal(size=(n, 42, 3)).cumsum(0)
        dev = hold_deviation(poses, (rng.random((n, 42)) < 0.7).astype(float))
        holds = hold_schedule(dev, budget)
        assert holds[0] == 0 and len(set(holds.tolist())) <= budget
        assert all(holds[i] <= i for i in range(n))
        brute = min(_cost(dev, [max([0] + [s for s in starts if s <= i]) for i in range(n)])
                    for r in range(min(budget, n)) for starts in itertools.combinations(range(1, n), r))
        assert abs(_cost(dev, holds) - brute) < 1e-9


def test_a_single_model_frame_goes_where_the_pose_jumps():
    poses = np.zeros((6, 42, 3))
    poses[4:] += 50.0                      # the hands move once, at frame 4
    assert hold_schedule(hold_deviation(poses, np.ones((6, 42))), 2).tolist() == [0, 0, 0, 0, 4, 4]


def test_allocate_splits_a_budget_as_well_as_any_split_on_convex_curves():
    curves = [np.array([90.0, 40.0, 20.0, 10.0, 5.0]), np.array([30.0, 25.0, 21.0]), np.array([60.0, 10.0, 9.0, 8.5])]
    for total in range(3, 13):
        ks = allocate(curves, total)
        assert sum(ks) == min(total, sum(len(c) for c in curves)) and min(ks) >= 1
        best = min(sum(c[k - 1] for c, k in zip(curves, split))
                   for split in itertools.product(*(range(1, len(c) + 1) for c in curves)) if sum(split) <= total)
        assert sum(c[k - 1] for c, k in zip(curves, ks)) == best


def test_truth_at_interpolates_between_labels_and_drops_invalid_joints():
    t = np.array([0, 100, 200])
    joints = np.stack([np.full((42, 3), 10.0), np.full((42, 3), 20.0), np.full((42, 3), 40.0)])
    status = np.zeros((3, 42), int)
    status[1, 0] = 2
    out = truth_at(np.array([0, 50, 150, 200, 250]), {"t_us": t, "joints_3d": joints, "status": status})
    assert out[:4, 1, 0].tolist() == [10.0, 15.0, 30.0, 40.0] and np.isnan(out[4]).all()
    assert np.isnan(out[1:3, 0]).all() and out[0, 0, 0] == 10.0
    assert np.allclose(out[:4, 5, 2], np.interp([0, 50, 150, 200], t, joints[:, 5, 2]))


def test_the_sensor_fires_once_the_pose_has_moved_past_the_threshold():
    poses = np.zeros((7, 42, 3))
    poses[:, :, 0] = np.array([0.0, 3.0, 6.0, 6.0, 20.0, 21.0, 22.0])[:, None]
    change = pose_change(poses)
    assert change[0, 2] == 6.0 and change[2, 4] == 14.0
    assert sensor_holds(change, 5.0).tolist() == [0, 0, 2, 2, 4, 4, 4]
    assert sensor_holds(change, 100.0).tolist() == [0] * 7


def _record(poses, truth, step=2):
    t_us = np.arange(len(poses)) * 16667
    labels = {"t_us": t_us[::step], "joints_3d": truth[::step], "status": np.zeros((len(t_us[::step]), 42), int)}
    return SequenceRecord.from_run([SimpleNamespace(joints_3d=p, t_us=int(t)) for p, t in zip(poses, t_us)], labels)


def test_schedules_of_a_model_without_error():
    rng = np.random.default_rng(0)
    records = []
    for _ in range(3):
        truth = rng.normal(0, 20, (24, 42, 3)).cumsum(0)
        poses = truth.copy()               # the model's deviation is its error
        poses[0] = np.nan                  # a warm-up frame: no pose in any schedule
        records.append(_record(poses, truth))
    assert [r.frames for r in records] == [23] * 3 and records[0].joints == 42 * 12
    every = score_schedules(records, 1.0)
    assert every["model"][0] == every["motion"][0] == [r.error_sum() for r in records]
    for ratio in (3.0, 5.0):
        s = score_schedules(records, ratio)
        assert s["model"][1] <= int(69 / ratio) and s["motion"][1] <= int(69 / ratio)
        assert sum(r.error_sum() for r in records) < sum(s["motion"][0]) <= sum(s["periodic"][0])
        assert np.allclose(s["model"][0], s["motion"][0])   # no error: both see the same deviations
        assert s["sensor"][1] <= int(69 / ratio)
        assert sum(s["motion"][0]) <= sum(s["sensor"][0])   # hindsight beats no foresight on the same budget here
    assert sensor_threshold(records, 3) > sensor_threshold(records, 30)


def test_headroom_runs_always_full_once_per_sequence(tiny_bundle, tiny_dataset):
    report = run_headroom(tiny_bundle[0], tiny_dataset, sequences=2, rates=(30.0,), ratios=(1.0, 3.0))
    rows = report["rates"]["30"]
    assert rows["1"]["model"]["mpjpe_ratio"] == rows["1"]["motion"]["mpjpe_ratio"] == 1.0
    assert all(rows["3"][k]["model_frame_fraction"] <= 1 / 3 + 1e-9 for k in ("model", "motion", "sensor", "periodic"))
    assert rows["1"]["periodic"]["top1_lost"] == rows["1"]["periodic"]["top1_gained"] == 0
    assert set(report["classifier"]["30"]["phases"]) == {str(p) for p in range(1, 8)}   # every 8 frames
    assert "30 Hz, x3" in format_headroom(report) and "other phases of its cadence" in format_headroom(report)


@pytest.mark.parametrize("ratios", ["nan", "0.5", "3,x"])
def test_a_ratio_that_is_not_a_frames_per_second_ratio_is_refused(ratios, tmp_path, capsys):
    from runtime.__main__ import main

    assert main(["headroom", "--bundle", str(tmp_path), "--data", str(tmp_path), "--ratios", ratios]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: --ratios") and "Traceback" not in err


def test_a_record_replays_the_classifier_as_the_runtime_ran_it(tiny_bundle, tiny_dataset):
    import bundle as fmt
    from dataset import load_dataset
    from runtime.bench import run_sequence
    from runtime.config import load_config
    from runtime.gestures import GestureRunner

    b = fmt.open_bundle(tiny_bundle[0], fmt.FP32)
    cfg = load_config(threads=1, rate_hz=30.0, classifier={"every": 2, "sample_hz": 120.0})
    dataset = load_dataset(tiny_dataset)
    runner = lambda: GestureRunner(b.sessions["classifier"], cfg.classifier, b.classifier_window, (b.width, b.height))  # noqa: E731
    for name in dataset.list("heter", "test")[:2]:
        run = run_sequence(b, dataset.path(name), "full", cfg)
        record = SequenceRecord.from_run(run["res"], run["labels"])
        assert run["logits"] is not None
        own = runner()
        assert record.gesture(own) == int(np.argmax(run["logits"]))
        assert np.allclose(own.mean_logits, run["logits"], atol=1e-5)
        # Held keypoints reach the classifier: holding the first pose throughout is what
        # a runner fed that pose alone sees.
        still, held = runner(), runner()
        for t in record.times_us[record.first:]:
            still.update(int(t), record.keypoints[record.first], record.confidence[record.first])
        assert record.gesture(held, np.zeros(record.frames, int)) == int(np.argmax(still.mean_logits))
        assert np.allclose(held.mean_logits, still.mean_logits, atol=1e-5)
        assert not np.allclose(held.mean_logits, own.mean_logits, atol=1e-3)
