"""Pose and gesture metrics: 2D px error, MPJPE, PA-MPJPE, PCK/AUC, Top-1.

Every pose metric takes `pred` and `gt` of shape (N, J, D) and an optional
validity mask `valid: (N, J)` (bool, or 0/1 integers). Invalid joints are left
out entirely, so their coordinates may hold anything, NaN included. Means
pool all valid (sample, joint) pairs, so a sample with more valid joints
weighs more. A metric with no valid joint at all raises ValueError.
"""

from __future__ import annotations

import numpy as np


def _poses(pred, gt, valid, dim: int | None):
    """Checked float64 (N, J, D) pred/gt and (N, J) bool mask."""
    pred = np.asarray(pred, dtype=np.float64)
    gt = np.asarray(gt, dtype=np.float64)
    want = f"(N, J, {dim})" if dim else "(N, J, D)"
    if pred.ndim != 3 or (dim is not None and pred.shape[-1] != dim):
        raise ValueError(f"pred must have shape {want}, got {pred.shape}")
    if gt.shape != pred.shape:
        raise ValueError(f"gt must have the shape of pred {pred.shape}, got {gt.shape}")
    if valid is None:
        mask = np.ones(pred.shape[:2], dtype=bool)
    else:
        valid = np.asarray(valid)
        if valid.shape != pred.shape[:2]:
            raise ValueError(f"valid must have shape (N, J) = {pred.shape[:2]}, got {valid.shape}")
        if valid.dtype != bool and not (
            np.issubdtype(valid.dtype, np.integer) and np.isin(valid, (0, 1)).all()
        ):
            raise ValueError(f"valid must be bool or 0/1 integers, got dtype {valid.dtype}")
        mask = valid.astype(bool)
    if not mask.any():
        raise ValueError("valid marks no joint as valid; the metric is undefined")
    return pred, gt, mask


def _joint_errors(pred, gt, mask) -> np.ndarray:
    """(N, J) Euclidean errors, 0 where invalid so NaN in bad joints cannot leak."""
    diff = np.where(mask[..., None], pred - gt, 0.0)
    return np.linalg.norm(diff, axis=-1)


def error_2d(pred, gt, valid=None) -> float:
    """Mean 2D keypoint error in px. pred, gt: (N, J, 2) px; valid: (N, J)."""
    pred, gt, mask = _poses(pred, gt, valid, dim=2)
    return float(_joint_errors(pred, gt, mask)[mask].mean())


def mpjpe(pred, gt, valid=None) -> float:
    """Mean per-joint position error in mm. pred, gt: (N, J, 3) mm; valid: (N, J)."""
    pred, gt, mask = _poses(pred, gt, valid, dim=3)
    return float(_joint_errors(pred, gt, mask)[mask].mean())


def per_joint_error(pred, gt, valid=None) -> np.ndarray:
    """(J,) mean error of each joint over the samples where it is valid.

    pred, gt: (N, J, D), any unit (px for D=2, mm for D=3); valid: (N, J).
    A joint that is never valid gets NaN.
    """
    pred, gt, mask = _poses(pred, gt, valid, dim=None)
    err = _joint_errors(pred, gt, mask)
    count = mask.sum(axis=0)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(count > 0, err.sum(axis=0) / count, np.nan)


def procrustes_align(pred, gt, valid=None) -> np.ndarray:
    """Similarity-align each predicted pose onto its ground truth.

    pred, gt: (N, J, 3) mm; valid: (N, J). For each sample, finds the scale s,
    rotation R (a proper rotation: a reflection is never allowed) and
    translation t minimising sum_valid |s R p + t - g|^2 (Umeyama), then
    applies it to all J joints of pred. Returns aligned (N, J, 3) mm.
    A sample with no valid joint cannot be fitted and comes back all NaN.
    """
    pred, gt, mask = _poses(pred, gt, valid, dim=3)
    w = mask[..., None].astype(np.float64)                       # (N, J, 1)
    count = w.sum(axis=1, keepdims=True)                           # (N, 1, 1)
    safe = np.maximum(count, 1.0)
    p = np.where(mask[..., None], pred, 0.0)
    g = np.where(mask[..., None], gt, 0.0)
    mu_p = p.sum(axis=1, keepdims=True) / safe
    mu_g = g.sum(axis=1, keepdims=True) / safe
    pc = (p - mu_p) * w
    gc = (g - mu_g) * w
    cov = np.einsum("nji,njk->nik", gc, pc)                        # (N, 3, 3) = G^T P
    u, sig, vt = np.linalg.svd(cov)
    # Flip the weakest axis when the best orthogonal fit is a reflection.
    d = np.sign(np.linalg.det(u @ vt))
    d = np.where(d == 0, 1.0, d)
    sig[:, -1] *= d
    u[:, :, -1] *= d[:, None]
    rot = u @ vt                                                   # maps pred -> gt frame
    var_p = (pc**2).sum(axis=(1, 2))
    # A pred collapsed to one point is best mapped to the gt centroid (s = 0).
    scale = np.divide(sig.sum(axis=1), var_p, out=np.zeros_like(var_p), where=var_p > 0)
    aligned = scale[:, None, None] * np.einsum("nik,njk->nji", rot, pred - mu_p) + mu_g
    aligned[count[:, 0, 0] == 0] = np.nan
    return aligned


