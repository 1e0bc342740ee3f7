"""sim datasets: layout, ground truth against the rig and the renders, determinism, CLI."""

import dataclasses
import filecmp
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import sim
from calibration import load_rig
from events import read_events
from hands.gestures import GESTURES, GROUPS
from sim.dataset import PRESETS, generate_dataset, sequence_specs
from sim.geometry import OCCLUDED, OUT_OF_VIEW, VISIBLE
from sim.sequence import (STATUS_INTERPOLATED, STATUS_INVALID, STATUS_ORIGINAL, SequenceSpec,
                          _annotation_status, _interpolate_gaps, frame_times_us, make_scene)

ROOT = Path(__file__).resolve().parents[1]
TINY = PRESETS["tiny"]


def _generate(out, workers=1, seed=0, **kw):
    args = dict(participants=TINY["participants"], gestures=TINY["gestures"],
                reps=TINY["reps"], settings=TINY["settings"], seed=seed, workers=workers,
                progress=False, log=None)
    args.update(kw)
    return generate_dataset(out, **args)


@pytest.fixture(scope="module")
def tiny(tmp_path_factory):
    root = tmp_path_factory.mktemp("tiny")
    _generate(root)
    return root


def _sequences(root):
    ds = sim.load_dataset(root)
    return ds, [ds.sequence(n) for n in ds.list()]


def test_layout_and_label_arrays(tiny):
    ds = sim.load_dataset(tiny)
    names = ds.list()
    assert names == sorted(names) and len(names) == 6
    assert (tiny / "calibration.yaml").is_file() and (tiny / "dataset.json").is_file()
    w, h = TINY["settings"].resolution
    F = len(frame_times_us(TINY["settings"].duration_s, TINY["settings"].fps))
    for name in names:
        d = tiny / "sequences" / name
        assert sorted(p.name for p in d.iterdir()) == ["labels.npz", "left.raw", "meta.json",
                                                       "right.raw"]
        assert (d / "left.raw").read_bytes().startswith(b"% ")
        seq = ds.sequence(name)
        L, meta = seq.labels, seq.meta
        assert L["t_us"].shape == (F,) and L["t_us"].dtype == np.int64
        assert L["joints_3d"].shape == (F, 42, 3) and L["joints_3d"].dtype == np.float32
        assert L["joints_2d"].shape == (F, 2, 42, 2) and L["joints_2d"].dtype == np.float32
        assert L["visibility"].shape == (F, 2, 42) and L["visibility"].dtype == np.int8
        assert L["status"].shape == (F, 42) and L["status"].dtype == np.int8
        assert L["masks"].shape == (F, 2, h, w) and L["masks"].dtype == bool
        assert np.all(np.diff(L["t_us"]) > 0)
        g = GESTURES[int(L["gesture"])]
        assert meta["gesture"] == {"index": g.index, "name": g.name, "group": g.group,
                                   "hands": g.hands}
        assert int(L["group"]) == GROUPS.index(g.group)
        assert (int(L["participant"]), int(L["rep"])) == (meta["participant"], meta["rep"])
        assert name == f"p{meta['participant']:02d}_g{g.index:02d}_r{meta['rep']}_{meta['lighting']}"
        assert meta["events"] == {"left": len(seq.left), "right": len(seq.right)}
        assert (seq.left.width, seq.left.height) == (w, h)
        assert meta["frames"] == F and meta["resolution"] == [w, h]
    info = json.loads((tiny / "dataset.json").read_text())
    assert info["counts"]["sequences"] == 6 and info["version"] == sim.SIM_VERSION


