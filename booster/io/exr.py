"""Float OpenEXR images through OpenImageIO (lossless ZIP compression)."""

from __future__ import annotations

import os

import numpy as np

from booster.errors import DataError
from booster.io._oiio import read_native, write_native


def read_exr(path: str | os.PathLike) -> np.ndarray:
    """EXR -> float32 (H, W) for one channel, else (H, W, C); half channels are widened exactly."""
    pixels, _ = read_native(path, what="EXR file")
    if not np.issubdtype(pixels.dtype, np.floating):
        pixels = pixels.astype(np.float32)
    pixels = pixels.astype(np.float32, copy=False)
    return pixels[:, :, 0] if pixels.shape[2] == 1 else pixels


def write_exr(path: str | os.PathLike, arr: np.ndarray) -> os.PathLike:
    """Write float32 (or float16, kept as half) (H, W) or (H, W, C) as EXR, ZIP-compressed (lossless)."""
    a = np.asarray(arr)
    if a.dtype not in (np.float16, np.float32):
        if np.issubdtype(a.dtype, np.floating):
            a = a.astype(np.float32)
        else:
            raise DataError(f"{path}: write_exr takes float arrays, got {a.dtype}")
    return write_native(path, a, attributes={"compression": "zip"})
