"""The forward warp as a compiled row kernel (numba): the fast path of :func:`booster.generate.warp.forward_warp`.

Same semantics as the vectorised numpy path and the loop oracle in ``warp.py`` (splat onto floor(x_t) and
floor(x_t) + 1 with linear weights, z-buffer: the largest disparity reaching a right pixel wins and only
contributions within ``eps`` of it are accepted). All comparisons are made in float32 exactly as the
oracle makes them, so holes and the non-occlusion mask are identical; colours are accumulated in float64.

Why a kernel: the numpy path needs eight random-access passes (two scatter-max for the z-buffer, two
gathers for acceptance, four complex scatter-adds) over 2 contributions per pixel, about 0.3-0.5 ms each
at 640x480 here, plus elementwise work: 10-11 ms per image. The kernel runs each row in four sweeps over
row-sized scratch that stays in L1:

1. targets: each source's first slot, frac(x_t) and the disparity each of its two contributions brings
   (-inf: none), without branches, so it vectorises;
2. the z-buffer, turned into acceptance thresholds (+inf where nothing can be accepted);
3. acceptance, weights and the colour sums (RGB in one sweep, other channel counts one sweep per channel);
4. normalisation: weights and their inverses in one vectorised loop, the colours in a second.

Neighbouring sources share a slot (the second slot of one is the first of the next), so sweeps 2 and 3 keep
that shared slot's update in registers instead of storing it and loading it back in the next iteration.
Slots are unsigned, so indexing with them needs no negative-index fix-up. Sums keep the order of one addition
per contribution, so the output is bit for bit that of the plain per-contribution loops, and of the kernels
before (docs/notes/generate.md, "seventh pass": 1.4-1.9x faster than the sixth pass's kernel, by CPU;
same bits).

The edge-aware warp (:func:`ea_warp_rows`, used by :func:`booster.generate.edge_aware.warp_with_edges`)
runs in the same row loop: after a row's plain warp, M_e and the carried disparity of that row are computed
in place (same float32 rules as ``edge_aware.py``), and only the carried sources (a few per edge) are
splatted a second time, onto the touched slots only, filling pixels that are still holes. It gives
bit for bit what the plain kernel gives for ``forward_warp(image, carry, valid=carry > 0)`` composed as in
``warp_with_edges`` (tested), without the second full-image warp.

numba is optional (the ``fast`` extra, ``pip install "booster[fast]"``; the image installs it): :func:`available`
says whether it imports, and ``warp.py`` falls back to numpy.
The first call compiles (about 2 s per dtype; cached on disk afterwards, 0.2-0.3 s to load).
"""

from __future__ import annotations

import numpy as np

_kernel = None
_ea_kernel = None
_import_error: str | None = None
_targets_row = None  # the compiled row helpers, set by _load (the kernels call them by these names)
_zbuffer_row = None
_row_scratch = None
_rgb_row = None
_normalise_rgb_row = None
_channels_row = None
_plain_row = None
_carry_row = None


def available() -> bool:
    """True when numba imports (the kernel itself compiles on its first call, or loads from the disk cache)."""
    return _load() is not None


def _load():
    global _kernel, _ea_kernel, _import_error
    if _kernel is not None or _import_error is not None:
        return _kernel
    try:
        import numba
    except ImportError as exc:  # optional dependency: the numpy path is used instead
        _import_error = f"numba is not installed ({exc})"
        return None
    opts = {"nogil": True, "error_model": "numpy"}
    try:  # cached on disk next to this file; a read-only install compiles once per process instead
        _kernel, _ea_kernel = _compile(numba.njit(cache=True, **opts))
    except RuntimeError:
        _kernel, _ea_kernel = _compile(numba.njit(**opts))
    return _kernel


