"""Middlebury MiddEval3 (v3) stereo.

Release layout (root = the ``MiddEval3`` folder, or the folder that contains it)::

    MiddEval3/trainingF|H|Q/<scene>/im0.png, im1.png, calib.txt      (MiddEval3-data-*.zip)
    MiddEval3/trainingF|H|Q/<scene>/disp0GT.pfm, mask0nocc.png       (MiddEval3-GT0-*.zip, same folders)
    MiddEval3/testF|H|Q/<scene>/im0.png, im1.png

GT: PFM with inf = unknown -> 0, ``valid = disp > 0``. ``mask0nocc.png``: 255 = non-occluded,
128 = occluded, 0 = no GT; ``nonocc = mask == 255``.
"""

from __future__ import annotations

from typing import Any

from booster.data.sample import StereoSample
from booster.data.sources.base import PairRecord, Source, require_dir
from booster.data.sources.config import MiddleburyOptions
from booster.data.sources.loading import load_record
from booster.errors import DataError
from booster.storage import TreePath


class Middlebury(Source):
    name = "middlebury"
    options_model = MiddleburyOptions

    def _list(self, root: TreePath | None, cfg: Any) -> list[PairRecord]:
        assert root is not None
        folder = f"{cfg.split}{cfg.resolution}"
        if not (root / folder).is_dir() and (root / "MiddEval3" / folder).is_dir():
            root = root / "MiddEval3"
        base = require_dir(
            root / folder, f"Middlebury MiddEval3 '{folder}' folder",
            hint=f"pass the MiddEval3 folder that contains {folder}/<scene>/im0.png",
        )
        scenes = sorted(d for d in base.iterdir() if d.is_dir() and (d / "im0.png").is_file())
        if not scenes:
            raise DataError(f"no Middlebury scenes under {base}: expected {base}/<scene>/im0.png and im1.png")
        records = []
        has_gt = cfg.split == "training"
        if has_gt and not any((s / "disp0GT.pfm").is_file() for s in scenes):
            raise DataError(
                f"Middlebury ground truth not found: expected {scenes[0] / 'disp0GT.pfm'} "
                f"(extract MiddEval3-GT0-{cfg.resolution}.zip into the same MiddEval3 folder)"
            )
        for s in scenes:
            tag = f"middlebury/{cfg.resolution}/{s.name}" if has_gt else f"middlebury/test{cfg.resolution}/{s.name}"
            records.append(
                PairRecord(
                    id=tag, source=self.name, left=str(s / "im0.png"), right=str(s / "im1.png"),
                    disp=str(s / "disp0GT.pfm") if has_gt else None,
                    nonocc=str(s / "mask0nocc.png") if has_gt else None,
                    meta={"nonocc_kind": "mask255", "sparse": True, "resolution": cfg.resolution} if has_gt
                    else {"resolution": cfg.resolution},
                )
            )
        return records

    def load(self, record: PairRecord) -> StereoSample:
        return load_record(record)
