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

Two implementations of these semantics, selected by ``backend``:

* ``kernel`` (the default when numba is installed): a compiled row kernel,
  :mod:`booster.generate.warp_kernel`, three passes per row over L1-sized scratch.
* ``numpy``: vectorised in blocks of rows (every splat stays in its row, so blocks are independent and
  their temporaries stay cache-sized): ``np.maximum.at`` builds the z-buffer, ``np.add.at`` on
  complex128 accumulates two float64 sums (weight and weighted channels) per scatter.

Both give exactly the oracle's holes and non-occlusion masks (comparisons are made in float32 as the
oracle makes them); colours agree within rounding. ``benchmarks/warp.py`` times them.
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


_CHUNK = 1 << 16  # source pixels per block of rows: keeps the temporaries cache-sized and reused


_BACKENDS = ("auto", "kernel", "numpy")


def forward_warp(image: np.ndarray, disp: np.ndarray, valid: np.ndarray | None = None,
                 eps: float = 0.5, backend: str = "auto") -> WarpResult:
    """Warp ``image`` (H, W[, C]) with left-view ``disp`` (H, W, px) to the right view.

    ``valid`` (H, W) bool restricts which left pixels are splatted (others are also nonocc=False).
    ``backend``: ``kernel`` is the compiled row kernel (:mod:`booster.generate.warp_kernel`, needs numba),
    ``numpy`` the vectorised numpy path, ``auto`` the kernel when numba is installed, else numpy. Both
    give the same holes and non-occlusion masks as :func:`forward_warp_loop`.
    """
    if backend not in _BACKENDS:
        raise ValueError(f"unknown warp backend {backend!r}; choose one of {', '.join(_BACKENDS)}")
    img = _as_hwc(image)
    h, w, c = img.shape
    d = np.asarray(disp, np.float32)
    if d.shape != (h, w):
        raise ValueError(f"disparity shape {d.shape} does not match image {img.shape[:2]}")
    src_ok = np.isfinite(d)
    if valid is not None:
        src_ok &= np.asarray(valid, bool)

    from booster.generate import warp_kernel

    kernel_dtype = img.dtype.kind in "ui" or img.dtype in (np.float32, np.float64)
    if backend == "kernel" and not kernel_dtype:
        raise ValueError(f"the warp kernel takes integer, float32 or float64 images, not {img.dtype}; "
                         "use backend='numpy'")
    use_kernel = backend == "kernel" or (backend == "auto" and kernel_dtype and warp_kernel.available())
    res = (_forward_warp_kernel if use_kernel else _forward_warp_numpy)(img, d, src_ok, eps)
    if np.asarray(image).ndim == 2:
        res.right = res.right[..., 0]
    return res


def _forward_warp_kernel(img: np.ndarray, d: np.ndarray, src_ok: np.ndarray, eps: float) -> WarpResult:
    """The compiled row kernel (:mod:`booster.generate.warp_kernel`) on (H, W, C) arrays."""
    from booster.generate import warp_kernel

    h, w = d.shape
    right = np.empty(img.shape, img.dtype)
    weight = np.empty((h, w), np.float32)
    holes = np.empty((h, w), bool)
    nonocc = np.empty((h, w), bool)
    warp_kernel.warp_rows(np.ascontiguousarray(img), np.ascontiguousarray(d), src_ok, eps, right, weight, holes,
                          nonocc)
    return WarpResult(right=right, holes=holes, nonocc=nonocc, weight=weight)


