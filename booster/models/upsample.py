"""Learned convex upsampling ×4: each full-resolution pixel is a softmax-weighted mix of the 3×3
neighbourhood of its low-resolution parent (StereoBase / IGEV "superpixel" weights)."""

from __future__ import annotations

import torch
import torch.nn as nn
import torch.nn.functional as F

from booster.models.blocks import UpFuse


def convex_upsample(disp: torch.Tensor, weights: torch.Tensor, factor: int = 4) -> torch.Tensor:
    """disp (B,1,h,w) in full-resolution px, weights (B,9,factor*h,factor*w) summing to 1 over dim 1
    -> (B,1,factor*h,factor*w)."""
    b, _, h, w = disp.shape
    nb = F.unfold(disp, 3, padding=1).view(b, 9, h, w)  # 3×3 neighbours (zero outside)
    nb = F.interpolate(nb, scale_factor=factor, mode="nearest")  # (B,9,fh,fw)
    return (nb * weights).sum(dim=1, keepdim=True)


class UpsampleWeights(nn.Module):
    """features (B,C,H/4,W/4) + image stem (B,S,H/2,W/2) -> convex weights (B,9,H,W) (softmax over 9)."""

    def __init__(self, channels: int, stem_channels: int, norm: str = "instance"):
        super().__init__()
        self.fuse = UpFuse(channels, stem_channels, norm=norm)  # -> (B, 2S, H/2, W/2)
        self.out = nn.ConvTranspose2d(2 * stem_channels, 9, 4, stride=2, padding=1)

    def forward(self, feat: torch.Tensor, stem2: torch.Tensor) -> torch.Tensor:
        return F.softmax(self.out(self.fuse(feat, stem2)), dim=1)
