"""Calibration files: Kalibr, OpenCV FileStorage, ROS camera_info, JSON, DSEC; bad input."""
import json
import os
from pathlib import Path

import cv2
import numpy as np
import pytest
import yaml

import calibration.formats as F
from calibration import (CalibrationError, Camera, StereoRig, detect_format, load_dsec,
                         load_rig, save_rig)

DSEC = Path(__file__).resolve().parents[1].parent / "shared" / "data" / "dsec" / "cam_to_cam.yaml"
needs_dsec = pytest.mark.skipif(not DSEC.exists(), reason=f"{DSEC} is absent")


def make_rig(model="radtan", offset=1250.0, k3=0.0):
    if model == "radtan":
        d0, d1 = [-0.11, 0.05, 3e-4, -2e-4, k3], [-0.09, 0.04, -1e-4, 5e-4, 0.0]
    else:
        d0, d1 = [0.02, -0.01, 0.003, -0.001], [0.015, -0.004, 0.001, 0.0]
    c0 = Camera.from_intrinsics(556.7, 556.5, 342.4, 215.1, d0, model, (640, 480))
    c1 = Camera.from_intrinsics(555.5, 555.6, 321.0, 224.7, d1, model, (640, 480))
    R = cv2.Rodrigues(np.array([0.01, -0.02, 0.004]))[0]
    return StereoRig(c0, c1, R, [-64.2, 0.7, 1.9], offset)


def assert_same(a: StereoRig, b: StereoRig, offset=True, atol_T=1e-9):
    for ca, cb in zip(a.cameras, b.cameras):
        np.testing.assert_allclose(ca.K, cb.K, atol=1e-9)
        np.testing.assert_allclose(ca.dist, cb.dist, atol=1e-12)
        assert ca.model == cb.model and ca.resolution == cb.resolution
    np.testing.assert_allclose(a.R, b.R, atol=1e-12)
    np.testing.assert_allclose(a.T, b.T, atol=atol_T)
    if offset:
        assert a.time_offset_us == pytest.approx(b.time_offset_us, abs=1e-6)


# --------------------------------------------------------------------------- round trips

@pytest.mark.parametrize("fmt", ["kalibr", "opencv", "json"])
@pytest.mark.parametrize("model", ["radtan", "equidistant"])
def test_round_trip(tmp_path, fmt, model):
    rig = make_rig(model)
    path = tmp_path / ("rig.json" if fmt == "json" else "rig.yaml")
    written = save_rig(rig, path, fmt)
    assert written == [path]
    assert detect_format(path) == fmt
    assert_same(load_rig(path), rig)
    assert not [p for p in tmp_path.iterdir() if p.name.endswith(".tmp")]


@pytest.mark.parametrize("model", ["radtan", "equidistant"])
def test_ros_round_trip_stem_and_folder(tmp_path, model):
    rig = make_rig(model, offset=0.0)
    written = save_rig(rig, tmp_path / "rig.yaml", "ros")
    assert [p.name for p in written] == ["rig_left.yaml", "rig_right.yaml"]
    for p in [tmp_path / "rig.yaml", *written]:
        assert detect_format(p) == "ros"
        assert_same(load_rig(p), rig, atol_T=1e-9)
    folder = tmp_path / "pair"
    folder.mkdir()
    written = save_rig(rig, folder, "ros")
    assert [p.name for p in written] == ["left.yaml", "right.yaml"]
    assert_same(load_rig(folder), rig)
    assert_same(load_rig(folder / "right.yaml"), rig)
    info = yaml.safe_load(written[1].read_text())
    assert info["distortion_model"] == ("plumb_bob" if model == "radtan" else "equidistant")
    P = np.array(info["projection_matrix"]["data"]).reshape(3, 4)
    assert P[0, 3] / P[0, 0] == pytest.approx(-rig.baseline_mm / 1000, rel=1e-9)  # metres


def test_ros_drops_time_offset_with_warning(tmp_path):
    with pytest.warns(UserWarning, match="time offset"):
        save_rig(make_rig(offset=500.0), tmp_path / "r.yaml", "ros")
    assert load_rig(tmp_path / "r.yaml").time_offset_us == 0.0


