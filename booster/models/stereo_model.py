"""A stereo network = encoder (shared by both views) + StereoBase refinement, with ImageNet
normalisation and padding to a multiple of 32 inside, so any (B,3,H,W), H, W >= 64, works."""

from __future__ import annotations

from typing import Any

import torch
import torch.nn as nn
import torch.nn.functional as F
from torch.profiler import record_function

from booster.config import Config
from booster.models.refinement import StereoBaseRefinement

IMAGENET_MEAN = (0.485, 0.456, 0.406)
IMAGENET_STD = (0.229, 0.224, 0.225)
MULTIPLE = 32
MIN_SIDE = 64


def pad_to_multiple(x: torch.Tensor, multiple: int = MULTIPLE) -> tuple[torch.Tensor, tuple[int, int]]:
    """Replicate-pad bottom/right so H and W are multiples of ``multiple``; returns (padded, (H, W))."""
    h, w = x.shape[-2:]
    ph, pw = (-h) % multiple, (-w) % multiple
    if ph or pw:
        x = F.pad(x, (0, pw, 0, ph), mode="replicate")
    return x, (h, w)


class StereoModel(nn.Module):
    """``forward(left, right, iters=None)``: left/right (B,3,H,W) float RGB in [0, 255] ->
    {"disp": (B,1,H,W), "disp_preds": [(B,1,H,W), ...], "init_disp": (B,1,H,W)}, positive px, and
    "init_logits" (B,max_disp/4,H//4,W//4), the initial matching scores over the 1/4-resolution disparity bins.

    ``iters`` defaults to refinement.train_iters in training mode, test_iters in eval mode. In eval mode
    only the last iteration is upsampled (``disp_preds`` has one entry) unless ``all_preds=True``.
    """

    def __init__(self, name: str, config: Config, encoder: nn.Module, refinement: StereoBaseRefinement):
        super().__init__()
        self.name = name
        self.config = config
        self.encoder = encoder
        self.refinement = refinement
        self.register_buffer("mean", torch.tensor(IMAGENET_MEAN).view(1, 3, 1, 1) * 255.0, persistent=False)
        self.register_buffer("std", torch.tensor(IMAGENET_STD).view(1, 3, 1, 1) * 255.0, persistent=False)

    def extra_state_json(self) -> dict[str, Any]:
        """What the checkpoint needs beside name + config to rebuild this architecture offline."""
        dino = getattr(self.encoder, "dino", None)
        return {"dinov2_config": dino.hf_config_dict()} if dino is not None else {}

    def _check(self, left: torch.Tensor, right: torch.Tensor) -> None:
        if left.dim() != 4 or left.shape[1] != 3 or left.shape != right.shape:
            raise ValueError("expected left/right of the same shape (B,3,H,W), "
                             f"got {tuple(left.shape)} and {tuple(right.shape)}")
        h, w = left.shape[-2:]
        if h < MIN_SIDE or w < MIN_SIDE:
            raise ValueError(f"images must be at least {MIN_SIDE}x{MIN_SIDE}, got {h}x{w}")

    def forward(self, left: torch.Tensor, right: torch.Tensor, iters: int | None = None,
                all_preds: bool | None = None) -> dict:
        self._check(left, right)
        rc = self.refinement.cfg
        if iters is None:
            iters = rc.train_iters if self.training else rc.test_iters
        if all_preds is None:
            all_preds = self.training
        b = left.shape[0]
        both, (h, w) = pad_to_multiple(torch.cat([left, right], 0).float())  # (2B,3,Hp,Wp)
        both = (both - self.mean) / self.std
        with record_function("encoder"):
            feats = self.encoder(both)  # shared weights: one pass over both views
        feats_l = [f[:b] for f in feats]
        feats_r = [f[b:] for f in feats]
        out = self.refinement(both[:b], both[b:], feats_l, feats_r, iters=iters, all_preds=all_preds)
        crop = lambda t: t[..., :h, :w]  # noqa: E731
        return {"disp": crop(out["disp"]), "disp_preds": [crop(p) for p in out["disp_preds"]],
                "init_disp": crop(out["init_disp"]),
                "init_logits": out["init_logits"][..., : h // 4, : w // 4]}  # (B,D4,H/4,W/4), whole blocks
