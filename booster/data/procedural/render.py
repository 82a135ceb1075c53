"""Render a layered scene into both views with exact sub-pixel disparity.

Each view is a z-buffer over the layers (larger disparity = nearer wins). The left view samples each
layer at integer pixels. The right view is rendered by inverse mapping: a right pixel (xr, y) sees the
point of layer L at left x solving ``xl - d_L(xl, y) = xr`` (closed form for a plane), so the right
view is exact for any sub-pixel disparity; the texture is sampled linearly along the row there.
A left pixel is non-occluded when its point lands inside the right frame (x - d >= 0) and no other
layer covers that right position with a larger disparity.
"""

from __future__ import annotations

import numpy as np

from booster.data.procedural.config import ProceduralConfig
from booster.data.procedural.scene import Layer
from booster.data.procedural.shapes import Everywhere

_EPS = 1e-4  # px: a covering layer must be nearer than this to occlude


def _bbox(layer: Layer, cfg: ProceduralConfig) -> tuple[float, float, float, float]:
    if isinstance(layer.shape, Everywhere):
        return (0.0, 0.0, float(cfg.width + cfg.max_disp + 2), float(cfg.height - 1))
    return layer.shape.bbox


def _disp_range(layer: Layer, bbox) -> tuple[float, float]:
    """Min and max of the layer's disparity over its bbox (affine: extremes at the corners)."""
    x0, y0, x1, y1 = bbox
    vals = [layer.plane(x, y) for x in (x0, x1) for y in (y0, y1)]
    return min(vals), max(vals)


def _sample_rows(tex: np.ndarray, rows: np.ndarray, cols: np.ndarray) -> np.ndarray:
    """Linear interpolation of tex (th, tw, 3) along x: rows (h, 1) int, cols (h, w) float -> (h, w, 3)."""
    tw = tex.shape[1]
    c0 = np.clip(np.floor(cols), 0, tw - 2).astype(np.intp)
    f = np.clip(cols - c0, 0.0, 1.0).astype(np.float32)[..., None]
    flat = tex.reshape(-1, 3)
    idx = rows * tw + c0  # (h, w)
    return flat[idx] * (1.0 - f) + flat[idx + 1] * f


def render_left(layers: list[Layer], cfg: ProceduralConfig):
    """-> rgb (H, W, 3) float32, disp (H, W) float64, label (H, W) int16."""
    h, w = cfg.height, cfg.width
    zbuf = np.full((h, w), -np.inf)
    label = np.full((h, w), -1, np.int16)
    rgb = np.zeros((h, w, 3), np.float32)
    for li, layer in enumerate(layers):
        bx0, by0, bx1, by1 = _bbox(layer, cfg)
        x0, x1 = max(0, int(np.floor(bx0))), min(w, int(np.ceil(bx1)) + 1)
        y0, y1 = max(0, int(np.floor(by0))), min(h, int(np.ceil(by1)) + 1)
        if x0 >= x1 or y0 >= y1:
            continue
        ys = np.arange(y0, y1, dtype=np.float64)[:, None]
        xs = np.arange(x0, x1, dtype=np.float64)[None, :]
        d = layer.plane(xs, ys)  # (h', w')
        zb = zbuf[y0:y1, x0:x1]
        win = layer.shape.inside(xs, ys) & (d > zb)
        if not win.any():
            continue
        np.copyto(zb, d, where=win)
        np.copyto(label[y0:y1, x0:x1], np.int16(li), where=win)
        tex = layer.texture[y0 - layer.ty0:y1 - layer.ty0, x0 - layer.tx0:x1 - layer.tx0]
        np.copyto(rgb[y0:y1, x0:x1], tex, where=win[..., None])
    return rgb, zbuf, label


def render_right(layers: list[Layer], cfg: ProceduralConfig) -> np.ndarray:
    """-> rgb (H, W, 3) float32 of the right view, by inverse mapping of every layer."""
    h, w = cfg.height, cfg.width
    zbuf = np.full((h, w), -np.inf)
    rgb = np.zeros((h, w, 3), np.float32)
    for layer in layers:
        bbox = _bbox(layer, cfg)
        bx0, by0, bx1, by1 = bbox
        dmin, dmax = _disp_range(layer, bbox)
        x0, x1 = max(0, int(np.floor(bx0 - dmax))), min(w, int(np.ceil(bx1 - dmin)) + 1)
        y0, y1 = max(0, int(np.floor(by0))), min(h, int(np.ceil(by1)) + 1)
        if x0 >= x1 or y0 >= y1:
            continue
        ys = np.arange(y0, y1, dtype=np.float64)[:, None]
        xr = np.arange(x0, x1, dtype=np.float64)[None, :]
        xl = layer.plane.left_x(xr, ys)  # (h', w') left x of the layer point seen at xr
        tw = layer.texture.shape[1]
        d = layer.plane(xl, ys)
        zb = zbuf[y0:y1, x0:x1]
        win = layer.shape.inside(xl, ys) & (xl >= layer.tx0) & (xl <= layer.tx0 + tw - 1) & (d > zb)
        if not win.any():
            continue
        np.copyto(zb, d, where=win)
        rows = np.broadcast_to((ys - layer.ty0).astype(np.intp), win.shape)[win]
        vals = _sample_rows(layer.texture, rows, xl[win] - layer.tx0)
        rgb[y0:y1, x0:x1][win] = vals
    return rgb


def nonoccluded(layers: list[Layer], cfg: ProceduralConfig, disp: np.ndarray, label: np.ndarray) -> np.ndarray:
    """(H, W) bool: left pixels whose scene point is visible in the right view."""
    h, w = cfg.height, cfg.width
    xs = np.arange(w, dtype=np.float64)[None, :]
    xr = xs - disp  # (H, W) right x of every left pixel
    vis = xr >= 0.0
    d_lo = float(disp.min())
    d_hi = float(disp.max())
    for li, layer in enumerate(layers):
        bbox = _bbox(layer, cfg)
        bx0, by0, bx1, by1 = bbox
        dmin, dmax = _disp_range(layer, bbox)
        # right-view columns the layer can cover, then left columns that map there
        r0, r1 = bx0 - dmax, bx1 - dmin
        x0, x1 = max(0, int(np.floor(r0 + d_lo))), min(w, int(np.ceil(r1 + d_hi)) + 1)
        y0, y1 = max(0, int(np.floor(by0))), min(h, int(np.ceil(by1)) + 1)
        if x0 >= x1 or y0 >= y1:
            continue
        ys = np.arange(y0, y1, dtype=np.float64)[:, None]
        sub_xr = xr[y0:y1, x0:x1]
        xl = layer.plane.left_x(sub_xr, ys)
        covers = layer.shape.inside(xl, ys) & (layer.plane(xl, ys) > disp[y0:y1, x0:x1] + _EPS)
        covers &= label[y0:y1, x0:x1] != li
        vis[y0:y1, x0:x1] &= ~covers
    return vis
