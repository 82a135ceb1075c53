"""SceneFlow (Mayer et al. 2016): FlyingThings3D, Monkaa and Driving, final or clean pass, PFM disparity.

Release layout (root = the folder holding one folder per subset, as the archives extract)::

    FlyingThings3D/frames_finalpass/TRAIN|TEST/A|B|C/0000/left|right/0006.png
    FlyingThings3D/disparity/TRAIN|TEST/A|B|C/0000/left/0006.pfm
    Monkaa/frames_finalpass/<scene>/left|right/0000.png       Monkaa/disparity/<scene>/left/0000.pfm
    Driving/frames_finalpass/<15|35mm_focallength>/<scene_backwards|forwards>/<fast|slow>/left|right/0001.png
    Driving/disparity/.../left/0001.pfm

(subset folders may also be lower-case; ``frames_cleanpass`` for the clean pass.) Dense GT: no valid
mask; ``disp`` is the left disparity (invalid values, if any, -> 0).
"""

from __future__ import annotations

import os
from typing import Any

from booster.data.sample import StereoSample
from booster.data.sources.base import PairRecord, Source, first_existing_dir, require_dir
from booster.data.sources.config import SceneFlowOptions
from booster.data.sources.loading import load_record
from booster.errors import DataError
from booster.storage import TreePath

SUBSET_DIRS = {
    "flyingthings3d": ["FlyingThings3D", "flyingthings3d"],
    "monkaa": ["Monkaa", "monkaa"],
    "driving": ["Driving", "driving"],
}


def _left_frames(frames_dir: TreePath) -> list[tuple[str, ...]]:
    """The parts of the relative path of every ``.../left/*.png`` under frames_dir, sorted (one recursive listing
    on object storage)."""
    out = []
    for dirpath, dirnames, filenames in frames_dir.walk():
        dirnames.sort()
        if dirpath.name != "left":
            continue
        rel_dir = dirpath.relative_to(frames_dir)
        out.extend((*rel_dir.split("/"), f) for f in filenames if f.lower().endswith(".png"))
    return sorted(out)


def _swap_left(rel: tuple[str, ...], to: str) -> str:
    parts = list(rel)
    parts[-2] = to  # .../left/0006.png -> .../right/0006.png
    return "/".join(parts)


class SceneFlow(Source):
    name = "sceneflow"
    options_model = SceneFlowOptions

    def _subset_roots(self, root: TreePath, cfg: Any) -> dict[str, TreePath]:
        found = {k: first_existing_dir(root, names) for k, names in SUBSET_DIRS.items()}
        wanted = cfg.subsets or [k for k, v in found.items() if v is not None]
        if not wanted:
            raise DataError(
                f"no SceneFlow subset under {root}: expected {root}/FlyingThings3D/, {root}/Monkaa/ or {root}/Driving/ "
                f"each with frames_{cfg.frames}/ and disparity/"
            )
        out = {}
        for k in wanted:
            if found[k] is None:
                raise DataError(f"SceneFlow subset '{k}' not found: expected {root / SUBSET_DIRS[k][0]}")
            out[k] = found[k]
        return out

    def _list(self, root: TreePath | None, cfg: Any) -> list[PairRecord]:
        assert root is not None
        records = []
        for subset, sroot in self._subset_roots(root, cfg).items():
            frames = require_dir(sroot / f"frames_{cfg.frames}", f"SceneFlow {subset} {cfg.frames} images")
            disp = require_dir(sroot / "disparity", f"SceneFlow {subset} disparity")
            if subset == "flyingthings3d":
                splits = {"train": ["TRAIN"], "test": ["TEST"], "all": ["TRAIN", "TEST"]}[cfg.split]
                tops = [require_dir(frames / s, f"FlyingThings3D {s} folder") for s in splits]
            else:
                if cfg.split == "test":
                    continue  # Monkaa and Driving have no test split
                tops = [frames]
            for top in tops:
                for rel_top in _left_frames(top):
                    rel = rel_top if top == frames else (top.name, *rel_top)  # the parts of the path under frames
                    key = "/".join((*rel[:-2], os.path.splitext(rel[-1])[0]))  # drop 'left/' and '.png'
                    records.append(
                        PairRecord(
                            id=f"sceneflow/{subset}/{cfg.frames}/{key}",
                            source=self.name,
                            left=str(frames / "/".join(rel)),
                            right=str(frames / _swap_left(rel, "right")),
                            disp=str((disp / "/".join(rel)).with_suffix(".pfm")),
                            meta={"subset": subset, "frames": cfg.frames},
                        )
                    )
            if not any(r.meta["subset"] == subset for r in records):
                raise DataError(f"no SceneFlow frames found: expected {frames}/.../left/*.png")
        if not records:
            raise DataError(f"no SceneFlow pairs under {root} for split '{cfg.split}': "
                            "only FlyingThings3D has a TEST split")
        return records

    def load(self, record: PairRecord) -> StereoSample:
        return load_record(record)
