"""16-bit PNG disparity maps (KITTI / DrivingStereo convention): disp = value / scale, 0 = invalid.

``scale`` is 256 for KITTI and DrivingStereo half-size; DrivingStereo full-size uses 128.
"""

from __future__ import annotations

import os

import numpy as np

from booster.errors import DataError
from booster.io._oiio import read_native, write_native


def read_disparity_png(path: str | os.PathLike, scale: float = 256.0) -> np.ndarray:
    """uint16 PNG -> float32 (H, W) disparity in px (value / scale); 0 stays 0 (invalid)."""
    if scale <= 0:
        raise ValueError(f"scale must be positive, got {scale}")
    pixels, _ = read_native(path, what="disparity PNG")
    if pixels.dtype != np.uint16:
        raise DataError(
            f"{path}: expected a 16-bit disparity PNG (value/{scale:g} px), got {pixels.dtype} pixels; "
            "this is probably an ordinary image, not a disparity map"
        )
    if pixels.shape[2] != 1:
        raise DataError(f"{path}: expected a single-channel 16-bit disparity PNG, got {pixels.shape[2]} channels")
    return pixels[:, :, 0].astype(np.float32) / np.float32(scale)


def encode_disparity_uint16(disp: np.ndarray, scale: float = 256.0) -> np.ndarray:
    """float (H, W) disparity -> uint16 (H, W): round(d*scale); inf/NaN/<=0 -> 0. Positive values stay >= 1."""
    d = np.asarray(disp, dtype=np.float64)
    if d.ndim != 2:
        raise ValueError(f"disparity must be (H, W), got shape {d.shape}")
    ok = np.isfinite(d) & (d > 0)
    v = np.zeros(d.shape, dtype=np.float64)
    v[ok] = np.round(d[ok] * scale)
    if ok.any() and v[ok].max() > 65535:
        raise ValueError(f"disparity {d[ok].max():.3f} px does not fit a 16-bit PNG "
                         f"at scale {scale:g} (max {65535 / scale:.2f} px)")
    v[ok] = np.maximum(v[ok], 1)  # a tiny positive disparity must not turn into the invalid marker
    return v.astype(np.uint16)


def write_disparity_png(path: str | os.PathLike, disp: np.ndarray, scale: float = 256.0) -> os.PathLike:
    """Write float (H, W) disparity as a uint16 PNG; exact for values that are multiples of 1/scale."""
    try:
        v = encode_disparity_uint16(disp, scale)
    except ValueError as err:
        raise DataError(f"{path}: {err}") from None
    return write_native(path, v[:, :, None])
