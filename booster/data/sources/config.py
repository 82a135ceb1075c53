"""Options of the dataset readers (pydantic, extra=forbid): ``get_source(name).list(root, **options)``."""

from __future__ import annotations

from typing import Literal

from pydantic import Field, PositiveFloat

from booster.config import Config

SceneFlowSubset = Literal["flyingthings3d", "monkaa", "driving"]


class SceneFlowOptions(Config):
    """SceneFlow (Mayer et al. 2016) as released: one folder per subset with frames_<pass>/ and disparity/."""

    subsets: list[SceneFlowSubset] | None = Field(
        default=None, description="subsets to read; None = every subset present under the root (at least one)"
    )
    frames: Literal["finalpass", "cleanpass"] = Field(default="finalpass", description="rendering pass")
    split: Literal["train", "test", "all"] = Field(
        default="train",
        description="FlyingThings3D TRAIN/TEST folders; Monkaa and Driving have no test split and count as train",
    )


class KittiOptions(Config):
    split: Literal["training", "testing"] = Field(default="training", description="testing has no ground truth")
    gt: Literal["occ", "noc"] = Field(default="occ", description="which disparity map becomes `disp`")


class Eth3dOptions(Config):
    split: Literal["training", "test"] = Field(default="training", description="test has no ground truth")


class MiddleburyOptions(Config):
    resolution: Literal["F", "H", "Q"] = Field(default="H", description="MiddEval3 full / half / quarter size")
    split: Literal["training", "test"] = Field(default="training", description="test has no ground truth")


class DrivingStereoOptions(Config):
    split: Literal["train", "test", "sunny", "cloudy", "foggy", "rainy"] = Field(
        default="train", description="train/test sequences or one of the four weather subsets"
    )
    resolution: Literal["half", "full"] = Field(
        default="half", description="half-size (the training set exists only at half size) or full-size"
    )
    disp_scale: PositiveFloat | None = Field(
        default=None, description="PNG value / disp_scale = px; None = 256 for half-size, 128 for full-size"
    )

    def scale(self) -> float:
        if self.disp_scale is not None:
            return float(self.disp_scale)
        return 256.0 if self.resolution == "half" else 128.0
