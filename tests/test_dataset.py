"""dataset: reading the layout sim writes, and errors that name the file and key."""
import json
import shutil

import numpy as np
import pytest

import dataset
import sim
from dataset import DatasetError, load_dataset, load_labels, load_sequence, sequence_files
from sim.dataset import PRESETS, generate_dataset


@pytest.fixture(scope="module")
def two(tmp_path_factory):
    """Two 96x64 sequences: participant 0 (HETER train) and 1 (HETER test), gesture 0."""
    root = tmp_path_factory.mktemp("ds") / "two"
    generate_dataset(root, participants=(0, 1), gestures=(0,), reps=(0,), settings=PRESETS["tiny"]["settings"],
                     seed=0, workers=1, progress=False, log=None)
    return root


def _copy(root, tmp_path):
    out = tmp_path / "copy"
    shutil.copytree(root, out)
    return out


def test_round_trip(two):
    ds = load_dataset(two)
    assert sim.load_dataset is load_dataset and sim.load_sequence is load_sequence
    splits = json.loads((two / "splits" / "heter.json").read_text())
    assert ds.names("heter", "train") == splits["train"] == ds.list("heter", "train") == ["p00_g00_r0_normal"]
    assert ds.names("heter", "test") == splits["test"] and ds.list() == sorted(splits["train"] + splits["test"])
    assert ds.rig.cam0.resolution == (96, 64)
    for name in ds.list():
        seq = ds.sequence(name)
        meta = json.loads((two / "sequences" / name / "meta.json").read_text())
        assert seq.name == name and seq.meta == meta and seq.folder == two / "sequences" / name
        assert (seq.left.width, seq.left.height) == (seq.right.width, seq.right.height) == (96, 64)
        assert len(seq.left) == meta["events"]["left"] and len(seq.right) == meta["events"]["right"]
        L = seq.labels
        F = meta["frames"]
        assert L["t_us"].shape == (F,) and L["joints_3d"].shape == (F, 42, 3) and L["status"].shape == (F, 42)
        assert int(L["gesture"]) == 0
        assert L["masks"].shape == (F, 2, 64, 96) and L["masks"].dtype == bool and L["masks"].any()
        assert np.isin(L["status"], (dataset.STATUS_ORIGINAL, dataset.STATUS_INTERPOLATED,
                                     dataset.STATUS_INVALID)).all()
    assert dataset.list_sequences(two, "heter", "test") == ds.names("heter", "test")


def test_sequence_files_without_meta(two, tmp_path):
    folder = tmp_path / "seq"
    shutil.copytree(two / "sequences" / "p00_g00_r0_normal", folder)
    (folder / "meta.json").unlink()
    assert sequence_files(folder) == {"left": folder / "left.raw", "right": folder / "right.raw",
                                      "labels": folder / "labels.npz"}
    (folder / "right.raw").rename(folder / "right.dat.bak")
    with pytest.raises(DatasetError, match=r"seq: no right event file \(right\.raw, \.dat"):
        dataset.event_file(folder, "right")
    t = load_labels(folder / "labels.npz", keys=("t_us",))
    assert list(t) == ["t_us"]


def test_recording_from_a_sequence_folder(two):
    from export.recording import load_recording

    ds = load_dataset(two)
    left, right, t_ends = load_recording(ds.path(ds.list()[0]), ds.rig, frames=3)
    seq = ds.sequence(ds.list()[0])
    assert len(left) == len(seq.left) and len(right) == len(seq.right)
    assert np.array_equal(t_ends, seq.labels["t_us"][:3])


def test_dataset_errors_name_the_file(two, tmp_path):
    with pytest.raises(DatasetError) as err:
        load_dataset(tmp_path)
    assert str(err.value) == f"{tmp_path}/dataset.json: missing (is {tmp_path} a dataset folder?)"
    ds = load_dataset(two)
    with pytest.raises(DatasetError, match=r"dataset\.json: no split 'hetero' \(has \['heter', 'homo'\]\)"):
        ds.names("hetero", "train")
    with pytest.raises(ValueError, match=r"heter\.json: missing key 'val'"):
        ds.list("heter", "val")
    root = _copy(two, tmp_path)
    (root / "splits" / "homo.json").unlink()
    with pytest.raises(DatasetError, match=r"splits/homo\.json: missing \(split 'homo'"):
        load_dataset(root)
    (root / "dataset.json").write_text("{ nope")
    with pytest.raises(DatasetError, match=r"dataset\.json: not valid JSON"):
        load_dataset(root)


def test_sequence_errors_name_the_file_and_key(two, tmp_path):
    root = _copy(two, tmp_path)
    ds = load_dataset(root)
    name = ds.list()[0]
    folder = ds.path(name)
    meta = json.loads((folder / "meta.json").read_text())
    (folder / "meta.json").write_text(json.dumps(dict(meta, files=dict(meta["files"], left="gone.raw"))))
    with pytest.raises(DatasetError, match=r"gone\.raw: missing \(named by .*meta\.json files\.left\)"):
        ds.sequence(name)
    (folder / "meta.json").write_text(json.dumps({k: v for k, v in meta.items() if k != "resolution"}))
    with pytest.raises(DatasetError, match=r"meta\.json: missing key 'resolution'"):
        ds.sequence(name)
    (folder / "meta.json").unlink()
    with pytest.raises(DatasetError, match=rf"{name}/meta\.json: missing"):
        ds.sequence(name)
    with np.load(folder / "labels.npz") as z:
        np.savez(folder / "labels.npz", **{k: z[k] for k in z.files if k != "status"})
    with pytest.raises(DatasetError, match=r"labels\.npz: missing array 'status'"):
        load_labels(folder / "labels.npz")
    (folder / "labels.npz").write_bytes(b"not a zip")
    with pytest.raises(DatasetError, match=r"labels\.npz: not a readable npz"):
        load_labels(folder / "labels.npz")
    with pytest.raises(DatasetError, match=r"nothing\.npz: missing"):
        load_labels(folder / "nothing.npz")


def test_import_is_lean():
    import subprocess
    import sys
    from pathlib import Path

    code = ("import sys, dataset; bad = [m for m in sys.modules if m.split('.')[0] in ('torch', 'sim', 'model', 'cv2')]; "
            "assert not bad, bad")
    subprocess.run([sys.executable, "-c", code], cwd=Path(__file__).resolve().parents[1], check=True)