def test_splits_follow_the_paper(tiny):
    ds = sim.load_dataset(tiny)
    heter_test = ds.list("heter", "test")
    assert heter_test and all(int(n[1:3]) in (1, 2, 9) for n in heter_test)
    assert set(ds.list("heter", "train")) | set(heter_test) == set(ds.list())
    assert not set(ds.list("heter", "train")) & set(heter_test)
    assert sim.list_sequences(tiny, "homo", "train") == ds.list()  # the tiny preset has rep 0 only
    specs = sequence_specs(range(10), [0], range(5), seed=0)
    from sim.dataset import make_splits

    sp = make_splits(specs)
    assert {int(n.split("_r")[1][0]) for n in sp["homo"]["train"]} == {0, 1, 2}
    assert {int(n.split("_r")[1][0]) for n in sp["homo"]["test"]} == {3, 4}
    assert {int(n[1:3]) for n in sp["heter"]["test"]} == {1, 2, 9}
    with pytest.raises(ValueError):
        ds.list("heter", "val")


def test_gt_2d_is_the_projection_of_gt_3d(tiny):
    rig = load_rig(tiny / "calibration.yaml")
    ds, seqs = _sequences(tiny)
    for seq in seqs:
        L = seq.labels
        uv = rig.project(L["joints_3d"].reshape(-1, 3)).reshape(2, -1, 42, 2)
        uv = np.transpose(uv, (1, 0, 2, 3))
        ok = np.isfinite(uv)
        assert ok.mean() > 0.9
        assert np.abs(uv[ok] - L["joints_2d"][ok]).max() < 0.01
        # 3D in mm in front of the head-mounted cameras.
        present = L["status"] != STATUS_INVALID
        z = L["joints_3d"][..., 2][present]
        assert z.size == 0 or (z.min() > 150 and z.max() < 700)


def test_visibility_and_masks_agree_with_the_rendering(tiny):
    ds, seqs = _sequences(tiny)
    w, h = TINY["settings"].resolution
    counts = np.zeros(3, int)
    for seq in seqs:
        L = seq.labels
        vis, uv, masks = L["visibility"], L["joints_2d"], L["masks"]
        counts += np.bincount(vis.ravel(), minlength=3)
        original = np.repeat(L["status"][:, None] == STATUS_ORIGINAL, 2, axis=1)
        sel = (vis == VISIBLE) & original
        f, v, j = np.nonzero(sel)
        px = np.round(uv[f, v, j]).astype(int)
        assert np.all((px[:, 0] >= 0) & (px[:, 0] < w) & (px[:, 1] >= 0) & (px[:, 1] < h))
        assert masks[f, v, px[:, 1], px[:, 0]].all()  # visible joints lie on the hand mask
        # Absent hands are out of view and invalid.
        for hand, key in ((0, "left"), (1, "right")):
            sl = slice(21 * hand, 21 * hand + 21)
            if not seq.meta["hands_present"][key]:
                assert np.all(vis[:, :, sl] == OUT_OF_VIEW)
                assert np.all(L["status"][:, sl] == STATUS_INVALID)
    assert counts[VISIBLE] > 0 and counts[OCCLUDED] > 0


def _surface_points(parts, t, n_axis=10, n_dir=60):
    """Points on every primitive's surface at time index t (camera frame): an independent
    sampling of the solids the renderer draws, (N, 3) mm."""
    k = np.arange(n_dir) + 0.5
    phi = np.arccos(1 - 2 * k / n_dir)
    th = np.pi * (1 + 5 ** 0.5) * k
    sph = np.stack([np.cos(th) * np.sin(phi), np.sin(th) * np.sin(phi), np.cos(phi)], -1)
    pts = []
    s = np.linspace(0, 1, n_axis)[:, None]
    for c in range(parts.cap_a.shape[1]):
        if not parts.present[parts.cap_hand[c]]:
            continue
        a, b = parts.cap_a[t, c], parts.cap_b[t, c]
        r = parts.cap_ra[c] + (parts.cap_rb[c] - parts.cap_ra[c]) * s
        pts.append((a + (b - a) * s)[:, None, :] + r[:, :, None] * sph[None])
    for hand in range(2):
        if not parts.present[hand]:
            continue
        P = parts.palm[t, hand]
        c = P.mean(0)
        w = np.linspace(0, 1, 8)
        for i in range(len(P)):
            q0, q1 = P[i], P[(i + 1) % len(P)]
            grid = [c + a * (q0 - c) + b * (q1 - c) for a in w for b in w if a + b <= 1]
            pts.append(np.array(grid)[:, None, :] + parts.palm_r[hand].min() * 0.5 * sph[None, ::6])
    return np.concatenate([p.reshape(-1, 3) for p in pts])


