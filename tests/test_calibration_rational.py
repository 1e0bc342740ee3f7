"""OpenCV's rational (8-coefficient) distortion model in `calibration`, against OpenCV."""
import cv2
import numpy as np
import pytest

from calibration import CalibrationError, Camera, StereoRig, load_rig, read_rig, save_rig
from calibration.camera import distort, undistort

# A strong wide-angle lens: large k1 / k4 that nearly cancel, as real rational fits do.
WIDE = np.array([7.9986, 3.0830, -8.16e-05, 1.79e-04, 0.07636, 8.3890, 5.9211, 0.55966])
MILD = np.array([-0.21, 0.08, 4e-4, -3e-4, -0.01, 0.05, 0.01, 0.002])


def cam(D=WIDE, size=(1920, 1080)):
    return Camera.from_intrinsics(805.3, 805.9, 959.2, 538.8, D, "rational", size)


def scene(n=2000, spread=1.4, seed=0):
    rng = np.random.default_rng(seed)
    xy = rng.uniform(-spread, spread, (n, 2))
    z = rng.uniform(0.3, 4.0, (n, 1))
    return np.concatenate([xy * z, z], -1)


@pytest.mark.parametrize("D", [WIDE, MILD], ids=["wide", "mild"])
def test_project_matches_cv2_projectPoints(D):
    c, P = cam(D), scene()
    ref = cv2.projectPoints(P, np.zeros(3), np.zeros(3), c.K, D)[0][:, 0]
    np.testing.assert_allclose(c.project(P), ref, atol=1e-9, rtol=0)


@pytest.mark.parametrize("D", [WIDE, MILD], ids=["wide", "mild"])
def test_undistort_points_matches_cv2_and_the_truth(D):
    c, P = cam(D), scene(spread=1.0)
    uv = c.project(P)
    inside = (uv >= 0).all(1) & (uv[:, 0] < c.width) & (uv[:, 1] < c.height)
    uv, truth = uv[inside], (P[:, :2] / P[:, 2:])[inside]
    assert len(uv) > 500
    crit = (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 500, 1e-14)
    ref = cv2.undistortPoints(uv.reshape(-1, 1, 2), c.K, D, criteria=crit)[:, 0]
    got = c.undistort_points(uv)
    np.testing.assert_allclose(got, ref, atol=1e-9, rtol=0)
    np.testing.assert_allclose(got, truth, atol=1e-10, rtol=0)
    # Below 256 points the Newton iteration starts from the distorted coordinates itself.
    np.testing.assert_allclose(c.undistort_points(uv[:40]), truth[:40], atol=1e-10, rtol=0)


def test_rational_with_zero_denominator_terms_is_radtan():
    d5 = np.array([-0.21, 0.08, 4e-4, -3e-4, -0.01])
    xy = np.random.default_rng(1).uniform(-0.8, 0.8, (500, 2))
    np.testing.assert_array_equal(distort(xy, np.r_[d5, 0, 0, 0], "rational"),
                                  distort(xy, d5, "radtan"))
    xy_d = distort(xy, d5, "radtan")
    np.testing.assert_allclose(undistort(xy_d, np.r_[d5, 0, 0, 0], "rational"), xy, atol=1e-12)


def test_image_maps_invert_projection():
    """cv2.remap maps (ideal px -> raw px) agree with projecting the ideal ray."""
    c = Camera.from_intrinsics(300, 301, 161, 118, MILD, "rational", (320, 240))
    mx, my = c.image_maps()
    for v, u in ((100, 170), (5, 7), (230, 310)):
        ray = np.linalg.inv(c.K) @ [u, v, 1.0]
        np.testing.assert_allclose(c.project(ray[None])[0], [mx[v, u], my[v, u]], atol=1e-3)


def test_rational_rig_rectifies_and_triangulates():
    c0 = Camera.from_intrinsics(600, 601, 330, 242, MILD, "rational", (640, 480))
    c1 = Camera.from_intrinsics(598, 597, 318, 236, MILD * 0.9, "rational", (640, 480))
    rig = StereoRig(c0, c1, cv2.Rodrigues(np.array([0.01, -0.02, 0.003]))[0], [-70.0, 0.5, 1.0])
    from calibration import vertical_disparity

    vd = vertical_disparity(rig)
    assert vd["points"] > 200 and vd["max_px"] < 1e-6 < vd["raw_max_px"]
    P = scene(200, 0.4) * 300.0
    np.testing.assert_allclose(rig.triangulate(rig.project(P)), P, atol=1e-6)


@pytest.mark.parametrize("fmt", ["opencv", "ros", "json"])
def test_rational_round_trips_and_kalibr_refuses_it(tmp_path, fmt):
    c0 = Camera.from_intrinsics(600, 601, 330, 242, MILD, "rational", (640, 480))
    rig = StereoRig(c0, c0, np.eye(3), [-70.0, 0.0, 0.0])
    path = tmp_path / ("r.json" if fmt == "json" else "r.yaml")
    written = save_rig(rig, path, fmt)
    back = load_rig(written[0])
    assert back.cam0.model == back.cam1.model == "rational"
    np.testing.assert_allclose(back.cam1.dist, MILD, atol=1e-15)
    np.testing.assert_allclose(back.T, rig.T, atol=1e-9)
    with pytest.raises(CalibrationError, match="cam0.distortion_model: Kalibr has no rational"):
        save_rig(rig, tmp_path / "k.yaml", "kalibr")


def test_opencv_file_with_8_coefficients_reads_as_rational(tmp_path):
    fs = cv2.FileStorage(str(tmp_path / "s.yml"), cv2.FILE_STORAGE_WRITE)
    for k, v in (("image_width", 640), ("image_height", 480), ("K1", np.array(cam().K)),
                 ("D1", MILD.reshape(1, 8)), ("K2", np.array(cam().K)), ("D2", MILD.reshape(1, 8)),
                 ("R", np.eye(3)), ("T", np.array([[-60.0], [0], [0]]))):
        fs.write(k, v)
    fs.release()
    got = read_rig(tmp_path / "s.yml")
    assert got.rig.cam0.model == "rational" and got.rig.cam0.dist.tolist() == MILD.tolist()


def test_torch_inputs_refuse_rational_naming_the_model():
    rig = StereoRig(cam(MILD, (640, 480)), cam(MILD, (640, 480)), np.eye(3), [-60.0, 0, 0])
    with pytest.raises(CalibrationError, match="cam0.model: .*radtan distortion only.*rational"):
        rig.to_torch_inputs()
