"""Inference throughput (pairs/s): torch fp32 (baseline), torch half, onnxruntime on CPU, at batch 1 and B.

    OMP_NUM_THREADS=2 .venv/bin/python benchmarks/predict.py [--model stereobase] [--size small]
        [--height 256 --width 320] [--pairs 8] [--batch 4] [--device cpu]

Workload: a random-init model of the given preset (weights do not change the cost), random-texture pairs
whose right view is the left shifted by 4 px, ``test_iters`` refinement iterations. Each configuration
runs one warm-up batch, then ``--pairs`` pairs; the figure is pairs / wall time. Ratios are against torch
fp32 at batch 1 measured in the same run (> 1 = faster). Export time is reported but not counted.
``half`` is float16 autocast on CUDA and bfloat16 autocast on a CPU with native bf16 (skipped otherwise).
onnxruntime uses as many intra-op threads as torch (``torch.get_num_threads()``).
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time

os.environ.setdefault("HF_HUB_OFFLINE", "1")


def _pairs(n: int, h: int, w: int):
    import numpy as np

    rng = np.random.default_rng(0)
    wide = rng.integers(0, 255, (n, h, w + 4, 3), dtype=np.uint8)
    return np.ascontiguousarray(wide[:, :, 4:]), np.ascontiguousarray(wide[:, :, :w])


def _rate(fn, lefts, rights, batch: int, label: str = "") -> float:
    fn(lefts[:batch], rights[:batch])  # warm-up (allocations, oneDNN / onnxruntime kernel selection)
    t0 = time.perf_counter()
    for i in range(0, len(lefts), batch):
        fn(lefts[i:i + batch], rights[i:i + batch])
    rate = len(lefts) / (time.perf_counter() - t0)
    print(f"  {label} batch {batch}: {rate:.2f} pairs/s", flush=True)
    return rate


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", default="stereobase", choices=["stereobase", "booster"])
    ap.add_argument("--size", default="small", choices=["tiny", "small", "full"])
    ap.add_argument("--height", type=int, default=256)
    ap.add_argument("--width", type=int, default=320)
    ap.add_argument("--pairs", type=int, default=8)
    ap.add_argument("--batch", type=int, default=4)
    ap.add_argument("--device", default="cpu")
    ap.add_argument("--no-onnx", action="store_true")
    args = ap.parse_args()

    import torch

    from booster.errors import UserError
    from booster.models import build_model
    from booster.models.inference import half_dtype, predict_batch

    torch.manual_seed(0)
    model = build_model(args.model, {"size": args.size}).eval().to(args.device)
    lefts, rights = _pairs(args.pairs, args.height, args.width)
    rows: list[tuple[str, int, float]] = []
    for b in (1, args.batch):
        rows.append(("torch fp32", b, _rate(lambda left, right: predict_batch(model, left, right, device=args.device),
                                            lefts, rights, b, "torch fp32")))
    try:
        hd = str(half_dtype(args.device)).replace("torch.", "")
        for b in (1, args.batch):
            rows.append((f"torch {hd} (--half)", b, _rate(
                lambda left, right: predict_batch(model, left, right, device=args.device, half=True),
                lefts, rights, b, hd)))
    except UserError as err:
        print(f"half: skipped ({err})")
    export_s = None
    if not args.no_onnx:
        from booster.export.onnx_export import export_onnx
        from booster.export.onnx_runtime import OnnxPredictor

        with tempfile.TemporaryDirectory() as tmp:
            t0 = time.perf_counter()
            export_onnx(model.cpu(), f"{tmp}/m.onnx", height=args.height, width=args.width, verify=False)
            export_s = time.perf_counter() - t0
            model.to(args.device)
            ort = OnnxPredictor(f"{tmp}/m.onnx", threads=torch.get_num_threads())
            for b in (1, args.batch):
                rows.append(("onnxruntime CPU", b, _rate(ort.predict_batch, lefts, rights, b, "onnxruntime")))
    base = rows[0][2]
    print(f"\n{args.model} ({args.size}), {args.height}x{args.width}, {model.refinement.cfg.test_iters} iterations, "
          f"{args.pairs} pairs, device {args.device}, torch threads {torch.get_num_threads()}")
    print("| runtime | batch | pairs/s | vs torch fp32 batch 1 |\n|---|---:|---:|---:|")
    for name, b, rate in rows:
        print(f"| {name} | {b} | {rate:.2f} | {rate / base:.2f}x |")
    if export_s is not None:
        print(f"\nONNX export (not counted above): {export_s:.0f} s")


if __name__ == "__main__":
    main()
