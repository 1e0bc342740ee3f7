"""What ``python -m calibration check`` prints: per-camera intrinsics and field of view,
and for the pair the baseline, the rotation between the cameras and the vertical
disparity left after rectification; and what it refuses or warns about first
(:func:`rig_problems`)."""

from __future__ import annotations

import numpy as np

from .errors import CalibrationError
from .rig import Rectification, StereoRig, vertical_disparity

__all__ = ["describe", "format_description", "rig_problems", "ZERO_BASELINE_MM",
           "OFF_CENTRE_FRACTION"]

#: A baseline at or below this (mm) is no stereo pair: nothing can be triangulated.
ZERO_BASELINE_MM = 1e-6
#: A principal point farther than this share of the image size from the centre is worth a
#: warning (real lenses sit within a few per cent; 20 % suggests a crop or a wrong size).
OFF_CENTRE_FRACTION = 0.2


def rig_problems(rig: StereoRig, file=None) -> list[CalibrationError]:
    """Check a rig before describing it. Raises CalibrationError (naming the field) for
    what makes the description meaningless: a zero baseline, a principal point outside the
    image (a K for another resolution). Returns warnings, each a CalibrationError naming
    its field: cameras of different resolutions, a principal point far from the centre."""
    if rig.baseline_mm <= ZERO_BASELINE_MM:
        raise CalibrationError(f"zero baseline (T = {rig.T.tolist()} mm): both cameras have "
                               "one optical centre, so nothing can be triangulated or "
                               "rectified", file=file, field="T")
    warnings = []
    for name, cam in (("cam0", rig.cam0), ("cam1", rig.cam1)):
        w, h = cam.resolution
        if not (-0.5 <= cam.cx <= w - 0.5 and -0.5 <= cam.cy <= h - 0.5):
            fits = f"{round(2 * (cam.cx + 0.5))}x{round(2 * (cam.cy + 0.5))}"
            raise CalibrationError(f"principal point ({cam.cx:.1f}, {cam.cy:.1f}) px is outside "
                                   f"the {w}x{h} image (x -0.5..{w - 0.5}, y -0.5..{h - 0.5}): "
                                   f"a K for another resolution (this one fits about {fits})?",
                                   file=file, field=f"{name}.K")
        dx, dy = abs(cam.cx - (w - 1) / 2) / w, abs(cam.cy - (h - 1) / 2) / h
        if max(dx, dy) > OFF_CENTRE_FRACTION:
            warnings.append(CalibrationError(
                f"principal point ({cam.cx:.1f}, {cam.cy:.1f}) px is {100 * max(dx, dy):.0f} % "
                f"of the image size from the centre of the {w}x{h} image", file=file,
                field=f"{name}.K"))
    if rig.cam0.resolution != rig.cam1.resolution:
        (w0, h0), (w1, h1) = rig.cam0.resolution, rig.cam1.resolution
        warnings.append(CalibrationError(
            f"{w1}x{h1} differs from cam0's {w0}x{h0}: the model and runtime take one sensor "
            "size for both views, and the rectification here uses cam0's", file=file,
            field="cam1.resolution"))
    return warnings


def describe(rig: StereoRig, file_rect: Rectification | None = None) -> dict:
    """Plain-JSON summary of a rig.

    ``vertical_disparity``: exact correspondences (a grid at 5-50 baselines) through
    ``cv2.stereoRectify`` of this rig; ``vertical_disparity_file``: the same through the
    rectification stored in the file (when there is one; it shows whether the file's
    rectification agrees with its own extrinsics). Pixel figures in px, T in mm.
    """
    cams = []
    for name, cam in (("cam0", rig.cam0), ("cam1", rig.cam1)):
        cams.append({"name": name, "model": cam.model, "resolution": list(cam.resolution),
                     "fx": cam.fx, "fy": cam.fy, "cx": cam.cx, "cy": cam.cy,
                     "skew": float(cam.K[0, 1]), "fov_deg": cam.fov_deg(),
                     "dist": cam.dist.tolist()})
    out = {"cameras": cams, "baseline_mm": rig.baseline_mm, "T_mm": rig.T.tolist(),
           "rotation_deg": rig.rotation_deg, "time_offset_us": rig.time_offset_us}
    try:
        out["vertical_disparity"] = vertical_disparity(rig)
    except Exception as e:  # e.g. mixed distortion models cannot be rectified
        out["vertical_disparity"] = {"error": str(e)}
    if file_rect is not None:
        out["vertical_disparity_file"] = vertical_disparity(rig, file_rect)
    return out


def _dist_text(cam: dict) -> str:
    names = {"radtan": ("k1", "k2", "p1", "p2", "k3"),
             "rational": ("k1", "k2", "p1", "p2", "k3", "k4", "k5", "k6"),
             "equidistant": ("k1", "k2", "k3", "k4")}[cam["model"]]
    return " ".join(f"{n}={v:+.6g}" for n, v in zip(names, cam["dist"]))


def _vd_text(vd: dict) -> str:
    if "error" in vd:
        return f"n/a ({vd['error']})"
    return (f"rms {vd['rms_px']:.3g} px, max {vd['max_px']:.3g} px over {vd['points']} points "
            f"(before rectification: rms {vd['raw_rms_px']:.3g} px, max {vd['raw_max_px']:.3g} px)")


def format_description(d: dict) -> str:
    """The text form of :func:`describe`."""
    lines = []
    for c in d["cameras"]:
        fov = c["fov_deg"]
        lines += [f"{c['name']}: {c['resolution'][0]}x{c['resolution'][1]} {c['model']}",
                  f"  focal length   fx {c['fx']:.3f} px, fy {c['fy']:.3f} px"
                  + (f", skew {c['skew']:.4g}" if c["skew"] else ""),
                  f"  principal pt   cx {c['cx']:.3f} px, cy {c['cy']:.3f} px",
                  f"  field of view  {fov['horizontal']:.2f} x {fov['vertical']:.2f} deg "
                  f"(diagonal {fov['diagonal']:.2f} deg)",
                  f"  distortion     {_dist_text(c)}"]
    T = np.asarray(d["T_mm"])
    lines += ["pair (cam0 -> cam1):",
              f"  baseline       {d['baseline_mm']:.3f} mm, T = [{T[0]:.3f}, {T[1]:.3f}, "
              f"{T[2]:.3f}] mm",
              f"  rotation       {d['rotation_deg']:.4f} deg",
              f"  time offset    {d['time_offset_us']:g} us (t_cam0 = t_cam1 + offset)",
              f"  vertical disparity after rectification: {_vd_text(d['vertical_disparity'])}"]
    if "vertical_disparity_file" in d:
        lines.append("  vertical disparity with the file's own rectification: "
                     f"{_vd_text(d['vertical_disparity_file'])}")
    return "\n".join(lines)
