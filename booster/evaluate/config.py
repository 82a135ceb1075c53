"""Typed settings of the evaluation stage (the benchmark protocols themselves are in protocols.py)."""

from __future__ import annotations

from typing import ClassVar, Literal

from pydantic import Field

from booster.config import Config


class SGBMConfig(Config):
    """OpenCV StereoSGBM, the classical baseline. Defaults are OpenCV's usual recommendation
    (P1 = 8·cn·b², P2 = 32·cn·b² with cn = image channels (1 on grayscale), 3-way mode, speckle filter
    100 px / range 2, uniqueness 10 %, left-right check 1 px)."""

    block_size: int = Field(5, ge=1, description="matching block size (odd)")
    num_disparities: int | None = Field(
        None, description="search range, multiple of 16; None = the protocol's search_range rounded up to 16")
    min_disparity: int = 0
    p1_factor: int = Field(8, description="P1 = p1_factor * channels * block_size**2")
    p2_factor: int = Field(32, description="P2 = p2_factor * channels * block_size**2")
    disp12_max_diff: int = 1
    uniqueness_ratio: int = 10
    speckle_window_size: int = 100
    speckle_range: int = 2
    pre_filter_cap: int = 63
    mode: Literal["sgbm", "hh", "3way", "hh4"] = "3way"
    gray: bool = Field(True, description="match on grayscale images (the classical setting)")
    invalid_fill: Literal["zero", "nearest"] = Field(
        "zero", description="pixels SGBM marks invalid: 'zero' = disparity 0 (counted as errors, the default), "
                            "'nearest' = the nearest valid value to the left in the row")


class EvalConfig(Config):
    """How an evaluation runs (what is measured is the protocol's business)."""

    #: where and with how many actors it runs, and whether MLflow sees it: left out of cache keys
    EXECUTION_FIELDS: ClassVar[tuple[str, ...]] = (
        "local", "num_workers", "shard_size", "cpus_per_worker", "gpus_per_worker", "device", "mlflow", "force",
        "experiment")

    iters: int | None = Field(None, description="test-time refinement iterations of the model (None = model default)")
    scale: float = Field(1.0, gt=0, le=1, description="inference scale of checkpoint models: each pair is resized "
                         "by it, and the disparity back (booster.models.inference); 1 = full resolution")
    left_right_check: float | None = Field(
        None, gt=0, description="checkpoint models: check the left view's disparity against the right view's "
                                "(the model on the mirrored pair) and give pixels inconsistent by more than this "
                                "many px the background's disparity (booster.models.left_right); None = off")
    local: bool = Field(False, description="plain loop in this process instead of Ray actors")
    num_workers: int = Field(2, ge=1, description="Ray actors (each takes a shard of pairs at a time)")
    shard_size: int = Field(4, ge=1, description="pairs per Ray task")
    cpus_per_worker: float = Field(0.5, gt=0, description="logical CPUs per actor (fractional on small machines)")
    gpus_per_worker: float | None = Field(None, description="GPUs per actor; None = 1 if CUDA is present else 0")
    device: str | None = Field(None, description="torch device for checkpoint predictors; None = cuda if present")
    figures: bool = True
    keep_predictions: bool = Field(True, description="write each prediction (.npy) under out/<benchmark>/pred/")
    limit: int | None = Field(None, ge=1, description="evaluate only the first N pairs of each benchmark")
    hist_max_err: float = Field(20.0, gt=0, description="error histogram range [0, hist_max_err] px (+ overflow bin)")
    hist_bins: int = Field(80, ge=4)
    aggregation: Literal["per_image", "pooled"] = Field(
        "per_image", description="aggregation shown in the summary table (both are always computed and logged)")
    sgbm: SGBMConfig = Field(default_factory=SGBMConfig)
    mlflow: bool = Field(True, description="log each benchmark evaluation as an MLflow run")
    force: bool = Field(False, description="re-evaluate even when an identical MLflow evaluation exists")
    experiment: str = Field("booster-evaluate", description="MLflow experiment when the training run is unknown")
