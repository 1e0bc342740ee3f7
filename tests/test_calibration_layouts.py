"""The calibration layouts found in the field (issue 21), on files the tests write: Kalibr
with a %YAML:1.0 line and with IMU poses only, OpenCV without an image size or split in two
files, basalt JSON, ROS pairs under their usual names; errors name the format tried."""
import json

import cv2
import numpy as np
import pytest
import yaml

from calibration import CalibrationError, Camera, StereoRig, detect_format, load_rig, read_rig
from calibration.formats import ros_paths


def rig_of(model="radtan", size=(640, 480)):
    d = [-0.11, 0.05, 3e-4, -2e-4] if model == "radtan" else [0.02, -0.01, 0.003, -0.001]
    c0 = Camera.from_intrinsics(556.7, 556.5, 322.4, 235.1, d, model, size)
    c1 = Camera.from_intrinsics(555.5, 555.6, 321.0, 244.7, d, model, size)
    return StereoRig(c0, c1, cv2.Rodrigues(np.array([0.01, -0.02, 0.004]))[0], [-64.2, 0.7, 1.9])


def pose(rvec, t):
    M = np.eye(4)
    M[:3, :3], M[:3, 3] = cv2.Rodrigues(np.asarray(rvec, float))[0], t
    return M


def kalibr_cam(cam: Camera, **extra):
    return {"camera_model": "pinhole", "intrinsics": [cam.fx, cam.fy, cam.cx, cam.cy],
            "distortion_model": cam.model, "distortion_coeffs": cam.dist[:4].tolist(),
            "resolution": list(cam.resolution), **extra}


def imu_poses(rig):
    """T_imu_cam of both cameras of `rig` under an arbitrary IMU frame."""
    T_imu_c0 = pose([0.3, -1.2, 0.4], [0.02, -0.05, 0.01])
    T_c1_c0 = np.eye(4)
    T_c1_c0[:3, :3], T_c1_c0[:3, 3] = rig.R, rig.T / 1000.0
    return T_imu_c0, T_imu_c0 @ np.linalg.inv(T_c1_c0)


def test_kalibr_with_a_yaml_1_0_line_is_kalibr(tmp_path):
    rig = rig_of()
    M = np.eye(4)
    M[:3, :3], M[:3, 3] = rig.R, rig.T / 1000.0
    doc = {"cam0": kalibr_cam(rig.cam0), "cam1": kalibr_cam(rig.cam1, T_cn_cnm1=M.tolist())}
    path = tmp_path / "chain.yaml"
    path.write_text("%YAML:1.0 # for cv::FileStorage\n---\n" + yaml.safe_dump(doc))
    with pytest.raises(yaml.YAMLError):
        yaml.safe_load(path.read_text())
    assert detect_format(path) == "kalibr"
    np.testing.assert_allclose(load_rig(path).T, rig.T, atol=1e-9)


@pytest.mark.parametrize("key", ["T_imu_cam", "T_cam_imu"])
def test_kalibr_extrinsics_from_imu_poses_only(tmp_path, key):
    rig = rig_of("equidistant")
    a, b = imu_poses(rig)
    if key == "T_cam_imu":
        a, b = np.linalg.inv(a), np.linalg.inv(b)
    doc = {"cam0": kalibr_cam(rig.cam0, **{key: a.tolist()}),
           "cam1": kalibr_cam(rig.cam1, **{key: b.tolist()})}
    path = tmp_path / "imucam.yaml"
    path.write_text(yaml.safe_dump(doc))
    got = read_rig(path)
    np.testing.assert_allclose(got.rig.R, rig.R, atol=1e-12)
    np.testing.assert_allclose(got.rig.T, rig.T, atol=1e-9)
    assert got.notes == [f"extrinsics derived from cam0.{key} and cam1.{key} (the file has no "
                         "T_cn_cnm1 from cam0 to cam1)"]
    del doc["cam1"][key]
    path.write_text(yaml.safe_dump(doc))
    with pytest.raises(CalibrationError, match=r"cam1.T_cn_cnm1: missing, and cam0 / cam1 lack "
                                               r"T_cam_imu or T_imu_cam .*\(read as Kalibr "
                                               r"camchain\)"):
        load_rig(path)


