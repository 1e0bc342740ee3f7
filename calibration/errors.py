"""The calibration error type and the small validators every reader shares.

Every check raises :class:`CalibrationError` naming the file (when known) and
the field, in the file's own vocabulary (``cam1.T_cn_cnm1``, ``K2``,
``camera_matrix.data``), so that a user can find the bad number.
"""

from __future__ import annotations

from os import PathLike

import numpy as np

__all__ = ["CalibrationError", "ROTATION_TOL", "as_matrix", "as_rotation", "as_resolution",
           "check_focal"]

#: A rotation is accepted when ``max |R^T R - I| <= ROTATION_TOL`` and ``det R > 0``.
#: 1e-4 passes matrices printed with 6 significant digits and rejects anything
#: that is not a rotation (a scale of 1.0001 already fails).
ROTATION_TOL = 1e-4


class CalibrationError(ValueError):
    """A calibration that cannot be used; ``file`` and ``field`` say where, ``format``
    which file format the reader took the file for (None where no reader was involved).

    ``str(err)`` reads ``"<file>: <field>: <reason> (read as <format>)"`` (parts that are
    unknown are left out). :meth:`located` returns a copy with the file filled in and
    the field prefixed, for readers that validate a sub-structure; :meth:`read_as` a copy
    naming the format tried.
    """

    def __init__(self, reason: str, *, file: str | PathLike | None = None,
                 field: str | None = None, format: str | None = None):
        self.reason = reason
        self.file = None if file is None else str(file)
        self.field = field
        self.format = format
        text = ": ".join(p for p in (self.file, self.field, reason) if p)
        super().__init__(f"{text} (read as {format})" if format else text)

    def __reduce__(self):  # picklable despite the keyword-only __init__
        return (_rebuild, (self.reason, self.file, self.field, self.format))

    def located(self, file=None, prefix: str | None = None) -> "CalibrationError":
        """A copy with ``file`` set (unless already set) and ``prefix.`` before the field."""
        field = self.field
        if prefix:
            field = prefix if not field else f"{prefix}.{field}"
        return CalibrationError(self.reason, file=self.file or file, field=field,
                                format=self.format)

    def read_as(self, format: str) -> "CalibrationError":
        """A copy naming ``format`` (unless one is named already)."""
        return CalibrationError(self.reason, file=self.file, field=self.field,
                                format=self.format or format)


def _rebuild(reason, file, field, format):
    return CalibrationError(reason, file=file, field=field, format=format)


def as_matrix(value, shape: tuple[int, ...] | None, field: str, file=None) -> np.ndarray:
    """``value`` as a finite float64 array of ``shape`` (a flat list of the right size is
    reshaped; ``shape=None`` accepts any shape).

    Raises CalibrationError for a missing value, non-numbers, a wrong size, NaN or inf.
    """
    if value is None:
        raise CalibrationError("missing", file=file, field=field)
    try:
        a = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise CalibrationError(f"not a numeric array: {value!r}"[:200], file=file,
                               field=field) from None
    if shape is not None and a.shape != tuple(shape):
        if a.size != int(np.prod(shape)):
            raise CalibrationError(f"expected shape {tuple(shape)}, got {a.shape}", file=file,
                                   field=field)
        a = a.reshape(shape)
    bad = ~np.isfinite(a)
    if bad.any():
        idx = tuple(int(i) for i in np.argwhere(bad)[0])
        raise CalibrationError(f"non-finite value {a[idx]} at index {list(idx)}", file=file,
                               field=field)
    return a


def as_rotation(value, field: str, file=None, tol: float = ROTATION_TOL) -> np.ndarray:
    """A (3, 3) rotation: finite, ``max |R^T R - I| <= tol``, ``det > 0``."""
    R = as_matrix(value, (3, 3), field, file)
    err = float(np.abs(R.T @ R - np.eye(3)).max())
    if err > tol:
        raise CalibrationError(f"rotation is not orthonormal: max |R^T R - I| = {err:.3g} "
                               f"exceeds the tolerance {tol:g}", file=file, field=field)
    if np.linalg.det(R) <= 0:
        raise CalibrationError("rotation has det <= 0 (a reflection)", file=file, field=field)
    return R


def as_resolution(value, field: str, file=None) -> tuple[int, int]:
    """(width, height) as two positive integers."""
    r = as_matrix(value, (2,), field, file)
    if np.any(r != np.round(r)) or np.any(r <= 0):
        raise CalibrationError(f"resolution must be two positive integers [width, height], "
                               f"got {r.tolist()}", file=file, field=field)
    return int(r[0]), int(r[1])


def check_focal(K: np.ndarray, field: str, file=None) -> np.ndarray:
    """Check a (3, 3) camera matrix: fx, fy > 0, zero bottom row except K[2,2] = 1."""
    if K[0, 0] <= 0 or K[1, 1] <= 0:
        raise CalibrationError(f"focal lengths must be positive, got fx={K[0, 0]:g}, "
                               f"fy={K[1, 1]:g}", file=file, field=field)
    if K[1, 0] != 0 or K[2, 0] != 0 or K[2, 1] != 0 or K[2, 2] != 1:
        raise CalibrationError(f"not a camera matrix (expected [[fx, s, cx], [0, fy, cy], "
                               f"[0, 0, 1]]), got {K.tolist()}", file=file, field=field)
    return K
