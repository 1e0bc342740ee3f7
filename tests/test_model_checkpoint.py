"""Checkpoints load with weights_only=True, round-trip exactly and name what is wrong."""
import pytest
import torch

from model import create_model
from model.checkpoint import CheckpointError, load_checkpoint, read_checkpoint, save_checkpoint


def test_round_trip_restores_weights_optimizer_and_step(tmp_path):
    model = create_model("tiny", seed=3)
    opt = torch.optim.Adam(model.parameters(), lr=1e-3)
    model(*__import__("model.bench", fromlist=["stereo_batch"]).stereo_batch(model.cfg))["joints_3d"].sum().backward()
    opt.step()
    path = tmp_path / "c.pt"
    save_checkpoint(path, model, optimizer=opt, step=17, stage="bev", split_hash="abc")
    raw = torch.load(path, weights_only=True)  # no pickled code needed
    assert raw["step"] == 17 and raw["stage"] == "bev" and raw["split_hash"] == "abc"
    loaded, state = load_checkpoint(path)
    for (k, a), b in zip(model.state_dict().items(), loaded.state_dict().values()):
        assert torch.equal(a, b), k
    opt2 = torch.optim.Adam(loaded.parameters(), lr=1e-3)
    opt2.load_state_dict(state["optimizer"])
    assert opt2.state_dict()["state"][0]["step"] == opt.state_dict()["state"][0]["step"]
    assert not list(tmp_path.glob(".*tmp"))  # the temporary file was renamed away


def test_unknown_config_key_is_named(tmp_path):
    path = tmp_path / "c.pt"
    save_checkpoint(path, create_model("tiny", seed=0))
    raw = torch.load(path, weights_only=True)
    raw["config"]["refiner"]["depth"] = 3
    torch.save(raw, path)
    with pytest.raises(CheckpointError, match=r"refiner\.depth"):
        load_checkpoint(path)


def test_config_that_does_not_match_the_weights_is_named(tmp_path):
    path = tmp_path / "c.pt"
    save_checkpoint(path, create_model("tiny", seed=0))
    raw = torch.load(path, weights_only=True)
    raw["config"]["refiner"]["dim"] = 48
    torch.save(raw, path)
    with pytest.raises(CheckpointError, match=r"refiner\.view_embed.*48.*'refiner' keys"):
        load_checkpoint(path)


def test_missing_key_and_garbage_file(tmp_path):
    path = tmp_path / "c.pt"
    save_checkpoint(path, create_model("tiny", seed=0))
    raw = torch.load(path, weights_only=True)
    del raw["config"]
    torch.save(raw, path)
    with pytest.raises(CheckpointError, match="missing key 'config'"):
        read_checkpoint(path)
    path.write_bytes(b"not a checkpoint")
    with pytest.raises(CheckpointError, match="not a readable checkpoint"):
        read_checkpoint(path)
    with pytest.raises(CheckpointError, match="no such checkpoint"):
        read_checkpoint(tmp_path / "absent.pt")
