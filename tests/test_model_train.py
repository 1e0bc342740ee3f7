"""Training: the loss falls, a resumed run equals a straight one, DDP runs, evaluation is exact."""
import dataclasses
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch

from model.checkpoint import read_checkpoint
from model.data import StereoFrames
from model.evaluate import metrics
from model.train import STAGES, StageConfig, StageLoss, Trainer, _stack, load_train_config, trainable

ROOT = Path(__file__).resolve().parents[1]


def tiny_config(**stages):
    cfg = load_train_config("tiny")
    return dataclasses.replace(cfg, stages=dataclasses.replace(cfg.stages, **stages))


def test_training_steps_lower_the_loss_on_a_fixed_batch(tiny_dataset, tmp_path):
    trainer = Trainer(tiny_config(), tiny_dataset, tmp_path)
    model = trainer.model
    batch = _stack([trainer.frames[i] for i in range(4)])
    for stage in ("pose_2d", "bev"):
        params = trainable(model, stage)
        opt = torch.optim.Adam(params, lr=3e-3)
        net = StageLoss(model, stage, trainer.tcfg)
        model.train()
        first = net(batch)[0].item()
        for _ in range(15):
            loss, _ = net(batch)
            opt.zero_grad()
            loss.backward()
            opt.step()
        assert net(batch)[0].item() < 0.8 * first, stage


def test_resumed_run_equals_a_straight_run(tiny_dataset, tmp_path):
    # The first run ends at step 2 with a constant rate; the resumed one lengthens the stage
    # and adds a decay at step 3, as a straight run of the longer config has it.
    longer = StageConfig(4, 1e-3, decay_every=3, decay=0.1)
    straight = Trainer(tiny_config(pose_2d=longer), tiny_dataset, tmp_path / "a")
    straight.run_stage("pose_2d", None)
    first_half = Trainer(tiny_config(pose_2d=StageConfig(2, 1e-3)), tiny_dataset, tmp_path / "b")
    first_half.run_stage("pose_2d", None)
    assert read_checkpoint(tmp_path / "b" / "pose_2d.pt")["step"] == 2
    resumed = Trainer(tiny_config(pose_2d=longer), tiny_dataset, tmp_path / "b")
    resumed.run_stage("pose_2d", None)
    a, b = read_checkpoint(tmp_path / "a" / "pose_2d.pt"), read_checkpoint(tmp_path / "b" / "pose_2d.pt")
    assert a["step"] == b["step"] == 4
    assert a["optimizer"]["param_groups"][0]["lr"] == b["optimizer"]["param_groups"][0]["lr"] == pytest.approx(1e-4)
    for k in a["model"]:
        assert torch.equal(a["model"][k], b["model"][k]), k
    assert a["split_hash"] == b["split_hash"] and len(a["split_hash"]) == 64


def test_all_stages_and_evaluation_cli(tiny_dataset, tmp_path):
    out = tmp_path / "run"
    train = subprocess.run([sys.executable, "-m", "model", "train", "--config", "tiny", "--data", str(tiny_dataset),
                            "--out", str(out), "--export", str(out / "final.pt")],
                           cwd=ROOT, capture_output=True, text=True)
    assert train.returncode == 0, train.stderr[-3000:]
    for stage in STAGES:
        assert read_checkpoint(out / f"{stage}.pt")["stage"] == stage
    # refit trains on keypoints of the jointly fine-tuned model, not on the classifier stage's
    bev, joint = np.load(out / "keypoints_bev.npz"), np.load(out / "keypoints_joint.npz")
    assert sorted(bev.files) == sorted(joint.files) and "conf0" in bev.files
    assert not np.array_equal(bev["kp0"], joint["kp0"])
    # deployed trains on those and on the runtime's keypoints of the same sequences, from a
    # bundle of the weights refit left
    runtime = np.load(out / "keypoints_deployed.npz")
    assert sorted(f for f in runtime.files if f.startswith("kp0_")) == sorted(f"kp0_{k[2:]}" for k in joint.files
                                                                            if k.startswith("kp"))
    assert not np.array_equal(runtime["kp0_0"], joint["kp0"])
    final, last = read_checkpoint(out / "final.pt"), read_checkpoint(out / f"{STAGES[-1]}.pt")
    assert STAGES[-1] == "deployed" and (out / "deployed_bundle" / "manifest.json").is_file()
    assert all(torch.equal(final["model"][k], last["model"][k]) for k in last["model"])
    assert read_checkpoint(out / "final.pt")["optimizer"] is None
    evaluate = subprocess.run([sys.executable, "-m", "model", "evaluate", "--checkpoint", str(out / "final.pt"),
                               "--data", str(tiny_dataset), "--json", str(tmp_path / "r.json"),
                               "--plots", str(tmp_path / "plots")], cwd=ROOT, capture_output=True, text=True)
    assert evaluate.returncode == 0, evaluate.stderr[-3000:]
    assert "MPJPE per stage" in evaluate.stdout
    assert sorted(p.name for p in (tmp_path / "plots").iterdir()) == ["confusion.png", "mpjpe_per_stage.png",
                                                                      "pck_curve.png"]


