"""Small synthetic benchmarks with exactly representable (dyadic) disparities."""

import numpy as np

from booster.data.sample import StereoSample
from booster.evaluate.protocols import Protocol

H, W = 48, 64

MEMORY_PROTOCOL = Protocol(name="memory", title="Memory", source="memory", split="synthetic test pairs",
                           mask="all_valid", max_disp=None, search_range=16, needs_root=False)


def dyadic_sample(i: int, invalid_rows: int = 0, empty: bool = False, h: int = H, w: int = W) -> StereoSample:
    rng = np.random.default_rng(i)
    y, x = np.mgrid[0:h, 0:w]
    disp = (4.0 + 0.25 * ((x + 3 * y + i) % 16)).astype(np.float32)  # values k/4: exact in float32
    if invalid_rows:
        disp[:invalid_rows] = 0.0
    if empty:
        disp[:] = 0.0
    left = rng.integers(0, 256, (h, w, 3), dtype=np.uint8)
    right = rng.integers(0, 256, (h, w, 3), dtype=np.uint8)
    return StereoSample(id=f"pair-{i:02d}", source="memory", left=left, right=right, disp=disp)


def three_samples():
    """pair-00: all 3072 valid; pair-01: first 16 rows invalid (2048 valid); pair-02: no valid pixel."""
    return [dyadic_sample(0), dyadic_sample(1, invalid_rows=16), dyadic_sample(2, empty=True)]
