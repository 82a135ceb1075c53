"""Throughput of the evaluation runner (pairs/s) for SGBM and the tiny BooSTer model, against a plain loop.

    OMP_NUM_THREADS=1 .venv/bin/python benchmarks/evaluate.py [--pairs 16] [--model-pairs 6]

Workload: held-out procedural scenes (256x512 for SGBM, 128x256 for the tiny model, random weights).
Baseline (measured in the same run): a plain loop in this process — render, predict, score — no files,
no Ray. Compared against it:
  * runner --local, no output files            (runner bookkeeping: padding, masks, tables, tqdm)
  * runner --local, writing out/<bench>/...    (+ I/O: predictions .npy, CSV, Parquet; no figures)
  * runner on Ray, 2 actors x 0.5 CPU          (+ Ray: actor start, model load per actor, transfer);
    ray.init() is timed separately and not included; the fixed cost of starting actors is estimated from a
    1-pair Ray evaluation minus one plain-loop pair.
Ratios are runner time / plain-loop time (> 1 = overhead; < 1 = the runner is faster, e.g. two actors
on two cores).
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time

os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")
os.environ.setdefault("MLFLOW_DISABLE_TELEMETRY", "true")
os.environ.setdefault("HF_HUB_OFFLINE", "1")
os.environ.setdefault("RAY_AUTH_MODE", "disabled")  # a private local cluster; no token needed


def plain_loop(predictor, loader, protocol) -> float:
    from booster.evaluate.metrics import image_stats

    bound = predictor.bind(protocol)
    bound.setup()
    t0 = time.perf_counter()
    for pid in loader.ids():
        s = loader.load(pid)
        pred = bound.predict(s.left, s.right)
        image_stats(pred, s.disp, protocol.mask_for(s))
    return time.perf_counter() - t0


def runner(predictor, protocol, loader, cfg, out_dir=None) -> float:
    from booster.evaluate.runner import evaluate_model

    t0 = time.perf_counter()
    evaluate_model(predictor, protocol, cfg, loader=loader, out_dir=out_dir)
    return time.perf_counter() - t0


def measure(label, predictor, protocol, repeats: int) -> list[str]:
    from booster.evaluate.config import EvalConfig
    from booster.evaluate.datasets import loader_for

    loader = loader_for(protocol, None)
    n = len(loader.ids())
    plain_loop(predictor, loader, protocol)  # warm-up (imports, first-call costs)
    base = min(plain_loop(predictor, loader, protocol) for _ in range(repeats))
    local = EvalConfig(local=True, mlflow=False, figures=False)
    t_local = min(runner(predictor, protocol, loader, local) for _ in range(repeats))
    with tempfile.TemporaryDirectory() as tmp:
        t_io = min(runner(predictor, protocol, loader, local, out_dir=tmp) for _ in range(repeats))
    ray_cfg = EvalConfig(local=False, mlflow=False, figures=False, num_workers=2, cpus_per_worker=0.5,
                         shard_size=max(1, n // 4))
    t_ray = min(runner(predictor, protocol, loader, ray_cfg) for _ in range(repeats))
    one = EvalConfig(local=False, mlflow=False, figures=False, num_workers=1, cpus_per_worker=0.5, limit=1)
    t_fixed = min(runner(predictor, protocol, loader, one) for _ in range(repeats)) - base / n
    rows = [f"{label}: {n} pairs {protocol.source_options['height']}x{protocol.source_options['width']}"]
    for name, t in (("plain loop (baseline)", base), ("runner --local", t_local),
                    ("runner --local + files", t_io), ("runner on Ray (2 actors)", t_ray)):
        rows.append(f"  {name:<26} {n / t:7.2f} pairs/s   {t:7.2f} s   ratio {t / base:5.2f}")
    rows.append(f"  Ray fixed cost per evaluation (actor start + predictor setup, from a 1-pair run): {t_fixed:.2f} s")
    return rows


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--pairs", type=int, default=16, help="procedural pairs for SGBM")
    ap.add_argument("--model-pairs", type=int, default=6, help="procedural pairs for the tiny model")
    ap.add_argument("--repeats", type=int, default=2, help="best of N timings")
    args = ap.parse_args()

    import ray

    from booster.evaluate.predictors import ModulePredictor, SGBMPredictor
    from booster.evaluate.protocols import get_protocol

    t0 = time.perf_counter()
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False, configure_logging=False)
    t_init = time.perf_counter() - t0
    print(f"CPU cores: {os.cpu_count()}  OMP_NUM_THREADS={os.environ.get('OMP_NUM_THREADS')}  "
          f"ray.init: {t_init:.1f} s (not included below)")
    lines = measure("SGBM", SGBMPredictor(), get_protocol("procedural", count=args.pairs), args.repeats)

    import torch

    from booster.models import build_model

    torch.manual_seed(0)
    model = build_model("booster", {"size": "tiny"})
    tiny = ModulePredictor(model, name="booster-tiny", iters=None)
    lines += measure("booster tiny (random weights)", tiny,
                     get_protocol("procedural", count=args.model_pairs, height=128, width=256), args.repeats)
    print("\n".join(lines))
    ray.shutdown()


if __name__ == "__main__":
    main()
