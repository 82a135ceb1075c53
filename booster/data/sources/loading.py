"""The one loader most sources share: images + disparity + (optional) non-occlusion from a record.

``record.meta`` drives it:

* ``disp_scale`` (float, default 256): for 16-bit PNG disparity (value / scale).
* ``nonocc_kind``: ``"disp"`` (a second, non-occluded disparity map: nonocc = its disp > 0, as KITTI's
  noc maps), ``"mask255"`` (a mask image, nonocc = value 255, as ETH3D / Middlebury ``mask0nocc.png``).
* ``sparse`` (bool): set ``valid = disp > 0`` explicitly (sparse ground truth).
"""

from __future__ import annotations

import numpy as np

from booster.data.sample import StereoSample
from booster.data.sources.base import PairRecord, check_same_size, mask_equals
from booster.errors import DataError
from booster.io import read_disparity, read_image


def load_record(record: PairRecord, disp_override: np.ndarray | None = None) -> StereoSample:
    """Read every file the record names into a validated StereoSample (DataError on any bad file)."""
    if record.left is None or record.right is None:
        raise DataError(f"{record.id}: record has no left/right image paths")
    left = read_image(record.left)  # (H, W, 3) uint8
    right = read_image(record.right)  # (H, W, 3) uint8
    scale = float(record.meta.get("disp_scale", 256.0))
    disp = disp_override
    if disp is None and record.disp is not None:
        disp = read_disparity(record.disp, scale=scale)  # (H, W) float32, invalid = 0
    nonocc = None
    kind = record.meta.get("nonocc_kind")
    if record.nonocc is not None:
        if kind == "disp":
            nonocc = read_disparity(record.nonocc, scale=scale) > 0
        elif kind == "mask255":
            nonocc = mask_equals(record.nonocc, 255)
        else:  # pragma: no cover - reader bug
            raise RuntimeError(f"{record.id}: unknown nonocc_kind {kind!r}")
    valid = (disp > 0) if (disp is not None and record.meta.get("sparse")) else None
    sample = StereoSample(
        id=record.id,
        source=record.source,
        left=left,
        right=right,
        disp=disp,
        valid=valid,
        nonocc=nonocc,
        provenance={"files": record.files(), **{k: v for k, v in record.meta.items() if k != "nonocc_kind"}},
    )
    return check_same_size(sample, record)
