"""Pictures of stereo data: colourised disparity, error maps, image grids (numpy + matplotlib, no GUI).

Pictures are written to a location through :mod:`booster.storage` (a local path, ``s3://`` or ``gs://``), whole or not
at all; the savers return ``storage.local_or_uri`` of what they wrote.
"""

from __future__ import annotations

import io
import os

import numpy as np

from booster import storage


def _cmap_lut(name: str) -> np.ndarray:
    import matplotlib

    cmap = matplotlib.colormaps[name]
    return (cmap(np.linspace(0.0, 1.0, 256))[:, :3] * 255).astype(np.uint8)  # (256, 3)


def colorize_disparity(
    disp: np.ndarray,
    vmin: float | None = None,
    vmax: float | None = None,
    cmap: str = "turbo",
    invalid_color: tuple[int, int, int] = (0, 0, 0),
) -> np.ndarray:
    """(H, W) disparity -> (H, W, 3) uint8. Invalid (<= 0 or non-finite) pixels get ``invalid_color``.

    ``vmin``/``vmax`` default to the 1st/99th percentile of valid values.
    """
    d = np.asarray(disp, dtype=np.float32)
    valid = np.isfinite(d) & (d > 0)
    if vmin is None or vmax is None:
        vals = d[valid]
        lo, hi = (np.percentile(vals, [1, 99]) if vals.size else (0.0, 1.0))
        vmin = float(lo) if vmin is None else vmin
        vmax = float(hi) if vmax is None else vmax
    span = max(vmax - vmin, 1e-6)
    t = np.clip((np.nan_to_num(d) - vmin) / span, 0.0, 1.0)
    rgb = _cmap_lut(cmap)[(t * 255).astype(np.int32)]
    rgb[~valid] = invalid_color
    return rgb


def colorize_error(err: np.ndarray, valid: np.ndarray, max_err: float = 5.0) -> np.ndarray:
    """(H, W) absolute error in px -> (H, W, 3) uint8 (blue = 0, red >= max_err; invalid black)."""
    t = np.clip(np.nan_to_num(np.asarray(err, np.float32)) / max_err, 0.0, 1.0)
    rgb = _cmap_lut("coolwarm")[(t * 255).astype(np.int32)]
    rgb[~valid] = 0
    return rgb


def save_disparity_with_colorbar(path: str | os.PathLike, disp: np.ndarray, title: str = "disparity [px]",
                                 vmin: float | None = None, vmax: float | None = None) -> os.PathLike | str:
    """Colourised disparity with a labelled colour bar, as a PNG."""
    import matplotlib

    matplotlib.use("Agg", force=True)
    import matplotlib.pyplot as plt

    d = np.asarray(disp, np.float32)
    valid = np.isfinite(d) & (d > 0)
    vals = d[valid]
    if vmin is None:
        vmin = float(np.percentile(vals, 1)) if vals.size else 0.0
    if vmax is None:
        vmax = float(np.percentile(vals, 99)) if vals.size else 1.0
    h, w = d.shape
    fig, ax = plt.subplots(figsize=(max(4.0, w / 100 + 1.2), max(3.0, h / 100)), dpi=100)
    shown = np.where(valid, d, np.nan)
    im = ax.imshow(shown, cmap="turbo", vmin=vmin, vmax=vmax)
    ax.set_axis_off()
    ax.set_title(title)
    fig.colorbar(im, ax=ax, fraction=0.046, pad=0.04)
    try:
        return save_figure(fig, path, bbox_inches="tight")
    finally:
        plt.close(fig)


def image_grid(rows: list[list[np.ndarray]], labels: list[str] | None = None, pad: int = 4) -> np.ndarray:
    """Tile uint8 RGB tiles (each row may differ in height; tiles in a row are resized to the row's
    first tile height) into one (H, W, 3) image. ``labels`` are drawn at the top-left of each row."""
    import cv2

    out_rows = []
    for r, tiles in enumerate(rows):
        h = tiles[0].shape[0]
        fixed = []
        for t in tiles:
            if t.ndim == 2:
                t = np.repeat(t[..., None], 3, axis=2)
            if t.shape[0] != h:
                t = cv2.resize(t, (int(round(t.shape[1] * h / t.shape[0])), h), interpolation=cv2.INTER_AREA)
            fixed.append(t.astype(np.uint8))
            fixed.append(np.full((h, pad, 3), 255, np.uint8))
        row = np.concatenate(fixed[:-1], axis=1)
        if labels:
            row = row.copy()
            cv2.putText(row, labels[r], (5, 18), cv2.FONT_HERSHEY_SIMPLEX, 0.55, (255, 255, 255), 3, cv2.LINE_AA)
            cv2.putText(row, labels[r], (5, 18), cv2.FONT_HERSHEY_SIMPLEX, 0.55, (0, 0, 0), 1, cv2.LINE_AA)
        out_rows.append(row)
    width = max(r.shape[1] for r in out_rows)
    padded = []
    for row in out_rows:
        if row.shape[1] < width:
            row = np.concatenate([row, np.full((row.shape[0], width - row.shape[1], 3), 255, np.uint8)], axis=1)
        padded.append(row)
        padded.append(np.full((pad, width, 3), 255, np.uint8))
    return np.concatenate(padded[:-1], axis=0)


def save_figure(fig, path: str | os.PathLike, **savefig_kwargs) -> os.PathLike | str:
    """Write a matplotlib figure to ``path`` in the format its extension names (matplotlib's default without one)."""
    loc = storage.normalize(path)
    buf = io.BytesIO()
    fig.savefig(buf, format=os.path.splitext(loc)[1][1:].lower() or None, **savefig_kwargs)
    storage.write_bytes(loc, buf.getvalue())
    return storage.local_or_uri(loc)


def save_png(path: str | os.PathLike, rgb: np.ndarray) -> os.PathLike | str:
    """(H, W, 3) uint8 RGB as an image file in the format its extension names (OpenCV's encoders)."""
    import cv2

    loc = storage.normalize(path)
    ok, data = cv2.imencode(os.path.splitext(loc)[1], cv2.cvtColor(np.ascontiguousarray(rgb), cv2.COLOR_RGB2BGR))
    if not ok:
        raise OSError(f"could not write {loc}")
    storage.write_bytes(loc, data.tobytes())
    return storage.local_or_uri(loc)
