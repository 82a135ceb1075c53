"""Random disparity scaling: D' = alpha * D_mono with alpha ~ U(dmin, dmax) (paper eq. 2).

The generator for a sample is seeded by (global seed, sample id) through a stable hash (sha256, not
Python's per-process salted ``hash()``), so one sample can be regenerated alone, in any process, in any
order, and gives the same alpha every time.
"""

from __future__ import annotations

from typing import Literal

import numpy as np

from booster.runtime.seeds import item_rng, stable_seed

Unit = Literal["px", "width"]
__all__ = ["sample_alpha", "scale_disparity", "stable_seed"]


def sample_alpha(global_seed: int, sample_id: str, dmin: float, dmax: float, unit: Unit = "px",
                 width: int | None = None) -> float:
    """alpha ~ U(dmin, dmax) for this sample, in pixels of disparity at mono = 1.

    ``unit="width"``: dmin/dmax are fractions of the image width and the result is multiplied by
    ``width`` (so an image twice as wide gets twice the disparity, the same relative stereo baseline).
    """
    if not (0 <= dmin <= dmax):
        raise ValueError(f"need 0 <= dmin <= dmax, got dmin={dmin}, dmax={dmax}")
    u = float(item_rng(global_seed, sample_id, "alpha").uniform(dmin, dmax))
    if unit == "width":
        if width is None or width <= 0:
            raise ValueError("unit='width' needs the image width")
        return u * float(width)
    if unit != "px":
        raise ValueError(f"unknown unit {unit!r}: use 'px' or 'width'")
    return u


def scale_disparity(mono: np.ndarray, alpha: float) -> np.ndarray:
    """(H, W) relative disparity in [0, 1] -> (H, W) float32 pixel disparity alpha * mono."""
    return (np.asarray(mono, np.float32) * np.float32(alpha)).astype(np.float32)
