"""``python -m calibration convert | check | from-events``."""
import json
import subprocess
import sys
from pathlib import Path

import cv2
import numpy as np
import pytest
import yaml

import events
from calibration import Camera, StereoRig, load_rig, save_rig
from calibration.__main__ import main

ROOT = Path(__file__).resolve().parents[1]
DSEC = ROOT.parent / "shared" / "data" / "dsec" / "cam_to_cam.yaml"
needs_dsec = pytest.mark.skipif(not DSEC.exists(), reason=f"{DSEC} is absent")


def small_rig(offset=0.0):
    c0 = Camera.from_intrinsics(280, 281, 161.3, 118.7, [-0.12, 0.05, 4e-4, -3e-4], "radtan",
                                (320, 240))
    c1 = Camera.from_intrinsics(283, 282.5, 158.2, 121.4, [-0.1, 0.03, -2e-4, 5e-4], "radtan",
                                (320, 240))
    R = cv2.Rodrigues(np.array([0.01, -0.03, 0.005]))[0]
    return StereoRig(c0, c1, R, [-64.0, 0.8, 1.5], offset)


# --------------------------------------------------------------------------- check / convert

@needs_dsec
def test_check_dsec_prints_the_figures(capsys):
    assert main(["check", str(DSEC)]) == 0
    out = capsys.readouterr().out
    for text in ("(dsec)", "cam0: 640x480 radtan", "fx 556.718 px, fy 556.574 px",
                 "cx 342.420 px, cy 215.109 px", "field of view", "k1=-0.0979819",
                 "baseline       599.238 mm", "rotation       2.4291 deg",
                 "vertical disparity after rectification",
                 "vertical disparity with the file's own rectification"):
        assert text in out, text


