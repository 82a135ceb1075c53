"""Forward warp of the left view into the right view with sub-pixel splatting and a z-buffer.

Convention (booster.data.sample): x_right = x_left - disp. Every left pixel (y, x) with disparity d
lands at x_t = x - d in the same row and is splatted onto the two nearest integer columns
floor(x_t) and floor(x_t) + 1 with linear weights (1 - f, f), f = x_t - floor(x_t); a zero weight is
no contribution, so integer disparities copy pixels exactly.

Z-buffer: nearer surfaces have larger disparity. For every right pixel the largest disparity among
the contributions that reach it is the winner; only contributions within ``eps`` pixels of the winner
are accepted (so a slanted surface still blends its neighbouring samples, while a background sample is
never mixed into a foreground one). The right pixel is the weight-normalised mean of accepted colours.

Outputs: the right image, the hole mask (no accepted contribution reached that right pixel) and the
left view's non-occlusion mask (the left pixel's nearest-column contribution lies inside the image
and was accepted, i.e. the pixel is visible in the right view).

Everything is vectorised: one ``np.maximum.at`` builds the z-buffer, ``np.bincount`` accumulates.
:func:`forward_warp_loop` is the straightforward per-column, per-pixel Python loop with the same
semantics; tests use it as an oracle and ``benchmarks/warp.py`` as the baseline.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

_MIN_W = 1e-6


@dataclass
class WarpResult:
    right: np.ndarray  # (H, W, C) same dtype as the input image; holes are 0
    holes: np.ndarray  # (H, W) bool, True where no left pixel landed
    nonocc: np.ndarray  # (H, W) bool, left pixels visible in the right view
    weight: np.ndarray  # (H, W) float32 accepted splat weight per right pixel


def _as_hwc(image: np.ndarray) -> np.ndarray:
    img = np.asarray(image)
    return img[..., None] if img.ndim == 2 else img


def forward_warp(image: np.ndarray, disp: np.ndarray, valid: np.ndarray | None = None,
                 eps: float = 0.5) -> WarpResult:
    """Warp ``image`` (H, W[, C]) with left-view ``disp`` (H, W, px) to the right view.

    ``valid`` (H, W) bool restricts which left pixels are splatted (others are also nonocc=False).
    """
    img = _as_hwc(image)
    h, w, c = img.shape
    d = np.asarray(disp, np.float32)
    if d.shape != (h, w):
        raise ValueError(f"disparity shape {d.shape} does not match image {img.shape[:2]}")
    src_ok = np.isfinite(d)
    if valid is not None:
        src_ok &= np.asarray(valid, bool)
    d = np.where(src_ok, d, 0.0).astype(np.float32)

    n = h * w
    flat_img = img.reshape(-1, c)
    if src_ok.mean() < 0.5:  # few sources (e.g. the EA carried pixels): work on their indices only
        sel = np.flatnonzero(src_ok)  # (M,)
        dflat = d.reshape(-1)[sel]
        xcol = (sel % w).astype(np.float32)
        row_base = sel - sel % w
        flat_img = flat_img[sel]
        ok = np.ones(sel.size, bool)
    else:
        sel = None
        dflat = d.reshape(-1)
        xcol = np.tile(np.arange(w, dtype=np.float32), h)
        row_base = np.repeat(np.arange(h, dtype=np.int64) * w, w)  # (N,)
        ok = src_ok.reshape(-1)
    xt = xcol - dflat  # (N,) target column
    x0f = np.floor(xt)
    frac = xt - x0f  # (N,) in [0, 1)
    x0 = x0f.astype(np.int64)  # (N,)

    # two contributions per left pixel (k = 0: column floor(x_t), k = 1: floor(x_t) + 1); unusable ones
    # are routed to a dummy bin n with weight 0
    contrib = []
    for k, wk in ((0, 1.0 - frac), (1, frac)):
        tx = x0 + k
        okk = ok & (tx >= 0) & (tx < w) & (wk > _MIN_W)
        contrib.append((np.where(okk, row_base + tx, n), wk, okk))  # (N,) target, (N,) weight, (N,) usable

    near = x0 + (frac >= 0.5)  # nearest target column of each source
    inside = ok & (near >= 0) & (near < w)
    near_idx = np.where(inside, row_base + near, n)

    # bins: every right pixel + the dummy (dense), or only the pixels reached + the dummy (sparse)
    if sel is None:
        bins, nb = None, n + 1
    else:
        m = dflat.size
        bins, inv = np.unique(np.concatenate([contrib[0][0], contrib[1][0], near_idx, [n]]), return_inverse=True)
        contrib = [(inv[:m], contrib[0][1], contrib[0][2]), (inv[m:2 * m], contrib[1][1], contrib[1][2])]
        near_idx, nb = inv[2 * m:3 * m], bins.size  # bins[-1] == n is the dummy
    zbuf = np.full(nb, -np.inf, np.float32)
    for tgt, _, _ in contrib:
        np.maximum.at(zbuf, tgt, dflat)
    zbuf[nb - 1] = np.inf  # the dummy bin never accepts

    chans = [np.ascontiguousarray(flat_img[:, ch], dtype=np.float64) for ch in range(c)]  # C x (N,)
    wsum = np.zeros(nb)
    out = np.zeros((c, nb))
    for tgt, wk, _ in contrib:
        wacc = np.where(dflat >= zbuf[tgt] - eps, wk, 0.0)  # (N,) accepted weight
        wsum += np.bincount(tgt, weights=wacc, minlength=nb)
        for ch in range(c):
            out[ch] += np.bincount(tgt, weights=wacc * chans[ch], minlength=nb)
    wsum, out = wsum[: nb - 1], out[:, : nb - 1]
    if bins is not None:  # back to full size
        wfull, ofull = np.zeros(n), np.zeros((c, n))
        wfull[bins[:-1]] = wsum
        ofull[:, bins[:-1]] = out
        wsum, out = wfull, ofull  # (H*W,), (C, H*W)
    holes = wsum <= _MIN_W
    out *= ~holes / np.maximum(wsum, _MIN_W)  # normalise; holes -> 0

    # non-occlusion: the nearest-column contribution of each left pixel is in the image and accepted
    vis = inside & (dflat >= zbuf[near_idx] - eps)
    if sel is None:
        nonocc = vis
    else:
        nonocc = np.zeros(n, bool)
        nonocc[sel] = vis

    if np.issubdtype(img.dtype, np.integer):
        info = np.iinfo(img.dtype)
        out = np.clip(np.rint(out, out=out), info.min, info.max, out=out)
    right = np.ascontiguousarray(out.astype(img.dtype).T).reshape(h, w, c)  # (H, W, C)
    if np.asarray(image).ndim == 2:
        right = right[..., 0]
    return WarpResult(right=right, holes=holes.reshape(h, w), nonocc=nonocc.reshape(h, w),
                      weight=wsum.reshape(h, w).astype(np.float32))


def forward_warp_loop(image: np.ndarray, disp: np.ndarray, valid: np.ndarray | None = None,
                      eps: float = 0.5) -> WarpResult:
    """Same result as :func:`forward_warp`, written as a plain per-column, per-pixel Python loop.

    Slow (about a second per 640x480 image); the reference for tests and the benchmark baseline.
    """
    img = _as_hwc(image)
    h, w, c = img.shape
    d = np.asarray(disp, np.float32)
    ok = np.isfinite(d) if valid is None else (np.isfinite(d) & np.asarray(valid, bool))
    imgf = img.astype(np.float32)
    zbuf = np.full((h, w), -np.inf, np.float32)
    # pass 1: z-buffer
    for x in range(w):
        for y in range(h):
            if not ok[y, x]:
                continue
            xt = np.float32(x) - d[y, x]
            x0 = int(np.floor(xt))
            f = np.float32(xt - np.float32(x0))
            for tx, wk in ((x0, np.float32(1.0) - f), (x0 + 1, f)):
                if 0 <= tx < w and wk > _MIN_W and d[y, x] > zbuf[y, tx]:
                    zbuf[y, tx] = d[y, x]
    # pass 2: accumulate accepted contributions, non-occlusion
    acc = np.zeros((h, w, c), np.float64)
    wsum = np.zeros((h, w), np.float64)
    nonocc = np.zeros((h, w), bool)
    for x in range(w):
        for y in range(h):
            if not ok[y, x]:
                continue
            dv = d[y, x]
            xt = np.float32(x) - dv
            x0 = int(np.floor(xt))
            f = np.float32(xt - np.float32(x0))
            for tx, wk in ((x0, np.float32(1.0) - f), (x0 + 1, f)):
                if 0 <= tx < w and wk > _MIN_W and dv >= zbuf[y, tx] - eps:
                    acc[y, tx] += wk * imgf[y, x]
                    wsum[y, tx] += wk
            near = x0 + (1 if f >= 0.5 else 0)
            if 0 <= near < w and dv >= zbuf[y, near] - eps:
                nonocc[y, x] = True
    holes = wsum <= _MIN_W
    out = np.zeros((h, w, c), np.float32)
    out[~holes] = (acc[~holes] / wsum[~holes, None]).astype(np.float32)
    if np.issubdtype(img.dtype, np.integer):
        info = np.iinfo(img.dtype)
        right = np.clip(np.rint(out), info.min, info.max).astype(img.dtype)
    else:
        right = out.astype(img.dtype)
    if np.asarray(image).ndim == 2:
        right = right[..., 0]
    return WarpResult(right=right, holes=holes, nonocc=nonocc, weight=wsum.astype(np.float32))
