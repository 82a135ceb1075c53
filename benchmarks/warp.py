"""Forward-warp speed at 640x480: the two backends of forward_warp against two loop implementations.

* ``forward_warp(backend="kernel")`` (booster.generate.warp_kernel): the compiled numba row kernel, the
  default when numba is installed.
* ``forward_warp(backend="numpy")``: blocks of rows, np.maximum.at z-buffer + np.add.at on complex128
  (two float64 sums per scatter), no Python loop over rows or columns; the fallback without numba.
* ``column_loop`` (below): a loop over columns only, each column vectorised over its rows; the z-buffer
  and the accumulation each need one pass (same output, checked here).
* ``forward_warp_loop``: the straightforward loop over columns and, inside, over pixels (same output).

Usage: OMP_NUM_THREADS=1 .venv/bin/python benchmarks/warp.py [--repeats 10] [--sfm-repo DIR]

``--sfm-repo`` (a checkout of github.com/nianticlabs/stereo-from-mono) also times stereo-from-mono's own
plain warp and sharpen-and-warp on the same scene in this process, for issue 14's > 150x ratios; without it
the ratios use the figures measured on issue 14's machine.
Prints ms per image and the speed-up ratios; exits 1 if the default backend is < 20x the per-column loop
or < 20x the per-pixel loop. The candidates are timed interleaved (the shared machine's load hits all
alike); the ratio of the medians and of the best times are both printed, the pass check uses the ratio
of the best times (the least disturbed run of each). Everything runs on one thread.
"""

from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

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
    ap.add_argument("--sfm-repo", type=Path, help="a stereo-from-mono checkout: time its warps in this run too")
    args = ap.parse_args()
    from booster.generate import warp_kernel

    img, disp = scene()
    backends = ["kernel", "numpy"] if warp_kernel.available() else ["numpy"]
    default = backends[0]
    t = time.perf_counter()
    for b in backends:
        forward_warp(img, disp, backend=b)  # warm-up (the kernel compiles or loads its cache here)
    print(f"warm-up incl. kernel compile/cache load: {time.perf_counter() - t:.2f} s")
    # interleave the fast candidates so that the shared machine's changing load hits all alike
    times = {b: [] for b in backends + ["column"]}
    results = {}
    for _ in range(args.repeats):
        for b in backends:
            t, results[b] = timeit(lambda b=b: forward_warp(img, disp, backend=b), 1)
            times[b].append(t)
        t, (col_right, col_holes) = timeit(lambda: column_loop(img, disp), 1)
        times["column"].append(t)
    t_loop, loop = timeit(lambda: forward_warp_loop(img, disp), 1)
    ref = results[default]
    for r in results.values():
        assert (r.holes == loop.holes).all() and (r.nonocc == loop.nonocc).all()
        assert np.abs(r.right.astype(int) - loop.right).max() <= 1
    assert (col_holes == ref.holes).all() and np.abs(col_right.astype(int) - ref.right).max() <= 1
    med = {k: float(np.median(v)) for k, v in times.items()}
    best = {k: min(v) for k, v in times.items()}
    print(f"640x480 RGB forward warp, disparity up to {disp.max():.1f} px, holes {ref.holes.mean():.3%}, "
          f"{args.repeats} interleaved runs")
    names = {"kernel": "compiled row kernel (numba)       ", "numpy": "vectorised numpy (complex add.at) ",
             "column": "per-column loop, rows vectorised  "}
    for k in backends + ["column"]:
        line = f"  {names[k]}: {med[k]:8.2f} ms median, {best[k]:8.2f} best"
        if k != "column":
            ratios = np.array(times["column"]) / np.array(times[k])
            line += (f"  -> {med['column'] / med[k]:5.1f}x (medians), {best['column'] / best[k]:5.1f}x (best)"
                     f" vs the column loop (paired {ratios.min():.1f}-{ratios.max():.1f}x)")
        print(line)
    print(f"  per-column per-pixel Python loop  : {t_loop:8.2f} ms (one run)"
          + "".join(f"  -> {b} {t_loop / med[b]:6.1f}x" for b in backends))
    ok_col, ok_loop = best["column"] / best[default] >= 20, t_loop / med[default] >= 20
    print("PASS" if ok_col else "FAIL", f"(default backend '{default}' >= 20x against the per-column loop, best times)")
    print("PASS" if ok_loop else "FAIL", f"(default backend '{default}' >= 20x against the per-pixel loop)")
    if default != "kernel":
        print("note: numba is not installed, so the default backend is the numpy path")
    sfm = sfm_times(args.sfm_repo, img, disp, min(args.repeats, 3)) if args.sfm_repo else None
    if sfm:
        print(f"stereo-from-mono, in this process: sharpen-and-warp {sfm[0]:.0f} ms, plain warp {sfm[1]:.0f} ms (best)")
    ok_ea = edge_aware_warp(img, disp, backends, args.repeats, sfm)
    return 0 if ok_col and ok_loop and ok_ea else 1


# stereo-from-mono (Watson et al. 2020), measured side by side with booster in one process on the machine
# of issue 14: its sharpen-and-warp and its plain warp at 640x480. The references when --sfm-repo is not given.
SFM_EA_MS, SFM_PLAIN_MS = 672.0, 444.0


