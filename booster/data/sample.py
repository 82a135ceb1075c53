"""The one stereo sample every source, generator, store and loader exchanges.

Conventions (the whole project relies on them):

* ``left``/``right``: (H, W, 3) uint8 RGB.
* ``disp``: (H, W) float32 disparity of the **left** view in pixels, x_right = x_left - disp.
  **Invalid = 0.** Readers turn inf/NaN/negative values into 0. ``None`` when a sample has no ground truth.
* ``valid``: optional (H, W) bool; when ``None`` the valid set is ``disp > 0``. An explicit mask is
  authoritative: a pixel it marks valid with disparity exactly 0 (a point at infinity, e.g. the farthest
  pixels of a DiffMFS sample, ``alpha * mono`` with ``mono = 0`` there) is valid ground truth.
* ``nonocc``: optional (H, W) bool, True where the left pixel is visible in the right view.
* ``mono``: optional (H, W) float32 relative (inverse-depth-like) disparity in [0, 1]; the monocular
  pseudo-label used by the DSSI loss. Larger = nearer.
* ``provenance``: JSON-serialisable dict (alpha, seed, model names, source file paths, ...).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np


@dataclass
class StereoSample:
    id: str
    source: str
    left: np.ndarray  # (H, W, 3) uint8
    right: np.ndarray  # (H, W, 3) uint8
    disp: np.ndarray | None = None  # (H, W) float32, invalid = 0
    valid: np.ndarray | None = None  # (H, W) bool
    nonocc: np.ndarray | None = None  # (H, W) bool
    mono: np.ndarray | None = None  # (H, W) float32 in [0, 1]
    provenance: dict[str, Any] = field(default_factory=dict)

    @property
    def shape(self) -> tuple[int, int]:
        return int(self.left.shape[0]), int(self.left.shape[1])

    def valid_mask(self) -> np.ndarray:
        """(H, W) bool: pixels with usable ground truth: ``valid AND disp >= 0`` with an explicit mask
        (0 = at infinity), else ``disp > 0`` (0 = invalid); always finite."""
        if self.disp is None:
            return np.zeros(self.shape, dtype=bool)
        if self.valid is not None:
            return np.isfinite(self.disp) & (self.disp >= 0) & self.valid
        return np.isfinite(self.disp) & (self.disp > 0)

    def validate(self) -> "StereoSample":
        """Check dtypes and shapes; raise ValueError naming the sample and the field. Returns self."""
        def fail(msg: str) -> None:
            raise ValueError(f"sample '{self.id}' ({self.source}): {msg}")

        if not isinstance(self.left, np.ndarray) or self.left.ndim != 3 or self.left.shape[2] != 3:
            fail(f"left must be (H, W, 3), got {getattr(self.left, 'shape', type(self.left))}")
        if self.left.dtype != np.uint8:
            fail(f"left must be uint8, got {self.left.dtype}")
        if not isinstance(self.right, np.ndarray) or self.right.shape != self.left.shape:
            fail(f"right {getattr(self.right, 'shape', None)} does not match left {self.left.shape}")
        if self.right.dtype != np.uint8:
            fail(f"right must be uint8, got {self.right.dtype}")
        h, w = self.shape
        for name in ("disp", "valid", "nonocc", "mono"):
            arr = getattr(self, name)
            if arr is None:
                continue
            if not isinstance(arr, np.ndarray) or arr.shape != (h, w):
                fail(f"{name} must be ({h}, {w}) like the images, got {getattr(arr, 'shape', type(arr))}")
        if self.disp is not None and self.disp.dtype != np.float32:
            fail(f"disp must be float32, got {self.disp.dtype}")
        for name in ("valid", "nonocc"):
            arr = getattr(self, name)
            if arr is not None and arr.dtype != np.bool_:
                fail(f"{name} must be bool, got {arr.dtype}")
        if self.mono is not None and self.mono.dtype != np.float32:
            fail(f"mono must be float32, got {self.mono.dtype}")
        return self

