"""The one place a generator config becomes model backends: the depth backend from ``cfg.depth``, the
inpainter from ``cfg.inpaint`` (SD settings from ``cfg.inpaint.sd``); device and dtype from the top level.

Every call site (Ray actors in :mod:`booster.generate.stages`, :func:`booster.generate.single_view.generate_pair`,
the benchmarks) builds through these two functions, so a new setting is wired once.
"""

from __future__ import annotations

from booster.generate.config import GenerateConfig


def depth_backend(cfg: GenerateConfig):
    """Depth Anything for ``depth.backend: depth_anything``; None for ``given`` (the depth comes with the input)."""
    from booster.generate.depth import build_depth_backend

    d = cfg.depth
    if d.backend == "given":
        return None
    return build_depth_backend(d.backend, model=d.model, short_side=d.short_side, batch_size=d.batch_size,
                               device=cfg.device, dtype=cfg.dtype)


def inpainter(cfg: GenerateConfig):
    """The hole filler named by ``inpaint.method`` (a callable, see :mod:`booster.generate.inpaint`)."""
    from booster.generate.inpaint import build_inpainter

    i = cfg.inpaint
    if i.method == "sd":
        return build_inpainter("sd", model=i.sd.model, steps=i.sd.steps, guidance=i.sd.guidance,
                               prompt=i.sd.prompt, batch_size=i.sd.batch_size, device=cfg.device, dtype=cfg.dtype)
    return build_inpainter(i.method, radius=i.radius)


def depth_name(cfg: GenerateConfig) -> str:
    """What provenance records as the depth source: the model for Depth Anything, else ``given``."""
    return cfg.depth.model if cfg.depth.backend == "depth_anything" else "given"
