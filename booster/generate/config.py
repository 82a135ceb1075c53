"""Configuration of the DiffMFS generator (``booster generate --config gen.yaml``).

Three levels: :class:`GenerateConfig` (scaling, edge-aware module, inputs/outputs, Ray fan-out) holds a
:class:`DepthConfig` (``depth:``, the mono-depth backend) and an :class:`InpaintConfig` (``inpaint:``,
the hole filler) which holds an :class:`SDConfig` (``inpaint.sd:``, Stable Diffusion settings). A bare
string is shorthand for the backend alone: ``depth: given`` == ``depth: {backend: given}``,
``inpaint: telea`` == ``inpaint: {method: telea}``. The flat keys of earlier versions (``sd_model``,
``depth_workers``, ...) are refused with an error naming their new place.

The MfS arm (Watson et al. 2020; ``booster/generate/mfs_sampling.py``, ``mfs_sharpen.py``) is the same
generator with MfS's disparity sampling, depth sharpening and background fill, and no EA:
``generate: {ea: false, inpaint: {method: background}, scaling: {mode: mfs}, sharpen: {enabled: true}}``
(preset ``mfs.yaml``; MfS's numbers are the defaults of ``scaling`` and ``sharpen``). Both are off by default.
"""

from __future__ import annotations

from typing import Any, ClassVar, Literal

from pydantic import Field, ValidationError, model_validator
from pydantic_core import InitErrorDetails, PydanticCustomError

from booster.config import Config
from booster.runtime.digest import digest_json

#: old flat key -> where it lives now (the refusal message writes the new YAML)
MOVED_KEYS: dict[str, str] = {
    "depth_model": "depth: {model: ...}",
    "depth_short_side": "depth: {short_side: ...}",
    "depth_batch_size": "depth: {batch_size: ...}",
    "depth_workers": "depth: {workers: ...}",
    "inpaint_radius": "inpaint: {radius: ...}",
    "inpaint_workers": "inpaint: {workers: ...}",
    "sd_model": "inpaint: {sd: {model: ...}}",
    "sd_steps": "inpaint: {sd: {steps: ...}}",
    "sd_guidance": "inpaint: {sd: {guidance: ...}}",
    "sd_prompt": "inpaint: {sd: {prompt: ...}}",
    "sd_batch_size": "inpaint: {sd: {batch_size: ...}}",
}


#: key -> the field a bare string stands for (``inpaint: telea`` == ``inpaint: {method: telea}``); also given to
#: :func:`booster.config.apply_overrides`, so ``--set inpaint=telea --set inpaint.workers=2`` keeps both
SHORTHANDS: dict[str, str] = {"depth": "backend", "inpaint": "method", "scaling": "mode"}


def expand_shorthand(data: dict[str, Any]) -> dict[str, Any]:
    """A copy of generator settings with ``depth: NAME`` / ``inpaint: NAME`` spelled out as mappings, so
    that a dotted override (``depth.workers=2``) lands inside them instead of replacing the backend."""
    out = dict(data)
    for key, inner in SHORTHANDS.items():
        if key in out:
            out[key] = _shorthand(out[key], inner)
    return out


def _shorthand(data: Any, key: str) -> Any:
    """A bare string stands for ``{key: string}``."""
    return {key: data} if isinstance(data, str) else data


def _moved_error(key: str, value: Any) -> InitErrorDetails:
    """The validation error of an old flat key: located at the key, its message names the new place."""
    return InitErrorDetails(type=PydanticCustomError("moved_key", "generate.{key} moved: write {new}",
                                                     {"key": key, "new": MOVED_KEYS[key]}),
                            loc=(key,), input=value)


class ActorPoolSize(Config):
    """The size of a stage's Ray Data actor pool: ``workers`` alone is a fixed size (``{workers: 8}``);
    ``min_workers`` / ``max_workers`` make it an autoscaling pool, which an autoscaling cluster grows towards
    ``max_workers`` while inputs queue and shrinks to ``min_workers`` (each defaults to ``workers``)."""

    min_workers: int | None = Field(None, ge=1, description="autoscaling pool: fewest actors (default: workers)")
    max_workers: int | None = Field(None, ge=1, description="autoscaling pool: most actors (default: the larger "
                                    "of workers and min_workers)")

    @property
    def pool_size(self) -> tuple[int, int]:
        """(min, max) actors; equal for a fixed-size pool."""
        lo = self.min_workers if self.min_workers is not None else self.workers
        hi = self.max_workers if self.max_workers is not None else max(self.workers, lo)
        return lo, hi

    @model_validator(mode="after")
    def _check_pool_size(self) -> "ActorPoolSize":
        lo, hi = self.pool_size
        if lo > hi:
            raise ValueError(f"min_workers {lo} is more than max_workers {hi}: set min_workers <= max_workers")
        return self