def _compile(jit):
    """Jit the row helpers first (the kernels resolve them as globals by name), then the two kernels."""
    global _targets_row, _zbuffer_row, _row_scratch, _rgb_row, _normalise_rgb_row, _channels_row, _plain_row
    global _carry_row
    _targets_row, _zbuffer_row, _row_scratch = jit(_targets_row_py), jit(_zbuffer_row_py), jit(_row_scratch_py)
    _normalise_rgb_row = jit(_normalise_rgb_row_py)
    _rgb_row, _channels_row = jit(_rgb_row_py), jit(_channels_row_py)
    _plain_row, _carry_row = jit(_plain_row_py), jit(_carry_row_py)
    return jit(_warp_rows_py), jit(_warp_rows_ea_py)


def _need_kernel():
    if _load() is None:
        raise RuntimeError(f"the compiled warp kernel is unavailable: {_import_error}; "
                           "install numba or call forward_warp(..., backend='numpy')")


def warp_rows(img: np.ndarray, d: np.ndarray, ok: np.ndarray, eps: float, out: np.ndarray,
              wsum: np.ndarray, holes: np.ndarray, nonocc: np.ndarray) -> None:
    """Run the kernel. img (H, W, C), d (H, W) float32, ok (H, W) bool usable sources; fills out (H, W, C)
    of img's dtype (holes 0), wsum (H, W) float32 accepted weight, holes (H, W) bool (weight <= 1e-6,
    decided in float64) and nonocc (H, W) bool."""
    _need_kernel()
    round_out = bool(np.issubdtype(img.dtype, np.integer))
    _kernel(img, d, ok, np.float32(eps), round_out, out, wsum, holes, nonocc)


def ea_warp_rows(img: np.ndarray, d: np.ndarray, eps: float, tau: float, width: int, out: np.ndarray,
                 holes: np.ndarray, holes_plain: np.ndarray, nonocc: np.ndarray, edge: np.ndarray,
                 carried: np.ndarray) -> None:
    """The edge-aware warp in one pass. img (H, W, C), d (H, W) float32 (sources: finite d); fills out
    (H, W, C) (plain warp, then plain holes filled by the carried background), holes (H, W) bool (left for
    the inpainter), holes_plain (H, W) bool, nonocc (H, W) bool (plain warp), edge (H, W) bool M_e
    (d(x) - d(x+1) > tau), carried (H, W) bool (carried disparity > 0; ``width`` columns right of an edge)."""
    _need_kernel()
    round_out = bool(np.issubdtype(img.dtype, np.integer))
    _ea_kernel(img, d, np.float32(eps), np.float32(tau), int(width), round_out, out, holes, holes_plain, nonocc,
               edge, carried)


def _targets_row_py(d, ok, y, ps, fs, z0, z1):  # pragma: no cover - compiled by numba
    """Pass 1 of row y, without branches (it vectorises): each source's first padded slot ps = floor(x_t) + 2
    (uint64, so indexing with it needs no negative-index fix-up; 0, a pad, for unusable sources), frac(x_t)
    fs, and the disparity each of its two contributions brings, z0 to slot ps and z1 to slot ps + 1: -inf
    where there is no contribution (unusable source, or weight <= 1e-6). Later passes only compare them."""
    w = d.shape[1]
    min_w = np.float32(1e-6)
    one = np.float32(1.0)
    ninf = np.float32(-np.inf)
    lo = np.float32(-2.0)
    hi = np.float32(w)
    for x in range(w):
        dv = d[y, x]
        okv = ok[y, x]
        xt = np.float32(x) - dv
        x0f = np.floor(xt)
        f = xt - x0f
        x0c = min(max(x0f, lo), hi)  # farther out changes nothing
        p = np.uint64(np.int64(x0c) + 2)
        ps[x] = p if okv else np.uint64(0)
        fs[x] = f if okv else np.float32(0.0)
        z0[x] = dv if okv & (one - f > min_w) else ninf
        z1[x] = dv if okv & (f > min_w) else ninf


