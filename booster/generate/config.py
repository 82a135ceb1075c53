"""Configuration of the DiffMFS generator (``booster generate --config gen.yaml``)."""

from __future__ import annotations

from typing import ClassVar, Literal

from pydantic import Field, model_validator

from booster.config import Config


class GenerateConfig(Config):
    """Every setting of single-view -> stereo generation. Defaults follow the paper where it says.

    Scaling: D' = alpha * D_mono, alpha ~ U(dmin, dmax); ``unit="width"`` means dmin/dmax are fractions
    of the image width (0.02-0.15 of a 640 px image is 13-96 px), ``"px"`` means pixels.
    """

    # mono depth
    depth: Literal["given", "depth_anything"] = "depth_anything"
    depth_model: str = "depth-anything/Depth-Anything-V2-Small-hf"
    depth_short_side: int = Field(518, ge=14)
    depth_batch_size: int = Field(4, ge=1)
    # random scaling
    dmin: float = Field(0.02, ge=0.0)
    dmax: float = Field(0.15, gt=0.0)
    unit: Literal["px", "width"] = "width"
    # edge-aware module
    ea: bool = True
    tau: float = Field(1.0, gt=0.0, description="edge threshold on D'(x)-D'(x+1), px")
    ea_width: int = Field(3, ge=0, description="background pixels carried with the foreground per edge")
    zbuffer_eps: float = Field(0.5, ge=0.0, description="contributions within eps px of the z-buffer winner blend")
    # inpainting
    inpaint: Literal["none", "background", "telea", "ns", "sd"] = "sd"
    inpaint_radius: int = Field(3, ge=1)
    sd_model: str = "stabilityai/stable-diffusion-2-inpainting"
    sd_steps: int = Field(25, ge=1)
    sd_guidance: float = 7.5
    sd_prompt: str = ""
    sd_batch_size: int = Field(4, ge=1)
    device: str = "auto"
    dtype: Literal["auto", "float32", "float16", "bfloat16"] = "auto"
    # reproducibility, inputs, output
    seed: int = 0
    source: str = "diffmfs"
    min_side: int = Field(32, ge=8, description="smaller images are rejected")
    max_side: int = Field(1600, ge=32, description="larger images are downscaled to this long side")
    max_pixels: int = Field(150_000_000, ge=1, description="images with more pixels (per the file header) are "
                                                          "rejected before decoding (decompression bombs)")
    shard_size: int = Field(64, ge=1)
    store_mono: bool = Field(True, description="store the mono map (a third of a sample's bytes; for DiffMFS it "
                                               "equals disp / provenance.alpha, so false loses nothing)")
    # Ray fan-out
    depth_workers: int = Field(1, ge=1)
    inpaint_workers: int = Field(1, ge=1)
    cpus_per_worker: float = Field(0.5, gt=0.0)
    gpus_per_worker: float | None = Field(None, ge=0.0, description="None: 1 if the cluster has GPUs, else 0")
    batch_size: int = Field(4, ge=1, description="rows per Ray Data batch")
    accelerator_resource: str | None = Field(None, description="custom Ray resource of the nodes that run the "
                                             "Depth Anything / SD actors (infra/ray/cluster.yaml: gpu_generate)")
    cpu_resource: str | None = Field(None, description="custom Ray resource of the nodes that run the CPU stages "
                                     "(read, warp, classical inpainting, writing; infra/ray/cluster.yaml: cpu_warp)")

    EXECUTION_FIELDS: ClassVar[tuple[str, ...]] = ("depth_workers", "inpaint_workers", "cpus_per_worker", "gpus_per_worker", "batch_size",
                        "depth_batch_size", "sd_batch_size", "accelerator_resource", "cpu_resource")

    def content_hash(self, length: int = 16) -> str:
        """Hash of the fields that decide the samples (not worker counts or batch sizes): a store can be
        resumed on a different cluster size and still match."""
        import hashlib
        import json

        data = {k: v for k, v in self.model_dump(mode="json").items() if k not in self.EXECUTION_FIELDS}
        payload = f"GenerateConfig-content:{json.dumps(data, sort_keys=True, separators=(',', ':'))}".encode()
        return hashlib.sha256(payload).hexdigest()[:length]

    @model_validator(mode="after")
    def _check_range(self) -> "GenerateConfig":
        if self.dmin > self.dmax:
            raise ValueError(f"dmin ({self.dmin}) must be <= dmax ({self.dmax})")
        return self


class PseudoLabelConfig(Config):
    """``booster pseudo-label STORE``: Depth Anything on every left image -> the ``mono`` column."""

    EXECUTION_FIELDS: ClassVar[tuple[str, ...]] = ("batch_size", "workers", "cpus_per_worker", "gpus_per_worker")

    model: str = "depth-anything/Depth-Anything-V2-Small-hf"
    short_side: int = Field(518, ge=14)
    batch_size: int = Field(4, ge=1)
    device: str = "auto"
    dtype: Literal["auto", "float32", "float16", "bfloat16"] = "auto"
    overwrite: bool = Field(False, description="recompute mono also where a sample already has one")
    workers: int = Field(1, ge=1)
    cpus_per_worker: float = Field(0.5, gt=0.0)
    gpus_per_worker: float | None = Field(None, ge=0.0)
    shard_size: int | None = Field(None, ge=1, description="None: keep the input store's largest shard size")
