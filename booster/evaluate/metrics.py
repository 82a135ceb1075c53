"""Stereo error metrics: one formula a function, on numpy arrays or torch tensors.

Conventions
-----------
* ``pred``, ``gt``: (H, W) (or any equal shape) disparity in px; ``mask``: same-shape bool, the pixels
  that count (see :func:`eval_mask`).
* ``epe`` is in px; ``d1`` and ``bad_n`` are **percentages** (0-100), as in the paper's tables.
* A per-image metric over an empty mask is ``nan`` ("no valid pixel"). Aggregation:

  - **per-image mean** (OpenStereo's convention, the default in tables): the mean of the per-image
    values over the images that have at least one valid pixel; an image with no valid pixel is left out.
  - **pixel-pooled**: every valid pixel of the dataset weighs the same (sums of errors / counts over all
    images); an image with no valid pixel contributes 0 pixels.

  Both come from :class:`ImageStats` (sums and counts per image), so the two aggregations are computed
  from the same numbers.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Iterable

import numpy as np

BAD_THRESHOLDS: tuple[float, ...] = (0.5, 1.0, 2.0, 3.0)
D1_ABS_PX = 3.0
D1_REL = 0.05
METRIC_NAMES: tuple[str, ...] = ("epe", "d1") + tuple(f"bad_{t:g}" for t in BAD_THRESHOLDS)


def _is_torch(x: Any) -> bool:
    return type(x).__module__.startswith("torch")


def _to_numpy(x: Any) -> np.ndarray:
    if _is_torch(x):
        return x.detach().to("cpu").double().numpy()
    return np.asarray(x)


def abs_error(pred: Any, gt: Any) -> Any:
    """|pred - gt| elementwise (numpy or torch, same type out), computed in float64 for numpy."""
    if _is_torch(pred) or _is_torch(gt):
        return (pred - gt).abs()
    return np.abs(np.asarray(pred, np.float64) - np.asarray(gt, np.float64))


def eval_mask(gt: Any, max_disp: float | None = None, valid: Any = None, nonocc: Any = None) -> np.ndarray:
    """(H, W) bool: finite gt > 0, AND ``valid`` if given, AND gt < ``max_disp`` if given, AND ``nonocc`` if given."""
    g = _to_numpy(gt).astype(np.float64)
    m = np.isfinite(g) & (g > 0)
    if max_disp is not None:
        m &= g < float(max_disp)
    if valid is not None:
        m &= _to_numpy(valid).astype(bool)
    if nonocc is not None:
        m &= _to_numpy(nonocc).astype(bool)
    return m


def _masked_errors(pred: Any, gt: Any, mask: Any) -> tuple[np.ndarray, np.ndarray]:
    """(N,) absolute errors and (N,) gt values at the masked pixels, float64 numpy."""
    m = _to_numpy(mask).astype(bool)
    err = _to_numpy(abs_error(pred, gt)).astype(np.float64)
    g = _to_numpy(gt).astype(np.float64)
    if err.shape != m.shape or g.shape != m.shape:
        raise ValueError(f"pred/gt/mask shapes differ: {err.shape}, {g.shape}, {m.shape}")
    return err[m], g[m]


def epe(pred: Any, gt: Any, mask: Any) -> float:
    """End-point error: mean |pred - gt| over the mask, px. ``nan`` when the mask is empty."""
    e, _ = _masked_errors(pred, gt, mask)
    return float(e.mean()) if e.size else math.nan


def d1_outliers(err: np.ndarray, gt: np.ndarray) -> np.ndarray:
    """KITTI D1 outlier indicator: |d - gt| > 3 px AND |d - gt| > 5 % of gt."""
    return (err > D1_ABS_PX) & (err > D1_REL * gt)


def d1(pred: Any, gt: Any, mask: Any) -> float:
    """Percentage of masked pixels that are D1 outliers (KITTI 2015). ``nan`` when the mask is empty."""
    e, g = _masked_errors(pred, gt, mask)
    return float(100.0 * d1_outliers(e, g).mean()) if e.size else math.nan


def bad_n(pred: Any, gt: Any, mask: Any, n: float) -> float:
    """Percentage of masked pixels with |pred - gt| > ``n`` px (strict). ``nan`` when the mask is empty."""
    e, _ = _masked_errors(pred, gt, mask)
    return float(100.0 * (e > n).mean()) if e.size else math.nan


@dataclass
class ImageStats:
    """Sums and counts of one image: enough to give its own metrics and to pool over a dataset."""

    n_valid: int
    sum_abs_err: float
    n_d1: int
    n_bad: dict[float, int] = field(default_factory=dict)

    def metrics(self) -> dict[str, float]:
        """This image's metrics (``nan`` everywhere when it has no valid pixel)."""
        return _metrics_from_sums(self.n_valid, self.sum_abs_err, self.n_d1, self.n_bad)

    def to_row(self) -> dict[str, float]:
        row: dict[str, float] = {"n_valid": self.n_valid, "sum_abs_err": self.sum_abs_err, "n_d1": self.n_d1}
        for t in BAD_THRESHOLDS:
            row[f"n_bad_{t:g}"] = self.n_bad.get(t, 0)
        row.update(self.metrics())
        return row