def test_kalibr_layout(tmp_path):
    rig = make_rig()
    save_rig(rig, tmp_path / "camchain.yaml", "kalibr")
    d = yaml.safe_load((tmp_path / "camchain.yaml").read_text())
    assert d["cam0"]["intrinsics"] == pytest.approx([556.7, 556.5, 342.4, 215.1])
    assert len(d["cam0"]["distortion_coeffs"]) == 4
    M = np.array(d["cam1"]["T_cn_cnm1"])
    np.testing.assert_allclose(M[:3, 3], rig.T / 1000)
    np.testing.assert_allclose(M[3], [0, 0, 0, 1])
    assert d["cam1"]["timeshift_cam_imu"] - d["cam0"]["timeshift_cam_imu"] == pytest.approx(
        1250e-6)


def test_kalibr_chain_of_three(tmp_path):
    rig = make_rig()
    save_rig(rig, tmp_path / "c.yaml", "kalibr")
    d = yaml.safe_load((tmp_path / "c.yaml").read_text())
    d["cam2"] = dict(d["cam1"])
    (tmp_path / "c3.yaml").write_text(yaml.safe_dump(d))
    r02 = F.load_kalibr(tmp_path / "c3.yaml", "cam0", "cam2")
    M = np.eye(4)
    M[:3, :3], M[:3, 3] = rig.R, rig.T
    M2 = M @ M
    np.testing.assert_allclose(r02.R, M2[:3, :3], atol=1e-12)
    np.testing.assert_allclose(r02.T, M2[:3, 3], atol=1e-9)


def test_kalibr_refuses_what_it_cannot_hold(tmp_path):
    path = tmp_path / "c.yaml"
    with pytest.raises(CalibrationError, match=r"c.yaml: cam0.distortion_coeffs: Kalibr radtan "
                                               r"has 4 coefficients"):
        save_rig(make_rig(k3=0.01), path, "kalibr")
    assert not path.exists()
    cam = Camera([[500, 1.5, 320], [0, 500, 240], [0, 0, 1]], None, "radtan", (640, 480))
    with pytest.raises(CalibrationError, match="skew"):
        save_rig(StereoRig(cam, cam, np.eye(3), [-60, 0, 0]), path, "kalibr")
    # the other formats keep k3 and skew
    save_rig(make_rig(k3=0.01), path, "opencv")
    assert load_rig(path).cam0.dist[4] == 0.01


def test_opencv_files_from_cv2_and_opencv4_header(tmp_path):
    rig = make_rig()
    # what cv2.FileStorage (5.x: "%YAML 1.2") writes with the keys of OpenCV's stereo sample
    fs = cv2.FileStorage(str(tmp_path / "cv.yml"), cv2.FILE_STORAGE_WRITE)
    fs.write("image_width", 640)
    fs.write("image_height", 480)
    fs.write("M1", np.array(rig.cam0.K))
    fs.write("D1", rig.cam0.cv_dist.reshape(1, 5))
    fs.write("M2", np.array(rig.cam1.K))
    fs.write("D2", rig.cam1.cv_dist.reshape(5, 1))
    fs.write("R", np.array(rig.R))
    fs.write("T", np.array(rig.T / 1000).reshape(3, 1))
    fs.write("T_units", "m")
    fs.release()
    assert (tmp_path / "cv.yml").read_text().startswith("%YAML")
    assert detect_format(tmp_path / "cv.yml") == "opencv"
    assert_same(load_rig(tmp_path / "cv.yml"), rig, offset=False, atol_T=1e-9)
    # OpenCV <= 4 writes "%YAML:1.0", which PyYAML alone rejects
    text = (tmp_path / "cv.yml").read_text().splitlines()
    old = "\n".join(["%YAML:1.0", *text[1:]]) + "\n"
    (tmp_path / "cv4.yml").write_text(old)
    with pytest.raises(yaml.YAMLError):
        yaml.safe_load(old)
    assert_same(load_rig(tmp_path / "cv4.yml"), rig, offset=False, atol_T=1e-9)


def test_opencv_output_reads_back_in_cv2(tmp_path):
    rig = make_rig()
    save_rig(rig, tmp_path / "o.yaml", "opencv")
    fs = cv2.FileStorage(str(tmp_path / "o.yaml"), cv2.FILE_STORAGE_READ)
    np.testing.assert_allclose(fs.getNode("K1").mat(), rig.cam0.K)
    np.testing.assert_allclose(fs.getNode("T").mat().ravel(), rig.T)
    assert fs.getNode("T_units").string() == "mm"
    assert fs.getNode("image_width").real() == 640
    fs.release()