def _zbuffer_row_py(ps, z0, z1, eps, thr):  # pragma: no cover - compiled by numba
    """Pass 2: the largest disparity that reaches each padded slot, turned into the acceptance threshold
    winner - eps (float32, as the oracle computes it); slots nothing reaches and the pads get +inf, so
    ``z >= thr`` accepts exactly the contributions the oracle accepts (a missing one, -inf, never passes).

    Slot p + 1 of a source is usually slot p of the next one (smooth disparity: x_t advances by about one),
    so that update is held in a register (q, qv) and merged with the next source's, instead of a store the
    next iteration must load again; it goes to memory when the next source lands elsewhere. max is exact
    in any order, so this gives what one update per contribution gives."""
    w = ps.shape[0]
    ninf = np.float32(-np.inf)
    inf = np.float32(np.inf)
    one_u = np.uint64(1)
    for p in range(w + 4):
        thr[p] = ninf
    q = np.uint64(0)  # the pending slot and its value
    qv = ninf
    for x in range(w):
        p = ps[x]
        m0 = z0[x]
        if p == q:
            if qv > m0:
                m0 = qv
        elif qv > thr[q]:
            thr[q] = qv
        if m0 > thr[p]:
            thr[p] = m0
        q = p + one_u
        qv = z1[x]
    if qv > thr[q]:
        thr[q] = qv
    for p in range(w + 4):
        t = thr[p]
        thr[p] = t - eps if t > ninf else inf
    thr[0] = inf
    thr[1] = inf
    thr[w + 2] = inf
    thr[w + 3] = inf


def _rgb_row_py(img, y, round_out, out, wsum, holes, nonocc, thr, ps, fs, z0, z1, acc4,
                inv):  # pragma: no cover - compiled by numba
    """Passes 3-4 of row y for 3 channels: acceptance of each contribution (a source is visible, nonocc,
    when its nearer contribution is accepted), its weight and its weighted colours added to the slot's four
    float64 sums in acc4 (flat, 4 per slot: weight, r, g, b), then a branch-free normalisation (rounded for
    integer images). The pending slot p + 1 is held in registers as in the z-buffer pass; the sums of a slot
    are still formed in source order ((earlier + previous source) + this source), so they are bit for bit
    those of one addition per contribution."""
    w = ps.shape[0]
    one = np.float32(1.0)
    half = np.float32(0.5)
    one_u = np.uint64(1)
    two_u = np.uint64(2)
    three_u = np.uint64(3)
    four = np.uint64(4)
    for k in range(4 * (w + 4)):
        acc4[k] = 0.0
    q = np.uint64(0)  # the pending slot and its four sums
    qw = 0.0
    qr = 0.0
    qg = 0.0
    qb = 0.0
    for x in range(w):
        p = ps[x]
        f = fs[x]
        a0 = z0[x] >= thr[p]
        a1 = z1[x] >= thr[p + one_u]
        v0 = np.float64(one - f) if a0 else 0.0
        v1 = np.float64(f) if a1 else 0.0
        nonocc[y, x] = a1 if f >= half else a0
        r = np.float64(img[y, x, 0])
        g = np.float64(img[y, x, 1])
        b = np.float64(img[y, x, 2])
        k = p * four
        if p == q:
            sw = acc4[k] + qw
            sr = acc4[k + one_u] + qr
            sg = acc4[k + two_u] + qg
            sb = acc4[k + three_u] + qb
        else:
            kq = q * four
            acc4[kq] += qw
            acc4[kq + one_u] += qr
            acc4[kq + two_u] += qg
            acc4[kq + three_u] += qb
            sw = acc4[k]
            sr = acc4[k + one_u]
            sg = acc4[k + two_u]
            sb = acc4[k + three_u]
        acc4[k] = sw + v0
        acc4[k + one_u] = sr + v0 * r
        acc4[k + two_u] = sg + v0 * g
        acc4[k + three_u] = sb + v0 * b
        q = p + one_u
        qw = v1
        qr = v1 * r
        qg = v1 * g
        qb = v1 * b
    kq = q * four
    acc4[kq] += qw
    acc4[kq + one_u] += qr
    acc4[kq + two_u] += qg
    acc4[kq + three_u] += qb
    _normalise_rgb_row(y, round_out, out, wsum, holes, acc4, inv)


