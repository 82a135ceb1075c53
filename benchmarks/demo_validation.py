"""Score checkpoints on procedural *validation* scenes: the evidence for the demo's recipe choices.

The demo's choices (training data, step budget, test-time iterations, inference scale) are made here, on
procedural scenes from a seed range that no training store and no benchmark uses (2,000,000 ..), never on
the motorcycle pair (the test set). Two validation sets:

* ``in-range``: small, low-disparity scenes (``--height/--width``, disparities up to ``--train-max-disp``;
  the defaults, 128x256 and 32 px, are the first demo's training scenes, kept so figures stay comparable);
* ``wide``: 256x384 scenes with disparities up to ``--wide-max-disp`` (64 px by default): the range a
  real close-range pair can reach (the motorcycle pair: 60 px), the set the inference scale is chosen on.

For each checkpoint, each validation set, each test-time iteration count and each inference scale it prints
EPE px, D1 % and >2px % (per-image means, every pixel scored, as the benchmarks do). ``--sgbm`` adds OpenCV
SGBM (the benchmarks' settings; search range: the set's largest disparity, rounded up to 16) on the same
scenes, the baseline every choice is compared against.

    PYTHONPATH=$PWD .venv/bin/python benchmarks/demo_validation.py [CKPT ...] [--sgbm] --iters 4,8,12 --scales 1,0.9
"""

from __future__ import annotations

import argparse
import time

import torch

VAL_SEED_START = 2_000_000


def validation_scenes(count: int, height: int, width: int, max_disp: float):
    from booster.data.procedural import ProceduralConfig, render_scene

    cfg = ProceduralConfig(height=height, width=width, max_disp=max_disp)
    return [render_scene(VAL_SEED_START + i, cfg) for i in range(count)]


def score(model, scenes, iters: int, scale: float) -> dict[str, float]:
    """``model``: a loaded checkpoint, or an SGBM predictor (anything with ``predict(left, right)``)."""
    from booster.evaluate.metrics import aggregate_per_image, eval_mask, image_stats
    from booster.models.inference import predict_pair

    rows = []
    for s in scenes:
        if hasattr(model, "predict"):
            pred = model.predict(s.left, s.right)
        else:
            pred = predict_pair(model, s.left, s.right, iters=iters, scale=scale)
        rows.append(image_stats(pred, s.disp, eval_mask(s.disp)).to_row())
    agg = aggregate_per_image(rows)
    return {"epe": agg["epe"], "d1": agg["d1"], "bad2": agg["bad_2"]}


def main(argv: list[str] | None = None) -> int:
    from booster.models.checkpoint import load_checkpoint

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("checkpoints", nargs="*")
    ap.add_argument("--iters", default="4,8,12")
    ap.add_argument("--scales", default="1")
    ap.add_argument("--count", type=int, default=8)
    ap.add_argument("--height", type=int, default=128)
    ap.add_argument("--width", type=int, default=256)
    ap.add_argument("--train-max-disp", type=float, default=32.0)
    ap.add_argument("--wide-max-disp", type=float, default=64.0)
    ap.add_argument("--sets", default="in-range,wide")
    ap.add_argument("--sgbm", action="store_true", help="also score OpenCV SGBM on the same scenes")
    args = ap.parse_args(argv)
    torch.set_num_threads(2)
    sets = {"in-range": lambda: validation_scenes(args.count, args.height, args.width, args.train_max_disp),
            "wide": lambda: validation_scenes(args.count, 256, 384, args.wide_max_disp)}
    chosen = {name: sets[name]() for name in args.sets.split(",")}
    iters = [int(i) for i in args.iters.split(",")]
    scales = [float(s) for s in args.scales.split(",")]
    print("| checkpoint | set | iters | scale | EPE px | D1 % | >2px % | s |")
    print("|---|---|---:|---:|---:|---:|---:|---:|")
    if args.sgbm:
        from booster.evaluate.predictors import SGBMPredictor

        max_disp = {"in-range": args.train_max_disp, "wide": args.wide_max_disp}
        for name, scenes in chosen.items():
            t = time.perf_counter()
            r = score(SGBMPredictor(search_range=int(max_disp[name])), scenes, 0, 1.0)
            print(f"| SGBM | {name} | - | 1 | {r['epe']:.2f} | {r['d1']:.2f} | {r['bad2']:.2f} | "
                  f"{time.perf_counter() - t:.0f} |", flush=True)
    for ck in args.checkpoints:
        model = load_checkpoint(ck)
        for name, scenes in chosen.items():
            for it in iters:
                for sc in scales:
                    t = time.perf_counter()
                    r = score(model, scenes, it, sc)
                    print(f"| {ck} | {name} | {it} | {sc:g} | {r['epe']:.2f} | {r['d1']:.2f} | {r['bad2']:.2f} | "
                          f"{time.perf_counter() - t:.0f} |", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