def actor_pool_strategy(pool: ActorPoolSize, calls_per_actor: int = 1):
    """The Ray Data compute strategy of a stage's actor pool: a fixed ``size`` when min == max, else an
    autoscaling pool between ``min_size`` and ``max_size`` (Ray 2.61's ``ActorPoolStrategy``).

    ``calls_per_actor`` > 1 lets that many calls run at once in each actor, in threads (Ray's
    ``max_concurrent_calls_per_actor`` with ``enable_true_multi_threading``): an actor that writes its own shards
    then computes the next batch while the last one uploads (the upload waits on the network, not on the GIL).
    The actor's ``__call__`` must be safe to run in two threads at once."""
    import ray.data

    lo, hi = pool.pool_size
    threads = {} if calls_per_actor == 1 else {"max_concurrent_calls_per_actor": int(calls_per_actor),
                                               "enable_true_multi_threading": True}
    if lo == hi:
        return ray.data.ActorPoolStrategy(size=lo, **threads)
    return ray.data.ActorPoolStrategy(min_size=lo, max_size=hi, **threads)


class DepthConfig(ActorPoolSize):
    """``depth:`` the mono-depth backend (``given``: the depth comes with the input)."""

    EXECUTION_FIELDS: ClassVar[tuple[str, ...]] = ("batch_size", "workers", "min_workers", "max_workers")

    backend: Literal["given", "depth_anything"] = "depth_anything"
    model: str = Field("depth-anything/Depth-Anything-V2-Small-hf", description="hub id or local directory")
    short_side: int = Field(518, ge=14, description="model input short side, px")
    batch_size: int = Field(4, ge=1, description="images per forward pass")
    workers: int = Field(1, ge=1, description="Depth Anything actors")

    @model_validator(mode="before")
    @classmethod
    def _from_string(cls, data: Any) -> Any:
        return _shorthand(data, "backend")


class SDConfig(Config):
    """``inpaint.sd:`` Stable Diffusion inpainting (used when ``inpaint.method`` is ``sd``)."""

    EXECUTION_FIELDS: ClassVar[tuple[str, ...]] = ("batch_size",)

    model: str = Field("stabilityai/stable-diffusion-2-inpainting", description="hub id or local directory")
    steps: int = Field(25, ge=1, description="denoising steps")
    guidance: float = Field(7.5, description="classifier-free guidance scale")
    prompt: str = ""
    batch_size: int = Field(4, ge=1, description="images per pipeline call")


class InpaintConfig(ActorPoolSize):
    """``inpaint:`` how the holes of the warped right view are filled."""

    EXECUTION_FIELDS: ClassVar[tuple[str, ...]] = ("workers", "min_workers", "max_workers")

    method: Literal["none", "background", "telea", "ns", "sd"] = "sd"
    radius: int = Field(3, ge=1, description="cv2.inpaint radius (telea, ns), px")
    workers: int = Field(1, ge=1, description="inpainting actors")
    sd: SDConfig = Field(default_factory=SDConfig)

    @model_validator(mode="before")
    @classmethod
    def _from_string(cls, data: Any) -> Any:
        return _shorthand(data, "method")


