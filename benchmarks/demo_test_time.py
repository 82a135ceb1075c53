"""Test-time variants of a trained model, scored on the procedural *wide validation* scenes only.

Evidence for (or against) post-processing the demo's predictions; the motorcycle pair (the test set) is
never touched. For each checkpoint and each variant it prints EPE px / D1 % / >2px % on the scenes of
``demo_validation.py --sets wide`` (seeds 2,000,000 ..), at the given inference scale and iterations:

* ``base``: the model's prediction, as ``booster predict`` gives it;
* ``vflip``: the mean of the prediction and the un-flipped prediction of the upside-down pair (a vertical
  flip keeps every epipolar line a row);
* ``median3``, ``median5``: a 3x3 / 5x5 median filter of ``base``;
* ``scales``: the per-pixel median of the predictions at 0.8, 0.9 and 1.0;
* ``lr1``, ``lr2``: the classical left-right check and background fill at 1 and 2 px, through the shipped path
  (``predict_pair(..., left_right_check=px)``, :mod:`booster.models.left_right`): the right view's disparity
  comes from the mirrored pair; a left pixel whose disparity differs by more than 1 (2) px from the right
  view's at x - d takes the smaller of the nearest consistent disparities to its left and right in the row.

    PYTHONPATH=$PWD .venv/bin/python benchmarks/demo_test_time.py CKPT [CKPT ...] --count 16 --scale 0.9 \
        [--variants base lr2]
"""

from __future__ import annotations

import argparse
import functools
import time

import numpy as np
import torch

VARIANTS = ("base", "vflip", "median3", "median5", "scales", "lr1", "lr2")


def variants(model, left: np.ndarray, right: np.ndarray, iters: int, scale: float,
             names: tuple[str, ...] = VARIANTS) -> dict[str, np.ndarray]:
    """The predictions of the variants in ``names`` (each computed only when asked for)."""
    from scipy.ndimage import median_filter

    from booster.models.inference import predict_pair

    def predict(a, b, s=scale, check=None):
        return predict_pair(model, a, b, iters=iters, scale=s, left_right_check=check)

    base = functools.cache(lambda: predict(left, right))  # shared by the variants that start from it
    make = {
        "base": base,
        "vflip": lambda: 0.5 * (base() + predict(np.ascontiguousarray(left[::-1]),
                                                 np.ascontiguousarray(right[::-1]))[::-1]),
        "median3": lambda: median_filter(base(), size=3),
        "median5": lambda: median_filter(base(), size=5),
        "scales": lambda: np.median(np.stack([predict(left, right, s) for s in (0.8, 0.9, 1.0)]), axis=0),
        "lr1": lambda: predict(left, right, check=1.0),
        "lr2": lambda: predict(left, right, check=2.0),
    }
    return {name: make[name]() for name in names}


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
    ap.add_argument("--variants", nargs="+", choices=VARIANTS, default=list(VARIANTS),
                    help="the variants to score (default: all; `base lr2` takes about a third of the time)")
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
            for name, disp in variants(model, s.left, s.right, args.iters, args.scale, tuple(args.variants)).items():
                stats = image_stats(disp.astype(np.float32), s.disp, eval_mask(s.disp))
                rows.setdefault(name, []).append(stats.to_row())
        for name, r in rows.items():
            agg = aggregate_per_image(r)
            print(f"| {ck} | {name} | {agg['epe']:.2f} | {agg['d1']:.2f} | {agg['bad_2']:.2f} |", flush=True)
        print(f"({time.perf_counter() - t:.0f} s)", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