def test_occluded_joints_are_behind_another_surface(tiny):
    """For each occluded joint some sampled surface point covers its pixel ray nearer to the
    camera than the joint's own surface."""
    ds = sim.load_dataset(tiny)
    rig = ds.rig
    st = TINY["settings"]
    checked = 0
    for name in ds.list():
        seq = ds.sequence(name)
        meta = seq.meta
        spec = SequenceSpec(meta["participant"], meta["gesture"]["index"], meta["rep"],
                            meta["lighting"], tuple(meta["entropy"]))
        scene, _ = make_scene(spec, st, rig)
        parts0, joints0, _, _ = scene.at(seq.labels["t_us"])
        vis = seq.labels["visibility"]
        jr = np.tile(scene.geom.joint_radius, 2)
        for v in range(2):
            parts = parts0 if v == 0 else parts0.transformed(rig.R, rig.T)
            joints = joints0 if v == 0 else rig.to_cam1(joints0.reshape(-1, 3)).reshape(joints0.shape)
            for f, j in zip(*np.nonzero(vis[:, v] == OCCLUDED)):
                if checked > 400:
                    break
                P = joints[f, j]
                S = _surface_points(parts, f)
                d_j = np.linalg.norm(P)
                ray = P / d_j
                along = S @ ray
                perp = np.linalg.norm(S - along[:, None] * ray, axis=1)
                # Within 1.5 mm of the ray and clearly in front of the joint's surface.
                front = (perp < 1.5) & (along < d_j - jr[j] - 0.5)
                assert front.any(), (name, v, f, j)
                checked += 1
    assert checked > 20


def test_same_seed_same_bytes_any_worker_count(tiny, tmp_path):
    other = tmp_path / "again"
    _generate(other, workers=2)
    a = sorted(p.relative_to(tiny) for p in tiny.rglob("*") if p.is_file())
    b = sorted(p.relative_to(other) for p in other.rglob("*") if p.is_file())
    assert a == b
    for rel in a:
        assert filecmp.cmp(tiny / rel, other / rel, shallow=False), rel


def test_another_seed_gives_other_data(tiny, tmp_path):
    other = tmp_path / "seed1"
    _generate(other, seed=1, gestures=(0,), participants=(0,))
    a = read_events(tiny / "sequences" / "p00_g00_r0_normal" / "left.raw")
    names = sim.list_sequences(other)
    b = read_events(other / "sequences" / names[0] / "left.raw")
    assert len(a) != len(b) or not np.array_equal(a.t, b.t)


def _meta(root, name):
    return json.loads((Path(root) / "sequences" / name / "meta.json").read_text())


def test_every_sequence_has_a_camera_of_its_own(tiny):
    """per_sequence (the default): parameters and pixels differ between sequences, stay within
    the spread around the settings, and follow from the sequence's entropy alone."""
    from sim.sequence import SENSOR_SPREAD, sequence_sensors

    names = sim.list_sequences(tiny)
    params = [_meta(tiny, n)["sensor"] for n in names]
    assert len({p["c_mean"] for p in params}) == len(names)
    settings = TINY["settings"]
    for p in params:
        low, high = SENSOR_SPREAD["c_mean"]
        assert low * settings.c_mean <= p["c_mean"] <= high * settings.c_mean
        low, high = SENSOR_SPREAD["noise_scale"]
        assert low <= p["noise_scale"] <= high
    spec = next(s for s in sequence_specs(TINY["participants"], TINY["gestures"], TINY["reps"], 0)
                if s.name == names[0])
    (left, right), again = sequence_sensors(spec, settings)
    assert again == params[0]
    assert not np.array_equal(left.c_on, right.c_on)  # one camera model, each view its own pixels
    other_seed = dataclasses.replace(spec, entropy=(1,) + spec.entropy[1:])
    assert sequence_sensors(other_seed, settings)[1] != params[0]


