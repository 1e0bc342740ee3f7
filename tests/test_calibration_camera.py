"""calibration.Camera / StereoRig: projection, undistortion, triangulation, epipolar and
reprojection error, rectification, against OpenCV and against the torch model."""
import subprocess
import sys

import cv2
import numpy as np
import pytest

from calibration import (CalibrationError, Camera, StereoRig, remap_events, triangulate,
                         vertical_disparity)
from events import EventArray

CONVERGED = (cv2.TERM_CRITERIA_COUNT + cv2.TERM_CRITERIA_EPS, 200, 1e-14)


def rand_camera(rng, model="radtan", w=640, h=480):
    f = rng.uniform(350, 700)
    if model == "radtan":
        lo = np.array([-0.3, -0.1, -1e-3, -1e-3, -0.05])
    else:
        lo = np.array([-0.05, -0.02, -0.005, -0.002])
    return Camera.from_intrinsics(f, f * rng.uniform(0.98, 1.02), w / 2 + rng.uniform(-20, 20),
                                  h / 2 + rng.uniform(-20, 20), rng.uniform(lo, -lo), model,
                                  (w, h))


def rand_rig(rng, model="radtan"):
    R = cv2.Rodrigues(rng.normal(size=3) * 0.05)[0]
    T = np.array([-rng.uniform(60, 80), 0.0, 0.0]) + rng.normal(size=3) * 2
    return StereoRig(rand_camera(rng, model), rand_camera(rng, model), R, T)


def rand_points(rng, n, zlo=200, zhi=800, spread=0.45):
    z = rng.uniform(zlo, zhi, n)
    xy = rng.uniform(-spread, spread, (n, 2)) * z[:, None]
    return np.concatenate([xy, z[:, None]], -1)


# --------------------------------------------------------------------------- Camera

@pytest.mark.parametrize("seed", range(5))
def test_project_matches_cv2_radtan(seed):
    rng = np.random.default_rng(seed)
    cam, P = rand_camera(rng), rand_points(rng, 300)
    ref = cv2.projectPoints(P, np.zeros(3), np.zeros(3), np.array(cam.K), cam.cv_dist)[0][:, 0]
    np.testing.assert_allclose(cam.project(P), ref, atol=1e-9)


@pytest.mark.parametrize("seed", range(5))
def test_project_matches_cv2_fisheye(seed):
    rng = np.random.default_rng(seed)
    cam, P = rand_camera(rng, "equidistant"), rand_points(rng, 300, spread=1.2)
    ref = cv2.fisheye.projectPoints(P.reshape(-1, 1, 3), np.zeros(3), np.zeros(3),
                                    np.array(cam.K), cam.cv_dist)[0][:, 0]
    np.testing.assert_allclose(cam.project(P), ref, atol=1e-9)


@pytest.mark.parametrize("seed", range(5))
def test_undistort_matches_cv2_radtan(seed):
    rng = np.random.default_rng(seed)
    cam = rand_camera(rng)
    uv = rng.uniform([0, 0], cam.resolution, (400, 2))
    ref = cv2.undistortPoints(uv.reshape(-1, 1, 2), np.array(cam.K), cam.cv_dist,
                              criteria=CONVERGED)[:, 0]
    xy = cam.undistort_points(uv)
    np.testing.assert_allclose(xy, ref, atol=1e-10)
    # and it inverts project exactly
    back = cam.project(np.concatenate([xy, np.ones((len(xy), 1))], -1))
    np.testing.assert_allclose(back, uv, atol=1e-9)


@pytest.mark.parametrize("seed", range(5))
def test_undistort_matches_cv2_fisheye(seed):
    rng = np.random.default_rng(seed)
    cam = rand_camera(rng, "equidistant")
    uv = rng.uniform([0, 0], cam.resolution, (400, 2))
    ref = cv2.fisheye.undistortPoints(uv.reshape(-1, 1, 2), np.array(cam.K), cam.cv_dist)[:, 0]
    xy = cam.undistort_points(uv)
    np.testing.assert_allclose(xy, ref, atol=1e-8)
    back = cam.project(np.concatenate([xy, np.ones((len(xy), 1))], -1))
    np.testing.assert_allclose(back, uv, atol=1e-9)


