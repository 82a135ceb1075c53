"""Multi-level ConvGRU update: three GRUs at 1/16, 1/8 and 1/4 exchange hidden states every iteration;
the 1/4 GRU also reads the motion features (geometry lookup + current disparity) and predicts the
disparity update and the features that drive the convex upsampling."""

from __future__ import annotations

import torch
import torch.nn as nn
import torch.nn.functional as F


class MotionEncoder(nn.Module):
    """lookup (B,L,H,W), disp (B,1,H,W) -> (B, dim, H, W) whose last channel is ``disp`` itself."""

    def __init__(self, lookup_channels: int, dim: int):
        super().__init__()
        half = max(1, dim // 2)
        self.corr = nn.Sequential(nn.Conv2d(lookup_channels, half, 1), nn.ReLU(inplace=True),
                                  nn.Conv2d(half, half, 3, padding=1), nn.ReLU(inplace=True))
        self.disp = nn.Sequential(nn.Conv2d(1, half, 7, padding=3), nn.ReLU(inplace=True),
                                  nn.Conv2d(half, half, 3, padding=1), nn.ReLU(inplace=True))
        self.mix = nn.Sequential(nn.Conv2d(2 * half, dim - 1, 3, padding=1), nn.ReLU(inplace=True))

    def forward(self, lookup: torch.Tensor, disp: torch.Tensor) -> torch.Tensor:
        return torch.cat([self.mix(torch.cat([self.corr(lookup), self.disp(disp)], 1)), disp], 1)


class ConvGRU(nn.Module):
    """h (B,Ch,H,W), context gates (cz, cr, cq) each (B,Ch,H,W), inputs (B,Ci,H,W) -> new h.

    ``fused_gates``: the z and r gate convolutions (same input) run as one convolution with both weight
    sets concatenated — the same function and the same parameters (``convz``, ``convr``), one kernel
    call and one input reorder instead of two."""

    def __init__(self, hidden: int, inputs: int, fused_gates: bool = True):
        super().__init__()
        self.convz = nn.Conv2d(hidden + inputs, hidden, 3, padding=1)
        self.convr = nn.Conv2d(hidden + inputs, hidden, 3, padding=1)
        self.convq = nn.Conv2d(hidden + inputs, hidden, 3, padding=1)
        self.fused_gates = fused_gates

    def forward(self, h: torch.Tensor, ctx: tuple[torch.Tensor, ...], *x: torch.Tensor) -> torch.Tensor:
        cz, cr, cq = ctx
        xs = torch.cat(x, dim=1)
        hx = torch.cat([h, xs], dim=1)
        if self.fused_gates:
            w = torch.cat([self.convz.weight, self.convr.weight], 0)  # (2Ch, Ch+Ci, 3, 3)
            bias = torch.cat([self.convz.bias, self.convr.bias], 0)
            z, r = torch.sigmoid(F.conv2d(hx, w, bias, padding=1) + torch.cat([cz, cr], 1)).chunk(2, dim=1)
        else:
            z = torch.sigmoid(self.convz(hx) + cz)
            r = torch.sigmoid(self.convr(hx) + cr)
        q = torch.tanh(self.convq(torch.cat([r * h, xs], dim=1)) + cq)
        return (1 - z) * h + z * q


def pool2x(x: torch.Tensor) -> torch.Tensor:
    return F.avg_pool2d(x, 3, stride=2, padding=1)


def resize_to(x: torch.Tensor, ref: torch.Tensor) -> torch.Tensor:
    return F.interpolate(x, size=ref.shape[-2:], mode="bilinear", align_corners=True)


class MultiLevelUpdate(nn.Module):
    """One refinement iteration over hidden states [h4, h8, h16] (each ``hidden`` channels)."""

    def __init__(self, hidden: int, lookup_channels: int, motion_dim: int, head_dim: int, mask_channels: int,
                 fused_gates: bool = True):
        super().__init__()
        self.motion = MotionEncoder(lookup_channels, motion_dim)
        self.gru16 = ConvGRU(hidden, hidden, fused_gates)
        self.gru08 = ConvGRU(hidden, 2 * hidden, fused_gates)
        self.gru04 = ConvGRU(hidden, motion_dim + hidden, fused_gates)
        self.disp_head = nn.Sequential(nn.Conv2d(hidden, head_dim, 3, padding=1), nn.ReLU(inplace=True),
                                       nn.Conv2d(head_dim, 1, 3, padding=1))
        self.mask = nn.Sequential(nn.Conv2d(hidden, mask_channels, 3, padding=1), nn.ReLU(inplace=True))

    def forward(self, net: list[torch.Tensor], ctx: list[tuple[torch.Tensor, ...]], lookup: torch.Tensor,
                disp: torch.Tensor) -> tuple[list[torch.Tensor], torch.Tensor, torch.Tensor]:
        """-> (new hidden states, delta disparity (B,1,H/4,W/4), mask features (B,M,H/4,W/4))."""
        h4, h8, h16 = net
        h16 = self.gru16(h16, ctx[2], pool2x(h8))
        h8 = self.gru08(h8, ctx[1], pool2x(h4), resize_to(h16, h8))
        h4 = self.gru04(h4, ctx[0], self.motion(lookup, disp), resize_to(h8, h4))
        return [h4, h8, h16], self.disp_head(h4), self.mask(h4)