def _normalise_rgb_row_py(y, round_out, out, wsum, holes, acc4, inv):  # pragma: no cover - compiled by numba
    """Pass 4 of row y for 3 channels: weight, hole (no accepted contribution: weight <= 1e-6, decided in
    float64) and 1 / weight of each right pixel, then its weighted mean colour from its slot's sums. Two
    branch-free loops: with the division in the colour loop neither vectorised (1.66 ms per 640x480 image
    instead of 0.33 ms)."""
    w = wsum.shape[1]
    for x in range(w):
        s = acc4[4 * x + 8]
        wsum[y, x] = s
        hole = s <= 1e-6  # a hole has no accepted contribution: its sums are exactly 0
        holes[y, x] = hole
        inv[x] = 0.0 if hole else 1.0 / s
    if round_out:  # two copies of the colour loop, so neither has a branch per pixel
        for x in range(w):
            iv = inv[x]
            out[y, x, 0] = np.rint(acc4[4 * x + 9] * iv)
            out[y, x, 1] = np.rint(acc4[4 * x + 10] * iv)
            out[y, x, 2] = np.rint(acc4[4 * x + 11] * iv)
    else:
        for x in range(w):
            iv = inv[x]
            out[y, x, 0] = acc4[4 * x + 9] * iv
            out[y, x, 1] = acc4[4 * x + 10] * iv
            out[y, x, 2] = acc4[4 * x + 11] * iv


def _channels_row_py(img, y, round_out, out, wsum, holes, nonocc, thr, ps, fs, z0, z1, wa0, wa1, ws, acc,
                     inv):  # pragma: no cover - compiled by numba
    """Passes 3-4 of row y for any number of channels: acceptance and weights (wa0, wa1 per source, ws per
    slot), then one sweep per channel; same rules, same pending slot and same summation order as
    :func:`_rgb_row_py`, so a 3-channel image gives the same bits either way."""
    w = ps.shape[0]
    c = img.shape[2]
    one = np.float32(1.0)
    half = np.float32(0.5)
    one_u = np.uint64(1)
    for p in range(w + 4):
        ws[p] = 0.0
    q = np.uint64(0)
    qw = 0.0
    for x in range(w):
        p = ps[x]
        f = fs[x]
        a0 = z0[x] >= thr[p]
        a1 = z1[x] >= thr[p + one_u]
        v0 = np.float64(one - f) if a0 else 0.0
        v1 = np.float64(f) if a1 else 0.0
        wa0[x] = v0
        wa1[x] = v1
        nonocc[y, x] = a1 if f >= half else a0
        if p == q:
            ws[p] = (ws[p] + qw) + v0
        else:
            ws[q] += qw
            ws[p] += v0
        q = p + one_u
        qw = v1
    ws[q] += qw
    for x in range(w):
        s = ws[x + 2]
        wsum[y, x] = s
        hole = s <= 1e-6
        holes[y, x] = hole
        inv[x] = 0.0 if hole else 1.0 / s
    for ch in range(c):
        for p in range(w + 4):
            acc[p] = 0.0
        q = np.uint64(0)
        qa = 0.0
        for x in range(w):
            v = np.float64(img[y, x, ch])
            p = ps[x]
            if p == q:
                acc[p] = (acc[p] + qa) + wa0[x] * v
            else:
                acc[q] += qa
                acc[p] += wa0[x] * v
            q = p + one_u
            qa = wa1[x] * v
        acc[q] += qa
        for x in range(w):
            r = acc[x + 2] * inv[x]
            out[y, x, ch] = np.rint(r) if round_out else r


def _plain_row_py(img, d, ok, y, eps, round_out, out, wsum, holes, nonocc, thr, ps, fs, z0, z1, wa0, wa1, ws,
                  acc, inv, acc4):  # pragma: no cover - compiled by numba
    """One row of the plain warp; thr .. acc4 are the row scratch arrays (see _warp_rows_py)."""
    _targets_row(d, ok, y, ps, fs, z0, z1)
    _zbuffer_row(ps, z0, z1, eps, thr)
    if img.shape[2] == 3:
        _rgb_row(img, y, round_out, out, wsum, holes, nonocc, thr, ps, fs, z0, z1, acc4, inv)
    else:
        _channels_row(img, y, round_out, out, wsum, holes, nonocc, thr, ps, fs, z0, z1, wa0, wa1, ws, acc, inv)


