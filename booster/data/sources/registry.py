"""Name -> Source registry: ``get_source('kitti2015').list(root)``."""

from __future__ import annotations

from booster.data.sources.base import Source
from booster.errors import DataError


def _sources() -> dict[str, type[Source]]:
    from booster.data.sources.drivingstereo import DrivingStereo
    from booster.data.sources.eth3d import Eth3d
    from booster.data.sources.kitti2012 import Kitti2012
    from booster.data.sources.kitti2015 import Kitti2015
    from booster.data.sources.middlebury import Middlebury
    from booster.data.sources.motorcycle import Motorcycle
    from booster.data.sources.sceneflow import SceneFlow

    classes = [SceneFlow, Kitti2012, Kitti2015, Eth3d, Middlebury, DrivingStereo, Motorcycle]
    return {c.name: c for c in classes}


SOURCE_NAMES = ("sceneflow", "kitti2012", "kitti2015", "eth3d", "middlebury", "drivingstereo", "motorcycle")


def get_source(name: str) -> Source:
    """The Source registered under ``name``; DataError listing the known names otherwise."""
    table = _sources()
    key = name.strip().lower()
    if key not in table:
        raise DataError(f"unknown dataset source '{name}'; choose one of: {', '.join(SOURCE_NAMES)}")
    return table[key]()
