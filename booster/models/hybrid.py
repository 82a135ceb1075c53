"""BooSTer's hybrid encoder: VGG19 pyramid (1/4, 1/8, 1/16) + DINOv2 tokens (1/32), each adapted to the
refinement's widths, then the top-down decoder that spreads DINOv2's context into the finer levels."""

from __future__ import annotations

from typing import Any

import torch
import torch.nn as nn

from booster.models.blocks import ConvNormAct
from booster.models.config import HybridConfig
from booster.models.decoder import TopDownDecoder
from booster.models.dinov2 import DinoV2Encoder
from booster.models.vgg19 import VGG19Features, load_vgg19_weights


class HybridEncoder(nn.Module):
    """ImageNet-normalised (B,3,H,W), H, W multiples of 32 ->
    [(B,o0,H/4,W/4), (B,o1,H/8,W/8), (B,o2,H/16,W/16), (B,o3,H/32,W/32)] with o = ``out_channels``."""

    def __init__(self, cfg: HybridConfig, dino_hf_config: dict[str, Any] | None = None, load_weights: bool = True):
        super().__init__()
        self.vgg = VGG19Features(cfg.vgg.width_mult)
        if cfg.vgg.weights and load_weights:
            load_vgg19_weights(self.vgg, cfg.vgg.weights)
        if cfg.vgg.freeze:
            self.vgg.requires_grad_(False)
        self.dino = DinoV2Encoder(cfg.dino, dino_hf_config)
        a = cfg.adapter_channels
        self.adapters = nn.ModuleList(
            [ConvNormAct(c, o, k=3) for c, o in zip(self.vgg.out_channels, a[:3])]
            + [ConvNormAct(self.dino.out_channels, a[3], k=1)])
        self.decoder = TopDownDecoder(a)
        self.out_channels = self.decoder.out_channels

    def forward(self, x: torch.Tensor) -> list[torch.Tensor]:
        raw = self.vgg(x) + [self.dino(x)]  # 1/4, 1/8, 1/16 (VGG) + 1/32 (DINOv2)
        return self.decoder([ad(f) for ad, f in zip(self.adapters, raw)])
