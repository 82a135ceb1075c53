"""The exported computation and its contract, shared by the exporter and the onnxruntime predictor.

Graph: inputs ``left``, ``right`` (B, 3, H, W) float32 RGB in [0, 255]; output ``disparity``
(B, 1, H, W) float32 px. B is dynamic; H and W are dynamic multiples of :data:`MULTIPLE` (>= 64), unless
the graph was exported with a static size. Padding policy: the graph itself does no padding (H, W are
already multiples of 32); the caller replicate-pads bottom/right to the next multiple of 32 and crops
the output back, exactly what :class:`~booster.models.stereo_model.StereoModel` does inside, so the two
agree pixel for pixel.
"""

from __future__ import annotations

import numpy as np
import torch

from booster.models.stereo_model import MIN_SIDE, MULTIPLE

INPUT_NAMES = ("left", "right")
OUTPUT_NAME = "disparity"
OPSET = 18  # the opset torch 2.13's dynamo exporter was measured to export and onnxruntime to run


class DisparityGraph(torch.nn.Module):
    """``forward(left, right) -> disparity``: a StereoModel with the refinement iterations fixed."""

    def __init__(self, model: torch.nn.Module, iters: int):
        super().__init__()
        self.model = model
        self.iters = int(iters)

    def forward(self, left: torch.Tensor, right: torch.Tensor) -> torch.Tensor:
        return self.model(left, right, iters=self.iters)["disp"]  # (B,1,H,W)


def padded_size(height: int, width: int, multiple: int = MULTIPLE) -> tuple[int, int]:
    """(H, W) rounded up to multiples of ``multiple``; sides below MIN_SIDE are refused, as by the model."""
    if height < MIN_SIDE or width < MIN_SIDE:
        raise ValueError(f"images must be at least {MIN_SIDE}x{MIN_SIDE}, got {height}x{width}")
    return height + (-height) % multiple, width + (-width) % multiple


def pad_batch(images: np.ndarray, size: tuple[int, int]) -> np.ndarray:
    """(B, H, W, C) -> (B, Hp, Wp, C), replicate-padded at the bottom/right."""
    b, h, w, _ = images.shape
    hp, wp = size
    if (hp, wp) == (h, w):
        return images
    return np.pad(images, ((0, 0), (0, hp - h), (0, wp - w), (0, 0)), mode="edge")
