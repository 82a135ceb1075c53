"""Where a benchmark's pairs come from: small picklable loaders (``ids()`` + ``load(id)``) shipped to workers.

* :class:`SourceLoader`: a ``booster.data.sources`` reader (KITTI, ETH3D, Middlebury, DrivingStereo, ...).
* ``middlebury-motorcycle``: the ``motorcycle`` source (scikit-image's Middlebury 2014 pair) through a
  SourceLoader; :class:`MotorcycleLoader` reads ``skimage.data.stereo_motorcycle`` directly as a fallback.
* :class:`ProceduralLoader`: held-out procedural scenes, a fixed seed range, rendered on demand.
* :class:`InMemoryLoader`: a list of samples (tests, notebooks).
"""

from __future__ import annotations

import os
from typing import Any

from booster import storage
from booster.data.sample import StereoSample
from booster.errors import DataError
from booster.evaluate.protocols import Protocol
from booster.io.disparity import clean_disparity


class PairLoader:
    """Base: ``ids()`` lists pair ids in a fixed order; ``load(id)`` returns a StereoSample with gt."""

    def ids(self) -> list[str]:
        raise NotImplementedError

    def load(self, pair_id: str) -> StereoSample:
        raise NotImplementedError


class InMemoryLoader(PairLoader):
    def __init__(self, samples: list[StereoSample]):
        self._samples = {s.id: s for s in samples}
        if len(self._samples) != len(samples):
            raise DataError("InMemoryLoader: sample ids must be unique")

    def ids(self) -> list[str]:
        return list(self._samples)

    def load(self, pair_id: str) -> StereoSample:
        return self._samples[pair_id]


class SourceLoader(PairLoader):
    """Pairs listed once by ``get_source(name).list(root, **options)``; records travel with the loader."""

    def __init__(self, source: str, root: str | os.PathLike | None, options: dict[str, Any] | None = None):
        from booster.data.sources import get_source

        self.source = source
        src = get_source(source)
        self._records = {r.id: r for r in src.list(root, **(options or {}))}
        if not self._records:
            raise DataError(f"benchmark source '{source}' found no pairs under {root}")

    def ids(self) -> list[str]:
        return list(self._records)

    def load(self, pair_id: str) -> StereoSample:
        from booster.data.sources import get_source

        return get_source(self.source).load(self._records[pair_id])


class MotorcycleLoader(PairLoader):
    """Fallback for the one Middlebury 2014 pair scikit-image ships, used only when the ``motorcycle``
    source is unavailable (no occlusion mask; inf gt = invalid)."""

    PAIR_ID = "motorcycle/motorcycle"

    def ids(self) -> list[str]:
        return [self.PAIR_ID]

    def load(self, pair_id: str) -> StereoSample:
        import skimage.data

        left, right, disp = skimage.data.stereo_motorcycle()
        return StereoSample(id=self.PAIR_ID, source="motorcycle", left=left, right=right,
                            disp=clean_disparity(disp), provenance={"origin": "skimage.data.stereo_motorcycle"})


class ProceduralLoader(PairLoader):
    """Held-out procedural scenes ``seed_start .. seed_start + count - 1`` at ``height`` x ``width``."""

    def __init__(self, seed_start: int, count: int, height: int = 256, width: int = 512):
        self.seed_start, self.count, self.height, self.width = int(seed_start), int(count), int(height), int(width)

    def ids(self) -> list[str]:
        return [f"procedural-{self.seed_start + i}" for i in range(self.count)]

    def load(self, pair_id: str) -> StereoSample:
        from booster.data.procedural import ProceduralConfig, render_scene

        seed = int(pair_id.rsplit("-", 1)[1])
        return render_scene(seed, ProceduralConfig(height=self.height, width=self.width))


def benchmark_root(protocol: Protocol, root: str | os.PathLike | None) -> storage.TreePath | None:
    """``root/<name>`` for the first of ``protocol.root_names`` that exists, else ``root`` itself (so
    ``--root`` may be one benchmark's folder or a folder holding several): a local folder or an ``s3://`` /
    ``gs://`` prefix (:class:`booster.storage.TreePath`)."""
    if root is None:
        return None
    base = storage.TreePath(root)
    for name in protocol.root_names:
        if (base / name).is_dir():
            return base / name
    return base


def loader_for(protocol: Protocol, root: str | os.PathLike | None) -> PairLoader:
    """The loader of a protocol's pairs; ``root`` as in :func:`benchmark_root`."""
    if protocol.source == "procedural":
        return ProceduralLoader(**protocol.source_options)
    if protocol.source == "motorcycle":
        try:
            return SourceLoader("motorcycle", None)
        except (ImportError, KeyError, ValueError, DataError):
            return MotorcycleLoader()
    if root is None and protocol.needs_root:
        raise DataError(f"benchmark '{protocol.name}' needs --root (the directory holding the {protocol.title} data)")
    return SourceLoader(protocol.source, benchmark_root(protocol, root), dict(protocol.source_options))