def test_two_process_ddp_steps(tiny_dataset, tmp_path):
    env = dict(os.environ, OMP_NUM_THREADS="1")
    result = subprocess.run([sys.executable, "-m", "torch.distributed.run", "--nproc_per_node", "2",
                             "--master_port", "29517", "-m", "model", "train", "--config", "tiny",
                             "--data", str(tiny_dataset), "--out", str(tmp_path), "--stages", "pose_2d"],
                            cwd=ROOT, capture_output=True, text=True, env=env, timeout=300)
    assert result.returncode == 0, result.stderr[-3000:]
    assert read_checkpoint(tmp_path / "pose_2d.pt")["step"] == load_train_config("tiny").stages.pose_2d.steps


def hand_made_predictions():
    """Two frames of one sequence, every joint valid; errors chosen to be easy to sum by hand."""
    gt = np.zeros((2, 42, 3))
    gt[:, :, 0] = np.arange(42) * 10.0  # joints spread along x
    gt[:, :, 2] = 400.0
    pred = gt.copy()
    pred[0, :, 2] += 10.0  # frame 0: every joint 10 mm too far
    pred[1, :, 2] += 30.0  # frame 1: 30 mm
    init = gt.copy()
    init[:, :, 1] += 60.0  # triangulation 60 mm off everywhere
    gt2d = np.zeros((2, 2, 42, 2))
    pred2d = gt2d.copy()
    pred2d[..., 0] += 3.0
    pred2d[..., 1] += 4.0  # 5 px off everywhere
    logits = np.zeros((1, 38))
    logits[0, 5] = 1.0
    return {"joints_3d": pred, "joints_3d_init": init, "joints_3d_iters": np.stack([init, pred], 1),
            "keypoints_2d": pred2d, "gt_joints_3d": gt, "gt_joints_2d": gt2d,
            "valid_3d": np.ones((2, 42), bool), "valid_2d": np.ones((2, 2, 42), bool), "sequence": np.zeros(2, int),
            "seq_logits": logits, "seq_gesture": np.array([5]), "seq_lighting": np.array([1]),
            "seq_group": np.array([2]), "seq_names": np.array(["s"])}


def test_metrics_of_a_hand_made_prediction_file():
    report = metrics(hand_made_predictions())
    o = report["overall"]
    assert o["mpjpe_mm"] == pytest.approx(20.0)  # (10 + 30) / 2
    assert o["init_mpjpe_mm"] == pytest.approx(60.0)
    assert o["m2d_px"] == pytest.approx(5.0)
    # PCK is 0 below 10 mm, 0.5 from 10 mm, 1 from 30 mm; trapezoids on 1 mm steps over
    # 0..50 mm: (0.25 + 19 * 0.5 + 0.75 + 20 * 1) / 50 = 0.61.
    assert o["pck_auc"] == pytest.approx(0.61, abs=1e-9)
    assert o["init_pck_auc"] == pytest.approx(0.0)
    assert o["top1"] == 1.0
    assert report["mpjpe_per_stage_mm"] == pytest.approx({"initial": 60.0, "iteration_1": 60.0, "iteration_2": 20.0})
    # A depth offset along the camera axis is a translation: PA-MPJPE removes it.
    assert o["pa_mpjpe_mm"] == pytest.approx(0.0, abs=1e-6)
    assert set(report["scenarios"]) == {"low_light", "bimanual_all", "self_occlusion"}
    assert report["confusion"][5][5] == 1


