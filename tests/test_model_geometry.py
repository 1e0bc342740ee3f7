"""Tests for model/geometry.py against OpenCV, autograd and ONNX Runtime."""
import cv2
import numpy as np
import onnx
import onnxruntime as ort
import pytest
import torch
import torch.nn.functional as F

from model import geometry as G

J = 21


def rand_K(rng, B):
    K = np.zeros((B, 3, 3))
    K[:, 0, 0] = rng.uniform(450, 900, B)
    K[:, 1, 1] = K[:, 0, 0] * rng.uniform(0.98, 1.02, B)
    K[:, 0, 2], K[:, 1, 2], K[:, 2, 2] = rng.uniform(600, 680, B), rng.uniform(330, 390, B), 1.0
    return K


def rand_dist(rng, B):
    lo = np.array([-0.3, -0.1, -1e-3, -1e-3, -0.05])
    return rng.uniform(lo, -lo, (B, 5))


def rand_rig(rng, B):
    R = np.stack([cv2.Rodrigues(rng.normal(size=3) * 0.05)[0] for _ in range(B)])
    T = np.stack([[-rng.uniform(60, 80), 0.0, 0.0] for _ in range(B)]) + rng.normal(size=(B, 3)) * 2
    return R, T


def rand_points(rng, B, n=J):
    z = rng.uniform(200, 800, (B, n))
    xy = rng.uniform(-0.45, 0.45, (B, n, 2)) * z[..., None]
    return np.concatenate([xy, z[..., None]], -1)


def cv_project(X, K, d, R=np.eye(3), T=np.zeros(3)):
    uv, _ = cv2.projectPoints(X.reshape(-1, 1, 3), cv2.Rodrigues(R)[0], T.astype(np.float64), K, d)
    return uv.reshape(-1, 2)


def t(a, dtype=torch.float64):
    return torch.as_tensor(np.asarray(a), dtype=dtype)


@pytest.mark.parametrize("dtype,tol", [(torch.float64, 1e-6), (torch.float32, 2e-3)])
def test_project_points_matches_opencv(dtype, tol):
    rng = np.random.default_rng(0)
    B = 4
    X, K, d = rand_points(rng, B), rand_K(rng, B), rand_dist(rng, B)
    uv = G.project_points(t(X, dtype), t(K, dtype), t(d, dtype)).double().numpy()
    ref = np.stack([cv_project(X[b], K[b], d[b]) for b in range(B)])
    assert np.abs(uv - ref).max() < tol


def test_project_points_behind_camera_finite_and_leading_dims():
    pts = torch.tensor([[[0.0, 0.0, 0.0], [10.0, 5.0, -100.0], [1.0, 2.0, 500.0]]])
    K = torch.tensor([[[600.0, 0, 320], [0, 600, 240], [0, 0, 1]]])
    assert torch.isfinite(G.project_points(pts, K, torch.full((1, 5), 0.01))).all()
    many = G.project_points(pts.expand(2, 3, 3, 3), K.expand(2, 3, 3, 3), None)
    assert many.shape == (2, 3, 3, 2) and torch.allclose(many[1, 2], G.project_points(pts, K)[0])


def test_project_stereo_matches_opencv():
    rng = np.random.default_rng(1)
    B = 3
    X, R, T = rand_points(rng, B), *rand_rig(rng, B)
    K, d = rand_K(rng, 2 * B).reshape(B, 2, 3, 3), rand_dist(rng, 2 * B).reshape(B, 2, 5)
    uv = G.project_stereo(t(X), t(K), t(d), t(R), t(T)).numpy()
    assert uv.shape == (B, 2, J, 2)
    for b in range(B):
        assert np.abs(uv[b, 0] - cv_project(X[b], K[b, 0], d[b, 0])).max() < 1e-6
        assert np.abs(uv[b, 1] - cv_project(X[b], K[b, 1], d[b, 1], R[b], T[b])).max() < 1e-6


