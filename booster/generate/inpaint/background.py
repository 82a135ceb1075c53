"""The MfS hole fill (Watson et al. 2020): copy the same pixels from another random image, colour-matched.

The donor image is resized to the target size; each channel is affinely mapped so that its mean and
standard deviation over the target's *known* (non-hole) pixels match the target's, then the hole pixels
are copied from it.
"""

from __future__ import annotations

import numpy as np


def color_match(donor: np.ndarray, target: np.ndarray, known: np.ndarray) -> np.ndarray:
    """(H, W, 3) float32 donor with per-channel mean/std of ``target[known]``."""
    d = donor.astype(np.float32)
    t = target.astype(np.float32)
    out = np.empty_like(d)
    for c in range(d.shape[2]):
        dm, ds = float(d[..., c].mean()), float(d[..., c].std())
        if known.any():
            tm, ts = float(t[..., c][known].mean()), float(t[..., c][known].std())
        else:
            tm, ts = dm, ds
        out[..., c] = (d[..., c] - dm) * (ts / max(ds, 1e-6)) + tm
    return out


class BackgroundInpainter:
    name = "background"

    def __call__(self, images, holes, seeds=None, donors=None):
        import cv2

        if donors is None or len(donors) != len(images):
            raise ValueError("the 'background' inpainter needs one donor image per input (another random image)")
        out = []
        for im, hm, donor in zip(images, holes, donors):
            im = np.asarray(im, np.uint8)
            hm = np.asarray(hm, bool)
            h, w = hm.shape
            dn = np.asarray(donor, np.uint8)
            if dn.shape[:2] != (h, w):
                dn = cv2.resize(dn, (w, h), interpolation=cv2.INTER_AREA if dn.shape[0] > h else cv2.INTER_LINEAR)
            matched = np.clip(np.rint(color_match(dn, im, ~hm)), 0, 255).astype(np.uint8)
            res = im.copy()
            res[hm] = matched[hm]
            out.append(res)
        return out