def test_one_camera_per_dataset_on_request(tmp_path):
    settings = dataclasses.replace(TINY["settings"], sensors="per_dataset")
    _generate(tmp_path / "one", participants=(0,), gestures=(0, 1), settings=settings)
    params = [_meta(tmp_path / "one", n)["sensor"] for n in sim.list_sequences(tmp_path / "one")]
    assert params[0] == params[1] and params[0]["c_mean"] == settings.c_mean
    with pytest.raises(ValueError, match="sensors must be one of"):
        _generate(tmp_path / "bad", settings=dataclasses.replace(settings, sensors="per_frame"))


def test_annotation_status_mimics_the_paper():
    rng = np.random.default_rng(0)
    st = dataclasses.replace(TINY["settings"], interp_rate=0.3, invalid_rate=0.2)
    status = _annotation_status(rng, 60, (True, False), st)
    assert np.all(status[:, 1] == STATUS_INVALID)  # the absent hand
    s0 = status[:, 0]
    assert {STATUS_ORIGINAL, STATUS_INTERPOLATED} <= set(s0.tolist())
    # Every interpolated run is bracketed by original frames.
    for k in np.flatnonzero(s0 == STATUS_INTERPOLATED):
        before = s0[:k][s0[:k] != STATUS_INTERPOLATED]
        after = s0[k + 1:][s0[k + 1:] != STATUS_INTERPOLATED]
        assert before[-1] == STATUS_ORIGINAL and after[0] == STATUS_ORIGINAL
    t = np.arange(60) * 33_333
    joints = np.random.default_rng(1).normal(size=(60, 42, 3))
    out = _interpolate_gaps(joints, t, status)
    orig = s0 == STATUS_ORIGINAL
    assert np.array_equal(out[orig, :21], joints[orig, :21])
    k = int(np.flatnonzero(s0 == STATUS_INTERPOLATED)[0])
    a = k - 1
    b = k + 1 + int(np.argmax(s0[k + 1:] == STATUS_ORIGINAL))
    wgt = (t[k] - t[a]) / (t[b] - t[a])
    assert np.allclose(out[k, :21], joints[a, :21] + wgt * (joints[b, :21] - joints[a, :21]))


def test_default_preset_size():
    d = PRESETS["default"]
    specs = sequence_specs(d["participants"], d["gestures"], d["reps"], seed=0)
    frames = len(specs) * len(frame_times_us(d["settings"].duration_s, d["settings"].fps))
    assert len(specs) == 10 * 38 * 4 and 15_000 <= frames <= 50_000
    assert d["settings"].resolution == (320, 180)
    low = sum(s.lighting == "low" for s in specs) / len(specs)
    assert 0.2 < low < 0.4


def test_cli_generate_prints_a_closing_line(tmp_path):
    out = tmp_path / "cli"
    r = subprocess.run([sys.executable, "-m", "sim", "generate", "--out", str(out),
                        "--preset", "tiny", "--participants", "2", "--gestures", "clap,0",
                        "--reps", "1", "--resolution", "64x48", "--workers", "1",
                        "--no-progress"], cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    last = r.stdout.strip().splitlines()[-1]
    assert "wrote 2 sequences" in last and "events/s" in last
    test = sim.list_sequences(out, "heter", "test")  # participant 2 is a HETER test id
    assert [n[:11] for n in test] == ["p02_g00_r1_", "p02_g14_r1_"]
    info = subprocess.run([sys.executable, "-m", "sim", "info", str(out), "--json"], cwd=ROOT,
                          capture_output=True, text=True, timeout=60)
    assert info.returncode == 0 and json.loads(info.stdout)["resolution"] == [64, 48]
    bad = subprocess.run([sys.executable, "-m", "sim", "generate", "--out", str(out),
                          "--participants", "12"], cwd=ROOT, capture_output=True, text=True,
                         timeout=60)
    assert bad.returncode == 2 and "outside" in bad.stderr
