"""The optimizer's share of a CPU training step: one AdamW update (and the gradient-norm clip) of a model's
parameters, for torch's three AdamW implementations, measured in the same run. The training loop uses the
fused one (``booster.train.loop.build_optimizer``); the per-tensor loop was its optimizer before.

    PYTHONPATH=$PWD .venv/bin/python benchmarks/optimizer.py                       # booster small, 2 threads
    PYTHONPATH=$PWD .venv/bin/python benchmarks/optimizer.py --model stereobase --size tiny --steps 5

Prints ms per update for each implementation and its ratio to the per-tensor loop (``foreach=False``).
"""

from __future__ import annotations

import argparse
import time

IMPLEMENTATIONS: dict[str, dict] = {
    "per-tensor loop (foreach=False)": {"foreach": False},
    "foreach (multi-tensor ops)": {"foreach": True},
    "fused (one kernel, the loop's)": {"fused": True},
}


def time_updates(params, kwargs: dict, steps: int, warmup: int = 3) -> float:
    """Seconds per ``AdamW.step()`` over ``steps`` updates after ``warmup`` (the state is built there)."""
    import torch

    opt = torch.optim.AdamW(params, lr=1e-4, weight_decay=0.05, eps=1e-8, **kwargs)
    for _ in range(warmup):
        opt.step()
    t = time.perf_counter()
    for _ in range(steps):
        opt.step()
    return (time.perf_counter() - t) / steps


def time_clip(params, foreach: bool, steps: int) -> float:
    import torch

    t = time.perf_counter()
    for _ in range(steps):
        torch.nn.utils.clip_grad_norm_(params, 0.1, foreach=foreach)
    return (time.perf_counter() - t) / steps


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--model", default="booster", choices=["booster", "stereobase"])
    p.add_argument("--size", default="small", choices=["tiny", "small", "full"])
    p.add_argument("--steps", type=int, default=20, help="timed updates per implementation")
    p.add_argument("--threads", type=int, default=2)
    args = p.parse_args()

    import torch

    from booster.models import build_model

    torch.set_num_threads(args.threads)
    model = build_model(args.model, {"size": args.size})
    params = [q for q in model.parameters() if q.requires_grad]
    gen = torch.Generator().manual_seed(0)
    for q in params:
        q.grad = torch.randn(q.shape, generator=gen) * 1e-3
    n = sum(q.numel() for q in params)
    print(f"{args.model} {args.size}: {len(params)} parameter tensors, {n / 1e6:.2f} M parameters, "
          f"{args.threads} threads, {args.steps} updates each")
    times = {name: time_updates(params, kw, args.steps) for name, kw in IMPLEMENTATIONS.items()}
    base = times["per-tensor loop (foreach=False)"]
    print("| AdamW | ms per update | per-tensor / this |\n|---|---:|---:|")
    for name, dt in times.items():
        print(f"| {name} | {dt * 1e3:.1f} | {base / dt:.2f}x |")
    clip = {fe: time_clip(params, fe, args.steps) for fe in (False, True)}
    print(f"clip_grad_norm_: {clip[False] * 1e3:.1f} ms per-tensor, {clip[True] * 1e3:.1f} ms foreach "
          f"({clip[False] / clip[True]:.2f}x)")


if __name__ == "__main__":
    main()
