"""Test-time variants of a trained model, scored on the procedural *wide validation* scenes only.

Evidence for (or against) post-processing the demo's predictions; the motorcycle pair (the test set) is
never touched. For each checkpoint and each variant it prints EPE px / D1 % / >2px % on the scenes of
``demo_validation.py --sets wide`` (seeds 2,000,000 ..), at the given inference scale and iterations:

* ``base``: the model's prediction, as ``booster predict`` gives it;
* ``vflip``: the mean of the prediction and the un-flipped prediction of the upside-down pair (a vertical
  flip keeps every epipolar line a row);
* ``median3``, ``median5``: a 3x3 / 5x5 median filter of ``base``;
* ``scales``: the per-pixel median of the predictions at 0.8, 0.9 and 1.0;
* ``lr1``, ``lr2``: the classical left-right check and background fill. The right view's disparity comes
  from the mirrored pair (fliplr right, fliplr left), whose left view is the right one; a left pixel whose
  disparity differs by more than 1 (2) px from the right view's at x - d is replaced by the smaller of the
  nearest consistent disparities to its left and right in the row (occlusions belong to the background).

    PYTHONPATH=$PWD .venv/bin/python benchmarks/demo_test_time.py CKPT [CKPT ...] --count 16 --scale 0.9
"""

from __future__ import annotations

import argparse
import time

import numpy as np
import torch


def right_view_disparity(predict, left: np.ndarray, right: np.ndarray) -> np.ndarray:
    """(H, W) px disparity of the right view: the model on the mirrored pair, mirrored back."""
    return predict(np.ascontiguousarray(right[:, ::-1]), np.ascontiguousarray(left[:, ::-1]))[:, ::-1]


def left_right_inconsistent(disp_left: np.ndarray, disp_right: np.ndarray, threshold: float) -> np.ndarray:
    """(H, W) bool: |d_L(x) - d_R(round(x - d_L(x)))| > threshold, or x - d_L(x) outside the image."""
    w = disp_left.shape[1]
    x_right = np.arange(w)[None, :] - disp_left  # (H, W) px
    column = np.clip(np.rint(x_right).astype(np.int64), 0, w - 1)
    seen = np.take_along_axis(disp_right, column, axis=1)
    return (np.abs(disp_left - seen) > threshold) | (x_right < 0)


def background_fill(disp: np.ndarray, bad: np.ndarray) -> np.ndarray:
    """Each bad pixel takes the smaller of the nearest good disparities to its left and right in its row
    (only one side where the other has none; unchanged where the row has no good pixel)."""
    w = disp.shape[1]
    cols = np.arange(w)[None, :]
    left = np.maximum.accumulate(np.where(bad, -1, cols), axis=1)  # (H, W) nearest good column <= x, or -1
    right = np.minimum.accumulate(np.where(bad, w, cols)[:, ::-1], axis=1)[:, ::-1]  # nearest >= x, or w
    far = np.float32(np.inf)
    from_left = np.where(left >= 0, np.take_along_axis(disp, np.clip(left, 0, w - 1), axis=1), far)
    from_right = np.where(right < w, np.take_along_axis(disp, np.clip(right, 0, w - 1), axis=1), far)
    fill = np.minimum(from_left, from_right)
    return np.where(bad & np.isfinite(fill), fill, disp)


def variants(model, left: np.ndarray, right: np.ndarray, iters: int, scale: float) -> dict[str, np.ndarray]:
    from scipy.ndimage import median_filter

    from booster.models.inference import predict_pair

    def predict(a, b, s=scale):
        return predict_pair(model, a, b, iters=iters, scale=s)

    base = predict(left, right)
    upside_down = predict(np.ascontiguousarray(left[::-1]), np.ascontiguousarray(right[::-1]))[::-1]
    by_scale = np.stack([predict(left, right, s) for s in (0.8, 0.9, 1.0)])
    disp_right = right_view_disparity(predict, left, right)
    return {
        "base": base,
        "vflip": 0.5 * (base + upside_down),
        "median3": median_filter(base, size=3),
        "median5": median_filter(base, size=5),
        "scales": np.median(by_scale, axis=0),
        "lr1": background_fill(base, left_right_inconsistent(base, disp_right, 1.0)),
        "lr2": background_fill(base, left_right_inconsistent(base, disp_right, 2.0)),
    }


def main(argv: list[str] | None = None) -> int:
    from benchmarks.demo_validation import validation_scenes
    from booster.evaluate.metrics import aggregate_per_image, eval_mask, image_stats
    from booster.models.checkpoint import load_checkpoint

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("checkpoints", nargs="+")
    ap.add_argument("--count", type=int, default=16)
    ap.add_argument("--iters", type=int, default=4)
    ap.add_argument("--scale", type=float, default=0.9)
    ap.add_argument("--wide-max-disp", type=float, default=64.0)
    args = ap.parse_args(argv)
    torch.set_num_threads(2)
    scenes = validation_scenes(args.count, 256, 384, args.wide_max_disp)
    print("| checkpoint | variant | EPE px | D1 % | >2px % |")
    print("|---|---|---:|---:|---:|")
    for ck in args.checkpoints:
        model = load_checkpoint(ck)
        rows: dict[str, list[dict]] = {}
        t = time.perf_counter()
        for s in scenes:
            for name, disp in variants(model, s.left, s.right, args.iters, args.scale).items():
                stats = image_stats(disp.astype(np.float32), s.disp, eval_mask(s.disp))
                rows.setdefault(name, []).append(stats.to_row())
        for name, r in rows.items():
            agg = aggregate_per_image(r)
            print(f"| {ck} | {name} | {agg['epe']:.2f} | {agg['d1']:.2f} | {agg['bad_2']:.2f} |", flush=True)
        print(f"({time.perf_counter() - t:.0f} s)", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
