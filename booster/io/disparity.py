"""Read a disparity map of any supported format, with invalid (inf/NaN/negative) set to 0."""

from __future__ import annotations

import os

import numpy as np

from booster.errors import DataError
from booster.io.exr import read_exr
from booster.io.pfm import read_pfm
from booster.io.png16 import read_disparity_png

DISPARITY_EXTENSIONS = (".pfm", ".png", ".exr")


def clean_disparity(disp: np.ndarray) -> np.ndarray:
    """float32 copy with inf/NaN/negative values set to 0 (the invalid marker)."""
    d = np.asarray(disp, dtype=np.float32).copy()
    d[~np.isfinite(d) | (d < 0)] = 0.0
    return d


def read_disparity(path: str | os.PathLike, scale: float = 256.0) -> np.ndarray:
    """Dispatch by extension (.pfm / .png (value/scale) / .exr) -> float32 (H, W), invalid = 0.

    Multi-channel PFM/EXR files use their first channel.
    """
    p = os.fspath(path)
    ext = os.path.splitext(p)[1].lower()
    if ext == ".pfm":
        d = read_pfm(p)
    elif ext == ".png":
        d = read_disparity_png(p, scale=scale)
    elif ext == ".exr":
        d = read_exr(p)
    else:
        raise DataError(f"{p}: unknown disparity file type {ext!r}; expected one of {', '.join(DISPARITY_EXTENSIONS)}")
    if d.ndim == 3:
        d = d[:, :, 0]
    return clean_disparity(d)
