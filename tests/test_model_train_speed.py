"""Training throughput settings: the input cache gives the items the events give, the
schedules, the weight average and the device / precision settings."""
import dataclasses
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch

import events
from model.checkpoint import read_checkpoint
from model.config import ConfigError, build_dataclass
from model.data import Augment, InputCache, StereoFrames, dataset_files_hash, lnes_from_ages, newest_ages
from model.devices import autocast_dtype, resolve_device
from model.train import StageConfig, TrainConfig, Trainer, load_train_config, lr_factor

ROOT = Path(__file__).resolve().parents[1]


def random_events(n=4000, width=40, height=24, span_us=200_000, seed=0):
    rng = np.random.default_rng(seed)
    t = np.sort(rng.integers(0, span_us, n))
    return events.EventArray.from_arrays(t, rng.integers(0, width, n), rng.integers(0, height, n),
                                         rng.integers(0, 2, n), width, height)


@pytest.mark.parametrize("dt_us", [1, 9_999, 10_000, 25_000, 33_000])
def test_lnes_from_ages_equals_lnes_bit_for_bit(dt_us):
    ev = random_events()
    for t_now in (5_000, 120_000, 200_001):
        cells, ages = newest_ages(ev, t_now, 33_000)
        got = lnes_from_ages(cells, ages, dt_us, np.full((2, 24, 40), 7.0, np.float32))
        want = events.lnes(ev, t_now, dt_us, mode="newest")
        assert np.array_equal(got, want), (t_now, dt_us)


def test_newest_ages_of_an_empty_window():
    cells, ages = newest_ages(random_events(), 10_000_000, 1000)
    assert cells.size == ages.size == 0


