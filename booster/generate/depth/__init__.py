"""Monocular depth backends: images in, relative disparity in [0, 1] out (one map per image, input size).

* ``given``: the depth comes with the input (procedural scenes, files); :func:`normalize_given`.
* ``depth_anything``: Depth Anything (V2) through transformers, :class:`DepthAnythingBackend`.
"""

from __future__ import annotations

from booster.generate.depth.normalize import minmax_normalize, normalize_given

BACKENDS = ("given", "depth_anything")


def build_depth_backend(name: str, **opts):
    if name == "depth_anything":
        from booster.generate.depth.depth_anything import DepthAnythingBackend

        return DepthAnythingBackend(**opts)
    if name == "given":
        return None
    raise ValueError(f"unknown depth backend {name!r}; choose one of {', '.join(BACKENDS)}")


__all__ = ["BACKENDS", "build_depth_backend", "minmax_normalize", "normalize_given"]