def load_sfm_warp(repo: Path, h: int, w: int):
    """stereo-from-mono's ``WarpDataset`` from a checkout of github.com/nianticlabs/stereo-from-mono: its
    code runs from that checkout (nothing of it is copied here), with stand-ins for the imports its two
    warp methods do not use (torchvision, its base dataset, its colour transfer). Returns an instance set up
    for h x w images: ``process_disparity`` (normalise, random scale, sobel sharpening + nearest-neighbour
    fill) and ``project_image`` (occlusion mask + column-by-column splatting + background fill)."""
    import importlib.util
    import sys
    import types
    from unittest import mock

    import skimage.color

    path = Path(repo) / "datasets" / "warp_dataset.py"
    if not path.is_file():
        raise SystemExit(f"--sfm-repo {repo}: no datasets/warp_dataset.py there (a stereo-from-mono checkout?)")
    pkg = types.ModuleType("sfm_datasets")
    pkg.__path__ = [str(path.parent)]
    base = types.ModuleType("sfm_datasets.base_dataset")
    base.BaseDataset = object
    stand_ins = {"sfm_datasets": pkg, "sfm_datasets.base_dataset": base,
                 "torchvision": types.SimpleNamespace(transforms=None),
                 "utils": types.SimpleNamespace(transfer_color=None)}
    if not hasattr(skimage.color, "rgb2grey"):  # renamed rgb2gray in scikit-image 0.19
        skimage.color.rgb2grey = skimage.color.rgb2gray
    # the module sets thread variables at import; this process keeps its own (patch.dict restores both)
    with mock.patch.dict(sys.modules, stand_ins), mock.patch.dict(os.environ):
        spec = importlib.util.spec_from_file_location("sfm_datasets.warp_dataset", path)
        mod = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(mod)
    ds = mod.WarpDataset.__new__(mod.WarpDataset)
    ds.feed_height, ds.process_width, ds.max_disparity = h, w, 192
    ds.disable_sharpening, ds.disable_background = False, False
    ds.xs, ds.ys = np.meshgrid(np.arange(w), np.arange(h))
    return ds


def sfm_times(repo: Path, img, disp, repeats: int) -> tuple[float, float]:
    """Best ms of stereo-from-mono's plain warp (``project_image``) and of its sharpen-and-warp
    (``process_disparity`` then ``project_image``) on our scene, in this process."""
    import random

    h, w = disp.shape
    ds = load_sfm_warp(repo, h, w)
    random.seed(0)
    plain, sharp = [], []
    for _ in range(max(1, repeats)):
        t = time.perf_counter()
        ds.project_image(img, disp.astype(np.float64), img)
        plain.append(time.perf_counter() - t)
        t = time.perf_counter()
        ds.project_image(img, ds.process_disparity(disp.astype(np.float64)), img)
        sharp.append(time.perf_counter() - t)
    return min(sharp) * 1000, min(plain) * 1000


def edge_aware_warp(img, disp, backends, repeats, sfm: tuple[float, float] | None = None) -> bool:
    """warp_with_edges (plain warp + M_e + EA carry) against the plain warp, interleaved, per backend."""
    from booster.generate.edge_aware import warp_with_edges

    for b in backends:
        warp_with_edges(img, disp, 1.0, 3, backend=b)  # warm-up (compile / cache load)
    times = {(b, k): [] for b in backends for k in ("plain", "ea")}
    for _ in range(repeats):
        for b in backends:
            times[(b, "plain")].append(timeit(lambda b=b: forward_warp(img, disp, backend=b), 1)[0])
            times[(b, "ea")].append(timeit(lambda b=b: warp_with_edges(img, disp, 1.0, 3, backend=b), 1)[0])
    print(f"edge-aware warp (tau 1 px, width 3), {repeats} interleaved runs; EA/plain as the median of the "
          "ratios of adjacent runs (robust to the load drifting between runs)")
    sfm_ea, sfm_plain = sfm or (SFM_EA_MS, SFM_PLAIN_MS)
    where = "measured in this run" if sfm else "issue 14's figures from another machine (give --sfm-repo to measure)"
    ok = True
    for b in backends:
        p, e = min(times[(b, "plain")]), min(times[(b, "ea")])
        paired = np.array(times[(b, "ea")]) / np.array(times[(b, "plain")])
        q25, med, q75 = np.percentile(paired, [25, 50, 75])
        print(f"  {b:6s}: best plain {p:7.2f} ms, EA {e:7.2f} ms; EA/plain {med:.2f} (quartiles {q25:.2f}-{q75:.2f}); "
              f"stereo-from-mono's {sfm_ea:.0f} / {sfm_plain:.0f} ms ({where}) -> {sfm_ea / e:.0f}x (EA), "
              f"{sfm_plain / p:.0f}x (plain), best times")
        if b == "kernel":
            ok = med <= 1.5
            print("PASS" if ok else "FAIL", "(kernel EA warp <= 1.5x the plain warp, median paired ratio)")
            if sfm:
                fast = sfm_ea / e > 150 and sfm_plain / p > 150
                print("PASS" if fast else "FAIL", "(both ratios to stereo-from-mono > 150x, measured in this run)")
                ok = ok and fast
    return ok


if __name__ == "__main__":
    raise SystemExit(main())