def test_undistort_large_batch_uses_same_root():
    """Big batches seed Newton with OpenCV's iteration; the answer must not change."""
    rng = np.random.default_rng(3)
    cam = rand_camera(rng)
    uv = rng.uniform([0, 0], cam.resolution, (5000, 2))
    big = cam.undistort_points(uv)
    small = np.concatenate([cam.undistort_points(uv[i:i + 100]) for i in range(0, 5000, 100)])
    np.testing.assert_allclose(big, small, atol=1e-13)


def test_points_behind_camera_are_nan():
    cam = Camera.from_intrinsics(500, 500, 320, 240, resolution=(640, 480))
    uv = cam.project([[0, 0, 100], [0, 0, 0], [10, 0, -5]])
    assert np.isfinite(uv[0]).all() and np.isnan(uv[1:]).all()


def test_camera_fields_and_padding():
    cam = Camera([[500, 0, 320], [0, 501, 240], [0, 0, 1]], [0.1, -0.05, 1e-3, 2e-3], "radtan",
                 (640, 480))
    assert (cam.fx, cam.fy, cam.cx, cam.cy) == (500, 501, 320, 240)
    np.testing.assert_array_equal(cam.dist, [0.1, -0.05, 1e-3, 2e-3, 0.0])
    with pytest.raises(AttributeError):
        cam.K = np.eye(3)
    with pytest.raises(ValueError):
        cam.K[0, 0] = 1.0  # read-only


@pytest.mark.parametrize("kwargs, field", [
    (dict(K=[[0, 0, 320], [0, 500, 240], [0, 0, 1]]), "K"),
    (dict(K=[[500, 0, np.nan], [0, 500, 240], [0, 0, 1]]), "K"),
    (dict(dist=[0.1, 0.2, 0.3]), "dist"),
    (dict(model="equidistant", dist=[0.1] * 5), "dist"),
    (dict(model="fov"), "model"),
    (dict(resolution=(640, 0)), "resolution"),
])
def test_camera_rejects_bad_values(kwargs, field):
    args = dict(K=[[500, 0, 320], [0, 500, 240], [0, 0, 1]], dist=None, model="radtan",
                resolution=(640, 480))
    args.update(kwargs)
    with pytest.raises(CalibrationError) as e:
        Camera(**args)
    assert e.value.field == field


def test_scaled_keeps_pixel_centre_convention():
    rng = np.random.default_rng(0)
    cam = rand_camera(rng, w=1280, h=720)
    small = cam.scaled(320, 180)
    P = rand_points(rng, 50)
    np.testing.assert_allclose(small.project(P), (cam.project(P) + 0.5) / 4 - 0.5, atol=1e-9)
    np.testing.assert_array_equal(small.dist, cam.dist)
    assert small.resolution == (320, 180)


def test_fov_of_pinhole():
    cam = Camera.from_intrinsics(320, 320, 319.5, 239.5, resolution=(640, 480))
    fov = cam.fov_deg()
    assert fov["horizontal"] == pytest.approx(2 * np.degrees(np.arctan(320 / 320)))
    assert fov["vertical"] == pytest.approx(2 * np.degrees(np.arctan(240 / 320)))


def test_check_events_resolution():
    cam = Camera.from_intrinsics(300, 300, 160, 120, resolution=(320, 240))
    cam.check_events(EventArray.empty(320, 240))
    with pytest.raises(CalibrationError, match="rig.yaml: resolution: calibration is 320x240 "
                                               "but the events are 640x480"):
        cam.check_events(EventArray.empty(640, 480), file="rig.yaml")


# --------------------------------------------------------------------------- StereoRig

