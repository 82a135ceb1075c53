"""Left-right consistency check and background fill: the classical post-processing of a left-view disparity.

A left pixel x with disparity d_L(x) sees the right pixel x - d_L(x); where the right view's own disparity
there, d_R(x - d_L(x)), disagrees by more than a threshold, the pixel is occluded in the right view or
mismatched. Occluded pixels belong to the background (the nearer surface hides them), so each inconsistent
pixel takes the smaller of the nearest consistent disparities to its left and right in its row.

The rules used:

* the right view's disparity comes from the model itself, run on the mirrored pair (fliplr right,
  fliplr left): its left view is the right view mirrored, so its disparity, mirrored back, is d_R;
* d_R is read at the nearest column round(x - d_L(x)); a pixel whose match falls left of the image is
  inconsistent;
* a pixel with no consistent pixel on one side takes the other side's; a row with none stays as predicted.

Chosen on the procedural validation scenes: 2 px (docs/notes/training-speed.md, "Eighth pass").
"""

from __future__ import annotations

import numpy as np


def mirrored_pairs(lefts: np.ndarray, rights: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(B, H, W, 3) pairs -> the mirrored pairs (fliplr right, fliplr left), whose disparity mirrored back is the
    right view's."""
    return np.ascontiguousarray(rights[:, :, ::-1]), np.ascontiguousarray(lefts[:, :, ::-1])


def inconsistent(disp_left: np.ndarray, disp_right: np.ndarray, threshold: float) -> np.ndarray:
    """(H, W) bool: |d_L(x) - d_R(round(x - d_L(x)))| > threshold px, or x - d_L(x) < 0."""
    w = disp_left.shape[-1]
    x_right = np.arange(w) - disp_left  # (H, W) px: where each left pixel lands in the right view
    column = np.clip(np.rint(x_right), 0, w - 1).astype(np.int64)
    seen = np.take_along_axis(disp_right, column, axis=-1)
    return (np.abs(disp_left - seen) > threshold) | (x_right < 0)


def background_fill(disp: np.ndarray, bad: np.ndarray) -> np.ndarray:
    """(H, W) disparity with each ``bad`` pixel replaced by the smaller of the nearest good disparities to its
    left and right in its row (one side where the other has none; unchanged in a row without good pixels)."""
    w = disp.shape[-1]
    cols = np.arange(w)
    left = np.maximum.accumulate(np.where(bad, -1, cols), axis=-1)  # nearest good column <= x, or -1
    right = np.flip(np.minimum.accumulate(np.flip(np.where(bad, w, cols), -1), axis=-1), -1)  # >= x, or w
    from_left = np.where(left >= 0, np.take_along_axis(disp, np.clip(left, 0, w - 1), axis=-1), np.inf)
    from_right = np.where(right < w, np.take_along_axis(disp, np.clip(right, 0, w - 1), axis=-1), np.inf)
    fill = np.minimum(from_left, from_right)
    return np.where(bad & np.isfinite(fill), fill, disp).astype(disp.dtype)


def left_right_fill(disp_left: np.ndarray, disp_right: np.ndarray, threshold: float) -> np.ndarray:
    """The left disparity after the consistency check against ``disp_right`` and the background fill."""
    return background_fill(disp_left, inconsistent(disp_left, disp_right, threshold))
