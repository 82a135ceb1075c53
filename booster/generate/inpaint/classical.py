"""Classical hole filling with OpenCV (Telea fast marching, Navier-Stokes) and the no-op backend."""

from __future__ import annotations

import numpy as np


class NoInpainter:
    """Holes are kept (black); the caller marks them invalid."""

    name = "none"

    def __call__(self, images, holes, seeds=None, donors=None):
        return [np.asarray(im).copy() for im in images]


class CV2Inpainter:
    """``cv2.inpaint`` with INPAINT_TELEA (``telea``) or INPAINT_NS (``ns``); ``radius`` in px."""

    def __init__(self, method: str = "telea", radius: int = 3):
        if method not in ("telea", "ns"):
            raise ValueError(f"cv2 inpainting method must be 'telea' or 'ns', got {method!r}")
        self.name = method
        self.radius = int(radius)

    def __call__(self, images, holes, seeds=None, donors=None):
        import cv2

        flag = cv2.INPAINT_TELEA if self.name == "telea" else cv2.INPAINT_NS
        out = []
        for im, hm in zip(images, holes):
            im = np.ascontiguousarray(im, dtype=np.uint8)  # (H, W, 3)
            hm = np.asarray(hm, bool)
            if not hm.any():
                out.append(im.copy())
                continue
            filled = cv2.inpaint(im, hm.astype(np.uint8) * 255, self.radius, flag)
            res = im.copy()
            res[hm] = filled[hm]
            out.append(res)
        return out