def test_rig_rejects_non_rotation():
    cam = Camera.from_intrinsics(300, 300, 160, 120, resolution=(320, 240))
    with pytest.raises(CalibrationError, match="R: rotation is not orthonormal"):
        StereoRig(cam, cam, np.eye(3) * 1.001, [-60, 0, 0])
    with pytest.raises(CalibrationError, match="det"):
        StereoRig(cam, cam, np.diag([1.0, 1.0, -1.0]), [-60, 0, 0])
    with pytest.raises(CalibrationError, match="T: non-finite"):
        StereoRig(cam, cam, np.eye(3), [-60, np.inf, 0])


@pytest.mark.parametrize("model", ["radtan", "equidistant"])
def test_triangulate_exact(model):
    rng = np.random.default_rng(1)
    rig = rand_rig(rng, model)
    P = rand_points(rng, 200, spread=0.3)
    uv = rig.project(P)
    np.testing.assert_allclose(rig.triangulate(uv), P, atol=1e-6)
    assert rig.reprojection_error(P, uv).max() < 1e-9
    assert rig.epipolar_error(uv).max() < 1e-9


def test_triangulate_many_views_and_weights():
    rng = np.random.default_rng(2)
    cams = [rand_camera(rng) for _ in range(4)]
    poses = [None] + [(cv2.Rodrigues(rng.normal(size=3) * 0.1)[0], rng.normal(size=3) * 80)
                      for _ in range(3)]
    P = rand_points(rng, 100, spread=0.2)
    uvs = np.stack([c.project(P if p is None else P @ p[0].T + p[1]) for c, p in
                    zip(cams, poses)])
    np.testing.assert_allclose(triangulate(uvs, cams, poses), P, atol=1e-6)
    # a corrupted view with weight 0 does not matter
    bad = uvs.copy()
    bad[2] += 25.0
    w = np.ones((4, 100))
    w[2] = 0
    np.testing.assert_allclose(triangulate(bad, cams, poses, w), P, atol=1e-6)
    # one weighted view only: no solution
    w1 = np.zeros((4, 100))
    w1[0] = 1
    assert np.isnan(triangulate(uvs, cams, poses, w1)).all()


def test_triangulate_noise_weighting_prefers_confident_view():
    rng = np.random.default_rng(5)
    rig = rand_rig(rng)
    P = rand_points(rng, 300, spread=0.3)
    uv = rig.project(P)
    noisy = uv.copy()
    noisy[1] += rng.normal(0, 3.0, noisy[1].shape)
    noisy[0] += rng.normal(0, 0.1, noisy[0].shape)
    even = np.linalg.norm(rig.triangulate(noisy) - P, axis=1).mean()
    conf = np.stack([np.ones(300), np.full(300, 0.01)])
    weighted = np.linalg.norm(rig.triangulate(noisy, conf) - P, axis=1).mean()
    assert weighted < even


def test_epipolar_error_measures_vertical_offset():
    cam = Camera.from_intrinsics(500, 500, 320, 240, resolution=(640, 480))
    rig = StereoRig(cam, cam, np.eye(3), [-60.0, 0, 0])
    P = rand_points(np.random.default_rng(0), 20, spread=0.2)
    uv = rig.project(P)
    uv[1, :, 1] += 2.0  # epipolar lines are rows: 2 px off
    np.testing.assert_allclose(rig.epipolar_error(uv), 2.0, atol=1e-9)


def test_rectification_against_cv2():
    rng = np.random.default_rng(7)
    rig = rand_rig(rng)
    rect = rig.rectify()
    uv = rng.uniform([0, 0], [640, 480], (200, 2))
    for view, cam, R, P in ((0, rig.cam0, rect.R0, rect.P0), (1, rig.cam1, rect.R1, rect.P1)):
        ref = cv2.undistortPoints(uv.reshape(-1, 1, 2), np.array(cam.K), cam.cv_dist, R=R, P=P,
                                  criteria=CONVERGED)[:, 0]
        np.testing.assert_allclose(rect.rectify_points(view, uv), ref, atol=1e-7)
        lut = rect.event_map(view)
        assert lut.shape == (480, 640, 2) and lut.dtype == np.float32
        np.testing.assert_allclose(lut[100, 200], rect.rectify_points(view, [[200, 100]])[0],
                                   atol=1e-3)
        mx, my = rect.image_maps(view)
        assert mx.shape == (480, 640)
    vd = vertical_disparity(rig, rect)
    assert vd["max_px"] < 1e-6 and vd["raw_max_px"] > 0.1 and vd["points"] > 100


