"""Context network: from the left image, the initial ConvGRU hidden states and the per-level context
(added inside the GRU gates) at 1/4, 1/8 and 1/16."""

from __future__ import annotations

import torch
import torch.nn as nn

from booster.models.blocks import norm2d


class ResidualBlock(nn.Module):
    """Two 3×3 convs with norm + ReLU and an identity (or strided 1×1) skip."""

    def __init__(self, cin: int, cout: int, norm: str, stride: int = 1):
        super().__init__()
        self.conv1 = nn.Conv2d(cin, cout, 3, stride=stride, padding=1)
        self.conv2 = nn.Conv2d(cout, cout, 3, padding=1)
        self.norm1, self.norm2 = norm2d(norm, cout), norm2d(norm, cout)
        self.relu = nn.ReLU(inplace=True)
        self.skip: nn.Module = nn.Identity()
        if stride != 1 or cin != cout:
            self.skip = nn.Sequential(nn.Conv2d(cin, cout, 1, stride=stride), norm2d(norm, cout))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        y = self.relu(self.norm1(self.conv1(x)))
        y = self.relu(self.norm2(self.conv2(y)))
        return self.relu(self.skip(x) + y)


def _layer(cin: int, cout: int, norm: str, stride: int) -> nn.Sequential:
    return nn.Sequential(ResidualBlock(cin, cout, norm, stride), ResidualBlock(cout, cout, norm, 1))


class ContextNetwork(nn.Module):
    """Image (B,3,H,W) -> [(hidden, context)] at 1/4, 1/8, 1/16, each (B, dim, H/s, W/s);
    hidden through tanh, context through ReLU."""

    def __init__(self, widths: list[int], dim: int, norm: str = "batch"):
        super().__init__()
        w0, w1, w2 = widths
        self.stem = nn.Sequential(nn.Conv2d(3, w0, 7, padding=3), norm2d(norm, w0), nn.ReLU(inplace=True))
        self.to4 = nn.Sequential(_layer(w0, w0, norm, 1), _layer(w0, w1, norm, 2), _layer(w1, w2, norm, 2))
        self.to8 = _layer(w2, w2, norm, 2)
        self.to16 = _layer(w2, w2, norm, 2)
        # heads: 2*dim channels = hidden and context
        self.head4 = nn.Sequential(ResidualBlock(w2, w2, norm), nn.Conv2d(w2, 2 * dim, 3, padding=1))
        self.head8 = nn.Sequential(ResidualBlock(w2, w2, norm), nn.Conv2d(w2, 2 * dim, 3, padding=1))
        self.head16 = nn.Conv2d(w2, 2 * dim, 3, padding=1)
        self.dim = dim

    def forward(self, x: torch.Tensor) -> list[tuple[torch.Tensor, torch.Tensor]]:
        x4 = self.to4(self.stem(x))
        x8 = self.to8(x4)
        x16 = self.to16(x8)
        outs = []
        for head, feat in ((self.head4, x4), (self.head8, x8), (self.head16, x16)):
            hidden, ctx = head(feat).split(self.dim, dim=1)
            outs.append((torch.tanh(hidden), torch.relu(ctx)))
        return outs
