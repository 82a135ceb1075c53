"""LiDAR-like sparsification of dense ground truth: the sparse "real" source of the mixture when only
dense data is at hand (procedural scenes standing in for DrivingStereo's projected LiDAR).

Exact rules used here:

1. scan lines every ``row_spacing`` rows from a random phase, each jittered by -1, 0 or +1 row
   (jitter only when ``row_spacing > 2``, so lines never merge); no line in the top ``top_gap`` fraction
   of the rows (above the LiDAR's vertical field of view: about 0.3 of a KITTI or DrivingStereo frame);
2. along a line every pixel is kept with probability ``min(1, density * row_spacing / (1 - top_gap))``,
   so the expected kept fraction of the image is ``density``;
3. only pixels whose ground truth is valid are kept, and, with ``min_disp`` > 0, only those at least that
   near (disparity >= ``min_disp`` px: farther surfaces are beyond the LiDAR's range and return nothing);
   the rest of the disparity becomes 0 (invalid);
4. the pattern of a sample is seeded by (seed, sample id) (:mod:`booster.runtime.seeds`): the same
   sample is thinned the same way in any process, in any order.
"""

from __future__ import annotations

import numpy as np
from pydantic import Field

from booster.config import Config
from booster.runtime.seeds import stable_seed


class SparsifyConfig(Config):
    density: float = Field(0.05, gt=0, le=1, description="fraction of pixels that keep ground truth")
    row_spacing: int = Field(4, ge=1, description="scan lines every N rows (LiDAR beams), jittered by ±1")
    top_gap: float = Field(0.0, ge=0, lt=1, description="fraction of the rows, from the top, above the LiDAR's "
                           "field of view (no labels there; about 0.3 for KITTI / DrivingStereo)")
    min_disp: float = Field(0.0, ge=0, description="range limit as a disparity (px): farther pixels get no label")


def lidar_mask(shape: tuple[int, int], density: float, row_spacing: int, seed: int,
               top_gap: float = 0.0) -> np.ndarray:
    """(H, W) bool pattern of rules 1 and 2."""
    h, w = shape
    rng = np.random.default_rng(seed)
    mask = np.zeros((h, w), dtype=bool)
    phase = int(rng.integers(0, row_spacing))
    rows = np.arange(phase, h, row_spacing)
    rows = np.clip(rows + rng.integers(-1, 2, size=rows.size) * (row_spacing > 2), 0, h - 1)
    first = int(np.ceil(top_gap * h))  # the first row inside the field of view
    p = min(1.0, density * row_spacing / (1.0 - top_gap))
    for r in np.unique(rows):
        line = rng.random(w) < p  # drawn for every line, so top_gap does not reshuffle the lines below it
        if r >= first:
            mask[r] = line
    return mask


def sparsify(disp: np.ndarray, valid: np.ndarray, cfg: SparsifyConfig, seed: int, sample_id: str
             ) -> tuple[np.ndarray, np.ndarray]:
    """(H, W) disparity and its (H, W) bool validity -> (thinned disparity with 0 elsewhere, kept mask)."""
    keep = lidar_mask(disp.shape, cfg.density, cfg.row_spacing, stable_seed(seed, sample_id, "lidar"), cfg.top_gap)
    keep &= valid
    if cfg.min_disp > 0:
        keep &= disp >= cfg.min_disp
    return np.where(keep, disp, 0.0).astype(np.float32), keep