def _metrics_from_sums(n: int, sum_err: float, n_d1: int, n_bad: dict[float, int]) -> dict[str, float]:
    if n <= 0:
        return {k: math.nan for k in METRIC_NAMES}
    out = {"epe": sum_err / n, "d1": 100.0 * n_d1 / n}
    for t in BAD_THRESHOLDS:
        out[f"bad_{t:g}"] = 100.0 * n_bad.get(t, 0) / n
    return out


def image_stats(pred: Any, gt: Any, mask: Any) -> ImageStats:
    """Sums/counts of every metric over ``mask`` for one image (float64 arithmetic)."""
    e, g = _masked_errors(pred, gt, mask)
    return ImageStats(
        n_valid=int(e.size),
        sum_abs_err=float(e.sum()),
        n_d1=int(d1_outliers(e, g).sum()),
        n_bad={t: int((e > t).sum()) for t in BAD_THRESHOLDS},
    )


def aggregate_per_image(rows: Iterable[dict[str, Any]]) -> dict[str, float]:
    """Mean of per-image metrics over images with ``n_valid > 0`` (OpenStereo). ``nan`` if there is none."""
    rows = [r for r in rows if r["n_valid"] > 0]
    if not rows:
        return {k: math.nan for k in METRIC_NAMES}
    return {k: float(np.mean([float(r[k]) for r in rows])) for k in METRIC_NAMES}


def aggregate_pooled(rows: Iterable[dict[str, Any]]) -> dict[str, float]:
    """Every valid pixel of the dataset weighs the same; images with no valid pixel add 0 pixels."""
    rows = list(rows)
    n = int(sum(int(r["n_valid"]) for r in rows))
    sum_err = float(sum(float(r["sum_abs_err"]) for r in rows))
    n_d1 = int(sum(int(r["n_d1"]) for r in rows))
    n_bad = {t: int(sum(int(r[f"n_bad_{t:g}"]) for r in rows)) for t in BAD_THRESHOLDS}
    return _metrics_from_sums(n, sum_err, n_d1, n_bad)


AGGREGATIONS = {"per_image": aggregate_per_image, "pooled": aggregate_pooled}


def error_histogram(pred: Any, gt: Any, mask: Any, max_err: float, bins: int) -> np.ndarray:
    """(bins + 1,) int64 counts of masked |pred - gt| in ``bins`` equal bins over [0, max_err) plus one
    overflow bin for errors >= max_err. Counts add up over images (the pooled histogram)."""
    e, _ = _masked_errors(pred, gt, mask)
    idx = np.minimum((e / max_err * bins).astype(np.int64), bins)
    return np.bincount(idx, minlength=bins + 1).astype(np.int64)
