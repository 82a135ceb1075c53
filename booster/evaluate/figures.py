"""Figures of one benchmark evaluation: best / median / worst image grid and the pooled error histogram."""

from __future__ import annotations

import math
import os
from typing import Any

import numpy as np

from booster import storage, viz

GRID_TILE_WIDTH = 480  # px: tiles wider than this are shrunk in the grid


def pick_best_median_worst(per_image, metric: str = "epe") -> list[tuple[str, str]]:
    """[(label, pair id)] for the lowest, median and highest ``metric`` among images with valid pixels
    (fewer entries when there are fewer distinct images). Ties break by id order."""
    df = per_image[per_image["n_valid"] > 0].sort_values([metric, "id"], kind="mergesort")
    if df.empty:
        return []
    ids = list(df["id"])
    picks = [("best", ids[0]), ("median", ids[(len(ids) - 1) // 2]), ("worst", ids[-1])]
    seen, out = set(), []
    for label, pid in picks:
        if pid not in seen:
            seen.add(pid)
            out.append((label, pid))
    return out


def _shrink(tile: np.ndarray) -> np.ndarray:
    import cv2

    h, w = tile.shape[:2]
    if w <= GRID_TILE_WIDTH:
        return tile
    s = GRID_TILE_WIDTH / w
    return cv2.resize(tile, (GRID_TILE_WIDTH, max(1, int(round(h * s)))), interpolation=cv2.INTER_NEAREST)


def pair_tiles(left: np.ndarray, pred: np.ndarray, gt: np.ndarray, mask: np.ndarray, max_err: float = 5.0
               ) -> list[np.ndarray]:
    """[left, prediction, ground truth, error map] as uint8 RGB tiles; disparities share the gt colour range."""
    vals = gt[mask] if mask.any() else gt[gt > 0]
    vmin, vmax = (float(np.percentile(vals, 1)), float(np.percentile(vals, 99))) if vals.size else (None, None)
    err = np.abs(pred.astype(np.float64) - gt.astype(np.float64))
    return [_shrink(t) for t in (
        left,
        viz.colorize_disparity(np.where(pred > 0, pred, 0), vmin=vmin, vmax=vmax),
        viz.colorize_disparity(np.where(mask, gt, 0), vmin=vmin, vmax=vmax),
        viz.colorize_error(err, mask, max_err=max_err),
    )]


def label_strip(text: str, width: int, height: int = 22) -> np.ndarray:
    """(height, width, 3) white uint8 strip with ``text`` in black (a caption row of the grid)."""
    import cv2

    strip = np.full((height, width, 3), 255, np.uint8)
    cv2.putText(strip, text, (4, height - 7), cv2.FONT_HERSHEY_SIMPLEX, 0.45, (0, 0, 0), 1, cv2.LINE_AA)
    return strip


def save_error_histogram(path: str | os.PathLike, counts: np.ndarray, max_err: float,
                         title: str) -> os.PathLike | str:
    """Bar plot of the pooled |error| histogram (percent of scored pixels), overflow bar at the right."""
    import matplotlib

    matplotlib.use("Agg", force=True)
    import matplotlib.pyplot as plt

    counts = np.asarray(counts, np.float64)
    total = max(counts.sum(), 1.0)
    bins = counts.size - 1
    width = max_err / bins
    centers = (np.arange(bins) + 0.5) * width
    fig, ax = plt.subplots(figsize=(6.4, 3.6), dpi=100)
    ax.bar(centers, 100 * counts[:-1] / total, width=width * 0.95, color="#3b75af")
    ax.bar([max_err + width], [100 * counts[-1] / total], width=width * 0.95, color="#c0392b",
           label=f">= {max_err:g} px: {100 * counts[-1] / total:.1f}%")
    for t in (1, 2, 3):
        ax.axvline(t, color="gray", lw=0.8, ls="--")
    ax.set_yscale("log")
    ax.set_xlabel("|prediction - ground truth| [px]")
    ax.set_ylabel("% of scored pixels")
    ax.set_title(title)
    ax.legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    try:
        return viz.save_figure(fig, path)
    finally:
        plt.close(fig)


def write_figures(result: Any, loader, predictor,
                  pred_dir: str | os.PathLike | None) -> list[os.PathLike | str]:
    """``<out>/grid.png`` (left / prediction / gt / error for best, median, worst EPE) and
    ``<out>/error_hist.png``. Predictions come from ``pred_dir`` when saved, else are recomputed."""
    from booster.evaluate.predictors import predict_cropped
    from booster.evaluate.result import read_npy, safe_name

    out = result.out_dir
    paths: list[os.PathLike | str] = []
    rows = []
    table = result.per_image.set_index("id")
    for label, pid in pick_best_median_worst(result.per_image):
        sample = loader.load(pid)
        cached = storage.join(pred_dir, f"{safe_name(pid)}.npy") if pred_dir else None
        if cached is not None and storage.exists(cached):
            pred = read_npy(cached)
        else:
            predictor.setup()
            pred = predict_cropped(predictor, sample)
        mask = result.protocol.mask_for(sample)
        tiles = pair_tiles(sample.left, pred, sample.disp, mask)
        r = table.loc[pid]
        width = sum(t.shape[1] for t in tiles) + 4 * (len(tiles) - 1)
        rows.append([label_strip(f"{label}: {pid}   EPE {r['epe']:.2f} px   D1 {r['d1']:.1f}%   "
                                 f">2px {r['bad_2']:.1f}%", width)])
        rows.append(tiles)
    if rows:
        width = rows[0][0].shape[1]
        head = [[label_strip(f"{result.benchmark} / {result.predictor}:  left | prediction | ground truth "
                             f"(scored pixels) | |error| 0-5 px (black = not scored)", width)]]
        paths.append(viz.save_png(storage.join(out, "grid.png"), viz.image_grid(head + rows)))
    agg = result.summary["pooled"]
    epe = agg["epe"]
    title = (f"{result.benchmark} / {result.predictor}: pooled EPE "
             f"{'n/a' if math.isnan(epe) else f'{epe:.2f}'} px")
    paths.append(save_error_histogram(storage.join(out, "error_hist.png"), result.hist_counts, result.hist_max_err,
                                      title))
    return paths
