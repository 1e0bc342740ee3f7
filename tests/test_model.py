"""The EgoEV-HandPose reference model: shapes, gradients, determinism, configs, counts."""
import ast
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch

from model import ConfigError, config_from_dict, create_model, load_config
from model.bench import forward_backward, stereo_batch
from model.blocks import AxialSSM, BlazeBlock, DiagonalSSMKernel
from model.classifier import FRAME_FEATURES, frame_features, normalize_keypoints
from model.complexity import PAPER, complexity_report, count_parameters
from model.geometry import project_stereo
from model.keypoint_bev import sample_views

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def tiny():
    return create_model("tiny", seed=0)


def test_output_shapes(tiny):
    cfg = tiny.cfg
    h, w, n = cfg.input.height, cfg.input.width, cfg.refiner.iterations
    tiny.eval()
    with torch.no_grad():
        out = tiny(*stereo_batch(cfg, batch=3))
        logits = tiny.classify(torch.randn(3, 5, 2, 42, 2) * 20 + 40, torch.rand(3, 5, 2, 42))
    expected = {
        "heatmaps": (3, 2, 42, h // 4, w // 4),
        "mask_logits": (3, 2, 1, h // 4, w // 4),
        "features": (3, 2, cfg.backbone.feature_channels, h // 4, w // 4),
        "keypoints_2d": (3, 2, 42, 2),
        "confidence": (3, 2, 42),
        "joints_3d_init": (3, 42, 3),
        "joints_3d_iters": (3, n, 42, 3),
        "keypoints_2d_iters": (3, n, 2, 42, 2),
        "joints_3d": (3, 42, 3),
        "keypoints_2d_refined": (3, 2, 42, 2),
        "gate_buffer": (6, 2, h, w),
        "gate_mask": (6, 1, h // 4, w // 4),
    }
    assert {k: tuple(v.shape) for k, v in out.items()} == expected
    assert logits.shape == (3, 38)
    assert all(torch.isfinite(v).all() for v in out.values())


def test_the_gate_state_carries_the_previous_lnes_as_training_shows_it(tiny):
    """Training feeds the gate the previous frame's LNES; the next call's buffer must be
    that, not the gated sum, and a previous mask of zeros lets only half of it through."""
    tiny.eval()
    lnes, K, dist, R, T = stereo_batch(tiny.cfg)
    with torch.no_grad():
        first = tiny(lnes, K, dist, R, T)
        views = lnes.flatten(0, 1)
        assert torch.equal(first["gate_buffer"], views)
        gated = tiny.backbone.gate(views, views, torch.zeros_like(first["gate_mask"]))
    expected = 1.5 * views
    assert torch.allclose(gated, torch.where(expected > tiny.backbone.gate.floor, expected, torch.zeros_like(expected)))


def test_iterations_are_returned_and_consistent(tiny):
    tiny.eval()
    lnes, K, dist, R, T = stereo_batch(tiny.cfg)
    with torch.no_grad():
        out = tiny(lnes, K, dist, R, T)
    assert torch.equal(out["joints_3d_iters"][:, -1], out["joints_3d"])
    for k in range(tiny.cfg.refiner.iterations):
        reproj = project_stereo(out["joints_3d_iters"][:, k], K, dist, R, T)
        torch.testing.assert_close(out["keypoints_2d_iters"][:, k], reproj)
    # Each iteration moves the pose: the residual head is live, not a pass-through.
    steps = (out["joints_3d_iters"] - torch.cat([out["joints_3d_init"][:, None], out["joints_3d_iters"][:, :-1]], 1))
    assert (steps.abs().amax(dim=(0, 2, 3)) > 0).all()


def test_gradients_reach_every_parameter():
    model = create_model("tiny", seed=1).train()
    lnes, K, dist, R, T = stereo_batch(model.cfg)
    # The gate only sees gradient once it has a previous mask and buffer: run two frames.
    first = model(lnes, K, dist, R, T)
    inputs = (torch.rand_like(lnes), K, dist, R, T, first["gate_buffer"], first["gate_mask"])
    forward_backward(model, inputs)
    dead = [name for name, p in model.named_parameters() if p.grad is None or not p.grad.abs().sum() > 0]
    assert dead == []


def test_same_seed_same_output():
    inputs = stereo_batch(load_config("tiny"))
    outs = []
    for _ in range(2):
        model = create_model("tiny", seed=7).eval()
        with torch.no_grad():
            outs.append(model(*inputs)["joints_3d"])
    assert torch.equal(outs[0], outs[1])
    other = create_model("tiny", seed=8).eval()
    with torch.no_grad():
        assert not torch.equal(outs[0], other(*inputs)["joints_3d"])


def test_paper_config_parameter_counts_within_5_percent():
    model = create_model("paper", seed=0)
    assert model.cfg.input.width == 1280 and model.cfg.input.height == 720
    for module, key in ((model.backbone, "egoblaze_per_view"), (model.refiner, "keypoint_bev")):
        count = count_parameters(module) / 1e6
        assert abs(count - PAPER[key][0]) / PAPER[key][0] < 0.05, (key, count)


@pytest.mark.parametrize("data, key", [
    ({"backbone": {"stage_chanels": [8, 16]}}, "backbone.stage_chanels"),
    ({"refiner": {"dim": "wide"}}, "refiner.dim"),
    ({"refiner": {"iterations": 2.5}}, "refiner.iterations"),
    ({"input": {"height": True}}, "input.height"),
    ({"backbone": {"stage_channels": [8, "x", 16, 32]}}, "backbone.stage_channels[1]"),
    ({"colour": "red"}, "colour"),
])
def test_bad_config_names_the_key(data, key):
    with pytest.raises(ConfigError, match=key.replace("[", r"\[").replace("]", r"\]")):
        config_from_dict(data)


def test_config_file_error_names_the_file(tmp_path):
    path = tmp_path / "mine.yaml"
    path.write_text("name: mine\nclassifier: {layers: three}\n")
    with pytest.raises(ConfigError, match=r"mine\.yaml.*classifier\.layers"):
        load_config(path)
    with pytest.raises(ConfigError, match="available"):
        load_config("enormous")


def test_inconsistent_config_is_rejected():
    with pytest.raises(ConfigError, match="backbone.stage_blocks"):
        config_from_dict({"backbone": {"stage_channels": [8, 16, 24], "stage_blocks": [1, 1]}})


def test_config_round_trips_through_dict():
    cfg = load_config("small")
    assert config_from_dict(cfg.to_dict()) == cfg


def test_ssm_kernel_equals_the_recurrence():
    torch.manual_seed(0)
    kernel = DiagonalSSMKernel(channels=3, state=4, directions=1)
    length = 9
    k = kernel(torch.arange(length))[0]  # (C, L)
    x = torch.randn(3, length)
    a = -torch.exp(kernel.log_a[0])
    dt_a = torch.exp(kernel.log_dt[0]) * a
    b_bar = (torch.exp(dt_a) - 1) / a * kernel.b[0]
    state, ys = torch.zeros(3, 4), []
    for t in range(length):  # the sequential scan the convolution replaces
        state = torch.exp(dt_a) * state + b_bar * x[:, t:t + 1]
        ys.append((state * kernel.c[0]).sum(-1))
    scan = torch.stack(ys, -1)
    conv = torch.stack([sum(k[:, l] * x[:, t - l] for l in range(t + 1)) for t in range(length)], -1)
    torch.testing.assert_close(conv, scan, atol=1e-5, rtol=1e-5)


def test_axial_ssm_is_a_bidirectional_scan():
    torch.manual_seed(0)
    ssm = AxialSSM(channels=2, state=3, axis="w")
    x = torch.randn(1, 2, 3, 6)
    with torch.no_grad():
        y = ssm(x)
        k = ssm.kernel(torch.arange(6))
    # Reference: y[t] = sum_{s<=t} Kf[t-s] x[s] + sum_{s>t} Kb[s-t] x[s] + D x[t].
    ref = torch.zeros_like(x)
    for t in range(6):
        for s in range(6):
            tap = k[0][:, t - s] if s <= t else k[1][:, s - t]
            ref[..., t] += tap[None, :, None] * x[..., s]
    ref += ssm.skip[None, :, None, None] * x
    torch.testing.assert_close(y, ref, atol=1e-5, rtol=1e-5)
    # The H axis is the W axis of the transposed map.
    ssm_h = AxialSSM(channels=2, state=3, axis="h")
    ssm_h.load_state_dict(ssm.state_dict())
    with torch.no_grad():
        torch.testing.assert_close(ssm_h(x.transpose(2, 3)), y.transpose(2, 3))


@pytest.mark.parametrize("size", [(7, 9), (8, 8), (45, 80)])
def test_blaze_block_stride2_handles_odd_sizes(size):
    block = BlazeBlock(4, 6, kernel_size=5, stride=2)
    out = block(torch.randn(1, 4, *size))
    assert out.shape == (1, 6, -(-size[0] // 2), -(-size[1] // 2))


def test_projection_after_sampling_equals_paper_order():
    """The refiner projects features after sampling; for points inside the map that
    equals the paper's 1x1 conv on the full map followed by sampling."""
    torch.manual_seed(0)
    feats = torch.randn(1, 2, 5, 12, 16)
    linear = torch.nn.Linear(5, 7)
    uv = torch.rand(1, 2, 10, 2) * torch.tensor([60.0, 44.0]) + 1.5  # image 64 x 48, stride 4
    ours = linear(sample_views(feats, uv, (48, 64)))
    conv_maps = torch.einsum("bvchw,dc->bvdhw", feats, linear.weight) + linear.bias[:, None, None]
    theirs = sample_views(conv_maps, uv, (48, 64))
    torch.testing.assert_close(ours, theirs, atol=1e-5, rtol=1e-5)


def test_sampling_reads_the_pixel_at_its_coordinates():
    feats = torch.zeros(1, 2, 1, 12, 16)
    feats[0, 1, 0, 5, 9] = 1.0
    # Feature pixel (row 5, col 9) at stride 4 covers image px 36..39 x 20..23, centre (37.5, 21.5).
    uv = torch.tensor([37.5, 21.5]).expand(1, 2, 1, 2)
    got = sample_views(feats, uv, (48, 64))
    assert got[0, 1, 0, 0].item() == pytest.approx(1.0)
    assert got[0, 0, 0, 0].item() == 0.0


def test_normalize_keypoints_is_wrist_centred_and_palm_scaled():
    torch.manual_seed(0)
    kp = torch.randn(4, 3, 2, 42, 2) * 30 + 100
    v = normalize_keypoints(kp)
    assert v.shape == (4, 3, 168)
    hands = v.reshape(4, 3, 2, 2, 21, 2)
    assert hands[..., 0, :].abs().max() < 1e-6
    torch.testing.assert_close(hands[..., 9, :].norm(dim=-1), torch.ones(4, 3, 2, 2), atol=1e-4, rtol=0)
    # Translation and scale of the image do not change the vector.
    torch.testing.assert_close(normalize_keypoints(kp * 2.5 + 7.0), v, atol=1e-4, rtol=1e-4)
    with pytest.raises(ValueError, match="keypoints"):
        normalize_keypoints(torch.zeros(2, 21, 2))


def test_frame_features_place_the_hands():
    """Hand placement values worked out by hand; the numpy copy the runtime uses agrees."""
    import hands

    rng = np.random.default_rng(0)
    kp = rng.uniform(0, 300, (2, 42, 2)).astype(np.float32)
    kp[:, 0], kp[:, 9] = (100, 50), (100, 40)    # left: wrist, middle MCP -> palm 10 px
    kp[:, 21], kp[:, 30] = (200, 50), (200, 30)  # right: palm 20 px
    conf = rng.uniform(0, 1, (2, 42)).astype(np.float32)
    f = frame_features(torch.from_numpy(kp), torch.from_numpy(conf), 320, 180).numpy()
    assert f.shape == (FRAME_FEATURES,) == (188,)
    np.testing.assert_allclose(f[:168], normalize_keypoints(torch.from_numpy(kp)).numpy())
    wrists = [(100 - 160) / 320, (50 - 90) / 320, (200 - 160) / 320, (50 - 90) / 320]
    np.testing.assert_allclose(f[168:176], wrists * 2, atol=1e-6)
    np.testing.assert_allclose(f[176:180], [100 / 15 / 5, 0.0] * 2, atol=1e-5)
    np.testing.assert_allclose(f[180:184], np.log([10 / 320 + 1e-4, 20 / 320 + 1e-4] * 2), atol=1e-5)
    np.testing.assert_allclose(f[184:188], conf.reshape(2, 2, 21).mean(-1).ravel(), atol=1e-6)
    batch = rng.uniform(0, 300, (5, 3, 2, 42, 2)).astype(np.float32)
    bconf = rng.uniform(0, 1, (5, 3, 2, 42)).astype(np.float32)
    np.testing.assert_allclose(hands.frame_features(batch, bconf, 320, 180),
                               frame_features(torch.from_numpy(batch), torch.from_numpy(bconf), 320, 180).numpy(),
                               rtol=1e-5, atol=1e-5)
    with pytest.raises(ValueError, match="confidence"):
        frame_features(torch.from_numpy(kp), torch.from_numpy(conf[:, :21]), 320, 180)
    with pytest.raises(ValueError, match="confidence"):
        hands.frame_features(kp, conf[None], 320, 180)


def test_classifier_rejects_a_wrong_frame_vector(tiny):
    with pytest.raises(ValueError, match=str(FRAME_FEATURES)):
        tiny.classifier(torch.zeros(1, 4, 84))
    with pytest.raises(ValueError, match="max_frames"):
        tiny.classifier(torch.zeros(1, tiny.cfg.classifier.max_frames + 1, FRAME_FEATURES))


def test_forward_rejects_wrong_input_size(tiny):
    lnes, K, dist, R, T = stereo_batch(tiny.cfg)
    with pytest.raises(ValueError, match="lnes"):
        tiny(lnes[..., :-4], K, dist, R, T)


def test_backbone_exports_exactly_to_onnx(tmp_path):
    ort = pytest.importorskip("onnxruntime")
    backbone = create_model("tiny", seed=0).backbone.eval()
    h, w = 64, 96
    lnes, buffer, mask = torch.rand(2, 2, h, w), torch.rand(2, 2, h, w), torch.rand(2, 1, h // 4, w // 4)

    class Wrapped(torch.nn.Module):
        def __init__(self, m):
            super().__init__()
            self.m = m

        def forward(self, lnes, buffer, mask):
            out = self.m(lnes, buffer, mask)
            return out["heatmaps"], out["features"], out["gate_mask"]

    path = tmp_path / "backbone.onnx"
    torch.onnx.export(Wrapped(backbone).eval(), (lnes, buffer, mask), str(path), opset_version=17, dynamo=False,
                      input_names=["lnes", "buffer", "mask"])
    session = ort.InferenceSession(str(path), providers=["CPUExecutionProvider"])
    got = session.run(None, {"lnes": lnes.numpy(), "buffer": buffer.numpy(), "mask": mask.numpy()})
    with torch.no_grad():
        want = Wrapped(backbone)(lnes, buffer, mask)
    for g, w_ in zip(got, want):
        np.testing.assert_allclose(g, w_.numpy(), atol=1e-4, rtol=1e-4)
    import onnx
    ops = {n.op_type for n in onnx.load(str(path)).graph.node}
    assert not ops & {"Loop", "Scan", "If"}


def test_complexity_cli_json():
    out = subprocess.run([sys.executable, "-m", "model", "complexity", "--config", "tiny", "--json", "--frames", "8"],
                         cwd=ROOT, capture_output=True, text=True, check=True)
    report = json.loads(out.stdout)
    assert set(report["modules"]) == set(PAPER)
    mods = report["modules"]
    assert mods["egoblaze_stereo"]["macs"] == 2 * mods["egoblaze_per_view"]["macs"]
    assert mods["total"]["params"] == sum(mods[k]["params"] for k in ("egoblaze_per_view", "keypoint_bev", "classifier"))
    assert all(m["flops"] == 2 * m["macs"] > 0 for m in mods.values())
    assert any("paper" in note for note in report["notes"])


def test_complexity_counts_a_known_layer():
    model = create_model("tiny", seed=0)
    report = complexity_report(model, frames=4)
    c = model.cfg.classifier
    # Embedding alone is T * 188 * D MACs; the whole classifier must count at least that.
    assert report["modules"]["classifier"]["macs"] >= 4 * FRAME_FEATURES * c.dim
    assert report["modules"]["classifier"]["params"] == count_parameters(model.classifier)


def _imported_modules(path: Path) -> set[str]:
    tree = ast.parse(path.read_text())
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names |= {a.name.split(".")[0] for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            names.add(node.module.split(".")[0])
    return names


def test_model_imports_no_runtime_code():
    for path in (ROOT / "model").glob("*.py"):
        assert not _imported_modules(path) & {"runtime", "export", "quantize"}, path
    code = "import sys, model; print(sorted(m for m in ('runtime', 'export', 'quantize') if m in sys.modules))"
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"
