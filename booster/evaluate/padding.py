"""Pad an image pair to a predictor's size multiple and crop the prediction back (for predictors that
do not pad themselves; BooSTer models pad internally and declare ``multiple = 1``)."""

from __future__ import annotations

import numpy as np

Pads = tuple[int, int, int, int]  # (top, bottom, left, right)


def pads_for(height: int, width: int, multiple: int) -> Pads:
    """Padding that makes (height, width) multiples of ``multiple``; split evenly top/bottom, left/right
    (the extra pixel, if odd, goes to the bottom/right)."""
    if multiple <= 1:
        return (0, 0, 0, 0)
    ph = (-height) % multiple
    pw = (-width) % multiple
    return (ph // 2, ph - ph // 2, pw // 2, pw - pw // 2)


def pad_image(img: np.ndarray, pads: Pads) -> np.ndarray:
    """(H, W, C) or (H, W) -> padded with edge replication."""
    top, bottom, left, right = pads
    if not any(pads):
        return img
    width = ((top, bottom), (left, right)) + ((0, 0),) * (img.ndim - 2)
    return np.pad(img, width, mode="edge")


def crop_back(disp: np.ndarray, pads: Pads) -> np.ndarray:
    """(H+ph, W+pw) -> (H, W): undo :func:`pad_image`."""
    top, bottom, left, right = pads
    h, w = disp.shape[:2]
    return disp[top:h - bottom, left:w - right]
