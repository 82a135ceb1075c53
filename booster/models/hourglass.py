"""3D hourglass cost regulariser with feature-guided excitation.

Three stride-2 3D stages (1/8, 1/16, 1/32 of the image, disparity halved each time) and two decoding
stages back to 1/8, then a transposed conv to the input resolution. After each stage the volume is
multiplied by a per-pixel, per-channel sigmoid gate predicted from the left image features of the same
scale (shared over disparity) — the "feature-guided excitation" of CoEx / IGEV / StereoBase.
"""

from __future__ import annotations

import torch
import torch.nn as nn

from booster.models.blocks import ConvNormAct, ConvNormAct3d


class FeatureExcitation(nn.Module):
    """volume (B,Cv,D,H,W), features (B,Cf,H,W) -> volume * sigmoid(gate(features)) broadcast over D."""

    def __init__(self, volume_channels: int, feature_channels: int):
        super().__init__()
        mid = max(1, feature_channels // 2)
        self.gate = nn.Sequential(ConvNormAct(feature_channels, mid, k=1, norm="batch"),
                                  nn.Conv2d(mid, volume_channels, 1))

    def forward(self, volume: torch.Tensor, features: torch.Tensor) -> torch.Tensor:
        return volume * torch.sigmoid(self.gate(features)).unsqueeze(2)


def _stage(cin: int, cout: int, stride: int) -> nn.Sequential:
    return nn.Sequential(ConvNormAct3d(cin, cout, stride=stride), ConvNormAct3d(cout, cout))


class Hourglass3D(nn.Module):
    """volume (B,c,D,H,W) at 1/4 with D, H, W divisible by 8, features [f8, f16, f32] of widths
    ``feature_channels`` -> regularised volume (B,c,D,H,W)."""

    def __init__(self, c: int, feature_channels: list[int]):
        super().__init__()
        f8, f16, f32 = feature_channels
        self.down1 = _stage(c, 2 * c, 2)      # 1/8
        self.down2 = _stage(2 * c, 4 * c, 2)  # 1/16
        self.down3 = _stage(4 * c, 6 * c, 2)  # 1/32
        self.up3 = ConvNormAct3d(6 * c, 4 * c, transposed=True)
        self.up2 = ConvNormAct3d(4 * c, 2 * c, transposed=True)
        self.up1 = ConvNormAct3d(2 * c, c, norm=False, activation=None, transposed=True)
        self.agg16 = nn.Sequential(ConvNormAct3d(8 * c, 4 * c, k=1), ConvNormAct3d(4 * c, 4 * c),
                                   ConvNormAct3d(4 * c, 4 * c))
        self.agg8 = nn.Sequential(ConvNormAct3d(4 * c, 2 * c, k=1), ConvNormAct3d(2 * c, 2 * c),
                                  ConvNormAct3d(2 * c, 2 * c))
        self.ex8 = FeatureExcitation(2 * c, f8)
        self.ex16 = FeatureExcitation(4 * c, f16)
        self.ex32 = FeatureExcitation(6 * c, f32)
        self.ex16_up = FeatureExcitation(4 * c, f16)
        self.ex8_up = FeatureExcitation(2 * c, f8)

    def forward(self, volume: torch.Tensor, feats: list[torch.Tensor]) -> torch.Tensor:
        f8, f16, f32 = feats
        v8 = self.ex8(self.down1(volume), f8)      # (B,2c,D/2,H/8,W/8)
        v16 = self.ex16(self.down2(v8), f16)       # (B,4c,D/4,H/16,W/16)
        v32 = self.ex32(self.down3(v16), f32)      # (B,6c,D/8,H/32,W/32)
        v16 = self.ex16_up(self.agg16(torch.cat([self.up3(v32), v16], 1)), f16)
        v8 = self.ex8_up(self.agg8(torch.cat([self.up2(v16), v8], 1)), f8)
        return self.up1(v8)                        # (B,c,D,H/4,W/4)