class ScalingConfig(Config):
    """``scaling:`` relative disparity -> pixel disparity.

    ``booster`` (default): D' = alpha * minmax(mono), alpha ~ U(dmin, dmax) in ``unit`` (the top-level
    ``dmin``/``dmax``/``unit``; paper eq. 2). ``mfs``: D = s * m / max(m) with m shifted to >= 0 only if
    negative, s ~ U(max_disp) px at ``at_width`` (scaled by W / at_width), and with probability
    ``oversize_prob`` s ~ U(oversize_factor) * max_disp[1] (:mod:`booster.generate.mfs_sampling`); the
    top-level ``dmin``/``dmax``/``unit`` are not used then. The defaults are the numbers of the MfS code.
    """

    mode: Literal["booster", "mfs"] = "booster"
    max_disp: tuple[float, float] = Field((50.0, 192.0), description="mfs: range of the maximum disparity s, "
                                          "px at at_width")
    at_width: int | None = Field(800, ge=1, description="mfs: image width max_disp refers to (s scales with "
                                 "W / at_width); null: max_disp is absolute px")
    oversize_prob: float = Field(0.01, ge=0.0, le=1.0, description="mfs: share of samples whose s is drawn "
                                 "beyond max_disp[1]")
    oversize_factor: tuple[float, float] = Field((1.05, 1.15), description="mfs: the oversize s range, "
                                                 "x max_disp[1]")

    @model_validator(mode="before")
    @classmethod
    def _from_string(cls, data: Any) -> Any:
        return _shorthand(data, "mode")

    @model_validator(mode="after")
    def _check_ranges(self) -> "ScalingConfig":
        lo, hi = self.max_disp
        if not (0 < lo <= hi):
            raise ValueError(f"scaling.max_disp must be [low, high] with 0 < low <= high, got {list(self.max_disp)}")
        f_lo, f_hi = self.oversize_factor
        if not (1.0 <= f_lo <= f_hi):
            raise ValueError("scaling.oversize_factor must be [low, high] with 1 <= low <= high, got "
                             f"{list(self.oversize_factor)}")
        return self


class SharpenConfig(Config):
    """``sharpen:`` MfS depth sharpening (:mod:`booster.generate.mfs_sharpen`): pixels whose Sobel magnitude of
    the pixel disparity exceeds ``threshold`` take the disparity of the nearest pixel that does not."""

    enabled: bool = False
    threshold: float = Field(3.0, gt=0.0, description="Sobel magnitude of D (px per px) above which a pixel "
                             "is a flying pixel (MfS code: 3)")


