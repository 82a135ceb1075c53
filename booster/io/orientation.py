"""EXIF orientation: turn an image as stored into the image as a viewer shows it.

Phones and cameras store the sensor's pixels and record how to turn them in the EXIF ``Orientation``
tag (1-8), which OpenImageIO reports as the ``Orientation`` attribute. Single-view photos for DiffMFS
must be turned first, or a portrait photo becomes a sideways scene (and the monocular depth model,
trained on upright images, does worse on it). Stereo pairs are never turned: their epipolar geometry
is defined on the stored pixels.
"""

from __future__ import annotations

import numpy as np

# tag value -> what it takes to show the stored pixels upright (the EXIF 2.3 table)
ORIENTATIONS = {
    1: "as stored",
    2: "mirror left-right",
    3: "rotate 180",
    4: "mirror top-bottom",
    5: "transpose (mirror left-right, then rotate 90 counter-clockwise)",
    6: "rotate 90 clockwise",
    7: "transverse (mirror left-right, then rotate 90 clockwise)",
    8: "rotate 90 counter-clockwise",
}


def apply_orientation(pixels: np.ndarray, orientation: int) -> np.ndarray:
    """(H, W[, C]) stored pixels -> the upright image; values outside 1-8 (unknown, absent) leave it as stored."""
    a = np.asarray(pixels)
    o = int(orientation)
    if o == 2:
        a = a[:, ::-1]
    elif o == 3:
        a = a[::-1, ::-1]
    elif o == 4:
        a = a[::-1]
    elif o == 5:
        a = np.swapaxes(a, 0, 1)
    elif o == 6:
        a = np.rot90(a, k=-1)
    elif o == 7:
        a = np.swapaxes(a[::-1, ::-1], 0, 1)
    elif o == 8:
        a = np.rot90(a, k=1)
    return np.ascontiguousarray(a)
