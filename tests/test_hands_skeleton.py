"""Skeleton layout, bone helpers, the package's torch-free import and its `skeleton` verb."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from hands import skeleton as sk

ROOT = Path(__file__).resolve().parents[1]


def test_constants_and_names():
    assert (sk.JOINTS_PER_HAND, sk.NUM_HANDS, sk.NUM_JOINTS) == (21, 2, 42)
    assert len(sk.JOINT_NAMES) == 42 and len(set(sk.JOINT_NAMES)) == 42
    assert sk.JOINT_NAMES[sk.WRIST] == "left_wrist"
    assert sk.JOINT_NAMES[sk.MIDDLE_MCP] == "left_middle_mcp"
    assert sk.JOINT_NAMES[4] == "left_thumb_tip"
    assert sk.JOINT_NAMES[21] == "right_wrist"
    assert sk.JOINT_NAMES[21 + 8] == "right_index_tip"
    assert sk.JOINT_NAMES[41] == "right_pinky_tip"
    # right hand names mirror the left ones joint for joint
    for i in range(21):
        assert sk.JOINT_NAMES[i].removeprefix("left_") == sk.JOINT_NAMES[i + 21].removeprefix("right_")


def test_fingers():
    assert list(sk.FINGERS) == ["thumb", "index", "middle", "ring", "pinky"]
    assert sk.FINGERS["thumb"] == (1, 2, 3, 4)
    assert sk.FINGERS["middle"][0] == sk.MIDDLE_MCP
    assert sk.FINGERS["pinky"] == (17, 18, 19, 20)
    covered = sorted(j for joints in sk.FINGERS.values() for j in joints)
    assert covered == list(range(1, 21))


def test_bones_form_two_trees_rooted_at_wrists():
    assert len(sk.HAND_BONES) == 20 and len(sk.BONES) == 40
    left, right = sk.BONES[:20], sk.BONES[20:]
    assert [(p + 21, c + 21) for p, c in left] == list(right)
    assert list(left) == list(sk.HAND_BONES)
    children = [c for _, c in sk.BONES]
    assert sorted(children) == sorted(set(range(42)) - {0, 21})  # one parent each, wrists none
    assert sk.PARENTS.shape == (42,)
    assert sk.PARENTS[0] == -1 and sk.PARENTS[21] == -1
    for p, c in sk.BONES:
        assert sk.PARENTS[c] == p
        assert p // 21 == c // 21  # no bone crosses hands
    # walking up from every joint reaches its own hand's wrist without cycling
    for j in range(42):
        node, steps = j, 0
        while sk.PARENTS[node] >= 0:
            node = sk.PARENTS[node]
            steps += 1
            assert steps <= 4
        assert node == 21 * (j // 21)
    with pytest.raises(ValueError):
        sk.PARENTS[0] = 3  # shared constant is read-only


def test_hand_slice_and_joints():
    assert sk.hand_slice("left") == slice(0, 21)
    assert sk.hand_slice(1) == slice(21, 42)
    np.testing.assert_array_equal(sk.hand_joints("right"), np.arange(21, 42))
    np.testing.assert_array_equal(sk.hand_joints(0), np.arange(21))
    x = np.arange(42)
    np.testing.assert_array_equal(x[sk.hand_slice("RIGHT")], sk.hand_joints("right"))
    for bad in ("middle", 2, -1, True, None):
        with pytest.raises(ValueError, match="hand"):
            sk.hand_slice(bad)


def test_bone_lengths():
    joints = np.zeros((42, 3))
    # put each joint 10 mm further along x than its parent
    for p, c in sk.BONES:
        joints[c] = joints[p] + [10.0, 0.0, 0.0]
    np.testing.assert_allclose(sk.bone_lengths(joints), np.full(40, 10.0))
    batch = np.stack([joints, 2 * joints])[None]  # (1, 2, 42, 3)
    out = sk.bone_lengths(batch)
    assert out.shape == (1, 2, 40)
    np.testing.assert_allclose(out[0, 1], 20.0)
    with pytest.raises(ValueError, match="joints"):
        sk.bone_lengths(np.zeros((21, 3)))


def test_package_does_not_import_torch():
    code = "import sys, hands; assert 'torch' not in sys.modules, 'hands imported torch'"
    subprocess.run([sys.executable, "-c", code], cwd=ROOT, check=True)


def test_cli_skeleton():
    out = subprocess.run(
        [sys.executable, "-m", "hands", "skeleton"], cwd=ROOT, check=True, capture_output=True, text=True
    ).stdout
    assert "42 joints" in out and "40 bones" in out
    assert "right_index_tip" in out and "left_wrist" in out