def test_rectify_equidistant():
    rig = rand_rig(np.random.default_rng(8), "equidistant")
    vd = vertical_disparity(rig)
    assert vd["max_px"] < 1e-6


def test_remap_events_moves_and_drops():
    lut = np.zeros((4, 5, 2), np.float32)
    lut[..., 0] = np.arange(5)[None, :] + 0.4  # x + 0.4 -> rounds to x
    lut[..., 1] = np.arange(4)[:, None] + 1.0  # y + 1 -> last row falls off
    ev = EventArray.from_arrays([1, 2, 3], [0, 4, 2], [0, 1, 3], [1, 0, 1], 5, 4)
    out = remap_events(ev, lut)
    np.testing.assert_array_equal(out.x, [0, 4])
    np.testing.assert_array_equal(out.y, [1, 2])
    np.testing.assert_array_equal(out.t, [1, 2])


def test_to_torch_inputs_and_scaled():
    rig = rand_rig(np.random.default_rng(9))
    d = rig.to_torch_inputs()
    assert d["K"].shape == (2, 3, 3) and d["dist"].shape == (2, 5)
    assert d["R"].shape == (3, 3) and d["T"].shape == (3,) and d["K"].dtype == np.float32
    small = rig.scaled(320, 240)
    assert small.cam1.resolution == (320, 240) and small.baseline_mm == rig.baseline_mm
    with pytest.raises(CalibrationError, match="cam0.model: the torch model handles radtan"):
        rand_rig(np.random.default_rng(9), "equidistant").to_torch_inputs()


# --------------------------------------------------------------------------- torch agreement

@pytest.mark.parametrize("seed", range(4))
def test_agrees_with_torch_geometry(seed):
    torch = pytest.importorskip("torch")
    from model import geometry as G

    rng = np.random.default_rng(100 + seed)
    B, J = 3, 64
    rigs = [rand_rig(rng) for _ in range(B)]
    P = np.stack([rand_points(rng, J) for _ in range(B)])
    inp = [r.to_torch_inputs(np.float64) for r in rigs]
    K = torch.tensor(np.stack([d["K"] for d in inp]))
    dist = torch.tensor(np.stack([d["dist"] for d in inp]))
    R = torch.tensor(np.stack([d["R"] for d in inp]))
    T = torch.tensor(np.stack([d["T"] for d in inp]))
    Pt = torch.tensor(P)

    ours = np.stack([r.project(p) for r, p in zip(rigs, P)])  # (B, 2, J, 2)
    theirs = G.project_stereo(Pt, K, dist, R, T).numpy()
    assert np.abs(ours - theirs).max() < 1e-4
    mono = G.project_points(Pt, K[:, 0], dist[:, 0]).numpy()
    assert np.abs(ours[:, 0] - mono).max() < 1e-4

    conf = rng.uniform(0.2, 1.0, (B, 2, J))
    noisy = ours + rng.normal(0, 0.5, ours.shape)
    for uv in (ours, noisy):
        ours_X = np.stack([r.triangulate(u, c) for r, u, c in zip(rigs, uv, conf)])
        # 100 fixed-point iterations: the model's default 10 leaves up to ~1e-2 (normalized)
        # at the corners of the strongest lenses here, which triangulates mm away
        theirs_X = G.triangulate_pixels(torch.tensor(uv), torch.tensor(conf), K, dist, R, T,
                                        iterations=100).numpy()
        assert np.abs(ours_X - theirs_X).max() < 0.01
    np.testing.assert_allclose(np.stack([r.triangulate(u) for r, u in zip(rigs, ours)]), P,
                               atol=1e-6)


def test_package_does_not_import_torch():
    code = ("import sys, calibration, calibration.formats, calibration.from_events, "
            "calibration.summary; assert 'torch' not in sys.modules, 'calibration imported torch'")
    subprocess.run([sys.executable, "-c", code], check=True)
