"""Procedural stereo scenes: the embedded stand-in for SceneFlow and a source of single-view images
with known relative depth (for the DiffMFS path).

``render_scene(seed, cfg)`` draws a far slanted background plane plus layered objects (polygons,
ellipses, slanted planes, poles and wires) at random depths, textures them with crops of the
photographs scikit-image ships mixed with procedural noise, and renders both views with exact
sub-pixel disparity, the left view's non-occlusion mask and normalised inverse depth ``mono``.
"""

from __future__ import annotations

from collections import Counter

import numpy as np

from booster.data.procedural.config import ProceduralConfig
from booster.data.procedural.render import nonoccluded, render_left, render_right
from booster.data.procedural.scene import Layer, sample_layers
from booster.data.procedural.textures import photo_pool
from booster.data.sample import StereoSample

__all__ = ["ProceduralConfig", "render_scene", "single_view_image", "scene_layers", "normalise_disparity"]


def _to_uint8(rgb: np.ndarray) -> np.ndarray:
    return np.clip(np.rint(rgb), 0, 255).astype(np.uint8)


def normalise_disparity(disp: np.ndarray) -> np.ndarray:
    """(H, W) -> float32 in [0, 1], 1 = nearest (largest disparity)."""
    lo, hi = float(disp.min()), float(disp.max())
    return ((disp - lo) / max(hi - lo, 1e-9)).astype(np.float32)


def scene_layers(seed: int, cfg: ProceduralConfig | None = None) -> list[Layer]:
    """The layers of scene ``seed`` (background first, then far to near)."""
    cfg = cfg or ProceduralConfig()
    return sample_layers(np.random.default_rng(int(seed)), cfg)


def _provenance(seed: int, cfg: ProceduralConfig, layers: list[Layer]) -> dict:
    return {
        "generator": "procedural",
        "seed": int(seed),
        "config_hash": cfg.config_hash(),
        "layers": dict(Counter(layer.kind for layer in layers)),
        "textures": "photos+noise" if (cfg.use_photos and photo_pool()) else "noise",
    }


def render_scene(seed: int, cfg: ProceduralConfig | None = None) -> StereoSample:
    """A stereo sample with exact ``disp`` (float32 px, > 0 everywhere), ``nonocc`` and ``mono``."""
    cfg = cfg or ProceduralConfig()
    layers = scene_layers(seed, cfg)
    left, disp, label = render_left(layers, cfg)
    right = render_right(layers, cfg)
    nonocc = nonoccluded(layers, cfg, disp, label)
    disp32 = disp.astype(np.float32)
    return StereoSample(
        id=f"procedural-{int(seed)}",
        source="procedural",
        left=_to_uint8(left),
        right=_to_uint8(right),
        disp=disp32,
        valid=None,
        nonocc=nonocc,
        mono=normalise_disparity(disp32),
        provenance=_provenance(seed, cfg, layers),
    )


def single_view_image(seed: int, cfg: ProceduralConfig | None = None) -> tuple[np.ndarray, np.ndarray]:
    """(image (H, W, 3) uint8, mono (H, W) float32 in [0, 1], larger = nearer): the left view only."""
    cfg = cfg or ProceduralConfig()
    layers = scene_layers(seed, cfg)
    left, disp, _ = render_left(layers, cfg)
    return _to_uint8(left), normalise_disparity(disp.astype(np.float32))