@pytest.mark.parametrize("iterations", [5, 10])
def test_undistort_points_matches_opencv(iterations):
    rng = np.random.default_rng(2)
    B = 4
    X, K, d = rand_points(rng, B), rand_K(rng, B), rand_dist(rng, B)
    uv = np.stack([cv_project(X[b], K[b], d[b]) for b in range(B)])
    xy = G.undistort_points(t(uv), t(K), t(d), iterations).numpy()
    crit = (cv2.TERM_CRITERIA_COUNT, iterations, 0.0)
    for b in range(B):
        ref = cv2.undistortPoints(uv[b].reshape(-1, 1, 2), K[b], d[b], criteria=crit).reshape(-1, 2)
        assert np.abs(xy[b] - ref).max() * K[b, 0, 0] < 1e-3  # px equivalent
    if iterations == 10:  # and it actually inverts the distortion for moderate coefficients
        assert np.abs(xy - X[..., :2] / X[..., 2:]).max() * K[:, 0, 0].max() < 1e-2


def _stereo_case(rng, B, noise_px=0.0):
    X, R, T = rand_points(rng, B), *rand_rig(rng, B)
    f = 600.0
    x0 = X[..., :2] / X[..., 2:]
    X1 = np.einsum("bij,bnj->bni", R, X) + T[:, None]
    x1 = X1[..., :2] / X1[..., 2:]
    x0 = x0 + rng.normal(size=x0.shape) * noise_px / f
    x1 = x1 + rng.normal(size=x1.shape) * noise_px / f
    return X, R, T, x0, x1


def test_triangulate_exact_recovery_noise_free():
    rng = np.random.default_rng(3)
    X, R, T, x0, x1 = _stereo_case(rng, 8)
    w = torch.rand(8, J, dtype=torch.float64) + 0.5
    Xt = G.triangulate_weighted(t(x0), t(x1), w, w.flip(-1), t(R), t(T))
    assert (Xt.numpy() - X).__abs__().max() < 1e-3  # includes the Tikhonov bias


def test_triangulate_matches_opencv_dlt_with_noise():
    rng = np.random.default_rng(4)
    B = 20
    X, R, T, x0, x1 = _stereo_case(rng, B, noise_px=0.5)
    ones = torch.ones(B, J, dtype=torch.float64)
    Xt = G.triangulate_weighted(t(x0), t(x1), ones, ones, t(R), t(T)).numpy()
    P0 = np.hstack([np.eye(3), np.zeros((3, 1))])
    ref = np.stack([cv2.triangulatePoints(P0, np.hstack([R[b], T[b][:, None]]), x0[b].T, x1[b].T)
                    for b in range(B)])
    ref = (ref[:, :3] / ref[:, 3:]).transpose(0, 2, 1)
    diff = np.linalg.norm(Xt - ref, axis=-1)
    err_me, err_cv = np.linalg.norm(Xt - X, axis=-1), np.linalg.norm(ref - X, axis=-1)
    # two algebraic estimators (inhomogeneous normal equations vs homogeneous SVD): they agree
    # far below the noise-induced error (mean ~4 mm, up to ~40 mm at 800 mm depth)
    assert np.median(diff) < 0.05 and diff.mean() < 0.1 and diff.max() < 2.0
    assert abs(err_me.mean() - err_cv.mean()) < 0.02 * err_cv.mean()


