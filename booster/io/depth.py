"""Metric depth from disparity, and depth files: PFM in metres, 16-bit PNG in millimetres (0 = invalid).

``Z = fx * baseline / (d + doffs)`` for a rectified pair (d and doffs in px, baseline in metres, Z in
metres). A pixel is invalid (NaN in the float map, 0 in the PNG) where the disparity is not finite,
not positive, or ``d + doffs <= 0``.
"""

from __future__ import annotations

import os

import numpy as np

from booster.io._oiio import write_native
from booster.io.calibration import StereoCalibration

PNG_MM_MAX = 65535  # the largest depth a 16-bit millimetre PNG holds: 65.535 m


def depth_from_disparity(disp: np.ndarray, calib: StereoCalibration) -> np.ndarray:
    """(H, W) disparity in px -> (H, W) float32 depth in metres, NaN where invalid."""
    d = np.asarray(disp, dtype=np.float64)
    denom = d + calib.doffs
    ok = np.isfinite(d) & (d > 0) & (denom > 0)
    z = np.full(d.shape, np.nan, dtype=np.float64)
    z[ok] = calib.fx * calib.baseline / denom[ok]
    return z.astype(np.float32)


def encode_depth_mm(depth_m: np.ndarray) -> tuple[np.ndarray, int]:
    """(H, W) depth in metres -> (uint16 (H, W) millimetres, count of valid pixels beyond 65.535 m).

    NaN / non-positive -> 0. Depths that round beyond 65535 mm cannot be stored and are also written as 0
    (invalid) rather than clipped to a wrong depth; the count says how many.
    """
    z = np.asarray(depth_m, dtype=np.float64)
    if z.ndim != 2:
        raise ValueError(f"depth must be (H, W), got shape {z.shape}")
    ok = np.isfinite(z) & (z > 0)
    mm = np.zeros(z.shape, dtype=np.float64)
    mm[ok] = np.maximum(np.round(z[ok] * 1000.0), 1)  # a valid depth never becomes the invalid marker
    far = mm > PNG_MM_MAX
    mm[far] = 0
    return mm.astype(np.uint16), int(far.sum())


def write_depth_png_mm(path: str | os.PathLike, depth_m: np.ndarray) -> int:
    """Write depth (metres) as a 16-bit PNG in millimetres, 0 = invalid; returns the count of pixels
    beyond 65.535 m that had to be written as 0."""
    mm, far = encode_depth_mm(depth_m)
    write_native(path, mm[:, :, None])
    return far
