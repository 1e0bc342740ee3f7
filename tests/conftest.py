"""Fixtures shared across test files."""
import io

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