def _predictions(errors_mm, correct):
    """One 2-frame sequence per entry: every joint `errors_mm[s]` off in depth; gesture 5,
    classified right where `correct[s]`."""
    n = len(errors_mm)
    base = hand_made_predictions()
    gt = np.tile(base["gt_joints_3d"], (n, 1, 1))
    pred = gt.copy()
    pred[:, :, 2] += np.repeat(errors_mm, 2)[:, None]
    logits = np.zeros((n, 38))
    logits[np.arange(n), np.where(correct, 5, 6)] = 1.0
    return {**base, "joints_3d": pred, "gt_joints_3d": gt, "valid_3d": np.ones((2 * n, 42), bool),
            "sequence": np.repeat(np.arange(n), 2), "seq_logits": logits, "seq_gesture": np.full(n, 5),
            "seq_names": np.array([f"s{k}" for k in range(n)])}


def test_compare_pairs_two_evaluations_by_sequence(tmp_path):
    from model.evaluate import compare, format_comparison

    ref = _predictions([10.0, 20.0, 30.0, 40.0], [True, True, False, True])
    cand = _predictions([12.0, 22.0, 32.0, 42.0], [True, False, True, False])
    c = compare(ref, cand)
    assert c["sequences"] == 4
    assert c["mpjpe_mm"]["reference"] == pytest.approx(25.0) and c["mpjpe_mm"]["candidate"] == pytest.approx(27.0)
    # every sequence is 2 mm worse: the paired difference has no spread at all
    assert c["mpjpe_mm"]["difference"] == pytest.approx(2.0) and c["mpjpe_mm"]["interval"] == pytest.approx([2.0, 2.0])
    t = c["top1"]
    assert (t["lost"], t["gained"]) == (2, 1) and t["drop_points"] == pytest.approx(25.0)
    assert t["drop_interval_points"][0] < 25.0 < t["drop_interval_points"][1]
    assert 0 < t["p_two_sided"] <= 1
    assert "2 lost / 1 gained" in format_comparison(c)
    other = _predictions([10.0, 20.0, 30.0], [True, True, True])
    with pytest.raises(ValueError, match="seq_names"):
        compare(ref, other)
    for name, p in (("a", ref), ("b", cand), ("c", other)):
        np.savez(tmp_path / f"{name}.npz", **p)
    cli = [sys.executable, "-m", "model", "compare"]
    ok = subprocess.run(cli + [str(tmp_path / "a.npz"), str(tmp_path / "b.npz"), "--json", str(tmp_path / "c.json")],
                        cwd=ROOT, capture_output=True, text=True)
    assert ok.returncode == 0 and "2 lost / 1 gained" in ok.stdout, ok.stderr[-2000:]
    assert json.loads((tmp_path / "c.json").read_text())["top1"]["lost"] == 2
    bad = subprocess.run(cli + [str(tmp_path / "a.npz"), str(tmp_path / "c.npz")], cwd=ROOT, capture_output=True,
                         text=True)
    assert bad.returncode == 2 and bad.stderr.startswith("error: predictions: 'seq_names' differs")


