"""The forward warp as a compiled row kernel (numba): the fast path of :func:`booster.generate.warp.forward_warp`.

Same semantics as the vectorised numpy path and the loop oracle in ``warp.py`` (splat onto floor(x_t) and
floor(x_t) + 1 with linear weights, z-buffer: the largest disparity reaching a right pixel wins and only
contributions within ``eps`` of it are accepted). All comparisons are made in float32 exactly as the
oracle makes them, so holes and the non-occlusion mask are identical; colours are accumulated in float64.

Why a kernel: the numpy path needs eight random-access passes (two scatter-max for the z-buffer, two
gathers for acceptance, four complex scatter-adds) over 2 contributions per pixel, about 0.3-0.5 ms each
at 640x480 here, plus elementwise work: 10-11 ms per image. The kernel runs each row in three passes over
row-sized scratch that stays in L1 (z-buffer; acceptance and weights; one pass per channel), about
3.5 ms per 640x480 RGB image on this machine.

numba is optional (the ``fast`` extra, ``pip install "booster[fast]"``; the image installs it): :func:`available`
says whether it imports, and ``warp.py`` falls back to numpy.
The first call compiles (about 2 s per dtype; cached on disk afterwards, 0.2-0.3 s to load).
"""

from __future__ import annotations

import numpy as np

_kernel = None
_import_error: str | None = None


def available() -> bool:
    """True when numba imports (the kernel itself compiles on its first call, or loads from the disk cache)."""
    return _load() is not None


def _load():
    global _kernel, _import_error
    if _kernel is not None or _import_error is not None:
        return _kernel
    try:
        import numba
    except ImportError as exc:  # optional dependency: the numpy path is used instead
        _import_error = f"numba is not installed ({exc})"
        return None
    try:  # cached on disk next to this file; a read-only install compiles once per process instead
        _kernel = numba.njit(cache=True, nogil=True, error_model="numpy")(_warp_rows_py)
    except RuntimeError:
        _kernel = numba.njit(nogil=True, error_model="numpy")(_warp_rows_py)
    return _kernel


def warp_rows(img: np.ndarray, d: np.ndarray, ok: np.ndarray, eps: float, out: np.ndarray,
              wsum: np.ndarray, holes: np.ndarray, nonocc: np.ndarray) -> None:
    """Run the kernel. img (H, W, C), d (H, W) float32, ok (H, W) bool usable sources; fills out (H, W, C)
    of img's dtype (holes 0), wsum (H, W) float32 accepted weight, holes (H, W) bool (weight <= 1e-6,
    decided in float64) and nonocc (H, W) bool."""
    kernel = _load()
    if kernel is None:
        raise RuntimeError(f"the compiled warp kernel is unavailable: {_import_error}; "
                           "install numba or call forward_warp(..., backend='numpy')")
    round_out = bool(np.issubdtype(img.dtype, np.integer))
    kernel(img, d, ok, np.float32(eps), round_out, out, wsum, holes, nonocc)


def _warp_rows_py(img, d, ok, eps, round_out, out, wsum, holes, nonocc):  # pragma: no cover - compiled by numba
    h, w, c = img.shape
    min_w = np.float32(1e-6)
    one = np.float32(1.0)
    half = np.float32(0.5)
    # scratch for one row. Right pixels are indexed p = column + 2 over a padded row of w + 4 (columns
    # -2 .. w + 1), so that every contribution has a slot and the pads are simply never accepted
    thr = np.empty(w + 4, np.float32)  # z-buffer, then acceptance threshold (winner - eps)
    ps = np.empty(w, np.int64)  # padded slot of each source's first contribution, floor(x_t) + 2
    fs = np.empty(w, np.float32)  # frac(x_t): weight of the second contribution (slot ps + 1)
    wa0 = np.empty(w, np.float64)  # accepted weight of the first contribution (0 when rejected)
    wa1 = np.empty(w, np.float64)  # accepted weight of the second contribution
    ws = np.empty(w + 4, np.float64)  # accepted weight per slot
    acc = np.empty(w + 4, np.float64)  # weighted sum of one channel per slot
    inv = np.empty(w, np.float64)  # 1 / weight, 0 in holes
    for y in range(h):
        # pass 1: the largest disparity that reaches each right pixel (weights <= 1e-6 do not count)
        for p in range(w + 4):
            thr[p] = -np.inf
        for x in range(w):
            if not ok[y, x]:
                ps[x] = 0
                fs[x] = 0
                continue
            dv = d[y, x]
            xt = np.float32(x) - dv
            x0f = np.floor(xt)
            f = xt - x0f
            x0f = min(max(x0f, np.float32(-2.0)), np.float32(w))  # farther out changes nothing
            p = int(x0f) + 2
            ps[x] = p
            fs[x] = f
            if one - f > min_w and dv > thr[p]:
                thr[p] = dv
            if f > min_w and dv > thr[p + 1]:
                thr[p + 1] = dv
        thr[0] = np.inf  # the pads never accept
        thr[1] = np.inf
        thr[w + 2] = np.inf
        thr[w + 3] = np.inf
        for p in range(w + 4):
            thr[p] = thr[p] - eps  # float32, as the oracle computes it
            ws[p] = 0.0
        # pass 2: accept the contributions within eps of the winner; a source is visible (nonocc) when its
        # nearer contribution is accepted
        for x in range(w):
            p = ps[x]
            dv = d[y, x]
            f = fs[x]
            w0 = one - f
            a0 = ok[y, x] and w0 > min_w and dv >= thr[p]
            a1 = ok[y, x] and f > min_w and dv >= thr[p + 1]
            v0 = np.float64(w0) if a0 else 0.0
            v1 = np.float64(f) if a1 else 0.0
            wa0[x] = v0
            wa1[x] = v1
            ws[p] += v0
            ws[p + 1] += v1
            nonocc[y, x] = a1 if f >= half else a0
        for x in range(w):
            s = ws[x + 2]
            wsum[y, x] = s
            hole = s <= 1e-6  # a hole has no accepted contribution: its sums are exactly 0
            holes[y, x] = hole
            inv[x] = 0.0 if hole else 1.0 / s
        # pass 3, per channel: weighted sums, normalised (and rounded for integer images)
        for ch in range(c):
            for p in range(w + 4):
                acc[p] = 0.0
            for x in range(w):
                v = np.float64(img[y, x, ch])
                p = ps[x]
                acc[p] += wa0[x] * v
                acc[p + 1] += wa1[x] * v
            for x in range(w):
                r = acc[x + 2] * inv[x]
                out[y, x, ch] = np.rint(r) if round_out else r
