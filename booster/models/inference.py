"""Running a stereo model on numpy images: one pair -> disparity (H, W) float32 in px."""

from __future__ import annotations

import numpy as np
import torch

from booster.errors import DataError


def to_tensor(image: np.ndarray) -> torch.Tensor:
    """(H,W,3) uint8 RGB -> (1,3,H,W) float32 in [0,255]."""
    return torch.from_numpy(np.ascontiguousarray(image)).permute(2, 0, 1).unsqueeze(0).float()


@torch.inference_mode()
def predict_pair(model: torch.nn.Module, left: np.ndarray, right: np.ndarray, iters: int | None = None,
                 device: str | torch.device = "cpu") -> np.ndarray:
    """Disparity of the left view, (H, W) float32 px, for uint8 RGB ``left``/``right`` (H, W, 3)."""
    if left.shape != right.shape:
        raise DataError(f"left and right images differ in size: {left.shape} vs {right.shape}")
    if left.ndim != 3 or left.shape[2] != 3:
        raise DataError(f"expected (H, W, 3) RGB images, got {left.shape}")
    was_training = model.training
    model.eval()
    try:
        out = model(to_tensor(left).to(device), to_tensor(right).to(device), iters=iters)
    finally:
        model.train(was_training)
    return out["disp"][0, 0].float().cpu().numpy()
