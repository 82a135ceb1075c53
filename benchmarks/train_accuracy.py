"""Equal accuracy of the fast training step: train the same model with the "reference" and the "fast" step
of ``benchmarks/train.py`` (same seed, data, schedule and number of optimizer steps) on procedural scenes,
then score both on held-out procedural scenes (other seeds; never the motorcycle pair, the test set) at
several test-time GRU iteration counts. Prints EPE / D1 / >3px per step and iteration count, and the wall
time of each training (measured in the same run, so the ratio is meaningful on a shared machine).

    PYTHONPATH=$PWD .venv/bin/python benchmarks/train_accuracy.py --steps 150
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
from pathlib import Path


def build_store(root: Path, seeds: range, h: int, w: int, max_disp: float) -> Path:
    from booster.data.procedural import ProceduralConfig, render_scene
    from booster.data.store import StoreWriter

    cfg = ProceduralConfig(height=h, width=w, max_disp=max_disp)
    with StoreWriter(root, config_hash=f"acc-{seeds.start}-{len(seeds)}-{h}x{w}", shard_size=16) as wr:
        for s in seeds:
            wr.add(render_scene(s, cfg))
    return root


def score(model, store_path: Path, iters_list: list[int], max_disp: float) -> dict[int, dict[str, float]]:
    """Pooled EPE, D1 and >3px over every pixel with ground truth < max_disp of the store, per iteration count."""
    import numpy as np

    from booster.data.store import StereoStore
    from booster.evaluate.metrics import aggregate_pooled, eval_mask, image_stats
    from booster.models.inference import predict_pair

    store = StereoStore(str(store_path))
    out = {}
    for iters in iters_list:
        rows = []
        for i in range(len(store)):
            s = store[i]
            pred = predict_pair(model, s.left, s.right, iters=iters)
            rows.append(image_stats(pred, s.disp, eval_mask(s.disp, max_disp=max_disp)).to_row())
        m = aggregate_pooled(rows)
        out[iters] = {"epe": m["epe"], "d1": m["d1"], "bad_3": m.get("bad_3", np.nan)}
    return out


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--model", default="stereobase")
    p.add_argument("--steps", type=int, default=150, help="optimizer steps of each training")
    p.add_argument("--crop", type=int, nargs=2, default=[128, 256])
    p.add_argument("--image", type=int, nargs=2, default=[160, 320])
    p.add_argument("--train-scenes", type=int, default=48)
    p.add_argument("--val-scenes", type=int, default=8)
    p.add_argument("--max-disp", type=float, default=32.0, help="largest disparity of the procedural scenes")
    p.add_argument("--lr", type=float, default=4e-4)
    p.add_argument("--iters", default="4,6,8,12", help="test-time GRU iterations to score")
    p.add_argument("--steps-compared", default="reference,fast")
    p.add_argument("--threads", type=int, default=2)
    args = p.parse_args()
    os.environ.setdefault("MLFLOW_DISABLE_TELEMETRY", "true")
    import torch

    from benchmarks.train import make_config
    from booster.train.loop import WorkerContext, train_worker

    torch.set_num_threads(args.threads)
    iters_list = [int(v) for v in args.iters.split(",")]
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        train = build_store(tmp / "train", range(0, args.train_scenes), *args.image, args.max_disp)
        val = build_store(tmp / "val", range(100_000, 100_000 + args.val_scenes), *args.image, args.max_disp)
        print(f"{args.model} small, {args.steps} steps, crop {args.crop[0]}x{args.crop[1]}, batch 2, lr {args.lr}; "
              f"{args.train_scenes} training scenes (seeds 0..), {args.val_scenes} held-out scenes (seeds 100000..) "
              f"{args.image[0]}x{args.image[1]}; load avg {os.getloadavg()[0]:.1f}", flush=True)
        for step in args.steps_compared.split(","):
            cfg = make_config(train, args.model, step, crop=args.crop, batch=2, steps=args.steps,
                              out=tmp / "out", threads=args.threads)
            cfg = cfg.model_copy(update={"lr": args.lr, "num_workers": 1})
            models = {}

            def model_fn(c, models=models):
                from booster.models import build_model

                models["m"] = build_model(c.model.name, c.model.config)
                return models["m"]

            t = time.perf_counter()
            state = train_worker(cfg, WorkerContext(checkpoint_root=str(tmp / f"ck-{step}"), model_fn=model_fn))
            wall = time.perf_counter() - t
            res = score(models["m"], val, iters_list, args.max_disp)
            last = state.history[-1] if state.history else {}
            print(f"{step:9s}: trained {args.steps} steps ({cfg.iters} GRU iters) in {wall:.0f} s "
                  f"(load avg {os.getloadavg()[0]:.1f}), final train loss {last.get('loss/total', float('nan')):.3f}",
                  flush=True)
            for iters, m in res.items():
                print(f"    held-out, {iters:2d} test iters: EPE {m['epe']:.3f} px  D1 {m['d1']:.2f} %  "
                      f">3px {m['bad_3']:.2f} %", flush=True)


if __name__ == "__main__":
    main()
