"""Per-image normalisation of relative (inverse) depth to [0, 1]."""

from __future__ import annotations

import numpy as np

EPS = 1e-6


def minmax_normalize(d: np.ndarray, eps: float = EPS) -> np.ndarray:
    """(H, W) -> float32 (d - min) / (max - min + eps) over finite values; non-finite -> 0."""
    a = np.asarray(d, np.float32)
    fin = np.isfinite(a)
    if not fin.any():
        return np.zeros(a.shape, np.float32)
    lo, hi = float(a[fin].min()), float(a[fin].max())
    out = (np.where(fin, a, lo) - lo) / (hi - lo + eps)
    return np.clip(out, 0.0, 1.0).astype(np.float32)


def normalize_given(d: np.ndarray) -> np.ndarray:
    """Depth that came with the input: kept as is if already within [0, 1], else min-max normalised."""
    a = np.asarray(d, np.float32)
    fin = np.isfinite(a)
    if fin.all() and a.size and float(a.min()) >= 0.0 and float(a.max()) <= 1.0:
        return a.copy()
    return minmax_normalize(a)
