"""DINOv2 patch tokens as a feature map at 1/32 of the input (transformers, imported lazily).

Weights come from ``from_pretrained(path)`` (a hub id or a local dir written by ``save_pretrained``);
``facebook/dinov2-*`` and the with-registers variants both work (the class is chosen from the saved
config's ``model_type``). Without a path a randomly initialised model is built from
:class:`~booster.models.config.RandomDinoConfig` (tests, CPU demo, benchmarks).

Two ways to land on the 1/32 grid (``resize_mode``):

* ``resize``: scale the (already padded to /32) image by patch/32 (14/32), so the patch grid is exactly
  H/32 × W/32; cheap (the ViT sees (32/14)² ≈ 5.2× fewer tokens).
* ``interpolate``: run at the native H/14 grid and resample the token map bilinearly to H/32.
"""

from __future__ import annotations

from typing import Any

import torch
import torch.nn as nn
import torch.nn.functional as F

from booster.errors import ConfigError
from booster.models.config import DinoConfig

_MODEL_CLASSES = {"dinov2": ("Dinov2Model", "Dinov2Backbone"),
                  "dinov2_with_registers": ("Dinov2WithRegistersModel", "Dinov2WithRegistersBackbone")}


def random_hf_config(cfg: DinoConfig) -> dict[str, Any]:
    """The transformers config dict of the random model described by ``cfg.random``."""
    r = cfg.random
    d: dict[str, Any] = dict(hidden_size=r.hidden_size, num_hidden_layers=r.num_hidden_layers,
                             num_attention_heads=r.num_attention_heads, mlp_ratio=r.mlp_ratio,
                             patch_size=r.patch_size, image_size=518)
    if r.num_register_tokens:
        d.update(model_type="dinov2_with_registers", num_register_tokens=r.num_register_tokens)
    else:
        d["model_type"] = "dinov2"
    return d


def _classes(model_type: str, kind: str):
    import transformers

    if model_type not in _MODEL_CLASSES:
        raise ConfigError(f"DINOv2 config has model_type '{model_type}'; expected one of {sorted(_MODEL_CLASSES)}")
    model_name, backbone_name = _MODEL_CLASSES[model_type]
    cls = getattr(transformers, backbone_name if kind == "backbone" else model_name)
    conf_cls = getattr(transformers, "Dinov2WithRegistersConfig" if model_type != "dinov2" else "Dinov2Config")
    return cls, conf_cls


def _backbone_kwargs(hf: Any, kind: str) -> dict[str, Any]:
    """from_pretrained overrides for the backbone classes: the last layer, as a (B, C, h, w) map."""
    if kind != "backbone":
        return {}
    return dict(out_indices=[hf.num_hidden_layers], reshape_hidden_states=True, apply_layernorm=True)


def build_vit(cfg: DinoConfig, hf_config: dict[str, Any] | None = None) -> nn.Module:
    """A transformers DINOv2 module: random from ``hf_config`` (a saved config dict) or ``cfg.random``,
    or pretrained from ``cfg.path`` when no ``hf_config`` is given."""
    if hf_config is None and cfg.path is not None:
        from transformers import AutoConfig

        try:
            hf = AutoConfig.from_pretrained(cfg.path)
        except (OSError, ValueError) as err:
            raise ConfigError(f"cannot load DINOv2 from '{cfg.path}': {str(err).splitlines()[0]} "
                              "(give a local dir written by save_pretrained, or a hub id with network access)"
                              ) from None
        cls, _ = _classes(hf.model_type, cfg.kind)
        if hf.model_type == "dinov2_with_registers" and hf.patch_size != 14:
            raise ConfigError(f"{cfg.path}: Dinov2WithRegisters with patch_size {hf.patch_size}; DINOv2 weights use 14")
        return cls.from_pretrained(cfg.path, **_backbone_kwargs(hf, cfg.kind))
    d = dict(hf_config if hf_config is not None else random_hf_config(cfg))
    model_type = d.pop("model_type", "dinov2")
    cls, conf_cls = _classes(model_type, cfg.kind)
    known = conf_cls().to_dict()
    kwargs = {k: v for k, v in d.items() if k in known}
    if cfg.kind == "backbone":
        kwargs.update(out_indices=[int(kwargs.get("num_hidden_layers", 12))], reshape_hidden_states=True,
                      apply_layernorm=True)
        kwargs.pop("out_features", None)
        kwargs.pop("stage_names", None)
    hf = conf_cls(**kwargs)
    return cls(hf)


class DinoV2Encoder(nn.Module):
    """ImageNet-normalised image (B,3,H,W), H and W multiples of 32 -> tokens (B, C, H/32, W/32)."""

    def __init__(self, cfg: DinoConfig, hf_config: dict[str, Any] | None = None):
        super().__init__()
        self.cfg = cfg
        self.vit = build_vit(cfg, hf_config)
        hf = self.vit.config
        self.patch = int(hf.patch_size)
        self.registers = int(getattr(hf, "num_register_tokens", 0) or 0)
        self.out_channels = int(hf.hidden_size)
        self.frozen = cfg.freeze
        if self.frozen:
            self.vit.requires_grad_(False)
            self.vit.eval()
        mask_token = getattr(getattr(self.vit, "embeddings", None), "mask_token", None)
        if mask_token is not None:
            mask_token.requires_grad_(False)  # only used for masked pre-training, never in a forward here

    def hf_config_dict(self) -> dict[str, Any]:
        """The transformers config (enough to rebuild the architecture offline, weights aside)."""
        d = self.vit.config.to_dict()
        return {k: v for k, v in d.items() if isinstance(v, (int, float, str, bool, list, type(None)))}

    def train(self, mode: bool = True) -> DinoV2Encoder:
        super().train(mode)
        if self.frozen:
            self.vit.eval()  # frozen: dropout/stochastic depth stay off
        return self

    def _tokens(self, x: torch.Tensor) -> torch.Tensor:
        """x (B,3,h,w) -> token map (B, C, h/patch, w/patch)."""
        b, _, h, w = x.shape
        gh, gw = h // self.patch, w // self.patch
        if self.cfg.kind == "backbone":
            return self.vit(pixel_values=x).feature_maps[-1]  # (B, C, gh, gw)
        seq = self.vit(pixel_values=x).last_hidden_state  # (B, 1 + R + gh*gw, C)
        tok = seq[:, 1 + self.registers:]
        return tok.transpose(1, 2).reshape(b, -1, gh, gw)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        b, _, h, w = x.shape
        if h % 32 or w % 32:
            raise ValueError(f"DINOv2 encoder needs H, W multiples of 32, got {h}x{w} (pad first)")
        out_hw = (h // 32, w // 32)
        if self.cfg.resize_mode == "resize":
            x = F.interpolate(x, size=(out_hw[0] * self.patch, out_hw[1] * self.patch), mode="bilinear",
                              align_corners=False, antialias=True)
        with torch.set_grad_enabled(torch.is_grad_enabled() and not self.frozen):
            tok = self._tokens(x)
        if tok.shape[-2:] != out_hw:
            tok = F.interpolate(tok, size=out_hw, mode="bilinear", align_corners=False)
        return tok  # (B, C, H/32, W/32)
