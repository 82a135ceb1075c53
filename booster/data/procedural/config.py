"""Settings of the procedural stereo scene generator."""

from __future__ import annotations

from pydantic import Field, model_validator

from booster.config import Config


class ProceduralConfig(Config):
    """One procedural scene: a far slanted background plane plus layered textured objects.

    Disparities are in pixels of the left view; every pixel has a valid disparity in
    ``[min_disp, max_disp]`` (the background occupies the low end of the range).
    """

    height: int = Field(256, ge=16, le=4096, description="image height in pixels")
    width: int = Field(512, ge=16, le=8192, description="image width in pixels")
    max_disp: float = Field(48.0, gt=0, description="largest disparity of any object [px]")
    min_disp: float = Field(1.0, gt=0, description="smallest disparity (far background) [px]")
    background_range: float = Field(
        0.12, ge=0, le=1, description="background disparity spans min_disp + [0, this * (max-min)]"
    )
    min_objects: int = Field(6, ge=0, description="fewest objects (polygons, ellipses, planes, thin) per scene")
    max_objects: int = Field(14, ge=0, description="most objects per scene")
    thin_fraction: float = Field(0.25, ge=0, le=1, description="share of objects that are poles or wires")
    plane_fraction: float = Field(0.2, ge=0, le=1, description="share of objects that are strongly slanted planes")
    max_slant: float = Field(0.12, ge=0, lt=0.5, description="largest |dd/dx|, |dd/dy| of a slanted plane [px/px]")
    object_slant: float = Field(0.02, ge=0, lt=0.5, description="largest slant of ordinary objects [px/px]")
    photo_probability: float = Field(
        0.85, ge=0, le=1, description="chance a layer is textured with a photo crop (else pure noise)"
    )
    noise_mix: float = Field(0.35, ge=0, le=1, description="largest weight of procedural noise mixed into a photo")
    grain: float = Field(2.0, ge=0, description="std of per-pixel grain added to every texture (grey levels)")
    use_photos: bool = Field(True, description="use scikit-image's bundled photos (falls back to noise if absent)")

    @model_validator(mode="after")
    def _check_ranges(self) -> "ProceduralConfig":
        if self.min_disp >= self.max_disp:
            raise ValueError(f"min_disp ({self.min_disp}) must be below max_disp ({self.max_disp})")
        if self.min_objects > self.max_objects:
            raise ValueError(f"min_objects ({self.min_objects}) must not exceed max_objects ({self.max_objects})")
        return self
