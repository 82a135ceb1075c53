"""scikit-image's Middlebury 2014 'Motorcycle' pair (``skimage.data.stereo_motorcycle()``); no root needed.

Images (500, 741, 3) uint8; the disparity has inf where there is no ground truth -> 0, ``valid`` = finite.
"""

from __future__ import annotations

import os
from typing import Any

import numpy as np

from booster.data.sample import StereoSample
from booster.data.sources.base import PairRecord, Source, check_same_size
from booster.errors import DataError
from booster.io.disparity import clean_disparity


class Motorcycle(Source):
    name = "motorcycle"
    needs_root = False

    def _list(self, root: os.PathLike | None, cfg: Any) -> list[PairRecord]:
        return [PairRecord(id="motorcycle/motorcycle", source=self.name, left=None, right=None,
                           meta={"origin": "skimage.data.stereo_motorcycle"})]

    def load(self, record: PairRecord) -> StereoSample:
        try:
            import skimage.data
        except ImportError:  # pragma: no cover - scikit-image is a test extra
            raise DataError("the motorcycle source needs scikit-image (pip install scikit-image)") from None
        left, right, disp = skimage.data.stereo_motorcycle()  # (H, W, 3) uint8 x2, (H, W) float32 with inf
        raw = np.asarray(disp, dtype=np.float32)
        valid = np.isfinite(raw) & (raw > 0)
        sample = StereoSample(
            id=record.id, source=self.name,
            left=np.ascontiguousarray(left, dtype=np.uint8), right=np.ascontiguousarray(right, dtype=np.uint8),
            disp=clean_disparity(raw), valid=valid,
            provenance={"origin": "skimage.data.stereo_motorcycle", "dataset": "Middlebury 2014 Motorcycle"},
        )
        return check_same_size(sample, record)
