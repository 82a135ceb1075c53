"""Hole-filling backends for warped right views: none / background / telea / ns / sd.

Every backend is a callable ``inpainter(images, holes, seeds, donors=None) -> list of images``:
``images`` (H, W, 3) uint8 warped right views (holes are 0), ``holes`` (H, W) bool, ``seeds`` one int
per image (for stochastic backends), ``donors`` one (h, w, 3) uint8 image per item for ``background``.
Only hole pixels change; all other pixels are returned exactly as given.
"""

from __future__ import annotations

from booster.generate.inpaint.background import BackgroundInpainter
from booster.generate.inpaint.classical import CV2Inpainter, NoInpainter

BACKENDS = ("none", "background", "telea", "ns", "sd")


def build_inpainter(name: str, **opts):
    """Backend by name. ``opts``: radius (cv2); model, steps, guidance, prompt, batch_size, device, dtype (sd)."""
    if name == "none":
        return NoInpainter()
    if name == "background":
        return BackgroundInpainter()
    if name in ("telea", "ns"):
        return CV2Inpainter(name, radius=opts.get("radius", 3))
    if name == "sd":
        from booster.generate.inpaint.sd import SDInpainter

        return SDInpainter(**{k: v for k, v in opts.items() if k != "radius"})
    raise ValueError(f"unknown inpainting backend {name!r}; choose one of {', '.join(BACKENDS)}")


__all__ = ["BACKENDS", "build_inpainter", "BackgroundInpainter", "CV2Inpainter", "NoInpainter"]