class GenerateConfig(Config):
    """Every setting of single-view -> stereo generation. Defaults follow the paper where it says.

    Scaling: D' = alpha * D_mono, alpha ~ U(dmin, dmax); ``unit="width"`` means dmin/dmax are fractions
    of the image width (0.02-0.15 of a 640 px image is 13-96 px), ``"px"`` means pixels.
    """

    # mono depth
    depth: DepthConfig = Field(default_factory=DepthConfig)
    # random scaling
    dmin: float = Field(0.02, ge=0.0)
    dmax: float = Field(0.15, gt=0.0)
    unit: Literal["px", "width"] = "width"
    scaling: ScalingConfig = Field(default_factory=ScalingConfig)
    # MfS depth sharpening (off: the DiffMFS path)
    sharpen: SharpenConfig = Field(default_factory=SharpenConfig)
    # edge-aware module
    ea: bool = True
    tau: float = Field(1.0, gt=0.0, description="edge threshold on D'(x)-D'(x+1), px")
    ea_width: int = Field(3, ge=0, description="background pixels carried with the foreground per edge")
    zbuffer_eps: float = Field(0.5, ge=0.0, description="contributions within eps px of the z-buffer winner blend")
    # inpainting
    inpaint: InpaintConfig = Field(default_factory=InpaintConfig)
    # model device and precision (Depth Anything, SD)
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
    store_mono: bool = Field(False, description="store the mono map as its own column (a third of a sample's "
                                                "bytes). It equals disp / provenance.alpha, and the store reader "
                                                "derives it from that when the column is null, so false (the "
                                                "default) loses nothing; samples in memory always carry it")
    # Ray fan-out
    cpus_per_worker: float = Field(0.5, gt=0.0)
    gpus_per_worker: float | None = Field(None, ge=0.0, description="None: 1 if the cluster has GPUs, else 0")
    batch_size: int = Field(4, ge=1, description="rows per Ray Data batch")
    accelerator_resource: str | None = Field(None, description="custom Ray resource of the nodes that run the "
                                             "Depth Anything / SD actors (infra/ray/cluster.yaml: gpu_generate)")
    cpu_resource: str | None = Field(None, description="custom Ray resource of the nodes that run the CPU stages "
                                     "(read, warp, classical inpainting, writing; infra/ray/cluster.yaml: cpu_warp)")
    writer: Literal["auto", "fill_worker", "tasks"] = Field(
        "auto", description="where shards are written: 'fill_worker' (each inpaint actor writes the shard of the "
        "rows it has just encoded: no hand-off of the encoded bytes, the write on the worker's own core), "
        "'tasks' (separate CPU tasks after the fill), 'auto' (tasks after SD, so an accelerator never waits on "
        "a disk; the fill worker otherwise)")
    writer_calls: int = Field(
        4, ge=1, le=16, description="calls each fill actor that writes its own shards runs at once, in threads "
        "(not SD): while some upload a shard, another computes. Synchronous, a shard's upload to S3 stalls the "
        "actor; 2 hid a quarter of that wait here, 4 nearly all of it (docs/notes/cluster.md). Memory: each call "
        "holds one shard of decoded rows, so an actor holds writer_calls x shard_size samples; lower one of them "
        "for large images on a small node")

    #: worker counts and batch sizes of depth/inpaint live (and are listed) in those sub-configs
    EXECUTION_FIELDS: ClassVar[tuple[str, ...]] = ("cpus_per_worker", "gpus_per_worker", "batch_size",
                                                   "accelerator_resource", "cpu_resource", "writer",
                                                   "writer_calls")

    def content_hash(self, length: int = 16) -> str:
        """Hash of the fields that decide the samples (:meth:`result_dump`: no worker counts or batch sizes
        at any level): a store can be resumed on a different cluster size and still match."""
        return digest_json(self._content_dump(), length, salt="GenerateConfig-content")

    #: sections added after stores were written: left out of the content hash while at their defaults, so
    #: a store written before they existed still resumes (its samples are the same)
    DEFAULT_FREE_SECTIONS: ClassVar[tuple[str, ...]] = ("scaling", "sharpen")

    def _content_dump(self) -> dict[str, Any]:
        out = self.result_dump()
        for name in self.DEFAULT_FREE_SECTIONS:
            if getattr(self, name) == type(self).model_fields[name].default_factory():
                out.pop(name, None)
        return out

    @model_validator(mode="before")
    @classmethod
    def _refuse_moved_keys(cls, data: Any) -> Any:
        if isinstance(data, dict):
            moved = [k for k in MOVED_KEYS if k in data]
            if moved:  # one error per key, located at the key: pydantic merges these into its own (2.13, tested)
                raise ValidationError.from_exception_data(cls.__name__, [_moved_error(k, data[k]) for k in moved])
        return data

    @model_validator(mode="after")
    def _check_range(self) -> "GenerateConfig":
        if self.dmin > self.dmax:
            raise ValueError(f"dmin ({self.dmin}) must be <= dmax ({self.dmax})")
        return self


class PseudoLabelConfig(ActorPoolSize):
    """``booster pseudo-label STORE``: Depth Anything on every left image -> the ``mono`` column."""

    EXECUTION_FIELDS: ClassVar[tuple[str, ...]] = ("batch_size", "workers", "cpus_per_worker", "gpus_per_worker",
                                                   "accelerator_resource", "min_workers", "max_workers")

    model: str = "depth-anything/Depth-Anything-V2-Small-hf"
    short_side: int = Field(518, ge=14)
    batch_size: int = Field(4, ge=1)
    device: str = "auto"
    dtype: Literal["auto", "float32", "float16", "bfloat16"] = "auto"
    overwrite: bool = Field(False, description="recompute mono also where a sample already has one")
    workers: int = Field(1, ge=0, description="Depth Anything actors (a Ray Data actor pool that also writes the "
                         "shards); 0 = label in this process, without Ray")
    cpus_per_worker: float = Field(0.5, gt=0.0)
    gpus_per_worker: float | None = Field(None, ge=0.0, description="GPUs per actor; None = 1 when the Ray cluster "
                                          "has GPUs, else 0")
    accelerator_resource: str | None = Field(None, description="custom Ray resource of the nodes that run the "
                                             "Depth Anything actors (infra/ray/cluster.yaml: gpu_generate)")
    shard_size: int | None = Field(None, ge=1, description="None: keep the input store's largest shard size")