def _row_scratch_py(w):  # pragma: no cover - compiled by numba
    """Scratch for one row. Right pixels are indexed p = column + 2 over a padded row of w + 4 (columns
    -2 .. w + 1), so that every contribution has a slot and the pads are simply never accepted."""
    thr = np.empty(w + 4, np.float32)  # z-buffer, then acceptance threshold (winner - eps; +inf: accept none)
    ps = np.empty(w, np.uint64)  # padded slot of each source's first contribution, floor(x_t) + 2
    fs = np.empty(w, np.float32)  # frac(x_t): weight of the second contribution (slot ps + 1)
    z0 = np.empty(w, np.float32)  # disparity of the first contribution (-inf: none)
    z1 = np.empty(w, np.float32)  # disparity of the second contribution
    wa0 = np.empty(w, np.float64)  # accepted weight of the first contribution (0 when rejected)
    wa1 = np.empty(w, np.float64)  # accepted weight of the second contribution
    ws = np.empty(w + 4, np.float64)  # accepted weight per slot
    acc = np.empty(w + 4, np.float64)  # weighted sum of one channel per slot
    inv = np.empty(w, np.float64)  # 1 / weight, 0 in holes
    acc4 = np.empty(4 * (w + 4), np.float64)  # weight and 3 colour sums per slot (the 3-channel sweep)
    return thr, ps, fs, z0, z1, wa0, wa1, ws, acc, inv, acc4


def _warp_rows_py(img, d, ok, eps, round_out, out, wsum, holes, nonocc):  # pragma: no cover - compiled by numba
    h, w = d.shape
    thr, ps, fs, z0, z1, wa0, wa1, ws, acc, inv, acc4 = _row_scratch(w)
    for y in range(h):
        _plain_row(img, d, ok, y, eps, round_out, out, wsum, holes, nonocc, thr, ps, fs, z0, z1, wa0, wa1, ws,
                   acc, inv, acc4)