def write_cv(path, entries: dict):
    fs = cv2.FileStorage(str(path), cv2.FILE_STORAGE_WRITE)
    for k, v in entries.items():
        fs.write(k, v)
    fs.release()


def cv_entries(rig, T_scale=1.0):
    return {"image_width": 640, "image_height": 480, "distortion_model": "radtan",
            "K1": np.array(rig.cam0.K), "D1": rig.cam0.cv_dist.reshape(1, 5),
            "K2": np.array(rig.cam1.K), "D2": rig.cam1.cv_dist.reshape(1, 5),
            "R": np.array(rig.R), "T": np.array(rig.T * T_scale).reshape(3, 1)}


def test_opencv_unit_of_T_and_the_rule_that_decided(tmp_path):
    rig = make_rig()
    write_cv(tmp_path / "mm.yaml", cv_entries(rig))
    got = F.read_rig(tmp_path / "mm.yaml")
    assert_same(got.rig, rig, offset=False)  # |T| = 64 mm: mm by plausibility
    assert any(n.startswith("T in mm (no T_units; by plausibility") for n in got.notes)
    write_cv(tmp_path / "m.yaml", cv_entries(rig, 1e-3))
    got = F.read_rig(tmp_path / "m.yaml")
    assert_same(got.rig, rig, offset=False, atol_T=1e-9)  # |T| = 0.064: metres
    assert any(n.startswith("T in m (no T_units; by plausibility") for n in got.notes)
    # The board's square size shares T's unit and wins over plausibility.
    write_cv(tmp_path / "sq.yaml", {**cv_entries(rig, 1e-3), "square_size": 25.0})
    got = F.read_rig(tmp_path / "sq.yaml")
    np.testing.assert_allclose(got.rig.T, rig.T * 1e-3)  # 0.064 in mm: what the board says
    assert any("square_size 25 " in n and "is in mm" in n for n in got.notes)
    # T_units wins over everything and needs no note when it says mm.
    write_cv(tmp_path / "u.yaml", {**cv_entries(rig, 1e-3), "square_size": 25.0, "T_units": "m"})
    got = F.read_rig(tmp_path / "u.yaml")
    assert_same(got.rig, rig, offset=False)
    assert got.notes == ["T in m (T_units)"]


def test_opencv_P2_and_Q_are_compared_with_T(tmp_path):
    rig = make_rig()
    rect = rig.rectify()  # in mm; the file below has T in metres
    P2, Q = np.array(rect.P1), np.array(rect.Q)
    P2[:, 3] /= 1000.0
    Q[3] *= 1000.0  # Q[3, 2] = -1 / Tx
    entries = {**cv_entries(rig, 1e-3), "P2": P2, "Q": Q}
    write_cv(tmp_path / "p.yaml", entries)
    notes = F.read_rig(tmp_path / "p.yaml").notes
    assert any("P2[0,3] / P2[0,0] states the same baseline" in n for n in notes), notes
    entries["P2"] = np.array(rect.P1)  # still in mm while T is in metres: inconsistent
    write_cv(tmp_path / "bad.yaml", entries)
    notes = F.read_rig(tmp_path / "bad.yaml").notes
    assert any("does not belong to this T" in n for n in notes), notes
    del entries["P2"]
    write_cv(tmp_path / "q.yaml", entries)
    notes = F.read_rig(tmp_path / "q.yaml").notes
    assert any("1 / Q[3,2] states the same baseline" in n for n in notes), notes


def test_json_is_plain(tmp_path):
    rig = make_rig()
    save_rig(rig, tmp_path / "r.json", "json")
    d = json.loads((tmp_path / "r.json").read_text())
    assert d["format"] == "egoev-stereo-rig" and d["units"] == "mm"
    assert d["cam1"]["model"] == "radtan" and len(d["cam1"]["dist"]) == 5
    d["units"], d["T"] = "m", (np.array(d["T"]) / 1000).tolist()
    (tmp_path / "m.json").write_text(json.dumps(d))
    np.testing.assert_allclose(load_rig(tmp_path / "m.json").T, rig.T)


def test_files_are_written_atomically(tmp_path, monkeypatch):
    path = tmp_path / "rig.yaml"
    path.write_text("old contents\n")

    def fail(src, dst):
        raise OSError("disk full")

    monkeypatch.setattr(F.os, "replace", fail)
    with pytest.raises(OSError, match="disk full"):
        save_rig(make_rig(), path, "kalibr")
    assert path.read_text() == "old contents\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["rig.yaml"]