def test_loader_items_match_the_labels(tiny_dataset):
    from model import create_model
    from sim.dataset import load_dataset, load_labels

    cfg = create_model("tiny").cfg
    names = load_dataset(tiny_dataset).list("heter", "train")
    frames = StereoFrames(tiny_dataset, names[:1], cfg)
    item = frames[3]
    labels = load_labels(Path(tiny_dataset) / "sequences" / names[0] / "labels.npz")
    assert item["lnes"].shape == (2, 2, cfg.input.height, cfg.input.width)
    assert item["gate_mask"].shape == (2, 1, cfg.input.height // 4, cfg.input.width // 4)
    np.testing.assert_allclose(item["joints_3d"].numpy(), labels["joints_3d"][3])
    assert float(item["lnes"].max()) <= 1.0 and float(item["lnes"].max()) > 0
    # Polarity swap exchanges the ON and OFF channels.
    from model.data import Augment
    swapped = StereoFrames(tiny_dataset, names[:1], cfg, augment=Augment(polarity_swap=1.0), caches=frames.sequences)
    assert torch.equal(swapped[(3, 0)]["lnes"], item["lnes"].flip(1))


def test_keypoint_clips_pair_keypoints_with_their_confidence():
    from model.data import KeypointClips

    kp = [np.arange(10 * 2 * 42 * 2, dtype=np.float32).reshape(10, 2, 42, 2), np.ones((3, 2, 42, 2), np.float32)]
    conf = [np.linspace(0, 1, 10 * 2 * 42, dtype=np.float32).reshape(10, 2, 42), np.full((3, 2, 42), 0.5, np.float32)]
    clips = KeypointClips(kp, conf, [4, 7], frames=4, stride=3)
    assert len(clips) == 3 + 1  # starts 0, 3, 6 of the first; one padded window of the second
    k, c, label = clips[1]
    assert torch.equal(k, torch.from_numpy(kp[0][3:7])) and torch.equal(c, torch.from_numpy(conf[0][3:7]))
    k, c, label = clips[3]
    assert label.item() == 7 and k.shape == (4, 2, 42, 2) and torch.equal(c[3], c[2])  # last frame repeated
    with pytest.raises(ValueError, match="sequence 1: confidence"):
        KeypointClips(kp, [conf[0], conf[1][:, :, :21]], [4, 7], frames=4, stride=3)


def test_keypoint_cache_key_follows_the_pose_weights_only():
    from model import create_model
    from model.train import pose_weights_hash

    model = create_model("tiny", seed=0)
    before = pose_weights_hash(model)
    with torch.no_grad():
        model.classifier.head[0].weight.add_(1.0)
    assert pose_weights_hash(model) == before  # the classifier does not change cached keypoints
    with torch.no_grad():
        next(model.backbone.parameters()).add_(1e-3)
    assert pose_weights_hash(model) != before


def test_a_stage_trains_the_same_after_earlier_stages_ran_or_were_loaded(tiny_dataset, tmp_path):
    """Dropout draws must not depend on what this process did before the stage started."""
    import shutil

    import yaml

    model_cfg = yaml.safe_load((ROOT / "model" / "configs" / "tiny.yaml").read_text())
    model_cfg["classifier"]["dropout"] = 0.3  # tiny's 0.0 would draw nothing
    (tmp_path / "tiny_dropout.yaml").write_text(yaml.safe_dump(model_cfg))
    cfg = dataclasses.replace(tiny_config(), model=str(tmp_path / "tiny_dropout.yaml"))
    straight = Trainer(cfg, tiny_dataset, tmp_path / "a")
    straight.run_stage("pose_2d", None)
    straight.run_stage("bev", tmp_path / "a" / "pose_2d.pt")
    shutil.copytree(tmp_path / "a", tmp_path / "b")
    straight.run_stage("classifier", tmp_path / "a" / "bev.pt")
    torch.manual_seed(12345)  # a process that did something else first
    loaded = Trainer(cfg, tiny_dataset, tmp_path / "b")
    loaded.run_stage("classifier", tmp_path / "b" / "bev.pt")
    a, b = read_checkpoint(tmp_path / "a" / "classifier.pt"), read_checkpoint(tmp_path / "b" / "classifier.pt")
    for k in a["model"]:
        assert torch.equal(a["model"][k], b["model"][k]), k


def test_evaluate_on_a_split_without_test_sequences_says_so(tiny_dataset, tmp_path):
    import json
    import shutil
    import subprocess
    import sys

    from model import create_model
    from model.checkpoint import save_checkpoint

    data = tmp_path / "data"
    shutil.copytree(tiny_dataset, data)
    split = data / json.loads((data / "dataset.json").read_text())["splits"]["heter"]
    lists = json.loads(split.read_text())
    split.write_text(json.dumps({**lists, "test": []}))
    save_checkpoint(tmp_path / "c.pt", create_model("tiny", seed=0))
    result = subprocess.run([sys.executable, "-m", "model", "evaluate", "--checkpoint", str(tmp_path / "c.pt"),
                             "--data", str(data), "--split", "heter"], capture_output=True, text=True,
                            cwd=Path(__file__).resolve().parents[1])
    assert result.returncode == 2 and "has no test sequences" in result.stderr and "Traceback" not in result.stderr
