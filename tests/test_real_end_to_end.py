"""A bundle exported with a real stereo calibration (DSEC's event pair) runs on real
recordings (a Prophesee Gen3 VGA camera's EVT 2.0 files) at sensor resolution. Skips
where ../shared/data is absent."""
import json
import subprocess
import sys
from pathlib import Path

import pytest

import calibration
import events

ROOT = Path(__file__).resolve().parents[1]
SHARED = ROOT.parent / "shared" / "data"
DSEC = SHARED / "dsec" / "cam_to_cam.yaml"
EVT2 = SHARED / "real" / "events" / "faery_evt2.raw"

pytestmark = pytest.mark.skipif(not (DSEC.is_file() and EVT2.is_file()), reason="../shared/data is absent")


@pytest.fixture(scope="module")
def dsec_bundle(tmp_path_factory):
    from export.bundle import write_bundle
    from model import create_model

    rig = calibration.load_rig(DSEC)
    out = tmp_path_factory.mktemp("real") / "dsec_tiny"
    write_bundle(create_model("tiny", seed=0).eval(), rig, out, samples=2, log=lambda *_: None)
    return out, rig


def _run(*args):
    return subprocess.run([sys.executable, "-m", "runtime", "run", *map(str, args), "--quiet"], cwd=ROOT,
                          capture_output=True, text=True, timeout=300)


def test_real_recording_through_a_real_calibration(dsec_bundle, tmp_path):
    bundle, rig = dsec_bundle
    assert tuple(rig.cam0.resolution) == (640, 480)
    with events.EventReader(EVT2) as r:  # the header names the camera, not its size
        assert (r.width, r.height) == (640, 480) and r.resolution_source.kind == "sensor"
    out = tmp_path / "poses.jsonl"
    # One real recording for both views: the runtime warns that the 3D joints mean nothing.
    result = _run("--bundle", bundle, "--left", EVT2, "--right", EVT2, "--force", "--out", out, "--rate", "200")
    assert "are the same file" in result.stderr
    assert result.returncode == 0, result.stderr[-2000:]
    summary = json.loads(result.stdout)
    lines = [json.loads(line) for line in out.read_text().splitlines()]
    assert summary["frames"] == len(lines) > 10
    assert summary["events"] == [521_252, 521_252]  # every event of the file, both views
    # 2D joints come back in sensor px of the 640 x 480 cameras, not the model's 96 x 64
    model_tier = [r for r in lines if r["tier"] != "TRACK"]
    assert model_tier and max(v for r in model_tier for view in r["keypoints_2d"] for j in view
                              for v in j if v is not None) > 96


def test_a_recording_of_another_sensor_size_is_refused_or_rescaled_on_request(dsec_bundle, tmp_path):
    """The same real events against a 1280 x 720 calibration: refused naming both sizes,
    mapped onto the calibrated sensor with --rescale-events."""
    from export.bundle import write_bundle
    from model import create_model

    rig = calibration.load_rig(DSEC)
    hd = rig.scaled(1280, 960)
    bundle = tmp_path / "hd"
    write_bundle(create_model("tiny", seed=0).eval(), hd, bundle, samples=2, log=lambda *_: None)
    refused = _run("--bundle", bundle, "--left", EVT2, "--right", EVT2, "--force")
    assert refused.returncode == 2
    assert "640x480 (from the sensor table" in refused.stderr and "calibration is 1280x960" in refused.stderr
    rescaled = _run("--bundle", bundle, "--left", EVT2, "--right", EVT2, "--force", "--rescale-events", "--rate", "200")
    assert rescaled.returncode == 0, rescaled.stderr[-2000:]
    assert json.loads(rescaled.stdout)["frames"] > 10