@needs_dsec
def test_check_json(capsys):
    assert main(["check", str(DSEC), "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["format"] == "dsec" and d["baseline_mm"] == pytest.approx(599.24, abs=0.01)
    c1 = d["cameras"][1]
    assert c1["fx"] == pytest.approx(555.5678, abs=1e-3) and c1["resolution"] == [640, 480]
    assert 55 < c1["fov_deg"]["horizontal"] < 65 and 40 < c1["fov_deg"]["vertical"] < 52
    assert d["vertical_disparity"]["max_px"] < 1e-6
    assert d["vertical_disparity"]["raw_max_px"] > 1  # the raw pair is not row-aligned
    assert d["vertical_disparity_file"]["max_px"] < 1e-6
    assert 2.0 < d["rotation_deg"] < 3.0


@needs_dsec
@pytest.mark.parametrize("fmt", ["kalibr", "opencv", "ros", "json"])
def test_convert_dsec(tmp_path, capsys, fmt):
    out = tmp_path / ("rig.json" if fmt == "json" else "rig.yaml")
    assert main(["convert", str(DSEC), str(out), "--to", fmt]) == 0
    written = capsys.readouterr().out.split()
    assert len(written) == (2 if fmt == "ros" else 1)
    rig, ref = load_rig(written[0]), load_rig(DSEC)
    np.testing.assert_allclose(rig.T, ref.T, atol=1e-9)
    np.testing.assert_allclose(rig.cam1.K, ref.cam1.K)
    assert main(["convert", written[0], str(tmp_path / "back.json")]) == 0  # format from .json
    assert json.loads((tmp_path / "back.json").read_text())["format"] == "egoev-stereo-rig"


def test_convert_to_ros_folder(tmp_path, capsys):
    save_rig(small_rig(), tmp_path / "r.json", "json")
    assert main(["convert", str(tmp_path / "r.json"), str(tmp_path / "ros") + "/"]) == 0
    assert sorted(p.name for p in (tmp_path / "ros").iterdir()) == ["left.yaml", "right.yaml"]
    assert main(["check", str(tmp_path / "ros")]) == 0
    assert "(ros)" in capsys.readouterr().out


def test_errors_name_file_and_field(tmp_path, capsys):
    bad = tmp_path / "camchain.yaml"
    save_rig(small_rig(), bad, "kalibr")
    d = yaml.safe_load(bad.read_text())
    d["cam1"]["intrinsics"][1] = -1.0
    bad.write_text(yaml.safe_dump(d))
    assert main(["check", str(bad)]) == 2
    err = capsys.readouterr().err
    assert f"{bad}: cam1.intrinsics: focal lengths must be positive" in err
    assert main(["convert", str(tmp_path / "missing.yaml"), str(tmp_path / "o.yaml")]) == 2
    assert "missing.yaml: <file>: no such file" in capsys.readouterr().err


def test_check_events_resolution(tmp_path, capsys):
    save_rig(small_rig(), tmp_path / "r.yaml", "kalibr")
    ev = events.EventArray.from_arrays([1, 2], [0, 1], [0, 1], [1, 0], 640, 480)
    events.write_events(tmp_path / "a.npz", ev)
    assert main(["check", str(tmp_path / "r.yaml"), "--events", str(tmp_path / "a.npz"),
                 str(tmp_path / "a.npz")]) == 2
    assert "r.yaml: cam0.resolution: calibration is 320x240 but the events are 640x480" in \
        capsys.readouterr().err


def write_json_rig(path, rig):
    save_rig(rig, path, "json")
    return str(path)


def test_check_refuses_a_zero_baseline(tmp_path, capsys):
    rig = small_rig().replace(T=[0.0, 0.0, 0.0])
    path = write_json_rig(tmp_path / "zero.json", rig)
    assert main(["check", path]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"error: {path}: T: zero baseline") and len(err.splitlines()) == 1
    assert "Assertion" not in err and "cv::" not in err


def test_check_refuses_a_principal_point_outside_the_image(tmp_path, capsys):
    # K of a 640x480 calibration with a 320x240 resolution: cx = 322 lies beyond 319.5.
    rig = small_rig()
    wide = Camera.from_intrinsics(560, 562, 322.6, 237.4, rig.cam1.dist, "radtan", (320, 240))
    path = write_json_rig(tmp_path / "pp.json", rig.replace(cam1=wide))
    assert main(["check", path]) == 2
    err = capsys.readouterr().err
    assert (f"error: {path}: cam1.K: principal point (322.6, 237.4) px is outside the 320x240 "
            "image") in err and "fits about 646x476" in err


def test_check_warns_about_mixed_resolutions_and_off_centre_points(tmp_path, capsys):
    rig = small_rig()
    big = Camera.from_intrinsics(560, 562, 322.6, 237.4, rig.cam1.dist, "radtan", (640, 480))
    off = Camera.from_intrinsics(280, 281, 260.0, 118.7, rig.cam0.dist, "radtan", (320, 240))
    path = write_json_rig(tmp_path / "mixed.json", rig.replace(cam0=off, cam1=big))
    assert main(["check", path]) == 0
    cap = capsys.readouterr()
    assert (f"warning: {path}: cam1.resolution: 640x480 differs from cam0's 320x240") in cap.err
    assert f"warning: {path}: cam0.K: principal point (260.0, 118.7) px is 31 % " in cap.err
    assert "baseline" in cap.out
    assert main(["check", path, "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert len(d["warnings"]) == 2 and d["notes"] == []


def test_check_takes_resolution_cameras_and_a_pair(tmp_path, capsys):
    rig = small_rig()
    fs = cv2.FileStorage(str(tmp_path / "intr.yml"), cv2.FILE_STORAGE_WRITE)
    for k, v in (("K1", np.array(rig.cam0.K)), ("D1", rig.cam0.cv_dist.reshape(1, 5)),
                 ("K2", np.array(rig.cam1.K)), ("D2", rig.cam1.cv_dist.reshape(1, 5))):
        fs.write(k, v)
    fs.release()
    fs = cv2.FileStorage(str(tmp_path / "extr.yml"), cv2.FILE_STORAGE_WRITE)
    fs.write("R", np.array(rig.R))
    fs.write("T", np.array(rig.T / 1000).reshape(3, 1))
    fs.release()
    files = [str(tmp_path / "intr.yml"), str(tmp_path / "extr.yml")]
    assert main(["check", *files]) == 2
    assert "pass --resolution WxH" in capsys.readouterr().err
    assert main(["check", *files, "--resolution", "320x240"]) == 0
    out = capsys.readouterr().out
    assert f"baseline       {rig.baseline_mm:.3f} mm" in out
    assert "note: image size 320x240 from --resolution" in out
    assert "note: T in m (no T_units; by plausibility" in out
    out_file = tmp_path / "rig.json"
    assert main(["convert", *files, str(out_file), "--resolution", "320x240"]) == 0
    assert "note: T in m" in capsys.readouterr().err
    np.testing.assert_allclose(load_rig(out_file).T, rig.T, atol=1e-9)
    assert main(["check", *files, files[0]]) == 2
    assert "at most two calibration files" in capsys.readouterr().err
    with pytest.raises(SystemExit) as stop:  # argparse's own usage error
        main(["check", files[0], "--cameras", "2"])
    assert stop.value.code == 2
    assert "cameras must be two indices I,J" in capsys.readouterr().err


def test_module_entry_point(tmp_path):
    save_rig(small_rig(), tmp_path / "r.yaml", "kalibr")
    res = subprocess.run([sys.executable, "-m", "calibration", "check", str(tmp_path / "r.yaml")],
                         cwd=ROOT, capture_output=True, text=True, check=True)
    assert f"baseline       {small_rig().baseline_mm:.3f} mm" in res.stdout


# --------------------------------------------------------------------------- from-events

@pytest.fixture(scope="module")
def recording_files(tmp_path_factory):
    from sim.checkerboard import blinking_checkerboard

    rig = small_rig(offset=800.0)
    left, right = blinking_checkerboard(rig, (9, 6), 25.0, seed=11, n_poses=14)
    folder = tmp_path_factory.mktemp("rec")
    events.write_events(folder / "left.npz", left)
    events.write_events(folder / "right.raw", right)  # Prophesee RAW, EVT 3.0
    return rig, folder


def test_from_events_end_to_end(recording_files, capsys):
    rig, folder = recording_files
    out = folder / "rig.yaml"
    report = folder / "report.json"
    code = main(["from-events", str(folder / "left.npz"), str(folder / "right.raw"),
                 "--board", "9x6", "--square", "25", "--out", str(out), "--format", "kalibr",
                 "--report", str(report)])
    cap = capsys.readouterr()
    assert code == 0, cap.err
    assert "blinks" in cap.err  # the tqdm progress bar
    assert "RMS reprojection error" in cap.out and f"wrote {out}" in cap.out
    est = load_rig(out, "kalibr")
    for a, b in zip(est.cameras, rig.cameras):
        assert abs(a.fx / b.fx - 1) < 0.005 and abs(a.fy / b.fy - 1) < 0.005
    assert abs(est.baseline_mm - rig.baseline_mm) < 1.0
    assert abs(est.time_offset_us - 800.0) < 20
    d = json.loads(report.read_text())
    assert d["rms_stereo_px"] < 0.5 and len(d["views"]) == 28 and d["failed"] == []


def test_from_events_bad_input(recording_files, tmp_path, capsys):
    _, folder = recording_files
    args = [str(folder / "left.npz"), str(folder / "right.raw"), "--out",
            str(tmp_path / "o.yaml"), "--no-progress"]
    assert main(["from-events", *args, "--board", "9", "--square", "25"]) == 2
    assert "board must look like 9x6" in capsys.readouterr().err
    assert main(["from-events", *args, "--board", "9x6", "--square", "-1"]) == 2
    assert "--square must be positive" in capsys.readouterr().err
    assert main(["from-events", *args, "--board", "9x6", "--square", "25", "--k3"]) == 2
    assert "Kalibr radtan holds k1 k2 p1 p2 only" in capsys.readouterr().err
    assert main(["from-events", str(tmp_path / "none.npz"), *args[1:], "--board", "9x6",
                 "--square", "25"]) == 2
    assert "none.npz" in capsys.readouterr().err
    wrong = tmp_path / "wrong.json"
    save_rig(small_rig().scaled(640, 480), wrong, "json")
    assert main(["from-events", *args, "--board", "9x6", "--square", "25", "--initial",
                 str(wrong)]) == 2
    assert f"{wrong}: cam0.resolution: calibration is 640x480 but the events are 320x240" in \
        capsys.readouterr().err
    assert not (tmp_path / "o.yaml").exists()