def test_written_files_have_normal_permissions(tmp_path):
    save_rig(make_rig(), tmp_path / "rig.yaml", "kalibr")
    mask = os.umask(0)
    os.umask(mask)
    assert (tmp_path / "rig.yaml").stat().st_mode & 0o777 == 0o666 & ~mask


# --------------------------------------------------------------------------- DSEC

@needs_dsec
def test_load_dsec_event_pair():
    rig = load_dsec(DSEC)
    assert detect_format(DSEC) == "dsec"
    assert load_rig(DSEC) == rig
    d = yaml.safe_load(DSEC.read_text())
    intr, ext = d["intrinsics"], d["extrinsics"]
    T30 = np.array(ext["T_32"]) @ np.array(ext["T_21"]) @ np.array(ext["T_10"])
    np.testing.assert_allclose(rig.R, T30[:3, :3], atol=1e-15)
    np.testing.assert_allclose(rig.T, T30[:3, 3] * 1000, atol=1e-12)  # metres -> mm
    assert rig.baseline_mm == pytest.approx(599.24, abs=0.01)
    assert rig.T[0] < 0  # cam3 is to the right: X3 = R X0 + T has negative x translation
    fx, fy, cx, cy = intr["cam3"]["camera_matrix"]
    assert (rig.cam1.fx, rig.cam1.fy, rig.cam1.cx, rig.cam1.cy) == (fx, fy, cx, cy)
    np.testing.assert_array_equal(rig.cam0.dist[:4], intr["cam0"]["distortion_coeffs"])
    assert rig.cam0.resolution == rig.cam1.resolution == (640, 480)
    # the file's own rectification of cam3 is what cv2.stereoRectify gives for this pair
    np.testing.assert_allclose(rig.rectify().R1, ext["R_rect3"], atol=1e-9)
    rect = F.load_file_rectification(DSEC, rig)
    np.testing.assert_allclose(rect.R0, ext["R_rect0"])


@needs_dsec
def test_dsec_converts_to_every_format(tmp_path):
    rig = load_dsec(DSEC)
    for fmt in ("kalibr", "opencv", "ros", "json"):
        out = save_rig(rig, tmp_path / f"{fmt}.yaml", fmt)
        assert_same(load_rig(out[0]), rig, atol_T=1e-9)


# --------------------------------------------------------------------------- bad input

def kalibr_dict():
    return {"cam0": {"camera_model": "pinhole", "intrinsics": [500.0, 500.0, 320.0, 240.0],
                     "distortion_model": "radtan", "distortion_coeffs": [0.1, 0.01, 0.0, 0.0],
                     "resolution": [640, 480]},
            "cam1": {"T_cn_cnm1": [[1, 0, 0, -0.06], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]],
                     "camera_model": "pinhole", "intrinsics": [500.0, 500.0, 320.0, 240.0],
                     "distortion_model": "radtan", "distortion_coeffs": [0.1, 0.01, 0.0, 0.0],
                     "resolution": [640, 480]}}


def _del(d, *keys):
    for k in keys[:-1]:
        d = d[k]
    del d[keys[-1]]


def _set(d, value, *keys):
    for k in keys[:-1]:
        d = d[k]
    d[keys[-1]] = value


