"""Training throughput on this CPU: samples/s of a full training step (forward, losses, backward,
clip, AdamW) for ``stereobase`` and ``booster`` at a 256x512 crop, and of the data loader alone
(store read + decode + augmentation + collation, in loader worker processes).

The loader must be at least 3x faster than the step, so it never starves the model; the ratio
loader/step is printed for each model, both measured in the same run.

    .venv/bin/python benchmarks/train.py                 # small models, 256x512, batch 2
    .venv/bin/python benchmarks/train.py --size tiny --steps 2

Models: the ``small`` presets by default (the ``full`` ones are GPU-sized; stated in the output).
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
from pathlib import Path


def build_store(root: Path, n: int, h: int, w: int) -> Path:
    from booster.data.procedural import ProceduralConfig, render_scene
    from booster.data.store import StoreWriter

    cfg = ProceduralConfig(height=h, width=w, max_disp=64.0)
    with StoreWriter(root, config_hash=f"bench-{n}-{h}x{w}", shard_size=16) as wr:
        for i in range(n):
            wr.add(render_scene(i, cfg))
    return root


def make_config(store: Path, args, model: str, out: Path):
    from booster.train.config import TrainConfig

    return TrainConfig.model_validate(dict(
        model={"name": model, "config": {"size": args.size}},
        stores=[{"path": str(store), "ratio": 1}],
        augment={"crop_size": tuple(args.crop)},
        batch_size=args.batch, steps=args.steps + 1, iters=args.iters, checkpoint_every=10_000,
        num_workers=args.loader_workers, output_dir=str(out), mlflow={"enabled": False, "log_every": 1000},
        progress=False,
    ))


def bench_loader(cfg, batches: int) -> float:
    """Samples/s of the batch stream alone (after one warm-up batch)."""
    from booster.train.data import BatchStream

    stream = BatchStream(cfg, 0, 1)
    stream.next()
    t = time.perf_counter()
    for _ in range(batches):
        stream.next()
    dt = time.perf_counter() - t
    return batches * cfg.micro_batch / dt


def bench_train(cfg, ckpt_root: Path) -> tuple[float, int]:
    """Samples/s of training steps 2..N (step 1 is warm-up); returns (samples/s, parameter count)."""
    from booster.train.loop import WorkerContext, train_worker

    times: list[float] = []
    nparams = {}

    def model_fn(c):
        from booster.models import build_model

        m = build_model(c.model.name, c.model.config)
        nparams["n"] = sum(p.numel() for p in m.parameters())
        return m

    train_worker(cfg, WorkerContext(checkpoint_root=str(ckpt_root), model_fn=model_fn,
                                    on_step=lambda s, m: times.append(time.perf_counter())))
    dts = [b - a for a, b in zip(times[:-1], times[1:])]
    return cfg.batch_size / (sum(dts) / len(dts)), nparams["n"]


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--size", default="small", choices=["tiny", "small", "full"], help="model preset")
    p.add_argument("--crop", type=int, nargs=2, default=[256, 512], help="training crop H W")
    p.add_argument("--image", type=int, nargs=2, default=[320, 640], help="stored image size H W")
    p.add_argument("--batch", type=int, default=2, help="batch size")
    p.add_argument("--iters", type=int, default=4, help="GRU iterations per training step")
    p.add_argument("--steps", type=int, default=3, help="timed training steps (after 1 warm-up)")
    p.add_argument("--loader-workers", type=int, default=2, help="data-loader processes")
    p.add_argument("--loader-batches", type=int, default=12, help="timed loader batches")
    p.add_argument("--threads", type=int, default=2, help="torch threads for the training step")
    p.add_argument("--models", default="stereobase,booster")
    args = p.parse_args()
    os.environ.setdefault("MLFLOW_DISABLE_TELEMETRY", "true")
    import torch

    torch.set_num_threads(args.threads)
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        t = time.perf_counter()
        store = build_store(tmp / "store", 24, *args.image)
        print(f"store: 24 procedural scenes {args.image[0]}x{args.image[1]} ({time.perf_counter() - t:.1f} s), "
              f"load average {os.getloadavg()[0]:.1f}", flush=True)
        print(f"crop {args.crop[0]}x{args.crop[1]}, batch {args.batch}, {args.iters} GRU iters, "
              f"'{args.size}' presets, {args.threads} torch threads, {os.cpu_count()} CPUs", flush=True)
        cfg0 = make_config(store, args, "stereobase", tmp / "out")
        loader_sps = bench_loader(cfg0, args.loader_batches)
        print(f"data loader ({args.loader_workers} workers, full augmentation): {loader_sps:8.2f} samples/s", flush=True)
        for model in args.models.split(","):
            cfg = make_config(store, args, model, tmp / "out")
            cfg = cfg.model_copy(update={"num_workers": 0})  # the step alone: no loader processes competing
            sps, n = bench_train(cfg, tmp / f"ck-{model}")
            ratio = loader_sps / sps
            verdict = "OK (>= 3x)" if ratio >= 3 else "TOO SLOW (< 3x)"
            print(f"train step {model:10s} ({n / 1e6:.2f} M params): {sps:8.3f} samples/s   "
                  f"loader/step = {ratio:6.1f}x  {verdict}  (load avg {os.getloadavg()[0]:.1f})", flush=True)


if __name__ == "__main__":
    main()