def _forward_warp_numpy(img: np.ndarray, d: np.ndarray, src_ok: np.ndarray, eps: float) -> WarpResult:
    """The vectorised numpy path: blocks of rows, z-buffer by np.maximum.at, sums by complex np.add.at."""
    h, w, c = img.shape
    n = h * w
    flat_img = img.reshape(-1, c)
    out = np.empty((n, c))  # (N, C) float64 normalised colour
    wsum = np.empty(n)  # (N,) accepted weight
    nonocc = np.zeros(n, bool)
    if src_ok.mean() < 0.5:  # few sources (e.g. the EA carried pixels): work on their indices only
        sel = np.flatnonzero(src_ok)  # (M,)
        dflat = d.reshape(-1)[sel]
        col = sel % w
        vis = _splat(dflat, col.astype(np.float32) - dflat, sel - col, None, flat_img[sel], w, eps, out, wsum)
        nonocc[sel] = vis
    else:
        ok = None  # (N,) bool usable sources; None when all are
        if not src_ok.all():
            d = np.where(src_ok, d, np.float32(0))
            ok = src_ok.reshape(-1)
        dflat = d.reshape(-1)  # (N,)
        xt = (np.arange(w, dtype=np.float32) - d).reshape(-1)  # (N,) target column
        # rows are independent (every splat stays in its row): run blocks of rows, indices block-local
        rows = max(1, _CHUNK // w)
        base = np.repeat(np.arange(0, rows * w, w, dtype=np.int64), w)  # (rows*W,) row start
        for r0 in range(0, h, rows):
            s = slice(r0 * w, min(h, r0 + rows) * w)
            m = s.stop - s.start
            nonocc[s] = _splat(dflat[s], xt[s], base[:m], None if ok is None else ok[s], flat_img[s], w, eps,
                               out[s], wsum[s])
    holes = wsum <= _MIN_W

    if np.issubdtype(img.dtype, np.integer):
        # a weighted mean stays within its inputs' range (up to float64 rounding), so once rounded it
        # always fits the integer dtype: no clipping needed
        np.rint(out, out=out)
    right = out.astype(img.dtype).reshape(h, w, c)  # (H, W, C)
    return WarpResult(right=right, holes=holes.reshape(h, w), nonocc=nonocc.reshape(h, w),
                      weight=wsum.astype(np.float32).reshape(h, w))


def _splat(dflat: np.ndarray, xt: np.ndarray, base: np.ndarray, ok: np.ndarray | None, src: np.ndarray,
           w: int, eps: float, out: np.ndarray, wsum: np.ndarray) -> np.ndarray:
    """Z-buffered splat of M sources onto B = len(wsum) target pixels (whole rows of width ``w``).

    dflat (M,) float32 disparity, xt (M,) float32 target column, base (M,) int64 index of the source
    row's first target pixel, ok (M,) bool or None, src (M, C) colours. Writes out (B, C) float64
    normalised colour (0 in holes) and wsum (B,) float64 accepted weight; returns vis (M,) bool, the
    non-occlusion of each source.
    """
    nb, c = wsum.size, src.shape[1]
    x0f = np.floor(xt)
    w1 = xt - x0f  # (M,) frac in [0, 1): weight of column floor(x_t) + 1
    w0 = 1.0 - w1  # (M,) weight of column floor(x_t)
    # columns beyond [-2, w] contribute nothing either way; clipping keeps the int conversion defined
    x0 = np.clip(x0f, -2, w).astype(np.int64)  # (M,)

    # two contributions per source (k = 0: column x0, k = 1: x0 + 1); unusable ones go to a dummy
    # bin nb. "x0 + k in [0, w)" is one unsigned comparison.
    ok0 = (x0.view(np.uint64) < w) & (w0 > _MIN_W)
    ok1 = ((x0 + 1).view(np.uint64) < w) & (w1 > _MIN_W)
    if ok is not None:
        ok0 &= ok
        ok1 &= ok
    t0 = base + x0
    tg0 = np.where(ok0, t0, nb)  # (M,) target index
    t0 += 1
    tg1 = np.where(ok1, t0, nb)

    thr = np.full(nb + 1, -np.inf, np.float32)  # z-buffer: the largest disparity reaching each pixel
    np.maximum.at(thr, tg0, dflat)
    np.maximum.at(thr, tg1, dflat)
    thr -= eps  # (B+1,) acceptance threshold: winner - eps
    thr[nb] = np.inf  # the dummy bin never accepts

    # accumulate q = (weight, weight * channel 0, ...) per target with np.add.at on complex128,
    # which sums two float64 quantities per scatter (q[2p] in the real, q[2p+1] in the imaginary part)
    m, nq = dflat.size, c + 1
    npair = (nq + 1) // 2
    sums = np.zeros((npair, nb + 1), np.complex128)
    val = np.empty(m, np.complex128)  # (M,)
    exact_pairs = np.issubdtype(src.dtype, np.integer)  # finite colours: no NaN can cross channels
    if exact_pairs:  # colour pairs as complex numbers: (1, c0), (c1, c2), ...; val = weight * pair
        pairs = np.zeros((npair, m, 2))
        pairs[0, :, 0] = 1.0
        for ch in range(c):
            pairs[(ch + 1) // 2, :, (ch + 1) % 2] = src[:, ch]
        pairs = pairs.view(np.complex128)[..., 0]  # (npair, M)
    else:
        q = val.view(np.float64).reshape(m, 2)
    accepted = []
    for tg, wk in ((tg0, w0), (tg1, w1)):
        acc = dflat >= thr[tg]  # (M,) contribution accepted
        accepted.append(acc)
        wa = wk * acc  # (M,) float32 accepted weight (exactly the weight or 0)
        for p in range(npair):
            if exact_pairs:  # (wa + 0i) * (a + bi) = wa*a + (wa*b)i exactly
                np.multiply(wa, pairs[p], out=val)
            else:
                for j, i in enumerate((2 * p, 2 * p + 1)):
                    if i == 0:
                        q[:, 0] = wa
                    elif i <= c:
                        np.multiply(wa.astype(np.float64), src[:, i - 1], out=q[:, j])
                    else:
                        q[:, j] = 0.0
            np.add.at(sums[p], tg, val)
    sums = sums.view(np.float64).reshape(npair, nb + 1, 2)
    wsum[:] = sums[0, :nb, 0]
    # normalise. Every accepted weight exceeds _MIN_W, so a hole (wsum <= _MIN_W) has no accepted
    # contribution at all: its sums are exactly 0 and stay 0
    scale = 1.0 / np.maximum(wsum, _MIN_W)
    for ch in range(c):
        np.multiply(sums[(ch + 1) // 2, :nb, (ch + 1) % 2], scale, out=out[:, ch])

    # non-occlusion: the nearest-column contribution of each source is in the image and accepted
    # (the nearest column is x0 + 1 when frac >= 0.5, and that weight then always passes _MIN_W)
    return np.where(w1 >= 0.5, accepted[1], accepted[0])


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