KALIBR_CASES = [
    ("missing T", lambda d: _del(d, "cam1", "T_cn_cnm1"), "cam1.T_cn_cnm1", "missing"),
    ("missing cam1", lambda d: _del(d, "cam1"), "cam1", "missing"),
    ("missing intrinsics", lambda d: _del(d, "cam0", "intrinsics"), "cam0.intrinsics", "missing"),
    ("NaN", lambda d: _set(d, [500.0, float("nan"), 320.0, 240.0], "cam0", "intrinsics"),
     "cam0.intrinsics", "non-finite"),
    ("inf", lambda d: _set(d, [0.1, float("inf"), 0, 0], "cam1", "distortion_coeffs"),
     "cam1.distortion_coeffs", "non-finite"),
    ("zero focal", lambda d: _set(d, [0.0, 500.0, 320.0, 240.0], "cam1", "intrinsics"),
     "cam1.intrinsics", "focal lengths must be positive"),
    ("negative focal", lambda d: _set(d, [500.0, -500.0, 320.0, 240.0], "cam0", "intrinsics"),
     "cam0.intrinsics", "focal lengths must be positive"),
    ("not orthonormal", lambda d: _set(d, [[1.01, 0, 0, -0.06], [0, 1, 0, 0], [0, 0, 1, 0],
                                          [0, 0, 0, 1]], "cam1", "T_cn_cnm1"),
     "cam1.T_cn_cnm1", "not orthonormal"),
    ("reflection", lambda d: _set(d, [[1, 0, 0, -0.06], [0, 1, 0, 0], [0, 0, -1, 0],
                                     [0, 0, 0, 1]], "cam1", "T_cn_cnm1"),
     "cam1.T_cn_cnm1", "det"),
    ("bad last row", lambda d: _set(d, [[1, 0, 0, -0.06], [0, 1, 0, 0], [0, 0, 1, 0],
                                       [0, 0, 1, 1]], "cam1", "T_cn_cnm1"),
     "cam1.T_cn_cnm1", "last row"),
    ("fov model", lambda d: _set(d, "fov", "cam0", "distortion_model"), "cam0.distortion_model",
     "unsupported distortion model"),
    ("omni camera", lambda d: _set(d, "omni", "cam1", "camera_model"), "cam1.camera_model",
     "unsupported camera model"),
    ("5 radtan coeffs ok, 3 not", lambda d: _set(d, [0.1, 0.2, 0.3], "cam0",
                                                 "distortion_coeffs"),
     "cam0.distortion_coeffs", "4 or 5"),
    ("resolution", lambda d: _set(d, [640, 0], "cam0", "resolution"), "cam0.resolution",
     "positive integers"),
    ("rotation shape", lambda d: _set(d, [[1, 0, 0], [0, 1, 0]], "cam1", "T_cn_cnm1"),
     "cam1.T_cn_cnm1", "shape"),
]


@pytest.mark.parametrize("name, edit, field, reason", KALIBR_CASES,
                         ids=[c[0] for c in KALIBR_CASES])
def test_kalibr_bad_input_names_file_and_field(tmp_path, name, edit, field, reason):
    d = kalibr_dict()
    edit(d)
    path = tmp_path / "camchain.yaml"
    path.write_text(yaml.safe_dump(d))
    with pytest.raises(CalibrationError) as e:
        load_rig(path, "kalibr")
    assert e.value.file == str(path) and e.value.field == field
    assert reason in str(e.value) and str(path) in str(e.value)


def test_rotation_tolerance_accepts_rounded_matrices(tmp_path):
    d = kalibr_dict()
    R = cv2.Rodrigues(np.array([0.01, 0.2, -0.03]))[0]
    M = np.eye(4)
    M[:3, :3], M[:3, 3] = np.round(R, 6), [-0.06, 0, 0]
    d["cam1"]["T_cn_cnm1"] = M.tolist()
    (tmp_path / "c.yaml").write_text(yaml.safe_dump(d))
    np.testing.assert_allclose(load_rig(tmp_path / "c.yaml").R, np.round(R, 6))


JSON_CASES = [
    (lambda d: _del(d, "R"), "R", "missing"),
    (lambda d: _set(d, [[float("nan"), 0, 320], [0, 500, 240], [0, 0, 1]], "cam0", "K"), "cam0.K",
     "non-finite"),
    (lambda d: _set(d, [[-5, 0, 320], [0, 500, 240], [0, 0, 1]], "cam1", "K"), "cam1.K",
     "focal lengths must be positive"),
    (lambda d: _set(d, "kannala", "cam1", "model"), "cam1.model", "unsupported"),
    (lambda d: _set(d, "inch", "units"), "units", "unknown unit"),
    (lambda d: _set(d, [1, 2], "T"), "T", "shape"),
]


@pytest.mark.parametrize("edit, field, reason", JSON_CASES)
def test_json_bad_input(tmp_path, edit, field, reason):
    save_rig(make_rig(), tmp_path / "r.json", "json")
    d = json.loads((tmp_path / "r.json").read_text())
    edit(d)
    (tmp_path / "r.json").write_text(json.dumps(d))
    with pytest.raises(CalibrationError) as e:
        load_rig(tmp_path / "r.json")
    assert e.value.field == field and reason in str(e.value)
    assert str(tmp_path / "r.json") in str(e.value)


