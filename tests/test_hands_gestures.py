"""The 38-gesture vocabulary, its groups, look-ups and the `gestures` verb."""

import dataclasses
import re
import subprocess
import sys
from pathlib import Path

import pytest

from hands import gestures as gs

ROOT = Path(__file__).resolve().parents[1]


def test_vocabulary_shape():
    assert gs.NUM_GESTURES == 38 == len(gs.GESTURES)
    assert [g.index for g in gs.GESTURES] == list(range(38))
    names = [g.name for g in gs.GESTURES]
    assert len(set(names)) == 38
    assert all(re.fullmatch(r"[a-z]+(_[a-z]+)*", n) for n in names)
    assert all(g.hands in ("left", "right", "both") and g.description for g in gs.GESTURES)


def test_groups():
    assert gs.GROUPS == ("single_hand", "bimanual", "self_occlusion", "mutual_occlusion")
    sizes = {grp: len(gs.gestures_in_group(grp)) for grp in gs.GROUPS}
    assert all(n > 0 for n in sizes.values())
    assert sum(sizes.values()) == 38
    assert sizes == {"single_hand": 14, "bimanual": 10, "self_occlusion": 7, "mutual_occlusion": 7}
    # two-hand groups use both hands; single-hand ones use exactly one
    assert all(g.hands == "both" for g in gs.gestures_in_group("bimanual"))
    assert all(g.hands == "both" for g in gs.gestures_in_group("mutual_occlusion"))
    assert all(g.hands != "both" for g in gs.gestures_in_group("single_hand"))
    with pytest.raises(ValueError, match="group"):
        gs.gestures_in_group("two_hands")


def test_lookup():
    g = gs.gesture_by_name("interlock_fingers")
    assert g.group == "mutual_occlusion" and gs.GESTURES[g.index] is g
    assert gs.gesture_by_name("pinch").group == "single_hand"
    assert gs.group_of(gs.gesture_by_name("clap").index) == "bimanual"
    assert gs.group_of(0) == "single_hand" and gs.group_of(37) == "mutual_occlusion"
    with pytest.raises(KeyError, match="pinch"):
        gs.gesture_by_name("pnich")
    for bad in (-1, 38, 2.5, True):
        with pytest.raises(ValueError, match="index"):
            gs.group_of(bad)


def test_gesture_is_frozen_and_validated():
    g = gs.GESTURES[0]
    with pytest.raises(dataclasses.FrozenInstanceError):
        g.name = "other"
    with pytest.raises(ValueError, match="group"):
        gs.Gesture(0, "x", "nope", "left", "")
    with pytest.raises(ValueError, match="hands"):
        gs.Gesture(0, "x", "bimanual", "three", "")


def _cli(*args):
    return subprocess.run(
        [sys.executable, "-m", "hands", "gestures", *args], cwd=ROOT, check=True, capture_output=True, text=True
    ).stdout


def test_cli_gestures():
    out = _cli()
    assert "38 gestures" in out and "fist_behind_palm" in out and "swipe_left" in out
    sub = _cli("--group", "self_occlusion")
    assert "7 gestures" in sub and "palm_flip" in sub and "swipe_left" not in sub