def _carry_row_py(img, d, y, eps, tau, width, round_out, out, holes, edge, carried, cd, es, xs, ps, fs, thr, ws,
                  acc, wa0, wa1):  # pragma: no cover - compiled by numba
    """M_e and the carried background of row y, then the carried sources splatted onto the slots they
    touch; pixels of ``holes`` (the plain holes, on entry) that they reach are filled and cleared.
    Float32 rules of edge_aware.py: drop = d(x) - d(x+1) > tau; a pixel x + j (j = 1..width) right of
    an edge with foreground f > 0 is carried with the largest such f when d(x + j) < f - tau."""
    w = d.shape[1]
    c = img.shape[2]
    min_w = np.float32(1e-6)
    one = np.float32(1.0)
    for x in range(w):
        cd[x] = 0
        carried[y, x] = False
    for x in range(w - 1):  # M_e, without branches (it vectorises)
        edge[y, x] = d[y, x] - d[y, x + 1] > tau
    if w > 0:
        edge[y, w - 1] = False
    n = 0  # the edges with a foreground f > 0, in column order (edges are rare: the branch is predicted)
    for x in range(w - 1):
        if edge[y, x]:
            if d[y, x] > 0:
                es[n] = x
                n += 1
    for k in range(n):
        x = es[k]
        f = d[y, x]
        for j in range(1, width + 1):
            t = x + j
            if t >= w:
                break
            if d[y, t] < f - tau and f > cd[t]:
                cd[t] = f
    m = 0  # the carried pixels lie right of those edges: look there only, each column once, in order
    nxt = 0  # the first column not looked at yet
    for k in range(n):
        x = es[k]
        for t in range(max(x + 1, nxt), min(x + width + 1, w)):
            if cd[t] > 0:
                carried[y, t] = True
                if np.isfinite(cd[t]):  # the carried warp's sources: finite carried disparity
                    xs[m] = t
                    m += 1
        nxt = max(nxt, x + width + 1)
    if m == 0:
        return
    # the carried warp over its m sources only, on the padded slots they touch
    for k in range(m):
        x = xs[k]
        dv = cd[x]
        xt = np.float32(x) - dv
        x0f = np.floor(xt)
        f = xt - x0f
        x0f = min(max(x0f, np.float32(-2.0)), np.float32(w))
        p = int(x0f) + 2
        ps[k] = p
        fs[k] = f
        thr[p] = -np.inf
        thr[p + 1] = -np.inf
    for k in range(m):
        p = ps[k]
        dv = cd[xs[k]]
        f = fs[k]
        if one - f > min_w and dv > thr[p]:
            thr[p] = dv
        if f > min_w and dv > thr[p + 1]:
            thr[p + 1] = dv
    for k in range(m):  # pads never accept; then winner - eps (float32), once per slot
        for p in (ps[k], ps[k] + 1):
            if p < 2 or p >= w + 2:
                thr[p] = np.inf
            ws[p] = 0.0
    for k in range(m):
        for p in (ps[k], ps[k] + 1):
            if ws[p] == 0.0:  # first visit of this slot in this loop: turn its z-buffer into a threshold
                ws[p] = -1.0
                thr[p] = thr[p] - eps
    for k in range(m):
        for p in (ps[k], ps[k] + 1):
            ws[p] = 0.0
    for k in range(m):
        p = ps[k]
        dv = cd[xs[k]]
        f = fs[k]
        w0 = one - f
        v0 = np.float64(w0) if (w0 > min_w and dv >= thr[p]) else 0.0
        v1 = np.float64(f) if (f > min_w and dv >= thr[p + 1]) else 0.0
        wa0[k] = v0
        wa1[k] = v1
        ws[p] += v0
        ws[p + 1] += v1
    for ch in range(c):
        for k in range(m):
            acc[ps[k]] = 0.0
            acc[ps[k] + 1] = 0.0
        for k in range(m):
            v = np.float64(img[y, xs[k], ch])
            p = ps[k]
            acc[p] += wa0[k] * v
            acc[p + 1] += wa1[k] * v
        for k in range(m):
            for p in (ps[k], ps[k] + 1):
                t = p - 2
                s = ws[p]
                if 0 <= t < w and holes[y, t] and s > 1e-6:
                    r = acc[p] * (1.0 / s)
                    out[y, t, ch] = np.rint(r) if round_out else r
    for k in range(m):
        for p in (ps[k], ps[k] + 1):
            t = p - 2
            if 0 <= t < w and ws[p] > 1e-6:
                holes[y, t] = False


def _warp_rows_ea_py(img, d, eps, tau, width, round_out, out, holes, holes_plain, nonocc, edge,
                     carried):  # pragma: no cover - compiled by numba
    h, w = d.shape
    thr, ps, fs, z0, z1, wa0, wa1, ws, acc, inv, acc4 = _row_scratch(w)
    wsum = np.empty((1, w), np.float32)  # the plain weights are not an output here
    cd = np.empty(w, np.float32)  # carried disparity of the row (0 = not carried)
    es = np.empty(w, np.int64)  # columns of the row's edges with a foreground > 0
    xs = np.empty(w, np.int64)  # columns of the carried sources
    cps = np.empty(w, np.int64)  # their first padded slots
    ok = np.empty((1, w), np.bool_)
    for y in range(h):
        for x in range(w):
            ok[0, x] = np.isfinite(d[y, x])
        _plain_row(img[y:y + 1], d[y:y + 1], ok, 0, eps, round_out, out[y:y + 1], wsum, holes[y:y + 1],
                   nonocc[y:y + 1], thr, ps, fs, z0, z1, wa0, wa1, ws, acc, inv, acc4)
        for x in range(w):
            holes_plain[y, x] = holes[y, x]
        if width > 0:
            _carry_row(img, d, y, eps, tau, width, round_out, out, holes, edge, carried, cd, es, xs, cps, fs, thr,
                       ws, acc, wa0, wa1)
        else:
            for x in range(w):
                edge[y, x] = x + 1 < w and d[y, x] - d[y, x + 1] > tau
                carried[y, x] = False
