"""Pose and gesture metrics on hand-built cases with known answers."""

import numpy as np
import pytest

from hands import metrics as m

RNG = np.random.default_rng(0)


def _rotation(axis, angle_rad):
    """(3, 3) proper rotation about `axis` (Rodrigues)."""
    k = np.asarray(axis, float) / np.linalg.norm(axis)
    kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + np.sin(angle_rad) * kx + (1 - np.cos(angle_rad)) * kx @ kx


def _poses(n=4, j=42):
    return RNG.normal(scale=40.0, size=(n, j, 3))  # mm, hand-sized spread


# --- MPJPE / 2D error ----------------------------------------------------------

def test_known_offsets():
    gt = _poses()
    assert m.mpjpe(gt + [3.0, 4.0, 0.0], gt) == pytest.approx(5.0)
    assert m.mpjpe(gt, gt) == 0.0
    gt2 = gt[..., :2]
    assert m.error_2d(gt2 + [6.0, 8.0], gt2) == pytest.approx(10.0)
    # half the joints exact, half 20 mm off -> mean 10 mm
    pred = gt.copy()
    pred[:, ::2, 2] += 20.0
    assert m.mpjpe(pred, gt) == pytest.approx(10.0)


def test_per_joint_error():
    gt = _poses(n=3, j=4)
    pred = gt.copy()
    pred[:, 1, 0] += 6.0
    pred[0, 2, 1] += 9.0  # only sample 0 of joint 2 is off
    valid = np.ones((3, 4), bool)
    valid[:, 3] = False  # joint 3 never valid
    pred[:, 3] = 1e9
    err = m.per_joint_error(pred, gt, valid)
    assert err.shape == (4,)
    np.testing.assert_allclose(err[:3], [0.0, 6.0, 3.0])
    assert np.isnan(err[3])
    assert m.per_joint_error(gt[..., :2] + [0, 2.0], gt[..., :2]).tolist() == [2.0] * 4


# --- Procrustes ------------------------------------------------------------------

def test_similarity_copy_has_zero_pa_mpjpe():
    gt = _poses()
    rots = [_rotation([1, 2, 3], 0.7), _rotation([0, 0, 1], 2.5), _rotation([1, 0, 0], -1.2), np.eye(3)]
    scales = [0.5, 1.0, 2.3, 1.7]
    shifts = [[100, -50, 300], [0, 0, 0], [-20, 5, 7], [1, 1, 1]]
    pred = np.stack([s * g @ r.T + t for g, r, s, t in zip(gt, rots, scales, shifts)])
    assert m.mpjpe(pred, gt) > 10.0
    assert m.pa_mpjpe(pred, gt) == pytest.approx(0.0, abs=1e-8)
    np.testing.assert_allclose(m.procrustes_align(pred, gt), gt, atol=1e-8)


def test_reflection_is_not_allowed():
    gt = _poses(n=2)
    mirrored = gt * [-1.0, 1.0, 1.0]  # a chiral copy: only a reflection maps it back
    aligned = m.procrustes_align(mirrored, gt)
    # the fitted map pred -> aligned must have positive determinant (rotation, not mirror)
    for p, a in zip(mirrored, aligned):
        lin, *_ = np.linalg.lstsq(p - p.mean(0), a - a.mean(0), rcond=None)
        assert np.linalg.det(lin) > 0
    assert m.pa_mpjpe(mirrored, gt) > 5.0
    assert m.pa_mpjpe(mirrored, gt) <= m.mpjpe(mirrored, gt) + 1e-9


def test_pa_mpjpe_no_worse_than_mpjpe_under_noise():
    gt = _poses()
    pred = gt + RNG.normal(scale=5.0, size=gt.shape)
    assert 0.0 < m.pa_mpjpe(pred, gt) <= m.mpjpe(pred, gt)


def test_procrustes_fits_only_valid_joints():
    gt = _poses(n=2)
    pred = 1.5 * gt @ _rotation([0, 1, 1], 0.4).T + 12.0
    valid = np.ones(gt.shape[:2], bool)
    valid[:, [3, 30]] = False
    clean = m.procrustes_align(pred, gt, valid)
    corrupt = pred.copy()
    corrupt[:, 3] = 1e6
    corrupt[:, 30] = np.nan
    dirty = m.procrustes_align(corrupt, gt, valid)
    np.testing.assert_allclose(dirty[valid], clean[valid], atol=1e-6)
    assert m.pa_mpjpe(corrupt, gt, valid) == pytest.approx(0.0, abs=1e-6)


def test_procrustes_sample_without_valid_joints_is_nan():
    gt = _poses(n=2)
    valid = np.ones(gt.shape[:2], bool)
    valid[1] = False
    aligned = m.procrustes_align(gt + 3.0, gt, valid)
    assert np.isnan(aligned[1]).all()
    np.testing.assert_allclose(aligned[0], gt[0], atol=1e-8)
    assert m.pa_mpjpe(gt + 3.0, gt, valid) == pytest.approx(0.0, abs=1e-8)


# --- PCK / AUC -------------------------------------------------------------------

def test_pck_perfect_prediction():
    gt = _poses()
    t, frac = m.pck_curve(gt, gt)
    np.testing.assert_array_equal(t, np.linspace(0, 50, 51))
    # convention: correct when error <= threshold, so exact hits count even at 0 mm
    np.testing.assert_array_equal(frac, 1.0)
    assert m.pck_auc(gt, gt) == pytest.approx(1.0)


