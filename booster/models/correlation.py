"""Cost volumes over disparity candidates 0..D-1 at one scale (left view as reference).

Right-image features are shifted right by d (so pixel x of the left view meets x-d of the right); where
x < d there is no partner and the volume is 0.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F


def shift_right(x: torch.Tensor, d: int) -> torch.Tensor:
    """(B,C,H,W) -> same shape, out[..., x] = x[..., x-d] for x >= d, 0 before."""
    if d == 0:
        return x
    return F.pad(x[..., : x.shape[-1] - d], (d, 0))


def groupwise_correlation(left: torch.Tensor, right: torch.Tensor, max_disp: int, groups: int) -> torch.Tensor:
    """Group-wise correlation volume: left, right (B,C,H,W), C divisible by ``groups`` ->
    (B, groups, max_disp, H, W); entry g,d,y,x is the mean over the g-th channel group of
    left[y,x] * right[y,x-d]."""
    b, c, h, w = left.shape
    if c % groups:
        raise ValueError(f"feature channels {c} not divisible by {groups} groups")
    slices = []
    for d in range(max_disp):
        prod = left * shift_right(right, d)  # (B,C,H,W), zero where x < d
        slices.append(prod.view(b, groups, c // groups, h, w).mean(dim=2))
    return torch.stack(slices, dim=2)


def concat_volume(left: torch.Tensor, right: torch.Tensor, max_disp: int) -> torch.Tensor:
    """Concatenation volume: (B,C,H,W) x2 -> (B, 2C, max_disp, H, W); both halves 0 where x < d."""
    w = left.shape[-1]
    slices = []
    for d in range(max_disp):
        valid = (torch.arange(w, device=left.device) >= d).to(left.dtype)  # (W,)
        slices.append(torch.cat([left * valid, shift_right(right, d)], dim=1))
    return torch.stack(slices, dim=2)


def soft_argmin(logits: torch.Tensor) -> torch.Tensor:
    """(B, D, H, W) matching scores (higher = better) -> expected disparity (B, 1, H, W) under softmax over D."""
    prob = F.softmax(logits, dim=1)
    d = torch.arange(logits.shape[1], device=logits.device, dtype=logits.dtype).view(1, -1, 1, 1)
    return (prob * d).sum(dim=1, keepdim=True)
