"""Forward-warp speed at 640x480: the vectorised z-buffer splat against two loop implementations.

* ``forward_warp`` (booster.generate.warp): blocks of rows, np.maximum.at z-buffer + np.add.at on
  complex128 (two float64 sums per scatter), no per-pixel or per-column Python loops.
* ``forward_warp_loop``: the straightforward loop over columns and, inside, over pixels (same output).
* ``column_loop`` (below): a loop over columns only, each column vectorised over its rows; the z-buffer
  and the accumulation each need one pass (same output, checked here).

Usage: OMP_NUM_THREADS=1 .venv/bin/python benchmarks/warp.py [--repeats 10]
Prints ms per image and the speed-up ratios; exits 1 if the vectorised warp is < 20x the per-column loop
or < 20x the per-pixel loop. The two fast candidates are timed interleaved (the shared machine's load
hits both alike); the ratio of the medians and the ratio of the best times are both printed, the pass
check uses the ratio of the best times (the least disturbed run of each).
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from booster.generate.warp import _MIN_W, forward_warp, forward_warp_loop


def column_loop(image: np.ndarray, disp: np.ndarray, eps: float = 0.5):
    """Per-column Python loop, vectorised over rows: the z-buffer pass, then the accumulation pass."""
    h, w, c = image.shape
    img = image.astype(np.float64)
    d = disp.astype(np.float32)
    rows = np.arange(h)
    zbuf = np.full((h, w), -np.inf, np.float32)
    for x in range(w):
        xt = np.float32(x) - d[:, x]
        x0 = np.floor(xt).astype(np.int64)
        f = xt - x0
        for tx, wk in ((x0, 1 - f), (x0 + 1, f)):
            ok = (tx >= 0) & (tx < w) & (wk > _MIN_W)
            r, t = rows[ok], tx[ok]
            zbuf[r, t] = np.maximum(zbuf[r, t], d[ok, x])  # one contribution per row: no conflicts
    acc = np.zeros((h, w, c))
    wsum = np.zeros((h, w))
    for x in range(w):
        xt = np.float32(x) - d[:, x]
        x0 = np.floor(xt).astype(np.int64)
        f = xt - x0
        for tx, wk in ((x0, 1 - f), (x0 + 1, f)):
            ok = (tx >= 0) & (tx < w) & (wk > _MIN_W)
            r, t = rows[ok], tx[ok]
            a = d[ok, x] >= zbuf[r, t] - eps
            r, t, ww = r[a], t[a], wk[ok][a]
            acc[r, t] += ww[:, None] * img[r, x]
            wsum[r, t] += ww
    holes = wsum <= _MIN_W
    out = np.where(holes[..., None], 0, acc / np.maximum(wsum, _MIN_W)[..., None])
    return np.clip(np.rint(out), 0, 255).astype(np.uint8), holes


def scene(h=480, w=640):
    from booster.data.procedural import ProceduralConfig, single_view_image

    img, mono = single_view_image(0, ProceduralConfig(height=h, width=w))
    return img, (mono * 0.1 * w).astype(np.float32)  # up to 64 px of disparity


def timeit(fn, repeats):
    ts = []
    for _ in range(repeats):
        t = time.perf_counter()
        out = fn()
        ts.append(time.perf_counter() - t)
    return float(np.median(ts)) * 1000, out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=10)
    args = ap.parse_args()
    img, disp = scene()
    forward_warp(img, disp)  # warm-up
    # interleave the two fast candidates so that the shared machine's changing load hits both alike
    tv, tc = [], []
    for _ in range(args.repeats):
        t, ref = timeit(lambda: forward_warp(img, disp), 1)
        tv.append(t)
        t, (col_right, col_holes) = timeit(lambda: column_loop(img, disp), 1)
        tc.append(t)
    t_vec, t_col = float(np.median(tv)), float(np.median(tc))
    b_vec, b_col = min(tv), min(tc)
    ratios = np.array(tc) / np.array(tv)
    t_loop, loop = timeit(lambda: forward_warp_loop(img, disp), 1)
    assert (col_holes == ref.holes).all() and np.abs(col_right.astype(int) - ref.right).max() <= 1
    assert (loop.holes == ref.holes).all() and np.abs(loop.right.astype(int) - ref.right).max() <= 1
    print(f"640x480 forward warp, disparity up to {disp.max():.1f} px, holes {ref.holes.mean():.3%}")
    print(f"  vectorised (row blocks, complex add.at): {t_vec:9.2f} ms/image median, {b_vec:8.2f} best of {args.repeats}")
    print(f"  per-column loop, rows vectorised      : {t_col:9.2f} ms/image median, {b_col:8.2f} best"
          f"  -> vectorised is {t_col / t_vec:6.1f}x (medians), {b_col / b_vec:6.1f}x (best)"
          f" (paired ratios {ratios.min():.1f}-{ratios.max():.1f}x)")
    print(f"  per-column per-pixel Python loop      : {t_loop:9.2f} ms/image  -> vectorised is {t_loop / t_vec:6.1f}x faster (medians)")
    ok_col, ok_loop = b_col / b_vec >= 20, t_loop / t_vec >= 20
    print("PASS" if ok_col else "FAIL", "(>= 20x against the per-column loop, best times)")
    print("PASS" if ok_loop else "FAIL", "(>= 20x against the straightforward per-pixel loop)")
    return 0 if ok_col and ok_loop else 1


if __name__ == "__main__":
    raise SystemExit(main())
