"""Differentiable, ONNX-exportable camera geometry for the stereo hand model.

Conventions (shared by the whole ``model`` package):

* Pixels follow OpenCV: pixel centres at integer coordinates, u right, v down.
* Distortion is radtan / plumb_bob, ``dist = [k1, k2, p1, p2, k3]`` (OpenCV order).
* Camera 0 is the reference frame; ``R: (B, 3, 3)``, ``T: (B, 3)`` mm map camera-0
  coordinates into camera 1: ``X1 = R @ X0 + T``.
* Lengths are millimetres, normalized coordinates are ``(X / Z, Y / Z)``.

Every function is built from elementwise ops, MatMul, reductions, Softmax and
indexing only (no SVD / inverse / solve / det, no data-dependent control flow),
so that it exports to ONNX opset 17 with the TorchScript exporter.
"""
from __future__ import annotations

import torch
from torch import Tensor

MIN_DEPTH_MM = 1.0  # depth clamp in ``project_points``: points behind the camera stay finite


def _k(K: Tensor, i: int, j: int) -> Tensor:
    """Entry ``K[..., i, j]`` with a trailing singleton so it broadcasts over joints."""
    return K[..., i, j].unsqueeze(-1)


def distort_normalized(xy: Tensor, dist: Tensor) -> Tensor:
    """Apply radtan distortion to normalized coordinates.

    xy: (..., J, 2) undistorted normalized coords; dist: (..., 5) [k1, k2, p1, p2, k3].
    Returns (..., J, 2) distorted normalized coords (same camera frame).
    """
    x, y = xy[..., 0], xy[..., 1]
    k1, k2, p1, p2, k3 = (dist[..., i].unsqueeze(-1) for i in range(5))
    r2 = x * x + y * y
    radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3))
    xd = x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x)
    yd = y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y
    return torch.stack([xd, yd], dim=-1)


def normalized_to_pixel(xy: Tensor, K: Tensor) -> Tensor:
    """xy: (..., J, 2) distorted normalized coords; K: (..., 3, 3). Returns (..., J, 2) px."""
    x, y = xy[..., 0], xy[..., 1]
    u = _k(K, 0, 0) * x + _k(K, 0, 1) * y + _k(K, 0, 2)
    v = _k(K, 1, 1) * y + _k(K, 1, 2)
    return torch.stack([u, v], dim=-1)


def pixel_to_normalized(uv: Tensor, K: Tensor) -> Tensor:
    """Inverse of ``normalized_to_pixel`` (upper-triangular K, skew allowed).

    uv: (..., J, 2) px; K: (..., 3, 3). Returns (..., J, 2) normalized (still distorted) coords.
    """
    y = (uv[..., 1] - _k(K, 1, 2)) / _k(K, 1, 1)
    x = (uv[..., 0] - _k(K, 0, 2) - _k(K, 0, 1) * y) / _k(K, 0, 0)
    return torch.stack([x, y], dim=-1)


def project_points(points: Tensor, K: Tensor, dist: Tensor | None = None) -> Tensor:
    """Pinhole + radtan projection.

    points: (..., J, 3) mm in the camera's own frame; K: (..., 3, 3); dist: (..., 5) or None.
    Returns (..., J, 2) px. Depth is clamped to ``MIN_DEPTH_MM`` (1 mm), so points on or
    behind the image plane give large but finite pixels (and zero depth gradient there).
    """
    z = points[..., 2].clamp(min=MIN_DEPTH_MM).unsqueeze(-1)
    xy = points[..., :2] / z
    if dist is not None:
        xy = distort_normalized(xy, dist)
    return normalized_to_pixel(xy, K)


def transform_points(points: Tensor, R: Tensor, T: Tensor) -> Tensor:
    """Rigid transform X' = R @ X + T. points: (..., J, 3) mm; R: (..., 3, 3); T: (..., 3) mm."""
    return torch.matmul(points, R.transpose(-1, -2)) + T.unsqueeze(-2)