def test_pck_known_offset():
    gt = np.round(_poses())  # integer mm so (g + 10) - g is exactly 10
    pred = gt + [10.0, 0.0, 0.0]  # every joint exactly 10 mm off
    t, frac = m.pck_curve(pred, gt)
    np.testing.assert_array_equal(frac, (t >= 10.0).astype(float))
    # trapezoid over 1 mm steps: 0.5 for the 9-10 step, then 40 full steps
    assert m.pck_auc(pred, gt) == pytest.approx(40.5 / 50)
    _, frac = m.pck_curve(pred, gt, thresholds_mm=[5.0, 10.0, 15.0])
    np.testing.assert_array_equal(frac, [0.0, 1.0, 1.0])
    assert m.pck_auc(pred, gt, max_mm=5.0) == 0.0
    # every joint 60 mm off: nothing within 50 mm
    assert m.pck_auc(gt + [0, 60.0, 0], gt) == 0.0
    for bad in ([-1.0, 2.0], [[1.0]], []):
        with pytest.raises(ValueError, match="thresholds_mm"):
            m.pck_curve(pred, gt, thresholds_mm=bad)
    with pytest.raises(ValueError, match="max_mm"):
        m.pck_auc(pred, gt, max_mm=0)


# --- masks and argument checks --------------------------------------------------

@pytest.mark.parametrize(
    "metric",
    [m.mpjpe, m.pa_mpjpe, m.pck_auc, lambda p, g, valid: m.pck_curve(p, g, valid=valid)[1],
     m.per_joint_error, lambda p, g, valid: m.error_2d(p[..., :2], g[..., :2], valid)],
)
def test_invalid_joints_do_not_change_metrics(metric):
    gt = _poses(n=3)
    pred = gt + RNG.normal(scale=8.0, size=gt.shape)
    valid = RNG.random(gt.shape[:2]) > 0.3
    before = metric(pred, gt, valid=valid)
    pred[~valid] = 1e7
    gt[~valid] = np.nan
    after = metric(pred, gt, valid=valid)
    np.testing.assert_allclose(after, before, rtol=1e-10, atol=1e-10)
    assert np.all(np.isfinite(before) | np.isnan(before))


def test_mask_changes_the_mean():
    gt = _poses(n=1, j=3)
    pred = gt.copy()
    pred[0, 0, 0] += 30.0
    assert m.mpjpe(pred, gt) == pytest.approx(10.0)
    assert m.mpjpe(pred, gt, valid=[[False, True, True]]) == 0.0
    assert m.mpjpe(pred, gt, valid=np.array([[1, 0, 0]], np.uint8)) == pytest.approx(30.0)


@pytest.mark.parametrize("metric", [m.mpjpe, m.pa_mpjpe, m.pck_auc, m.pck_curve, m.per_joint_error,
                                    m.procrustes_align])
def test_all_invalid_raises(metric):
    gt = _poses(n=2, j=5)
    with pytest.raises(ValueError, match="valid"):
        metric(gt, gt, valid=np.zeros((2, 5), bool))


def test_shape_errors_name_the_argument():
    gt = _poses(n=2, j=5)
    with pytest.raises(ValueError, match="gt"):
        m.mpjpe(gt, gt[:, :4])
    with pytest.raises(ValueError, match="pred"):
        m.mpjpe(gt[0], gt[0])
    with pytest.raises(ValueError, match="pred"):
        m.error_2d(gt, gt)  # 3D passed to a 2D metric
    with pytest.raises(ValueError, match="valid"):
        m.mpjpe(gt, gt, valid=np.ones((2, 4), bool))
    with pytest.raises(ValueError, match="valid"):
        m.mpjpe(gt, gt, valid=np.full((2, 5), 0.5))
    with pytest.raises(ValueError, match="gt"):
        m.procrustes_align(gt, gt[:1])


# --- gesture metrics -------------------------------------------------------------

def test_top1_from_logits_and_labels():
    labels = np.array([0, 1, 2, 2])
    logits = np.array([[5.0, 0, 0], [0, 1, 3], [0, 0, 2], [9, 0, 1]])  # argmax 0, 2, 2, 0
    assert m.top1_accuracy(logits, labels) == pytest.approx(0.5)
    assert m.top1_accuracy(np.array([0, 1, 2, 0]), labels) == pytest.approx(0.75)
    assert m.top1_accuracy(labels.astype(float), labels) == 1.0
    with pytest.raises(ValueError, match="labels"):
        m.top1_accuracy(logits, labels[:3])
    with pytest.raises(ValueError, match="pred"):
        m.top1_accuracy(np.array([0.5, 1, 2, 2]), labels)
    with pytest.raises(ValueError, match="pred"):
        m.top1_accuracy(np.zeros((4, 3, 1)), labels)


def test_confusion_matrix():
    labels = [0, 0, 1, 2, 2, 2]
    pred = [0, 1, 1, 2, 0, 2]
    cm = m.confusion_matrix(pred, labels, num_classes=3)
    assert cm.dtype == np.int64
    np.testing.assert_array_equal(cm, [[1, 1, 0], [0, 1, 0], [1, 0, 2]])  # row = true class
    assert cm.sum() == 6 and np.trace(cm) / cm.sum() == pytest.approx(m.top1_accuracy(pred, labels))
    assert m.confusion_matrix([37], [3]).shape == (38, 38)
    assert m.confusion_matrix([37], [3])[3, 37] == 1
    with pytest.raises(ValueError, match="pred_labels"):
        m.confusion_matrix([3], [0], num_classes=3)
    with pytest.raises(ValueError, match="labels"):
        m.confusion_matrix([0], [-1], num_classes=3)
