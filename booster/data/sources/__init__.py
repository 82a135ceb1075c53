"""Readers for public stereo benchmarks and datasets, all yielding :class:`booster.data.sample.StereoSample`.

``get_source(name)`` with ``name`` in :data:`SOURCE_NAMES`; ``source.list(root, **options)`` ->
``list[PairRecord]`` (sorted, stable unique ids); ``source.load(record)`` -> ``StereoSample``.
Single-view image folders: :func:`booster.data.sources.single_view.list_images`.
"""

from booster.data.sources.base import PairRecord, Source
from booster.data.sources.registry import SOURCE_NAMES, get_source
from booster.data.sources.single_view import IMAGE_EXTENSIONS, list_images

__all__ = ["IMAGE_EXTENSIONS", "PairRecord", "SOURCE_NAMES", "Source", "get_source", "list_images"]
