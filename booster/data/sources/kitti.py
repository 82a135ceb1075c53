"""KITTI stereo 2012 and 2015 (shared logic; kitti2012.py / kitti2015.py name the folders).

Release layout (the root is the folder that holds ``training/`` and ``testing/``)::

    2012: training/colored_0/000000_10.png  colored_1/  disp_occ/  disp_noc/     (16-bit PNG, /256)
    2015: training/image_2/000000_10.png    image_3/    disp_occ_0/  disp_noc_0/

Only ``*_10.png`` frames have ground truth (``*_11`` are the next frames for scene flow) and are listed.
``disp`` is the occ map (or noc with ``gt='noc'``), ``valid = disp > 0`` (sparse LiDAR GT), and
``nonocc`` = pixels with a value in the noc map (noc ⊂ occ; occluded and no-GT pixels are False).
"""

from __future__ import annotations

from typing import Any

from booster.data.sample import StereoSample
from booster.data.sources.base import PairRecord, Source, require_dir
from booster.data.sources.config import KittiOptions
from booster.data.sources.loading import load_record
from booster.storage import TreePath


class KittiSource(Source):
    options_model = KittiOptions
    left_dir: str = ""
    right_dir: str = ""
    occ_dir: str = ""
    noc_dir: str = ""

    def _split_dir(self, root: TreePath, split: str) -> TreePath:
        if not (root / split).is_dir() and root.name == split:
            return root  # the user pointed at training/ itself
        return require_dir(
            root / split,
            f"the KITTI {self.name[-4:]} '{split}' folder",
            hint=f"pass the folder that contains {split}/{self.left_dir}/ and {split}/{self.right_dir}/",
        )

    def _list(self, root: TreePath | None, cfg: Any) -> list[PairRecord]:
        assert root is not None
        base = self._split_dir(root, cfg.split)
        left_dir = require_dir(base / self.left_dir, f"KITTI left images ({self.left_dir}/)")
        right_dir = require_dir(base / self.right_dir, f"KITTI right images ({self.right_dir}/)")
        has_gt = cfg.split == "training"
        if has_gt:
            require_dir(base / self.occ_dir, f"KITTI ground truth ({self.occ_dir}/)")
            require_dir(base / self.noc_dir, f"KITTI ground truth ({self.noc_dir}/)")
        gt_dir = self.occ_dir if cfg.gt == "occ" else self.noc_dir
        records = []
        for lp in sorted(left_dir.glob("*_10.png")):
            records.append(
                PairRecord(
                    id=f"{self.name}/{lp.stem}" if cfg.split == "training" else f"{self.name}/testing/{lp.stem}",
                    source=self.name,
                    left=str(lp),
                    right=str(right_dir / lp.name),
                    disp=str(base / gt_dir / lp.name) if has_gt else None,
                    nonocc=str(base / self.noc_dir / lp.name) if has_gt else None,
                    meta={"disp_scale": 256.0, "nonocc_kind": "disp", "sparse": True, "gt": cfg.gt} if has_gt else {},
                )
            )
        return records

    def load(self, record: PairRecord) -> StereoSample:
        return load_record(record)
