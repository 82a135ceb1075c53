"""StereoBase's encoder: MobileNetV2 pyramid (1/4 .. 1/32) followed by the top-down decoder."""

from __future__ import annotations

import torch
import torch.nn as nn

from booster.models.config import MobileNetV2Config
from booster.models.decoder import TopDownDecoder
from booster.models.mobilenetv2 import MobileNetV2Features


class MobileNetEncoder(nn.Module):
    """ImageNet-normalised (B,3,H,W) -> 4 maps at 1/4, 1/8, 1/16, 1/32 with ``out_channels`` widths."""

    def __init__(self, cfg: MobileNetV2Config):
        super().__init__()
        self.backbone = MobileNetV2Features(cfg.width_mult)
        self.decoder = TopDownDecoder(self.backbone.out_channels)
        self.out_channels = self.decoder.out_channels

    def forward(self, x: torch.Tensor) -> list[torch.Tensor]:
        return self.decoder(self.backbone(x))
