"""StereoBase refinement head: cost volumes at 1/4, 3D hourglass with feature-guided excitation,
soft-argmin initial disparity, context network, multi-level ConvGRU over the geometry lookup, convex
upsampling to full resolution.

All disparities are positive, in pixels of the tensor they live on (1/4-px inside, full px outside).
"""

from __future__ import annotations

import torch
import torch.nn as nn
from torch.profiler import record_function

from booster.errors import ConfigError
from booster.models.blocks import ConvNormAct
from booster.models.config import RefinementConfig
from booster.models.context import ContextNetwork
from booster.models.correlation import concat_volume, groupwise_correlation, soft_argmin
from booster.models.geometry import GeometryLookup
from booster.models.hourglass import Hourglass3D
from booster.models.update import MultiLevelUpdate
from booster.models.upsample import UpsampleWeights, convex_upsample


class StereoBaseRefinement(nn.Module):
    """Inputs: ImageNet-normalised left/right (B,3,H,W), H, W multiples of 32, and the encoder's
    left/right pyramids [(B,c0,H/4,W/4), (B,c1,H/8,W/8), (B,c2,H/16,W/16), (B,c3,H/32,W/32)]."""

    def __init__(self, cfg: RefinementConfig, feature_channels: list[int]):
        super().__init__()
        self.cfg = cfg
        s2, s4 = cfg.stem_channels
        c4 = feature_channels[0] + s4
        if c4 % cfg.num_groups:
            raise ConfigError(f"1/4 matching features have {c4} channels (encoder {feature_channels[0]} + stem {s4}), "
                              f"not divisible by refinement.num_groups={cfg.num_groups}; change one of them")
        self.stem2 = nn.Sequential(ConvNormAct(3, s2, stride=2), ConvNormAct(s2, s2, activation="relu"))
        self.stem4 = nn.Sequential(ConvNormAct(s2, s4, stride=2), ConvNormAct(s4, s4, activation="relu"))
        self.match = nn.Sequential(ConvNormAct(c4, c4), nn.Conv2d(c4, c4, 1))
        volume_channels = cfg.num_groups
        if cfg.concat_channels:
            mid = 4 * cfg.concat_channels
            self.concat = nn.Sequential(ConvNormAct(c4, mid, norm="batch", activation="relu"),
                                        nn.Conv2d(mid, cfg.concat_channels, 1, bias=False))
            volume_channels += 2 * cfg.concat_channels
        self.hourglass = Hourglass3D(volume_channels, feature_channels[1:])
        self.classifier = nn.Conv3d(volume_channels, 1, 3, padding=1, bias=False)
        self.context = ContextNetwork(cfg.context_widths, cfg.hidden_dim, cfg.context_norm)
        self.context_gates = nn.ModuleList(
            [nn.Conv2d(cfg.hidden_dim, 3 * cfg.hidden_dim, 3, padding=1) for _ in range(3)])
        lookup_channels = cfg.corr_levels * (volume_channels + 1) * (2 * cfg.corr_radius + 1)
        self.update = MultiLevelUpdate(cfg.hidden_dim, lookup_channels, cfg.motion_dim, cfg.disp_head_dim,
                                       cfg.mask_channels, fused_gates=cfg.kernels == "fast")
        self.up_gru = UpsampleWeights(cfg.mask_channels, s2, norm="batch")
        self.init_feat = nn.Sequential(ConvNormAct(c4, cfg.spx_channels),
                                       ConvNormAct(cfg.spx_channels, cfg.spx_channels, activation="relu"))
        self.up_init = UpsampleWeights(cfg.spx_channels, s2, norm="instance")

    def forward(self, left: torch.Tensor, right: torch.Tensor, feats_l: list[torch.Tensor],
                feats_r: list[torch.Tensor], iters: int, all_preds: bool = True) -> dict:
        cfg = self.cfg
        d4 = cfg.max_disp // 4
        # record_function labels name the parts in a torch.profiler trace (benchmarks/profile_train.py)
        with record_function("stems"):
            stem2_l = self.stem2(left)                                   # (B,s2,H/2,W/2)
            f4_l = torch.cat([feats_l[0], self.stem4(stem2_l)], 1)       # (B,c4,H/4,W/4)
            f4_r = torch.cat([feats_r[0], self.stem4(self.stem2(right))], 1)
            m_l, m_r = self.match(f4_l), self.match(f4_r)
        with record_function("cost_volume"):
            volumes = [groupwise_correlation(m_l, m_r, d4, cfg.num_groups)]  # (B,G,D4,H/4,W/4)
            if cfg.concat_channels:
                volumes.append(concat_volume(self.concat(m_l), self.concat(m_r), d4))  # (B,2Cc,D4,H/4,W/4)
        with record_function("hourglass"):
            geo = self.hourglass(torch.cat(volumes, 1), feats_l[1:])     # (B,Cv,D4,H/4,W/4)
            init_logits = self.classifier(geo).squeeze(1)                # (B,D4,H/4,W/4)
            disp = soft_argmin(init_logits)                              # (B,1,H/4,W/4), 1/4-px units
        init_disp4 = disp

        with record_function("context"):
            net, ctx = [], []
            for (hidden, context), gate in zip(self.context(left), self.context_gates):
                net.append(hidden)
                ctx.append(tuple(gate(context).split(cfg.hidden_dim, dim=1)))
        with record_function("lookup_build"):
            lookup = GeometryLookup(geo, m_l, m_r, levels=cfg.corr_levels, radius=cfg.corr_radius,
                                    sampler="gather" if cfg.kernels == "reference" else "grid_sample")

        preds = []
        for it in range(iters):
            with record_function(f"gru_iter_{it}"):
                disp = disp.detach()
                with record_function(f"gru_lookup_{it}"):
                    looked = lookup(disp)                                # (B,L,H/4,W/4)
                net, delta, mask_feat = self.update(net, ctx, looked, disp)
                disp = disp + delta
            if all_preds or it == iters - 1:
                with record_function(f"upsample_iter_{it}"):
                    preds.append(convex_upsample(disp * 4.0, self.up_gru(mask_feat, stem2_l)))  # (B,1,H,W)

        with record_function("upsample_init"):
            init_w = self.up_init(self.init_feat(f4_l), stem2_l)
            init_disp = convex_upsample(init_disp4 * 4.0, init_w)
        out = {"disp": preds[-1] if preds else init_disp, "disp_preds": preds, "init_disp": init_disp,
               "init_logits": init_logits}
        return out