def test_triangulate_confidence_weighting_direction():
    rng = np.random.default_rng(5)
    B = 4
    X, R, T = rand_points(rng, B), *rand_rig(rng, B)
    K = np.broadcast_to(rand_K(rng, 1), (B, 2, 3, 3)).copy()
    uv = G.project_stereo(t(X), t(K), None, t(R), t(T))
    uv = uv + torch.randn_like(uv) * 3.0  # inconsistent observations: the weights must pick
    xy0 = G.undistort_points(uv[:, 0], t(K[:, 0]), None)
    xy1 = G.undistort_points(uv[:, 1], t(K[:, 1]), None)

    def err(w0, w1):
        ones = torch.ones(B, J, dtype=torch.float64)
        P = G.triangulate_weighted(xy0, xy1, ones * w0, ones * w1, t(R), t(T))
        return G.reprojection_error(P, uv, t(K), None, t(R), t(T))  # (B, 2, J)

    eq, trust0, trust1 = err(1.0, 1.0), err(1.0, 1e-4), err(1e-4, 1.0)
    assert trust0[:, 0].max() < 0.01 and trust1[:, 1].max() < 0.01
    assert (trust0[:, 0] <= eq[:, 0] + 1e-9).all() and (trust0[:, 1] >= eq[:, 1] - 1e-9).all()
    assert (trust1[:, 1] <= eq[:, 1] + 1e-9).all() and (trust1[:, 0] >= eq[:, 0] - 1e-9).all()


def test_triangulate_degenerate_weights_finite():
    xy = torch.rand(1, 3, 2) * 0.1
    R, T = torch.eye(3)[None], torch.tensor([[-70.0, 0, 0]])
    for w0, w1 in ((0.0, 0.0), (1.0, 0.0), (0.0, 1.0)):
        X = G.triangulate_weighted(xy, xy, torch.full((1, 3), w0), torch.full((1, 3), w1), R, T)
        assert torch.isfinite(X).all()


def _gauss(H, W, u, v, sigma):
    ys, xs = torch.meshgrid(torch.arange(H, dtype=torch.float64), torch.arange(W, dtype=torch.float64),
                            indexing="ij")
    return -((xs - u) ** 2 + (ys - v) ** 2) / (2 * sigma**2)


def test_soft_argmax_subpixel_and_confidence():
    H, W = 48, 64
    uv_true = torch.tensor([[23.37, 17.81], [40.6, 30.15], [5.5, 9.25]], dtype=torch.float64)
    log_g = torch.stack([_gauss(H, W, u, v, 1.5) for u, v in uv_true])[None]
    uv, conf = G.soft_argmax_2d(log_g)  # softmax of a log-Gaussian = discrete Gaussian
    assert (uv[0] - uv_true).abs().max() < 0.05
    # MSE-style Gaussian heatmap (peak 1, sigma 3 px) with a small temperature
    g3 = torch.stack([_gauss(H, W, u, v, 3.0) for u, v in uv_true])[None].exp()
    uv, _ = G.soft_argmax_2d(g3, temperature=0.05)
    assert (uv[0] - uv_true).abs().max() < 0.05
    sig = [0.3, 0.7, 1.5, 3.0, 8.0]
    confs = torch.stack([G.soft_argmax_2d(_gauss(H, W, 20.2, 30.4, s)[None, None])[1][0, 0] for s in sig])
    flat = G.soft_argmax_2d(torch.zeros(1, 1, H, W))[1]
    assert confs[0] > 0.95 and flat.item() < 0.01 and (confs.diff() < 0).all() and (confs <= 1).all()
    assert abs(flat.item() - 9 / (H * W)) < 1e-6


def test_coordinate_mappings():
    uv = torch.rand(5, 2) * 100
    for s in (1, 4, 8):
        assert torch.allclose(G.image_to_heatmap_coords(G.heatmap_to_image_coords(uv, s), s), uv)
    # heatmap pixel 0 at stride 4 covers image pixels 0..3 -> centre 1.5
    assert G.heatmap_to_image_coords(torch.zeros(2), 4).tolist() == [1.5, 1.5]
    H, W = 12, 20  # grid_sample at pixel_to_grid(uv) reproduces a linear ramp exactly
    ys, xs = torch.meshgrid(torch.arange(H, dtype=torch.float64), torch.arange(W, dtype=torch.float64),
                            indexing="ij")
    img = (xs + 100 * ys)[None, None]
    pts = torch.rand(1, 1, 30, 2, dtype=torch.float64) * torch.tensor([W - 1.0, H - 1.0])
    s = F.grid_sample(img, G.pixel_to_grid(pts, W, H), align_corners=False)
    assert torch.allclose(s[0, 0, 0], pts[0, 0, :, 0] + 100 * pts[0, 0, :, 1])
    assert G.pixel_to_grid(torch.tensor([-0.5, -0.5]), W, H).tolist() == [-1.0, -1.0]


