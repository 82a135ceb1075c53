"""DrivingStereo (Yang et al. 2019): driving sequences with sparse LiDAR-derived disparity.

Release layouts (root = the folder the downloads were extracted into)::

    train (half-size only):  train-left-image/<seq>/<frame>.jpg   train-right-image/<seq>/<frame>.jpg
                             train-disparity-map/<seq>/<frame>.png
    test:                    test-left-image/left-image-{half,full}-size/<seq>/<frame>.jpg
                             test-right-image/right-image-{half,full}-size/<seq>/<frame>.jpg
                             test-disparity-map/disparity-map-{half,full}-size/<seq>/<frame>.png
                             (half-size also accepted flat: test-left-image/<seq>/...)
    weather subsets:         <sunny|cloudy|foggy|rainy>/left-image-{half,full}-size/<frame>.(jpg|png)
                             .../right-image-{half,full}-size/  .../disparity-map-{half,full}-size/<frame>.png

Disparity: 16-bit PNG, px = value / 256 (half-size) or / 128 (full-size; override with ``disp_scale``),
0 = invalid; ``valid = disp > 0``. Right image and disparity share the left image's relative path
(disparity with ``.png``).
"""

from __future__ import annotations

import os
from typing import Any

from booster.data.sample import StereoSample
from booster.data.sources.base import PairRecord, Source, require_dir
from booster.data.sources.config import DrivingStereoOptions
from booster.data.sources.loading import load_record
from booster.errors import DataError
from booster.storage import TreePath

_IMAGE_EXTS = (".jpg", ".jpeg", ".png")


def _folders(root: TreePath, split: str, res: str) -> tuple[TreePath, TreePath, TreePath]:
    """(left, right, disparity) folders for a split and resolution."""
    if split == "train":
        if res != "half":
            raise DataError("DrivingStereo: the training set is released at half size only; use resolution='half'")
        return root / "train-left-image", root / "train-right-image", root / "train-disparity-map"
    if split == "test":
        nested = root / "test-left-image" / f"left-image-{res}-size"
        flat_ok = (
            res == "half"
            and (root / "test-left-image").is_dir()
            and not any((root / "test-left-image").glob("left-image-*-size"))
        )
        if not flat_ok:
            return (nested, root / "test-right-image" / f"right-image-{res}-size",
                    root / "test-disparity-map" / f"disparity-map-{res}-size")
        return root / "test-left-image", root / "test-right-image", root / "test-disparity-map"
    base = root / split  # weather subset
    return base / f"left-image-{res}-size", base / f"right-image-{res}-size", base / f"disparity-map-{res}-size"


def _images_under(folder: TreePath) -> list[str]:
    """Image files under ``folder`` (recursive), as posix paths relative to it, sorted folder by folder (one
    recursive listing on object storage)."""
    out = []
    for dirpath, dirnames, filenames in folder.walk():
        dirnames.sort()
        for f in filenames:
            if os.path.splitext(f)[1].lower() in _IMAGE_EXTS:
                out.append((dirpath / f).relative_to(folder))
    return sorted(out, key=lambda rel: rel.split("/"))


class DrivingStereo(Source):
    name = "drivingstereo"
    options_model = DrivingStereoOptions

    def _list(self, root: TreePath | None, cfg: Any) -> list[PairRecord]:
        assert root is not None
        left_dir, right_dir, disp_dir = _folders(root, cfg.split, cfg.resolution)
        what = f"DrivingStereo {cfg.split} {cfg.resolution}-size"
        require_dir(left_dir, f"{what} left images")
        require_dir(right_dir, f"{what} right images")
        require_dir(disp_dir, f"{what} disparity maps")
        rels = _images_under(left_dir)
        if not rels:
            raise DataError(f"no images under {left_dir}: expected {what} left images (.jpg/.png)")
        scale = cfg.scale()
        return [
            PairRecord(
                id=f"drivingstereo/{cfg.split}/{cfg.resolution}/{os.path.splitext(rel)[0]}",
                source=self.name,
                left=str(left_dir / rel),
                right=str(right_dir / rel),
                disp=str(disp_dir / (os.path.splitext(rel)[0] + ".png")),
                meta={"disp_scale": scale, "sparse": True, "split": cfg.split, "resolution": cfg.resolution},
            )
            for rel in rels
        ]

    def load(self, record: PairRecord) -> StereoSample:
        return load_record(record)