def test_opencv_bad_input(tmp_path):
    rig = make_rig()
    K_nan = np.array(rig.cam1.K)
    K_nan[1, 1] = np.nan
    cases = [({"K2": None}, "K2", "missing"),
             ({"image_width": None}, "image_width", "missing"),
             ({"K2": K_nan}, "K2", "non-finite"),
             ({"K1": np.diag([500.0, 0.0, 1.0])}, "K1", "focal lengths must be positive"),
             ({"distortion_model": "omnidir"}, "distortion_model", "unsupported"),
             ({"R": np.eye(3) * 0.99}, "R", "not orthonormal"),
             ({"D1": np.ones((1, 3))}, "D1", "4 or 5")]
    for i, (change, field, reason) in enumerate(cases):
        entries = cv_entries(rig)
        for k, v in change.items():
            if v is None:
                del entries[k]
            else:
                entries[k] = v
        p = tmp_path / f"bad{i}.yaml"
        write_cv(p, entries)
        with pytest.raises(CalibrationError) as e:
            load_rig(p)
        assert e.value.field == field and reason in str(e.value), str(e.value)
        assert str(p) in str(e.value)
    write_cv(tmp_path / "ok.yaml", cv_entries(rig))
    text = (tmp_path / "ok.yaml").read_text().replace("rows: 3\n   cols: 3", "rows: 2\n   cols: 3",
                                                      1)
    (tmp_path / "decl.yaml").write_text(text)
    with pytest.raises(CalibrationError, match="decl.yaml: K1: matrix declares 2x3"):
        load_rig(tmp_path / "decl.yaml")


def test_ros_bad_input(tmp_path):
    save_rig(make_rig(offset=0), tmp_path / "r.yaml", "ros")
    right = tmp_path / "r_right.yaml"
    d = yaml.safe_load(right.read_text())
    d["distortion_model"] = "rational_polynomial"
    d["distortion_coefficients"]["data"] = [0.1, 0.01, 0, 0, 0, 0.2, 0, 0, 0, 0.003, 0, 0]
    right.write_text(yaml.safe_dump(d))
    with pytest.raises(CalibrationError, match=r"r_right.yaml: distortion_coefficients.data: "
                                               r"unsupported distortion: 12 coefficients with "
                                               r"non-zero thin-prism / tilt terms \(s2=0.003\)"
                                               r".*\(read as ROS camera_info pair\)"):
        load_rig(tmp_path / "r_left.yaml")
    d["distortion_coefficients"]["data"] = [0.1, 0.01, 0, 0, 0, 0.2, 0, 0]
    right.write_text(yaml.safe_dump(d))
    cam1 = load_rig(right).cam1
    assert cam1.model == "rational" and cam1.dist.tolist() == [0.1, 0.01, 0, 0, 0, 0.2, 0, 0]
    d["distortion_coefficients"]["data"] = [0.1, 0.01, 0, 0, 0, 0, 0, 0]  # = plumb_bob
    right.write_text(yaml.safe_dump(d))
    cam1 = load_rig(right).cam1
    assert cam1.model == "radtan" and cam1.dist[0] == 0.1
    right.unlink()
    with pytest.raises(CalibrationError, match="ROS pair needs both"):
        load_rig(tmp_path / "r_left.yaml", "ros")


def test_unrecognised_and_missing_files(tmp_path):
    (tmp_path / "x.yaml").write_text("foo: 1\n")
    with pytest.raises(CalibrationError, match="x.yaml: <file>: unrecognised"):
        load_rig(tmp_path / "x.yaml")
    with pytest.raises(CalibrationError, match="no such file"):
        load_rig(tmp_path / "nope.yaml")
    (tmp_path / "y.yaml").write_text("a: [1, 2\n")
    with pytest.raises(CalibrationError, match="not valid YAML"):
        load_rig(tmp_path / "y.yaml")
    with pytest.raises(CalibrationError, match="format"):
        save_rig(make_rig(), tmp_path / "z.yaml", "xml")


def test_resolution_mismatch_with_events_names_file(tmp_path):
    from events import EventArray

    save_rig(make_rig(), tmp_path / "r.yaml")
    rig = load_rig(tmp_path / "r.yaml")
    with pytest.raises(CalibrationError, match=r"r.yaml: cam1.resolution: calibration is "
                                               r"640x480 but the events are 320x240"):
        rig.check_events(EventArray.empty(640, 480), EventArray.empty(320, 240),
                         tmp_path / "r.yaml")
