"""Pydantic configs of the stereo models, with ``size`` presets (``tiny`` for tests, ``small`` for the CPU
demo, ``full`` for the paper).

A preset fills every field the caller did not give: ``BoosterConfig(size="tiny")`` is the tiny model,
``BoosterConfig(size="tiny", refinement={"hidden_dim": 24})`` the tiny model with a wider GRU. Once
validated, every value is explicit, so ``model_dump()`` round-trips to the same model whatever preset
produced it (the checkpoint's ``model.json`` stores the dumped values).
"""

from __future__ import annotations

from typing import Any, ClassVar, Literal

from pydantic import Field, field_validator, model_validator

from booster.config import Config
from booster.runtime.dicts import deep_merge

Size = Literal["tiny", "small", "full"]


class RefinementConfig(Config):
    """StereoBase refinement head (cost volumes, hourglass, ConvGRU, upsampling)."""

    max_disp: int = Field(192, description="largest disparity in px; the volumes span max_disp/4 at 1/4")
    num_groups: int = Field(8, description="groups of the group-wise correlation volume")
    concat_channels: int = Field(8, description="channels per view of the concat volume (0 = no concat volume)")
    hidden_dim: int = Field(128, description="ConvGRU hidden/context channels at 1/4, 1/8, 1/16")
    context_widths: list[int] = Field([64, 96, 128], description="widths of the context network stages")
    context_norm: Literal["batch", "instance", "group", "none"] = "batch"
    stem_channels: list[int] = Field([32, 48], description="image stem widths at 1/2 and 1/4")
    motion_dim: int = Field(128, description="motion-encoder output channels (GRU input at 1/4)")
    disp_head_dim: int = Field(256, description="hidden width of the disparity-update head")
    mask_channels: int = Field(32, description="GRU-state features that drive the convex upsampling")
    spx_channels: int = Field(24, description="width of the image-feature path that upsamples init_disp")
    corr_radius: int = Field(4, description="lookup radius (2r+1 samples) in the geometry volume")
    corr_levels: int = Field(2, description="levels of the geometry / all-pairs pyramid")
    kernels: Literal["fast", "reference"] = Field(
        "reference", description="implementation of the same function: fast (grid_sample geometry lookup, fused "
        "ConvGRU z/r gates) or reference (the gather lookup and separate gate convs); no parameter depends on "
        "it. reference by default: the tiny booster's learning test trains to 0.92x the best constant with fast "
        "against < 0.85x with reference (320 steps), so fast waits for an accuracy comparison")
    train_iters: int = Field(22, ge=1)
    test_iters: int = Field(32, ge=1)

    @field_validator("max_disp")
    @classmethod
    def _max_disp_multiple(cls, v: int) -> int:
        if v < 32 or v % 32:
            raise ValueError("must be a positive multiple of 32 (the 3D hourglass halves max_disp/4 three times)")
        return v

    @field_validator("context_widths")
    @classmethod
    def _three_widths(cls, v: list[int]) -> list[int]:
        if len(v) != 3 or min(v) < 1:
            raise ValueError("needs three positive widths (stages at 1/1, 1/2, 1/4)")
        return v

    @field_validator("stem_channels")
    @classmethod
    def _two_stems(cls, v: list[int]) -> list[int]:
        if len(v) != 2 or min(v) < 1:
            raise ValueError("needs two positive widths (1/2 and 1/4)")
        return v


class VGG19Config(Config):
    width_mult: float = Field(1.0, gt=0,
                              description="channel multiplier; 1.0 = torchvision layout (needed for weights)")
    weights: str | None = Field(None,
                                description="torchvision vgg19 state dict (.pth or .safetensors) to load strictly")
    freeze: bool = False


class RandomDinoConfig(Config):
    """Architecture of the randomly initialised DINOv2 used when no ``path`` is given."""

    hidden_size: int = 384
    num_hidden_layers: int = 12
    num_attention_heads: int = 6
    mlp_ratio: int = 4
    patch_size: int = 14
    num_register_tokens: int = 0


class DinoConfig(Config):
    path: str | None = Field(None, description="hub id or local dir for from_pretrained; None = random (see `random`)")
    kind: Literal["model", "backbone"] = Field("model", description="Dinov2Model or Dinov2Backbone classes")
    resize_mode: Literal["resize", "interpolate"] = Field(
        "resize", description="resize: input scaled by patch/32 -> grid is H/32 directly; "
        "interpolate: run at the H/patch grid, resample tokens to H/32")
    freeze: bool = True
    random: RandomDinoConfig = RandomDinoConfig()


