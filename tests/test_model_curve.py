"""The learning curve: points recorded while training, resumed runs, the plot and its CLI."""
import dataclasses
import json
import subprocess
import sys
from pathlib import Path

import pytest
import torch

from model.checkpoint import read_checkpoint
from model.curve import CURVE_FILE, HeldoutScorer, core_hours, read_curve
from model.train import STAGES, StageConfig, Trainer, load_train_config

ROOT = Path(__file__).resolve().parents[1]


def test_training_records_heldout_points_and_the_plot_marks_a_reference(tiny_dataset, tmp_path):
    tcfg = load_train_config("tiny")
    tcfg = dataclasses.replace(tcfg, stages=dataclasses.replace(tcfg.stages, classifier=StageConfig(0),
                                                                joint=StageConfig(0), refit=StageConfig(0),
                                                                deployed=StageConfig(0)))
    trainer = Trainer(tcfg, tiny_dataset, tmp_path, heldout=tiny_dataset, eval_every=2)
    trainer.run()
    points = read_curve(tmp_path / CURVE_FILE)
    assert [(p["stage"], p["step"]) for p in points] == [("pose_2d", 2), ("pose_2d", 4), ("bev", 2), ("bev", 3)]
    assert all(p["m2d_px"] > 0 and p["init_mpjpe_mm"] > 0 and p["stage_seconds"] > 0 for p in points)
    assert "mpjpe_mm" not in points[0] and points[-1]["mpjpe_mm"] > 0
    # The last point is the shipped model scored again on the same frames.
    again = HeldoutScorer(tiny_dataset, trainer.model.cfg).score(trainer.model, refine=True)
    assert again == pytest.approx({k: points[-1][k] for k in again})
    hours = core_hours(points, STAGES)
    assert hours[2] > hours[1] and hours[3] > hours[2]

    png = tmp_path / "curve.png"
    out = subprocess.run([sys.executable, "-m", "model", "curve", str(tmp_path / CURVE_FILE), "--png", str(png),
                          "--reference", str(tmp_path / "bev.pt"), "--heldout", str(tiny_dataset),
                          "--save-reference", str(tmp_path / "reference.json")],
                         cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr[-2000:]
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert f"mpjpe_mm {points[-1]['mpjpe_mm']:.2f}" in out.stdout
    saved = json.loads((tmp_path / "reference.json").read_text())
    assert saved["mpjpe_mm"] == pytest.approx(points[-1]["mpjpe_mm"]) and len(saved["sha256"]) == 64
    again = subprocess.run([sys.executable, "-m", "model", "curve", str(tmp_path / CURVE_FILE), "--png", str(png),
                            "--reference", str(tmp_path / "reference.json")],
                           cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert again.returncode == 0 and f"mpjpe_mm {points[-1]['mpjpe_mm']:.2f}" in again.stdout, again.stderr[-2000:]


def test_snapshot_and_resume_from_copy_the_run_state(tiny_dataset, tmp_path):
    run, state = tmp_path / "run", tmp_path / "state"
    tcfg = load_train_config("tiny")
    half = dataclasses.replace(tcfg, stages=dataclasses.replace(tcfg.stages, bev=StageConfig(2, 1e-3)))
    trainer = Trainer(half, tiny_dataset, run)
    trainer.run_stage("pose_2d", None)
    trainer.run_stage("bev", run / "pose_2d.pt")
    snap = subprocess.run([sys.executable, "-m", "model", "snapshot", "--out", str(run), "--state", str(state)],
                          cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert snap.returncode == 0, snap.stderr[-2000:]
    # The stage in progress as it is; the finished one as weights alone.
    assert (state / "bev.pt").read_bytes() == (run / "bev.pt").read_bytes()
    finished, full = read_checkpoint(state / "pose_2d.pt"), read_checkpoint(run / "pose_2d.pt")
    assert finished["optimizer"] is None and full["optimizer"] is not None
    assert all(torch.equal(finished["model"][k], full["model"][k]) for k in full["model"])
    assert (state / "pose_2d.pt").stat().st_size < 0.7 * (run / "pose_2d.pt").stat().st_size
    onto_itself = subprocess.run([sys.executable, "-m", "model", "snapshot", "--out", str(run), "--state", str(run)],
                                 cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert onto_itself.returncode != 0 and "copied onto itself" in onto_itself.stderr
    fresh = tmp_path / "fresh"
    train = subprocess.run([sys.executable, "-m", "model", "train", "--config", "tiny", "--data", str(tiny_dataset),
                            "--out", str(fresh), "--resume-from", str(state), "--stages", "pose_2d", "bev",
                            "--device", "cpu"], cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert train.returncode == 0, train.stderr[-2000:]
    assert "[pose_2d] complete at step 4" in train.stdout and "[bev] resuming at step 2" in train.stdout


def test_a_resumed_point_replaces_the_earlier_one_and_bad_lines_are_named(tmp_path):
    path = tmp_path / CURVE_FILE
    rows = [{"stage": "pose_2d", "step": 2, "stage_seconds": 1.0, "m2d_px": 9.0, "init_mpjpe_mm": 90.0},
            {"stage": "pose_2d", "step": 2, "stage_seconds": 1.5, "m2d_px": 8.0, "init_mpjpe_mm": 80.0}]
    path.write_text("".join(json.dumps(r) + "\n" for r in rows))
    assert read_curve(path) == [rows[1]]
    path.write_text(json.dumps(rows[0]) + "\n{oops\n")
    with pytest.raises(ValueError, match=f"{path}: line 2: not a curve point"):
        read_curve(path)
