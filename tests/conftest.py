"""Fixtures shared across test files."""
import io

import numpy as np
import pytest


@pytest.fixture(scope="session")
def tiny_dataset(tmp_path_factory):
    """A seconds-sized synthetic dataset in the sim/ layout: HETER train (participants 0, 3)
    and test (1, 2), three gestures, 96x64, 0.5 s sequences."""
    from sim.dataset import PRESETS, generate_dataset

    root = tmp_path_factory.mktemp("data") / "tiny"
    preset = PRESETS["tiny"]
    generate_dataset(root, participants=(0, 1, 2, 3), gestures=preset["gestures"], reps=(0,),
                     settings=preset["settings"], seed=0, workers=1, progress=False, log=io.StringIO())
    return root


def make_tiny_rig():
    """A 96x64 stereo rig (70 mm baseline, 2 deg toe-in, mild radtan) matching the tiny config."""
    import calibration

    K = np.array([[60.0, 0, 47.5], [0, 60.0, 31.5], [0, 0, 1]])
    cam = calibration.Camera(K, np.array([-0.05, 0.01, 1e-4, -1e-4, 0.0]), "radtan", (96, 64))
    th = np.deg2rad(2.0)
    R = np.array([[np.cos(th), 0, np.sin(th)], [0, 1, 0], [-np.sin(th), 0, np.cos(th)]])
    return calibration.StereoRig(cam, cam, R, np.array([-70.0, 0.0, 0.0]))


@pytest.fixture(scope="session")
def tiny_rig():
    return make_tiny_rig()


@pytest.fixture(scope="session")
def tiny_bundle(tmp_path_factory):
    """(folder, manifest) of a bundle of the tiny config (random weights, seed 0) with a
    4-frame synthetic recording. Shared: copy it before changing anything inside."""
    from export.bundle import write_bundle
    from export.recording import load_recording
    from model import create_model

    rig = make_tiny_rig()
    out = tmp_path_factory.mktemp("bundles") / "tiny"
    manifest = write_bundle(create_model("tiny", seed=0).eval(), rig, out,
                            recording=load_recording(None, rig, frames=4), log=lambda *_: None)
    return out, manifest