def pa_mpjpe(pred, gt, valid=None) -> float:
    """MPJPE in mm after per-sample Procrustes alignment fitted on valid joints.

    pred, gt: (N, J, 3) mm; valid: (N, J).
    """
    aligned = procrustes_align(pred, gt, valid)
    return mpjpe(aligned, gt, valid)


def pck_curve(pred, gt, thresholds_mm=None, valid=None) -> tuple[np.ndarray, np.ndarray]:
    """Percentage of correct 3D keypoints at each threshold.

    pred, gt: (N, J, 3) mm; thresholds_mm: (T,) mm, default 0, 1, ..., 50;
    valid: (N, J). A joint is correct when its error <= the threshold, so at
    threshold 0 only exact hits count. Returns (thresholds (T,) mm,
    fractions (T,) in [0, 1]).
    """
    pred, gt, mask = _poses(pred, gt, valid, dim=3)
    t = np.linspace(0.0, 50.0, 51) if thresholds_mm is None else np.asarray(thresholds_mm, dtype=np.float64)
    if t.ndim != 1 or t.size == 0 or not np.all(np.isfinite(t)) or np.any(t < 0):
        raise ValueError(f"thresholds_mm must be a non-empty 1-D array of finite values >= 0, got {t!r}")
    err = _joint_errors(pred, gt, mask)[mask]                      # (K,)
    fractions = (err[None, :] <= t[:, None]).mean(axis=1)
    return t, fractions


def pck_auc(pred, gt, max_mm: float = 50.0, num_thresholds: int = 51, valid=None) -> float:
    """Normalised area under the PCK curve over [0, max_mm], in [0, 1].

    pred, gt: (N, J, 3) mm; valid: (N, J). The curve is sampled at
    `num_thresholds` evenly spaced thresholds (default 1 mm apart), integrated
    with the trapezoid rule and divided by max_mm.
    """
    if not np.isfinite(max_mm) or max_mm <= 0:
        raise ValueError(f"max_mm must be a finite value > 0, got {max_mm!r}")
    if int(num_thresholds) != num_thresholds or num_thresholds < 2:
        raise ValueError(f"num_thresholds must be an integer >= 2, got {num_thresholds!r}")
    t, frac = pck_curve(pred, gt, np.linspace(0.0, max_mm, int(num_thresholds)), valid)
    return float(np.trapezoid(frac, t) / max_mm)


def _as_labels(x, name: str) -> np.ndarray:
    """(N,) int labels from (N,) integer labels or (N, C) logits/scores."""
    x = np.asarray(x)
    if x.ndim == 2:
        if x.shape[1] == 0:
            raise ValueError(f"{name} logits must have at least one class, got shape {x.shape}")
        return x.argmax(axis=1)
    if x.ndim != 1:
        raise ValueError(f"{name} must be (N,) labels or (N, C) logits, got shape {x.shape}")
    if not np.issubdtype(x.dtype, np.integer):
        if not (np.issubdtype(x.dtype, np.floating) and np.all(x == np.round(x))):
            raise ValueError(f"{name} labels must be integers, got dtype {x.dtype}")
    return x.astype(np.int64)


def _label_pair(pred, labels):
    pred_labels = _as_labels(pred, "pred")
    labels = np.asarray(labels)
    if labels.ndim != 1:
        raise ValueError(f"labels must have shape (N,), got {labels.shape}")
    labels = _as_labels(labels, "labels")
    if labels.shape != pred_labels.shape:
        raise ValueError(f"labels must have shape ({pred_labels.shape[0]},) to match pred, got {labels.shape}")
    if labels.size == 0:
        raise ValueError("labels is empty; the metric is undefined")
    return pred_labels, labels


def top1_accuracy(pred, labels) -> float:
    """Fraction of samples whose top prediction is the true class.

    pred: (N, C) logits/scores or (N,) predicted labels; labels: (N,) int.
    """
    pred_labels, labels = _label_pair(pred, labels)
    return float((pred_labels == labels).mean())


def confusion_matrix(pred_labels, labels, num_classes: int = 38) -> np.ndarray:
    """(C, C) int64 counts; row = true class, column = predicted class.

    pred_labels: (N,) int (or (N, C) logits); labels: (N,) int, both in [0, C).
    """
    pred_labels, labels = _label_pair(pred_labels, labels)
    for name, arr in (("pred_labels", pred_labels), ("labels", labels)):
        if arr.min() < 0 or arr.max() >= num_classes:
            raise ValueError(f"{name} must lie in [0, {num_classes}), got range [{arr.min()}, {arr.max()}]")
    flat = np.bincount(labels * num_classes + pred_labels, minlength=num_classes * num_classes)
    return flat.reshape(num_classes, num_classes).astype(np.int64)