def project_stereo(points: Tensor, K: Tensor, dist: Tensor | None, R: Tensor, T: Tensor) -> Tensor:
    """Project camera-0 points into both views.

    points: (B, J, 3) mm camera-0 frame; K: (B, 2, 3, 3); dist: (B, 2, 5) or None;
    R: (B, 3, 3), T: (B, 3) mm (camera 0 -> camera 1). Returns (B, 2, J, 2) px (view 0, view 1).
    """
    d0 = None if dist is None else dist[..., 0, :]
    d1 = None if dist is None else dist[..., 1, :]
    uv0 = project_points(points, K[..., 0, :, :], d0)
    uv1 = project_points(transform_points(points, R, T), K[..., 1, :, :], d1)
    return torch.stack([uv0, uv1], dim=-3)


def undistort_points(uv: Tensor, K: Tensor, dist: Tensor | None, iterations: int = 10) -> Tensor:
    """Pixels -> undistorted normalized coords by OpenCV's fixed-point iteration.

    uv: (..., J, 2) px; K: (..., 3, 3); dist: (..., 5) or None. Returns (..., J, 2)
    normalized coords in the camera frame. ``iterations`` is unrolled (no Loop node);
    equals ``cv2.undistortPointsIter`` with criteria (COUNT, iterations).
    """
    xy0 = pixel_to_normalized(uv, K)
    if dist is None:
        return xy0
    k1, k2, p1, p2, k3 = (dist[..., i].unsqueeze(-1) for i in range(5))
    x0, y0 = xy0[..., 0], xy0[..., 1]
    x, y = x0, y0
    for _ in range(iterations):
        r2 = x * x + y * y
        icdist = 1.0 / (1.0 + r2 * (k1 + r2 * (k2 + r2 * k3)))
        dx = 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x)
        dy = p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y
        x, y = (x0 - dx) * icdist, (y0 - dy) * icdist
    return torch.stack([x, y], dim=-1)


def soft_argmax_2d(heatmaps: Tensor, temperature: float = 1.0) -> tuple[Tensor, Tensor]:
    """Soft-argmax with a peak-sharpness confidence.

    heatmaps: (..., C, H, W) logits. p = softmax over H*W of heatmaps / temperature.
    Returns uv: (..., C, 2) expected (u, v) in heatmap pixels (OpenCV centre convention),
    confidence: (..., C) in [0, 1] = softmax mass inside a 3x3-pixel box centred on uv,
    each pixel weighted by its area overlap with the box (continuous in uv; 1 for a
    delta peak, 9 / (H*W) for a flat map).

    Note: on MSE-trained Gaussian heatmaps (peak ~1) T = 1 is badly biased towards the map
    centre by the background mass; T ~ 0.05 is unbiased (< 0.01 px) only for sigma >= ~3 px,
    narrower peaks lock to pixels. Raw logits (integral regression) avoid the trade-off.
    """
    H, W = heatmaps.shape[-2], heatmaps.shape[-1]
    logits = heatmaps.flatten(-2) / temperature
    p = torch.softmax(logits, dim=-1).unflatten(-1, (H, W))  # (..., C, H, W)
    xs = torch.arange(W, dtype=heatmaps.dtype, device=heatmaps.device)
    ys = torch.arange(H, dtype=heatmaps.dtype, device=heatmaps.device)
    # Sums as matrix products and |d| as max(d, -1 * d): operators every mobile accelerator
    # takes (NNAPI has no ReduceSum, CoreML's ML Program no Abs or Neg). The marginals come
    # first, so that few terms carry a coordinate's magnitude (float32 rounding).
    u = ((xs.new_ones(1, H) @ p) @ xs.unsqueeze(-1)).flatten(-3)  # (..., C)
    v = (ys.unsqueeze(0) @ (p @ xs.new_ones(W, 1))).flatten(-3)
    du, dv = xs - u.unsqueeze(-1), ys - v.unsqueeze(-1)
    wx = (2.0 - torch.maximum(du, du * -1.0)).clamp(0.0, 1.0)  # (..., C, W)
    wy = (2.0 - torch.maximum(dv, dv * -1.0)).clamp(0.0, 1.0)  # (..., C, H)
    conf = (wy.unsqueeze(-2) @ p @ wx.unsqueeze(-1)).flatten(-3)  # (..., C)
    return torch.stack([u, v], dim=-1), conf


