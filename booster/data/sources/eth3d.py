"""ETH3D two-view (low-res) stereo.

Release layout (root = the folder the zips were extracted into)::

    two_view_training/<scene>/im0.png, im1.png, calib.txt, images.txt, cameras.txt
    two_view_training_gt/<scene>/disp0GT.pfm, mask0nocc.png
    two_view_test/<scene>/im0.png, im1.png

GT disparity: PFM, inf = no ground truth -> 0; ``valid = disp > 0``. ``mask0nocc.png``: 255 = non-occluded.
If the GT zip was extracted into the scene folders instead (``two_view_training/<scene>/disp0GT.pfm``)
that works too.
"""

from __future__ import annotations

from typing import Any

from booster.data.sample import StereoSample
from booster.data.sources.base import PairRecord, Source, require_dir
from booster.data.sources.config import Eth3dOptions
from booster.data.sources.loading import load_record
from booster.errors import DataError
from booster.storage import TreePath


class Eth3d(Source):
    name = "eth3d"
    options_model = Eth3dOptions

    def _list(self, root: TreePath | None, cfg: Any) -> list[PairRecord]:
        assert root is not None
        img_root = require_dir(
            root / ("two_view_training" if cfg.split == "training" else "two_view_test"),
            f"ETH3D two-view {cfg.split} images",
            hint="extract two_view_training.7z (and two_view_training_gt.7z) into the root",
        )
        scenes = sorted(d for d in img_root.iterdir() if d.is_dir() and (d / "im0.png").is_file())
        if not scenes:
            raise DataError(f"no ETH3D scenes under {img_root}: expected {img_root}/<scene>/im0.png and im1.png")
        records = []
        gt_root = root / "two_view_training_gt"
        for s in scenes:
            if cfg.split == "training":
                gt_dir = gt_root / s.name if (gt_root / s.name / "disp0GT.pfm").is_file() else s
                if not (gt_dir / "disp0GT.pfm").is_file():
                    raise DataError(
                        f"ETH3D ground truth missing for scene '{s.name}': expected {gt_root / s.name / 'disp0GT.pfm'} "
                        "(extract two_view_training_gt into the root)"
                    )
                rec = PairRecord(
                    id=f"eth3d/{s.name}", source=self.name, left=str(s / "im0.png"), right=str(s / "im1.png"),
                    disp=str(gt_dir / "disp0GT.pfm"), nonocc=str(gt_dir / "mask0nocc.png"),
                    meta={"nonocc_kind": "mask255", "sparse": True},
                )
            else:
                rec = PairRecord(id=f"eth3d/test/{s.name}", source=self.name,
                                 left=str(s / "im0.png"), right=str(s / "im1.png"))
            records.append(rec)
        return records

    def load(self, record: PairRecord) -> StereoSample:
        return load_record(record)