def test_gradcheck():
    rng = np.random.default_rng(6)
    X, K, d = rand_points(rng, 1, 3), rand_K(rng, 1), rand_dist(rng, 1)
    Xr = t(X).requires_grad_()
    Kr, dr = t(K).requires_grad_(), t(d).requires_grad_()
    assert torch.autograd.gradcheck(G.project_points, (Xr, Kr, dr))
    uv = G.project_points(t(X), t(K), t(d)).detach().requires_grad_()
    assert torch.autograd.gradcheck(lambda a, b, c: G.undistort_points(a, b, c, 5), (uv, Kr, dr))
    _, R, T, x0, x1 = _stereo_case(rng, 1)
    x0, x1 = t(x0[:, :3]).requires_grad_(), t(x1[:, :3]).requires_grad_()
    R, T = t(R).requires_grad_(), t(T).requires_grad_()
    w0, w1 = ((torch.rand(1, 3, dtype=torch.float64) + 0.5).requires_grad_() for _ in range(2))
    assert torch.autograd.gradcheck(G.triangulate_weighted, (x0, x1, w0, w1, R, T))
    hm = (torch.randn(1, 2, 5, 6, dtype=torch.float64) * 2).requires_grad_()
    assert torch.autograd.gradcheck(lambda h: G.soft_argmax_2d(h, 0.7), (hm,))


class _Lift(torch.nn.Module):
    def forward(self, uv, conf, K, dist, R, T):
        P = G.triangulate_pixels(uv, conf, K, dist, R, T)
        return P, G.project_stereo(P, K, dist, R, T)


ALLOWED_OPS = {"Add", "Sub", "Mul", "Div", "Neg", "Abs", "Sqrt", "Pow", "Clip", "Max", "Min", "MatMul",
               "Reshape", "Transpose", "Unsqueeze", "Squeeze", "Concat", "Gather", "Slice", "Shape",
               "Constant", "ConstantOfShape", "Expand", "Identity", "Cast", "ReduceSum", "Split",
               "Where", "Equal", "Range", "EyeLike", "Reciprocal"}


def test_onnx_export_matches_torch(tmp_path):
    rng = np.random.default_rng(7)
    B = 2
    X, R, T = rand_points(rng, B), *rand_rig(rng, B)
    K, d = rand_K(rng, 2 * B).reshape(B, 2, 3, 3), rand_dist(rng, 2 * B).reshape(B, 2, 5)
    f32 = torch.float32
    uv = G.project_stereo(t(X), t(K), t(d), t(R), t(T))
    args = ((uv + torch.randn_like(uv) * 0.5).to(f32), (torch.rand(B, 2, J) * 0.5 + 0.5),
            t(K, f32), t(d, f32), t(R, f32), t(T, f32))
    path = tmp_path / "lift.onnx"
    names = ["uv", "conf", "K", "dist", "R", "T"]
    torch.onnx.export(_Lift(), args, str(path), dynamo=False, opset_version=17, input_names=names,
                      output_names=["points", "uv_reproj"])
    ops = {n.op_type for n in onnx.load(str(path)).graph.node}
    assert not ops & {"Loop", "If", "Scan"} and ops <= ALLOWED_OPS, ops - ALLOWED_OPS
    sess = ort.InferenceSession(str(path), providers=["CPUExecutionProvider"])
    P_ort, uv_ort = sess.run(None, {n: a.numpy() for n, a in zip(names, args)})
    with torch.no_grad():
        P_t, uv_t = _Lift()(*args)
    assert np.abs(P_ort - P_t.numpy()).max() < 1e-3 and np.abs(uv_ort - uv_t.numpy()).max() < 1e-3
    assert np.abs(P_t.double().numpy() - X).max() < 50  # sanity: noisy lift lands near the truth
