"""Real recordings and calibration files from the field (issue 21), read right the first time.

The files live beside the project in ../shared/data/real/ (its README gives each file's
source and the figures checked here); every test skips when that folder is absent. The
files are never copied into the project.
"""
import hashlib
from pathlib import Path

import numpy as np
import pytest

import events
from calibration import CalibrationError, load_rig, read_rig
from calibration.__main__ import main as calibration_main
from events.__main__ import main as events_main

REAL = Path(__file__).resolve().parents[1].parent / "shared" / "data" / "real"
EV, CAL = REAL / "events", REAL / "calib"
pytestmark = pytest.mark.skipif(not REAL.is_dir(), reason=f"{REAL} is absent")

# From the real folder's README (and faery's own tests for the digests).
FAERY_DIGESTS = {  # sha3-224 of t (u64), x (u16), y (u16), on (bool), as faery hashes them
    "t": "9855ba39c1baea316ae623b72466e420df60a7510248391856eb4eaf",
    "x": "93fc6cff19b483fd48ca53345c6c1cf05123681d7b7272a1717e9303",
    "y": "07cfaef58e5fa71ce9910ed5b88fb7e9fcf71e4a8654cc2c4666f1ae",
    "on": "d2b5e9c4047f4c431937b24cd46c8b504e055372b0ded1df77f0ffa1",
}
BASELINE_TOL_MM = 0.2


# --------------------------------------------------------------------------- events

@pytest.mark.parametrize("name, count", [("faery_evt2.raw", 521_252),
                                         ("expelliarmus_evt2_sample.raw", 539_481)])
def test_evt2_files_without_geometry_get_the_gen3_vga_sensor(name, count, capsys):
    rec = events.read_recording(EV / name)
    assert rec.format == "evt2" and (rec.width, rec.height) == (640, 480)
    assert rec.resolution_source.kind == "sensor" and rec.resolution_source.sensor == "Gen3 VGA"
    assert len(rec.events) == count and rec.stats.anomalies == 0
    assert events_main(["info", str(EV / name)]) == 0
    out = capsys.readouterr().out
    assert "resolution:  640 x 480 from the sensor table (Gen3 VGA), by plugin_name " \
           "hal_plugin_gen3_fx3" in out
    assert f"events:      {count:,}" in out


def test_faery_evt2_matches_faerys_own_decode():
    ev = events.read_events(EV / "faery_evt2.raw")
    assert (int(ev.t[0]), int(ev.t[-1])) == (913_716_224, 913_812_095)
    cols = {"t": ev.t.astype("<u8"), "x": ev.x.astype("<u2"), "y": ev.y.astype("<u2"),
            "on": ev.p.astype("?")}
    assert {k: hashlib.sha3_224(a.tobytes()).hexdigest() for k, a in cols.items()} == FAERY_DIGESTS


@pytest.mark.parametrize("name", ["faery_evt2.raw", "tonic_sample_ncars.dat"])
def test_chunked_reads_of_real_files_match_whole_reads(name):
    whole = events.read_events(EV / name)
    with events.EventReader(EV / name, chunk_bytes=4099) as r:
        parts = list(r)
    got = events.concatenate(parts)
    assert len(parts) > 3 and all(np.array_equal(getattr(got, k), getattr(whole, k))
                                  for k in "txyp")


def test_ncars_dat_without_width_height(capsys):
    rec = events.read_recording(EV / "tonic_sample_ncars.dat")
    assert len(rec.events) == 2_009 and rec.stats.anomalies == 0
    assert rec.resolution_source.kind == "default"
    assert events_main(["info", str(EV / "tonic_sample_ncars.dat"), "--json"]) == 0
    import json
    info = json.loads(capsys.readouterr().out)
    e = info["extent"]
    # N-CARS crops are about 120 x 100 px: the extent shows it, the default does not.
    assert e["x_max"] < 120 and e["y_max"] < 100
    assert info["resolution_source"]["text"].startswith("by default (the EVK4's 1280 x 720")
    assert events_main(["info", str(EV / "tonic_sample_ncars.dat"), "--resolution",
                        "120x100"]) == 0
    out = capsys.readouterr().out
    assert "resolution:  120 x 100 from the option" in out and "anomalies:   none" in out
    assert "extent:      x " in out


# --------------------------------------------------------------------------- calibration

@pytest.mark.parametrize("name, baseline, model, size", [
    ("kalibr_openvins_uzhfpv_indoor_imucam_chain.yaml", 79.621, "equidistant", (640, 480)),
    ("kalibr_openvins_kaist_vio_imucam_chain.yaml", 49.961, "radtan", (640, 480)),
    ("kalibr_openvins_euroc_imucam_chain.yaml", 110.078, "radtan", (752, 480)),
    ("opencv_tomates3d_stereo_calib.yml", 81.388, "radtan", (1280, 720)),
    ("ros_mvsec_indoor_flying", 99.882, "equidistant", (346, 260)),
])
def test_calibrations_with_known_baselines(name, baseline, model, size):
    got = read_rig(CAL / name)
    rig = got.rig
    assert abs(rig.baseline_mm - baseline) < BASELINE_TOL_MM
    assert rig.cam0.model == rig.cam1.model == model
    assert rig.cam0.resolution == rig.cam1.resolution == size


def test_kalibr_yaml_1_0_files_are_kalibr():
    for name in ("kalibr_openvins_uzhfpv_indoor_imucam_chain.yaml",
                 "kalibr_stereohobot_stereo_calib.yaml"):
        assert (CAL / name).read_text().startswith("%YAML:1.0")
        assert read_rig(CAL / name).format == "kalibr"


