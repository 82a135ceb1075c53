"""Depth Anything (V2) relative depth through transformers ``DepthAnythingForDepthEstimation``.

Pre-processing is done in torch (no torchvision): RGB in [0, 1], resized (bicubic) so the short side is
``short_side`` (518 by default) keeping the aspect ratio, both sides rounded to multiples of 14 (the
DINOv2 patch), normalised with the ImageNet mean/std. The raw output is unbounded relative inverse
depth (larger = nearer); it is resized back (bilinear) to the input size and min-max normalised per
image with an epsilon. Images are batched by their resized size; fp16 on CUDA by default.
"""

from __future__ import annotations

import numpy as np

from booster.errors import ConfigError
from booster.generate.depth.normalize import minmax_normalize

_MEAN = (0.485, 0.456, 0.406)
_STD = (0.229, 0.224, 0.225)


def model_input_size(h: int, w: int, short_side: int = 518, multiple: int = 14) -> tuple[int, int]:
    """(h', w'): short side scaled to ``short_side``, aspect kept, each side rounded to a multiple of 14."""
    s = short_side / min(h, w)
    return (max(multiple, int(round(h * s / multiple)) * multiple),
            max(multiple, int(round(w * s / multiple)) * multiple))


class DepthAnythingBackend:
    name = "depth_anything"

    def __init__(self, model: str = "depth-anything/Depth-Anything-V2-Small-hf", short_side: int = 518,
                 batch_size: int = 4, device: str = "auto", dtype: str = "auto"):
        import torch
        from transformers import DepthAnythingForDepthEstimation

        self.model_id = model
        self.short_side = int(short_side)
        self.batch_size = max(1, int(batch_size))
        self.device = ("cuda" if torch.cuda.is_available() else "cpu") if device == "auto" else device
        if dtype == "auto":
            self.dtype = torch.float16 if self.device.startswith("cuda") else torch.float32
        else:
            self.dtype = {"float32": torch.float32, "float16": torch.float16, "bfloat16": torch.bfloat16}[dtype]
        try:
            net = DepthAnythingForDepthEstimation.from_pretrained(model, dtype=self.dtype)
        except Exception as err:  # noqa: BLE001
            raise ConfigError(
                f"could not load the Depth Anything model '{model}' ({type(err).__name__}). Give a local directory "
                "saved with save_pretrained or a hub id in the Hugging Face cache, or use depth: given") from None
        self.net = net.to(self.device).eval()

    def _batch(self, imgs: list[np.ndarray], size: tuple[int, int]) -> list[np.ndarray]:
        import torch
        import torch.nn.functional as F

        x = torch.from_numpy(np.stack(imgs)).permute(0, 3, 1, 2).float() / 255.0  # (B, 3, H, W)
        x = F.interpolate(x, size=size, mode="bicubic", align_corners=False).clamp_(0, 1)
        mean = torch.tensor(_MEAN).view(1, 3, 1, 1)
        std = torch.tensor(_STD).view(1, 3, 1, 1)
        x = ((x - mean) / std).to(self.device, self.dtype)
        with torch.inference_mode():
            pred = self.net(pixel_values=x).predicted_depth  # (B, h'', w'')
        pred = pred.float().unsqueeze(1)
        pred = F.interpolate(pred, size=imgs[0].shape[:2], mode="bilinear", align_corners=False)[:, 0]
        return [minmax_normalize(p) for p in pred.cpu().numpy()]

    def __call__(self, images: list[np.ndarray]) -> list[np.ndarray]:
        """list of (H, W, 3) uint8 -> list of (H, W) float32 in [0, 1] (larger = nearer)."""
        out: list[np.ndarray | None] = [None] * len(images)
        groups: dict[tuple, list[int]] = {}
        for i, im in enumerate(images):
            h, w = im.shape[:2]
            groups.setdefault((h, w), []).append(i)
        for (h, w), idxs in groups.items():
            size = model_input_size(h, w, self.short_side)
            for s in range(0, len(idxs), self.batch_size):
                chunk = idxs[s:s + self.batch_size]
                for i, m in zip(chunk, self._batch([np.asarray(images[i], np.uint8) for i in chunk], size)):
                    out[i] = m
        return out  # type: ignore[return-value]