def heatmap_to_image_coords(uv_hm: Tensor, stride: int) -> Tensor:
    """(..., 2) heatmap px -> image px for a stride-s map covering the image: (u + 0.5) * s - 0.5."""
    return (uv_hm + 0.5) * stride - 0.5


def image_to_heatmap_coords(uv_img: Tensor, stride: int) -> Tensor:
    """(..., 2) image px -> heatmap px; inverse of ``heatmap_to_image_coords``."""
    return (uv_img + 0.5) / stride - 0.5


def pixel_to_grid(uv: Tensor, width: int, height: int) -> Tensor:
    """(..., 2) px (centre convention) -> [-1, 1] grid for ``F.grid_sample(align_corners=False)``.

    grid = 2 * (u + 0.5) / W - 1. This is the paper's u_hat = 2 u / W - 1 with u measured
    in the corner convention (u_corner = u_centre + 0.5): -1 / +1 are the outer image edges.
    """
    size = torch.tensor([width, height], dtype=uv.dtype, device=uv.device)
    return 2.0 * (uv + 0.5) / size - 1.0


def _view_rows(xy: Tensor, R: Tensor, T: Tensor) -> tuple[Tensor, Tensor, Tensor, Tensor]:
    """DLT rows a . X = b of one view with X_cam = R X + T.

    xy: (..., J, 2) normalized; R: (..., 3, 3); T: (..., 3) mm.
    Returns a_x, a_y: (..., J, 3) and b_x, b_y: (..., J) mm.
    """
    x, y = xy[..., 0:1], xy[..., 1:2]
    r0, r1, r2 = (R[..., i, :].unsqueeze(-2) for i in range(3))
    t0, t1, t2 = (T[..., i].unsqueeze(-1) for i in range(3))
    return x * r2 - r0, y * r2 - r1, t0 - x[..., 0] * t2, t1 - y[..., 0] * t2


def _outer(a: Tensor) -> Tensor:
    return a.unsqueeze(-1) * a.unsqueeze(-2)


def solve_sym3(M: Tensor, b: Tensor, eps: float = 1e-10) -> Tensor:
    """Solve (M + lam I) X = b for symmetric PSD M by the adjugate (cofactor) formula.

    M: (..., 3, 3); b: (..., 3). lam = eps * trace(M) / 3 + 1e-12 (relative Tikhonov, scale
    free in the weights); the determinant is floored at 1e-12 * (trace / 3)^3 so that
    rank-deficient systems (e.g. all weights 0) stay finite instead of inf / nan.
    """
    tr = M[..., 0, 0] + M[..., 1, 1] + M[..., 2, 2]
    lam = eps * tr / 3.0 + 1e-12
    a, b_, c = M[..., 0, 0] + lam, M[..., 0, 1], M[..., 0, 2]
    d, e, f = M[..., 1, 1] + lam, M[..., 1, 2], M[..., 2, 2] + lam
    c00, c01, c02 = d * f - e * e, c * e - b_ * f, b_ * e - c * d
    c11, c12, c22 = a * f - c * c, b_ * c - a * e, a * d - b_ * b_
    det = a * c00 + b_ * c01 + c * c02
    det = torch.maximum(det, 1e-12 * (tr / 3.0) ** 3 + lam**3)
    adj = torch.stack([torch.stack([c00, c01, c02], -1), torch.stack([c01, c11, c12], -1),
                       torch.stack([c02, c12, c22], -1)], -2)
    return torch.matmul(adj, b.unsqueeze(-1)).squeeze(-1) / det.unsqueeze(-1)