class HybridConfig(Config):
    vgg: VGG19Config = VGG19Config()
    dino: DinoConfig = DinoConfig()
    adapter_channels: list[int] = Field([48, 64, 96, 160], description="adapter outputs at 1/4, 1/8, 1/16, 1/32")

    @field_validator("adapter_channels")
    @classmethod
    def _four(cls, v: list[int]) -> list[int]:
        if len(v) != 4 or min(v) < 1:
            raise ValueError("needs four positive widths (1/4, 1/8, 1/16, 1/32)")
        return v


class MobileNetV2Config(Config):
    width_mult: float = Field(1.0, gt=0)


_TINY_REFINEMENT = dict(
    max_disp=64, num_groups=4, concat_channels=2, hidden_dim=16, context_widths=[8, 12, 16],
    stem_channels=[8, 8], motion_dim=16, disp_head_dim=16, mask_channels=8, spx_channels=8,
    train_iters=3, test_iters=3,
)
_SMALL_REFINEMENT = dict(
    max_disp=64, num_groups=8, concat_channels=4, hidden_dim=32, context_widths=[16, 24, 32],
    stem_channels=[16, 16], motion_dim=32, disp_head_dim=48, mask_channels=16, spx_channels=12,
    train_iters=6, test_iters=8,
)
_TINY_DINO = dict(hidden_size=32, num_hidden_layers=2, num_attention_heads=2, mlp_ratio=2)
_SMALL_DINO = dict(hidden_size=64, num_hidden_layers=2, num_attention_heads=2, mlp_ratio=2)

BOOSTER_PRESETS: dict[str, dict[str, Any]] = {
    "tiny": dict(refinement=_TINY_REFINEMENT, hybrid=dict(
        vgg=dict(width_mult=1 / 16), dino=dict(random=_TINY_DINO), adapter_channels=[8, 8, 16, 16])),
    "small": dict(refinement=_SMALL_REFINEMENT, hybrid=dict(
        vgg=dict(width_mult=0.125), dino=dict(random=_SMALL_DINO), adapter_channels=[16, 16, 32, 32])),
    "full": {},
}
STEREOBASE_PRESETS: dict[str, dict[str, Any]] = {
    "tiny": dict(refinement=_TINY_REFINEMENT, mobilenet=dict(width_mult=0.25)),
    "small": dict(refinement=_SMALL_REFINEMENT, mobilenet=dict(width_mult=0.5)),
    "full": {},
}


class _Preset(Config):
    size: Size = "full"
    PRESETS: ClassVar[dict[str, dict[str, Any]]] = {}

    @model_validator(mode="before")
    @classmethod
    def _apply_preset(cls, data: Any) -> Any:
        if not isinstance(data, dict):
            return data
        size = data.get("size", "full")
        preset = cls.PRESETS.get(size)
        if preset is None:
            return data  # an unknown size fails the Literal check with a clear message
        return deep_merge(preset, data)


class BoosterConfig(_Preset):
    """BooSTer: VGG19 + DINOv2 hybrid encoder with the StereoBase refinement.

    The paper's model starts from pretrained encoders (ImageNet VGG19, DINOv2). A ``full``-size model
    whose DINOv2 or VGG19 would start from random weights is refused when it is built for training
    (:meth:`check_pretrained`) unless ``allow_random_init`` says that is intended; ``tiny`` and ``small``
    (tests, the CPU demo) are random by design.
    """

    PRESETS: ClassVar[dict[str, dict[str, Any]]] = BOOSTER_PRESETS
    hybrid: HybridConfig = HybridConfig()
    refinement: RefinementConfig = RefinementConfig()
    allow_random_init: bool = Field(
        False, description="accept a full-size model whose DINOv2 / VGG19 start from random weights")

    def random_encoders(self) -> list[str]:
        """The config fields that leave an encoder randomly initialised (empty: both pretrained)."""
        missing = []
        if self.hybrid.dino.path is None:
            missing.append("hybrid.dino.path (DINOv2: a hub id such as facebook/dinov2-small, or a local dir)")
        if self.hybrid.vgg.weights is None:
            missing.append("hybrid.vgg.weights (ImageNet VGG19: torchvision's vgg19-dcbb9e9d.pth)")
        return missing

    def check_pretrained(self) -> None:
        """Raise ValueError if a full-size model would train from random encoders without saying so."""
        missing = self.random_encoders()
        if self.size == "full" and missing and not self.allow_random_init:
            raise ValueError(
                "a full-size booster model needs its pretrained encoders; set " + " and ".join(missing)
                + ", or allow_random_init: true to train them from random weights on purpose")


class StereoBaseConfig(_Preset):
    """StereoBase baseline: MobileNetV2 + top-down decoder with the same refinement."""

    PRESETS: ClassVar[dict[str, dict[str, Any]]] = STEREOBASE_PRESETS
    mobilenet: MobileNetV2Config = MobileNetV2Config()
    refinement: RefinementConfig = RefinementConfig()