def test_kalibr_chain_and_imu_poses_are_cross_checked(tmp_path):
    rig = rig_of()
    a, b = imu_poses(rig)
    M = np.eye(4)
    M[:3, :3], M[:3, 3] = rig.R, rig.T / 1000.0 + [0.002, 0, 0]  # chain 2 mm off the IMU poses
    doc = {"cam0": kalibr_cam(rig.cam0, T_imu_cam=a.tolist()),
           "cam1": kalibr_cam(rig.cam1, T_imu_cam=b.tolist(), T_cn_cnm1=M.tolist())}
    (tmp_path / "c.yaml").write_text(yaml.safe_dump(doc))
    got = read_rig(tmp_path / "c.yaml")
    np.testing.assert_allclose(got.rig.T, rig.T + [2, 0, 0], atol=1e-9)  # the chain wins
    assert got.notes == ["extrinsics from the T_cn_cnm1 chain; the two cameras' T_imu_cam give "
                         "a translation 2.000 mm away"]


# --------------------------------------------------------------------------- OpenCV

def write_cv(path, entries):
    fs = cv2.FileStorage(str(path), cv2.FILE_STORAGE_WRITE)
    for k, v in entries.items():
        fs.write(k, v)
    fs.release()


def cv_intrinsics(rig):
    return {"K1": np.array(rig.cam0.K), "D1": rig.cam0.cv_dist.reshape(1, 5),
            "K2": np.array(rig.cam1.K), "D2": rig.cam1.cv_dist.reshape(1, 5)}


def test_opencv_without_image_size_takes_the_option(tmp_path):
    rig = rig_of()
    path = tmp_path / "stereo.yml"
    write_cv(path, {**cv_intrinsics(rig), "R": np.array(rig.R), "T": rig.T.reshape(3, 1)})
    with pytest.raises(CalibrationError, match=r"stereo.yml: image_width/image_height: missing "
                                               r".*pass --resolution WxH.*\(read as OpenCV "
                                               r"FileStorage\)"):
        load_rig(path)
    got = read_rig(path, resolution=(640, 480))
    assert got.rig.cam0.resolution == got.rig.cam1.resolution == (640, 480)
    assert "image size 640x480 from --resolution (the file has none)" in got.notes
    write_cv(path, {**cv_intrinsics(rig), "R": np.array(rig.R), "T": rig.T.reshape(3, 1),
                    "image_width": 640, "image_height": 480})
    with pytest.raises(CalibrationError, match="cam0.resolution: the file says 640x480, "
                                               "--resolution says 320x240"):
        load_rig(path, resolution=(320, 240))


def test_opencv_intrinsics_and_extrinsics_pair(tmp_path):
    rig = rig_of()
    intr, extr = tmp_path / "cam_intrinsics.yml", tmp_path / "cam_extrinsics.yml"
    write_cv(intr, {**cv_intrinsics(rig), "image_width": 640, "image_height": 480,
                    "square_size": 0.025})
    write_cv(extr, {"R": np.array(rig.R), "T": (rig.T / 1000).reshape(3, 1)})
    got = read_rig((intr, extr))
    np.testing.assert_allclose(got.rig.T, rig.T, atol=1e-9)
    assert got.files == (intr, extr)
    assert any("square_size 0.025 (cam_intrinsics.yml) is in m" in n for n in got.notes)
    assert read_rig([extr, intr]).rig.T.tolist() == got.rig.T.tolist()  # either order
    with pytest.raises(CalibrationError, match=r"cam_intrinsics.yml: R: missing; this looks like "
                                               r"an intrinsics-only file.*cam_extrinsics.yml"):
        load_rig(intr)
    # A key both files hold must agree.
    write_cv(extr, {"R": np.array(rig.R), "T": (rig.T / 1000).reshape(3, 1),
                    "K1": np.array(rig.cam1.K)})
    with pytest.raises(CalibrationError, match=r"cam_extrinsics.yml: K1: differs from .*"
                                               r"cam_intrinsics.yml's K1"):
        load_rig((intr, extr))


# --------------------------------------------------------------------------- basalt

def quaternion_pose(rng):
    q = rng.normal(size=4)
    q /= np.linalg.norm(q)
    w, v = q[0], q[1:]
    angle = 2 * np.arccos(np.clip(w, -1, 1))  # axis-angle, so the matrix comes from cv2
    R = cv2.Rodrigues(v / np.linalg.norm(v) * angle)[0]
    t = rng.uniform(-0.1, 0.1, 3)
    node = {"px": t[0], "py": t[1], "pz": t[2], "qx": v[0], "qy": v[1], "qz": v[2], "qw": w}
    M = np.eye(4)
    M[:3, :3], M[:3, 3] = R, t
    return node, M