def test_cached_items_equal_items_from_events(tiny_dataset, tmp_path):
    tcfg = load_train_config("tiny")
    plain = Trainer(dataclasses.replace(tcfg, input_cache=False, polarity_swap=0.5, window_jitter=0.25),
                    tiny_dataset, tmp_path / "plain")
    cached = Trainer(dataclasses.replace(tcfg, input_cache=True, polarity_swap=0.5, window_jitter=0.25),
                     tiny_dataset, tmp_path / "cached")
    assert plain.frames.inputs is None and cached.frames.inputs is not None
    n = len(plain.frames)
    for i in list(range(0, n, max(1, n // 12))) + [n - 1]:
        for key in (i, (i, 1234 + i)):  # plain, and augmented with a seed
            a, b = plain.frames[key], cached.frames[key]
            for k in a:
                assert torch.equal(a[k], b[k]), (key, k)


def test_input_cache_is_rebuilt_for_other_data_and_refused_for_a_longer_window(tiny_dataset, tmp_path):
    tcfg = load_train_config("tiny")
    trainer = Trainer(tcfg, tiny_dataset, tmp_path / "run", cache_dir=tmp_path / "cache")
    names = trainer.train_names
    assert dataset_files_hash(tiny_dataset, names) != dataset_files_hash(tiny_dataset, names[1:])
    folder = trainer.frames.inputs.folder
    again = InputCache.open_or_build(tmp_path / "cache", dataset_files_hash(tiny_dataset, names),
                                     trainer.frames.sequences, trainer.frames.max_window_us)
    assert again.folder == folder and len(list((tmp_path / "cache").iterdir())) == 1
    longer = StereoFrames(tiny_dataset, names, trainer.model.cfg, augment=Augment(window_jitter=0.9),
                          caches=trainer.frames.sequences)
    with pytest.raises(ValueError, match=f"{folder}: made for other frames or a shorter window"):
        longer.use_inputs(trainer.frames.inputs)
    resensed = StereoFrames(tiny_dataset, names, trainer.model.cfg, augment=Augment(noise_hz=1.0),
                            caches=trainer.frames.sequences)
    with pytest.raises(ValueError, match="sensor augmentation"):
        resensed.use_inputs(trainer.frames.inputs)


def test_step_schedule_matches_torch_steplr():
    scfg = StageConfig(10, 1e-3, decay_every=3, decay=0.5)
    opt = torch.optim.SGD([torch.zeros(1, requires_grad=True)], lr=1e-3)
    steplr = torch.optim.lr_scheduler.StepLR(opt, step_size=3, gamma=0.5)
    for step in range(10):
        assert scfg.lr * lr_factor(scfg, step) == pytest.approx(opt.param_groups[0]["lr"])
        opt.step()
        steplr.step()


def test_cosine_schedule_warms_up_and_ends_at_its_floor():
    scfg = StageConfig(110, 1e-3, decay=0.05, schedule="cosine", warmup=10)
    factors = [lr_factor(scfg, s) for s in range(110)]
    assert factors[0] == pytest.approx(0.1) and factors[9] == pytest.approx(1.0)
    assert all(a >= b for a, b in zip(factors[9:], factors[10:]))
    assert lr_factor(scfg, 110) == pytest.approx(0.05)
    assert lr_factor(scfg, 60) == pytest.approx(0.05 + 0.95 * 0.5)


def test_bad_schedule_precision_and_average_are_named():
    with pytest.raises(ConfigError, match="stages.pose_2d.schedule: 'linear'"):
        build_dataclass(TrainConfig, {"stages": {"pose_2d": {"steps": 1, "schedule": "linear"}}})
    with pytest.raises(ConfigError, match="precision: 'fp8'"):
        build_dataclass(TrainConfig, {"precision": "fp8"})
    with pytest.raises(ConfigError, match="ema_decay"):
        build_dataclass(TrainConfig, {"ema_decay": 1.0})
    with pytest.raises(ConfigError, match="input_cache: expected true or false"):
        build_dataclass(TrainConfig, {"input_cache": "yes"})


def test_devices_and_precisions():
    assert resolve_device("cpu").type == "cpu"
    assert resolve_device("auto").type in ("cpu", "cuda", "mps")
    if not torch.cuda.is_available():
        with pytest.raises(ConfigError, match="cuda is not available"):
            resolve_device("cuda")
    with pytest.raises(ConfigError, match="device: 'tpu'"):
        resolve_device("tpu")
    cpu = torch.device("cpu")
    assert autocast_dtype("fp32", cpu) is None and autocast_dtype("bf16", cpu) is torch.bfloat16
    assert autocast_dtype("auto", cpu) is None  # bf16 measured slower on CPUs
    with pytest.raises(ConfigError, match="fp16 trains on CUDA only"):
        autocast_dtype("fp16", cpu)


def test_bf16_autocast_step_runs_on_cpu(tiny_dataset, tmp_path):
    tcfg = dataclasses.replace(load_train_config("tiny"), precision="bf16")
    trainer = Trainer(tcfg, tiny_dataset, tmp_path)
    run = trainer.start_stage("pose_2d", None)
    before = {k: v.clone() for k, v in trainer.model.backbone.state_dict().items()}
    loss, _ = trainer.train_step(run)
    assert torch.isfinite(loss) and run.step == 1
    assert any(not torch.equal(before[k], v) for k, v in trainer.model.backbone.state_dict().items())


def test_averaged_run_resumes_as_a_straight_run_and_ships_the_average(tiny_dataset, tmp_path):
    base = dataclasses.replace(load_train_config("tiny"), ema_decay=0.9)
    longer = dataclasses.replace(base, stages=dataclasses.replace(base.stages, pose_2d=StageConfig(4, 1e-3)))
    half = dataclasses.replace(base, stages=dataclasses.replace(base.stages, pose_2d=StageConfig(2, 1e-3)))
    straight = Trainer(longer, tiny_dataset, tmp_path / "a")
    straight.run_stage("pose_2d", None)
    Trainer(half, tiny_dataset, tmp_path / "b").run_stage("pose_2d", None)
    Trainer(longer, tiny_dataset, tmp_path / "b").run_stage("pose_2d", None)
    a, b = read_checkpoint(tmp_path / "a" / "pose_2d.pt"), read_checkpoint(tmp_path / "b" / "pose_2d.pt")
    for k in a["model"]:
        assert torch.equal(a["model"][k], b["model"][k]), k
        assert torch.equal(a["extra"]["train_weights"][k], b["extra"]["train_weights"][k]), k
    # The average is what the checkpoint ships and the trainer holds afterwards, and it
    # differs from the weights being trained.
    assert any(not torch.equal(a["model"][k], a["extra"]["train_weights"][k]) for k in a["model"]
               if k.startswith("backbone.") and a["model"][k].is_floating_point())
    for k, v in straight.model.state_dict().items():
        assert torch.equal(v, a["model"][k]), k


def test_train_bench_cli_prints_both_pipelines(tiny_dataset):
    out = subprocess.run([sys.executable, "-m", "model", "bench", "--train", "--train-config", "tiny", "--data",
                          str(tiny_dataset), "--steps", "2", "--sequences", "4", "--stages", "pose_2d"],
                         cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stderr[-3000:]
    for text in ("convolution peak", "before", "after", "frames/s", "% of peak", "after / before: x"):
        assert text in out.stdout, out.stdout