def test_uzhfpv_time_offset_from_the_two_timeshifts():
    # cam1.timeshift_cam_imu - cam0.timeshift_cam_imu = -0.016591431 - -0.016684572 s
    rig = load_rig(CAL / "kalibr_openvins_uzhfpv_indoor_imucam_chain.yaml")
    assert rig.time_offset_us == pytest.approx(93.141, abs=1e-3)


def test_euroc_extrinsics_come_from_the_imu_poses():
    got = read_rig(CAL / "kalibr_openvins_euroc_imucam_chain.yaml")
    assert got.notes == [("extrinsics derived from cam0.T_imu_cam and cam1.T_imu_cam (the file "
                          "has no T_cn_cnm1 from cam0 to cam1)")]


def test_stereohobot_rational_polynomial():
    rig = load_rig(CAL / "kalibr_stereohobot_stereo_calib.yaml")
    assert rig.cam0.model == "rational" and rig.cam0.resolution == (1920, 1080)
    assert rig.cam0.dist[0] == pytest.approx(7.99858522)
    assert rig.cam0.dist[7] == pytest.approx(0.559656382)
    assert rig.cam1.fx == pytest.approx(798.920288)
    # A rational model that real cameras produce still maps pixels to rays and back.
    uv = np.array([[100.0, 100.0], [959.2, 538.8], [1800.0, 1000.0]])
    np.testing.assert_allclose(rig.cam0.project(np.c_[rig.cam0.undistort_points(uv), np.ones(3)]),
                               uv, atol=1e-6)


def test_tomates3d_T_in_metres_decided_and_said():
    got = read_rig(CAL / "opencv_tomates3d_stereo_calib.yml")
    (note,) = got.notes
    assert note.startswith("T in m (no T_units; by plausibility")
    assert "P2[0,3] / P2[0,0] states the same baseline" in note


def test_hcslab_needs_a_resolution():
    path = CAL / "opencv_hcslab_iphone11_stereo_calib.yml"
    with pytest.raises(CalibrationError, match=r"image_width/image_height: missing.*pass "
                                               r"--resolution WxH.*\(read as OpenCV FileStorage\)"):
        load_rig(path)
    got = read_rig(path, resolution=(640, 480))
    assert got.rig.cam0.resolution == (640, 480)
    assert any(n.startswith("T in m (no T_units; by plausibility") for n in got.notes)


def test_thaytan_pair():
    intr, extr = CAL / "opencv_thaytan_intrinsics.yml", CAL / "opencv_thaytan_extrinsics.yml"
    with pytest.raises(CalibrationError, match=r"R: missing; this looks like an intrinsics-only "
                                               r"file.*opencv_thaytan_extrinsics.yml"):
        load_rig(intr, resolution=(1280, 960))
    got = read_rig((intr, extr), resolution=(1280, 960))
    # T's unit comes from the board's square size (22.56, mm) recorded in the intrinsics file.
    assert any("square_size 22.5555 (opencv_thaytan_intrinsics.yml) is in mm" in n
               for n in got.notes)
    # The file's P2[0,3] / P2[0,0] = -33312.24 / 548.37 restates the baseline in T's unit.
    assert abs(got.rig.baseline_mm - 33312.244945 / 548.374667) < BASELINE_TOL_MM


def test_tumvie_event_pair_by_index(capsys):
    path = CAL / "tumvie_camera-calibrationA.json"
    with pytest.raises(CalibrationError, match=r"4 cameras \(0: 1024x1024 kb4, 1: 1024x1024 kb4, "
                                               r"2: 1280x720 kb4, 3: 1280x720 kb4\)"):
        load_rig(path)
    got = read_rig(path, cameras=(2, 3))
    assert got.format == "basalt"
    assert got.rig.cam0.model == "equidistant" and got.rig.cam0.resolution == (1280, 720)
    assert got.rig.cam0.fx == pytest.approx(1049.5830934616608)
    assert 100 < got.rig.baseline_mm < 140  # the two Gen4 cameras of the TUM-VIE helmet
    assert calibration_main(["check", str(path), "--cameras", "2,3"]) == 0
    assert "(basalt)" in capsys.readouterr().out


def test_mvsec_ros_pair_by_either_file_or_folder():
    folder = CAL / "ros_mvsec_indoor_flying"
    rigs = [load_rig(p) for p in (folder, *sorted(folder.glob("*.yaml")))]
    for rig in rigs:
        np.testing.assert_array_equal(rig.T, rigs[0].T)


def test_every_calibration_file_reads_or_is_refused_by_check(capsys):
    """`calibration check` on each file: exit 0, or 2 with one line naming what is missing."""
    refused = {"opencv_hcslab_iphone11_stereo_calib.yml": "pass --resolution WxH",
               "opencv_thaytan_extrinsics.yml": "pass --resolution WxH",
               "opencv_thaytan_intrinsics.yml": "pass --resolution WxH",
               "tumvie_camera-calibrationA.json": "choose the stereo pair with --cameras"}
    for path in sorted(CAL.iterdir()):
        code = calibration_main(["check", str(path)])
        cap = capsys.readouterr()
        if path.name in refused:
            assert code == 2 and refused[path.name] in cap.err, path.name
            assert len(cap.err.strip().splitlines()) == 1
        else:
            assert code == 0, (path.name, cap.err)
            assert "baseline" in cap.out