def basalt_doc(n=4, seed=0):
    rng = np.random.default_rng(seed)
    poses, mats, intr, res = [], [], [], []
    for k in range(n):
        node, M = quaternion_pose(rng)
        poses.append(node)
        mats.append(M)
        intr.append({"camera_type": "kb4", "intrinsics": {
            "fx": 700.0 + k, "fy": 701.0 + k, "cx": 639.5, "cy": 359.5,
            "k1": 0.01 * k, "k2": -0.002, "k3": 0.001, "k4": -0.0005}})
        res.append([1280, 720])
    return {"value0": {"T_imu_cam": poses, "intrinsics": intr, "resolution": res,
                       "cam_time_offset_ns": 0}}, mats


def test_basalt_pair_by_index(tmp_path):
    doc, mats = basalt_doc()
    path = tmp_path / "calib.json"
    path.write_text(json.dumps(doc))
    assert detect_format(path) == "basalt"
    with pytest.raises(CalibrationError, match=r"4 cameras \(0: 1280x720 kb4.*--cameras I,J"):
        load_rig(path)
    got = read_rig(path, cameras=(2, 3))
    ref = np.linalg.inv(mats[3]) @ mats[2]
    np.testing.assert_allclose(got.rig.R, ref[:3, :3], atol=1e-12)
    np.testing.assert_allclose(got.rig.T, ref[:3, 3] * 1000, atol=1e-9)
    assert got.rig.cam0.model == "equidistant" and got.rig.cam0.fx == 702.0
    assert got.rig.cam1.dist.tolist() == [0.03, -0.002, 0.001, -0.0005]
    doc["value0"]["intrinsics"][3]["camera_type"] = "ds"
    path.write_text(json.dumps(doc))
    with pytest.raises(CalibrationError, match=r"value0.intrinsics\[3\].camera_type: unsupported "
                                               r"camera type 'ds'.*\(read as basalt"):
        load_rig(path, cameras=(2, 3))
    with pytest.raises(CalibrationError, match="camera 7 asked for, the file has 4"):
        load_rig(path, cameras=(0, 7))


# --------------------------------------------------------------------------- ROS

@pytest.mark.parametrize("left, right", [("cam_left_ros.yaml", "cam_right_ros.yaml"),
                                         ("rig_left.yaml", "rig_right.yaml"),
                                         ("left.yaml", "right.yaml"),
                                         ("Left-cam.yml", "Right-cam.yml")])
def test_ros_pair_names(tmp_path, left, right):
    assert ros_paths(tmp_path / left) == (tmp_path / left, tmp_path / right)
    assert ros_paths(tmp_path / right) == (tmp_path / left, tmp_path / right)


def test_ros_pair_under_its_usual_names(tmp_path):
    from calibration import save_rig

    rig = rig_of()
    folder = tmp_path / "ros"
    save_rig(rig, str(folder) + "/", "ros")
    (folder / "left.yaml").rename(folder / "camchain-imucam-flying_left_ros.yaml")
    (folder / "right.yaml").rename(folder / "camchain-imucam-flying_right_ros.yaml")
    for where in (folder, folder / "camchain-imucam-flying_right_ros.yaml"):
        np.testing.assert_allclose(load_rig(where).T, rig.T, atol=1e-6)
    explicit = read_rig((folder / "camchain-imucam-flying_left_ros.yaml",
                         folder / "camchain-imucam-flying_right_ros.yaml"))
    assert explicit.format == "ros"
    np.testing.assert_allclose(explicit.rig.T, rig.T, atol=1e-6)


def test_errors_name_the_format_tried(tmp_path):
    cam = {"intrinsics": [1, 1, 0, 0], "resolution": [4, 4]}
    (tmp_path / "k.yaml").write_text(yaml.safe_dump({"cam0": cam, "cam1": cam}))
    with pytest.raises(CalibrationError) as e:
        load_rig(tmp_path / "k.yaml")
    assert e.value.format == "Kalibr camchain"
    assert str(e.value).endswith("(read as Kalibr camchain)")
    assert e.value.field == "cam0.distortion_model"
    import pickle
    again = pickle.loads(pickle.dumps(e.value))
    assert str(again) == str(e.value) and again.field == e.value.field