def triangulate_weighted(xy0: Tensor, xy1: Tensor, w0: Tensor, w1: Tensor, R: Tensor, T: Tensor,
                         eps: float = 1e-10) -> Tensor:
    """Confidence-weighted two-view DLT as 3x3 normal equations in inhomogeneous X.

    xy0, xy1: (..., J, 2) undistorted normalized coords of views 0 / 1; w0, w1: (..., J)
    confidences (>= 0); R: (..., 3, 3), T: (..., 3) mm (camera 0 -> camera 1).
    Each view adds rows x * r3 - r1, y * r3 - r2 (times its weight) to A^T W A X = A^T W b.
    Returns (..., J, 3) mm camera-0 frame. With ``eps`` = 1e-10 (relative Tikhonov, see
    ``solve_sym3``) the bias is < 1e-4 mm at 300-800 mm depth and 60-80 mm baseline.
    """
    eye = torch.eye(3, dtype=xy0.dtype, device=xy0.device).expand_as(R)
    Ms, rhss = [], []
    for xy, w, Rv, Tv in ((xy0, w0, eye, torch.zeros_like(T)), (xy1, w1, R, T)):
        ax, ay, bx, by = _view_rows(xy, Rv, Tv)
        w = w.unsqueeze(-1)
        Ms.append(w.unsqueeze(-1) * (_outer(ax) + _outer(ay)))
        rhss.append(w * (ax * bx.unsqueeze(-1) + ay * by.unsqueeze(-1)))
    return solve_sym3(Ms[0] + Ms[1], rhss[0] + rhss[1], eps)


def triangulate_pixels(uv: Tensor, conf: Tensor, K: Tensor, dist: Tensor | None, R: Tensor,
                       T: Tensor, iterations: int = 10) -> Tensor:
    """Undistort both views then ``triangulate_weighted``.

    uv: (B, 2, J, 2) px; conf: (B, 2, J); K: (B, 2, 3, 3); dist: (B, 2, 5) or None;
    R: (B, 3, 3), T: (B, 3) mm. Returns (B, J, 3) mm camera-0 frame.
    """
    xy = [undistort_points(uv[..., v, :, :], K[..., v, :, :],
                           None if dist is None else dist[..., v, :], iterations) for v in (0, 1)]
    return triangulate_weighted(xy[0], xy[1], conf[..., 0, :], conf[..., 1, :], R, T)


def reprojection_error(points: Tensor, uv: Tensor, K: Tensor, dist: Tensor | None, R: Tensor,
                       T: Tensor) -> Tensor:
    """Euclidean reprojection error per view and joint.

    points: (B, J, 3) mm camera-0 frame; uv: (B, 2, J, 2) px observations; K: (B, 2, 3, 3);
    dist: (B, 2, 5) or None; R: (B, 3, 3); T: (B, 3) mm. Returns (B, 2, J) px.
    """
    return torch.linalg.vector_norm(project_stereo(points, K, dist, R, T) - uv, dim=-1)


def example_rig(batch: int, height: int, width: int, baseline_mm: float = 70.0,
                dtype: torch.dtype = torch.float32) -> tuple[Tensor, Tensor, Tensor, Tensor]:
    """A plausible head-mounted pair for tests and counts, not a calibration.

    ~80 degree horizontal field of view, mild radtan distortion, camera 1 `baseline_mm`
    to the right of camera 0 and toed in by 2 degrees. Returns K (B, 2, 3, 3),
    dist (B, 2, 5), R (B, 3, 3), T (B, 3) mm.
    """
    f = 0.6 * width
    K = torch.tensor([[f, 0.0, (width - 1) / 2], [0.0, f, (height - 1) / 2], [0.0, 0.0, 1.0]], dtype=dtype)
    dist = torch.tensor([-0.05, 0.01, 1e-4, -1e-4, 0.0], dtype=dtype)
    angle = torch.tensor(2.0 * torch.pi / 180.0, dtype=dtype)
    c, s = torch.cos(angle), torch.sin(angle)
    R = torch.tensor([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]], dtype=dtype)  # optical axes converge
    T = torch.tensor([-baseline_mm, 0.0, 0.0], dtype=dtype)
    return (K.expand(batch, 2, 3, 3).clone(), dist.expand(batch, 2, 5).clone(),
            R.expand(batch, 3, 3).clone(), T.expand(batch, 3).clone())
