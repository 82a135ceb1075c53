"""Where a CPU training step spends its time: forward and backward per part of the model (encoder, stems,
cost volume, hourglass, context, lookup build, each GRU iteration, each upsampling), loss, optimizer and
data, for the ``small`` presets at 128x256, batch 2, 2 torch threads (the issue-16 setting).

    PYTHONPATH=$PWD .venv/bin/python benchmarks/profile_train.py                    # today's step
    PYTHONPATH=$PWD .venv/bin/python benchmarks/profile_train.py --step fast         # the fast step

How parts are attributed: the model's forward wraps each part in ``torch.profiler.record_function``
(labels in refinement.py / stereo_model.py). Every forward op carries an autograd sequence number; the
backward node of that op (``autograd::engine::evaluate_function: ...``) carries the same number, so its
time is charged to the label that enclosed the forward op. Times are one profiled step after warm-up
steps (median of ``--repeat`` profiled steps per part); the profiler adds overhead, so the shares matter,
not the absolute figures. "data" is the in-process cost of one batch (store read + augmentation +
collation, ``num_workers=0``); in training it runs in loader processes.
"""

from __future__ import annotations

import argparse
import os
import statistics
import tempfile
import time
from collections import defaultdict
from pathlib import Path

PART_ORDER = ["data", "encoder", "stems", "cost_volume", "hourglass", "context", "lookup_build", "gru_lookup",
              "gru_iter", "upsample_iter", "upsample_init", "model", "loss", "optimizer", "other"]


def attribute(events) -> dict[str, list[float]]:
    """Profiler events of one step -> {label: [forward ms, backward ms]} (labels as in the model)."""
    labels = [e for e in events if _is_label(e.name)]
    fwd = defaultdict(float)
    for e in labels:  # exclusive: minus the labels directly inside it (model -> encoder, hourglass, ...)
        inside = [m for m in labels if m is not e and _within(m, e)]
        direct = [m for m in inside if not any(k is not m and _within(m, k) for k in inside)]
        fwd[e.name] += (e.cpu_time_total - sum(m.cpu_time_total for m in direct)) / 1e3
    # innermost enclosing label of each forward op with an autograd sequence number
    labels.sort(key=lambda e: e.time_range.start)
    seq_label: dict[int, str] = {}
    for e in events:
        if e.sequence_nr < 0 or e.name.startswith("autograd::") or _is_label(e.name):
            continue
        t = e.time_range.start
        inner = None
        for lab in labels:
            if lab.time_range.start <= t <= lab.time_range.end:
                inner = lab.name  # later starts are nested deeper
            elif lab.time_range.start > t:
                break
        if inner is not None:
            seq_label.setdefault(e.sequence_nr, inner)
    bwd = defaultdict(float)
    total_bwd = 0.0
    for e in events:
        if e.name.startswith("autograd::engine::evaluate_function"):
            ms = e.cpu_time_total / 1e3
            total_bwd += ms
            bwd[seq_label.get(e.sequence_nr, "other")] += ms
    return {k: [fwd.get(k, 0.0), bwd.get(k, 0.0)] for k in set(fwd) | set(bwd)}


def _within(inner, outer) -> bool:
    return outer.time_range.start <= inner.time_range.start and inner.time_range.end <= outer.time_range.end


def _is_label(name: str) -> bool:
    return name in PART_ORDER or name.startswith(("gru_iter_", "gru_lookup_", "upsample_iter_"))


def _group(name: str) -> str:
    for p in ("gru_iter", "gru_lookup", "upsample_iter"):
        if name.startswith(p + "_"):
            return p
    return name


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--models", default="stereobase,booster")
    p.add_argument("--step", default="reference", choices=["reference", "fast"], help="which training step")
    p.add_argument("--crop", type=int, nargs=2, default=[128, 256])
    p.add_argument("--batch", type=int, default=2)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--warmup", type=int, default=2)
    p.add_argument("--repeat", type=int, default=2, help="profiled steps (median per part)")
    args = p.parse_args()
    import torch
    from torch.profiler import ProfilerActivity, profile, schedule

    from benchmarks.train import build_store, make_config
    from booster.train.loop import WorkerContext, train_worker

    torch.set_num_threads(args.threads)
    with tempfile.TemporaryDirectory() as tmp:
        store = build_store(Path(tmp) / "store", 8, args.crop[0] + 32, args.crop[1] + 64)
        for name in args.models.split(","):
            cfg = make_config(store, name, args.step, crop=args.crop, batch=args.batch,
                              steps=1 + args.repeat * args.warmup, out=Path(tmp) / "out", threads=args.threads)
            cfg = cfg.model_copy(update={"num_workers": 0})  # data in-process, so its cost shows as "data"
            runs: list[tuple[float, dict]] = []
            stamps: list[float] = []
            prof = profile(activities=[ProfilerActivity.CPU],
                           schedule=schedule(wait=0, warmup=args.warmup - 1, active=1, repeat=args.repeat,
                                             skip_first=1),
                           on_trace_ready=lambda p_, runs=runs, stamps=stamps: runs.append(
                               (stamps[-1] - stamps[-2], attribute(p_.events()))))

            def on_step(step, metrics, stamps=stamps, prof=prof):
                stamps.append(time.perf_counter())
                prof.step()

            with prof:
                stamps.append(time.perf_counter())
                train_worker(cfg, WorkerContext(checkpoint_root=str(Path(tmp) / f"ck-{name}"), on_step=on_step))
            runs = [(w * 1e3, parts) for w, parts in runs]
            groups: dict[str, list[list[float]]] = defaultdict(lambda: [[], []])
            for _, parts in runs:
                acc = defaultdict(lambda: [0.0, 0.0])
                for k, (f, b) in parts.items():
                    acc[_group(k)][0] += f
                    acc[_group(k)][1] += b
                for k, (f, b) in acc.items():
                    groups[k][0].append(f)
                    groups[k][1].append(b)
            wall = statistics.median(w for w, _ in runs)
            print(f"\n{name} ({args.step} step): {args.crop[0]}x{args.crop[1]}, batch {args.batch}, "
                  f"{cfg.iters} GRU iters, {args.threads} threads; profiled step {wall:.0f} ms "
                  f"(load avg {os.getloadavg()[0]:.1f})")
            print("| part | forward ms | backward ms | share % |\n|---|---|---|---|")
            rows = {}
            for k, (fs, bs) in groups.items():
                rows[k] = (statistics.median(fs), statistics.median(bs))
            total = sum(f + b for f, b in rows.values())
            per_iter = {"gru_iter": cfg.iters, "gru_lookup": cfg.iters, "upsample_iter": cfg.iters}
            for k in PART_ORDER:
                if k in rows:
                    f, b = rows[k]
                    note = f" ({cfg.iters} iterations, {(f + b) / per_iter[k]:.0f} ms each)" if k in per_iter else ""
                    print(f"| {k}{note} | {f:.0f} | {b:.0f} | {100 * (f + b) / total:.1f} |")
            print(f"| total | | | {total:.0f} ms |")


if __name__ == "__main__":
    main()
