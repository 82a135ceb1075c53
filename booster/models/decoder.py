"""Top-down decoder: carries coarse context down the pyramid (1/32 -> 1/16 -> 1/8 -> 1/4), as StereoBase
does after its MobileNetV2. Used by both encoders, so the refinement always sees decoded features."""

from __future__ import annotations

import torch
import torch.nn as nn

from booster.models.blocks import ConvNormAct, UpFuse


class TopDownDecoder(nn.Module):
    """[x4 (c0), x8 (c1), x16 (c2), x32 (c3)] -> [f4 (2c0), f8 (2c1), f16 (2c2), x32 (c3)], same strides."""

    def __init__(self, channels: list[int]):
        super().__init__()
        c0, c1, c2, c3 = channels
        self.up32_16 = UpFuse(c3, c2)
        self.up16_8 = UpFuse(2 * c2, c1)
        self.up8_4 = UpFuse(2 * c1, c0)
        self.out4 = ConvNormAct(2 * c0, 2 * c0, 3)
        self.out_channels = [2 * c0, 2 * c1, 2 * c2, c3]

    def forward(self, feats: list[torch.Tensor]) -> list[torch.Tensor]:
        x4, x8, x16, x32 = feats
        f16 = self.up32_16(x32, x16)
        f8 = self.up16_8(f16, x8)
        f4 = self.out4(self.up8_4(f8, x4))
        return [f4, f8, f16, x32]
