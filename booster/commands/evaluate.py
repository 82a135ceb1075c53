"""`booster evaluate --checkpoint CKPT | --baseline sgbm --benchmarks kitti15,eth3d,... --root DIR --out DIR`."""

from __future__ import annotations

import argparse

NAME = "evaluate"
HELP = "zero-shot evaluation of checkpoints / the SGBM baseline on stereo benchmarks (EPE, D1, >Npx)"
DESCRIPTION = (
    "Evaluates each model on each benchmark under the protocol printed with the results, on Ray actors "
    "(or --local). Writes per-image tables (CSV + Parquet), figures and summary.md/summary.csv under --out "
    "and logs one MLflow run per model x benchmark; an identical earlier evaluation is reused unless --force. "
    "Benchmarks that need no download: middlebury-motorcycle, procedural."
)


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--checkpoint", action="append", default=[], metavar="CKPT",
                   help="checkpoint directory (model.safetensors + model.json); repeat for several models")
    p.add_argument("--baseline", action="append", default=[], choices=["sgbm"],
                   help="classical baseline to evaluate (OpenCV StereoSGBM)")
    p.add_argument("--benchmarks", default="middlebury-motorcycle",
                   help="comma-separated: kitti2012 (kitti12), kitti2015 (kitti15), eth3d, middlebury, "
                        "drivingstereo, middlebury-motorcycle, procedural")
    p.add_argument("--root", default=None, help="folder holding the benchmarks (or one benchmark's folder)")
    p.add_argument("--out", default="runs/eval", help="output folder (default runs/eval)")
    p.add_argument("--config", default=None, help="EvalConfig YAML (booster/evaluate/config.py)")
    p.add_argument("--set", dest="sets", action="append", default=[], metavar="KEY=VALUE",
                   help="override an EvalConfig field, e.g. --set sgbm.block_size=7")
    p.add_argument("--iters", type=int, default=None, help="test-time refinement iterations (model default if unset)")
    p.add_argument("--scale", type=float, default=None,
                   help="inference scale of checkpoint models in (0, 1]: pairs resized by it (default 1)")
    p.add_argument("--left-right-check", type=float, default=None, metavar="PX",
                   help="checkpoint models: pixels whose disparity disagrees with the right view's by more than PX "
                        "take the background's (twice the inference; default off)")
    p.add_argument("--device", default="auto",
                   help="torch device of checkpoint models: auto (default: CUDA where present, else CPU; resolved "
                        "on each Ray actor), cpu, cuda or cuda:N")
    p.add_argument("--json", action="store_true",
                   help="print one JSON document of the results on stdout; the progress and tables go to stderr "
                        "(schema: docs/contracts.md)")
    p.add_argument("--local", action="store_true", help="plain loop in this process instead of Ray actors")
    p.add_argument("--workers", type=int, default=None, help="number of Ray actors")
    p.add_argument("--limit", type=int, default=None, help="only the first N pairs of each benchmark")
    p.add_argument("--force", action="store_true", help="evaluate again even if MLflow has an identical run")
    p.add_argument("--no-tracking", action="store_true", help="do not log to (or reuse from) MLflow")
    p.add_argument("--tracking-uri", default=None, help="MLflow URI (default $MLFLOW_TRACKING_URI or runs/mlflow.db)")
    p.add_argument("--no-figures", action="store_true", help="skip the figures")
    p.add_argument("--aggregation", choices=["per_image", "pooled"], default=None,
                   help="aggregation shown in the table (both are computed and logged; default per_image)")


def build_config(args: argparse.Namespace):
    from booster.config import load_config
    from booster.evaluate.config import EvalConfig
    from booster.models.inference import check_left_right

    cfg = load_config(EvalConfig, args.config, args.sets)
    updates = {"iters": args.iters, "scale": args.scale, "num_workers": args.workers, "limit": args.limit,
               "aggregation": args.aggregation, "left_right_check": check_left_right(args.left_right_check)}
    updates = {k: v for k, v in updates.items() if v is not None}
    if getattr(args, "device", "auto") != "auto":
        updates["device"] = args.device
    if args.local:
        updates["local"] = True
    if args.force:
        updates["force"] = True
    if args.no_tracking:
        updates["mlflow"] = False
    if args.no_figures:
        updates["figures"] = False
    return cfg.model_copy(update=updates) if updates else cfg


def build_predictors(args: argparse.Namespace, cfg) -> list:
    from booster.errors import UserError
    from booster.evaluate.predictors import CheckpointPredictor, SGBMPredictor

    preds = [CheckpointPredictor(c, iters=cfg.iters, device=cfg.device, scale=cfg.scale,
                                 left_right_check=cfg.left_right_check) for c in args.checkpoint]
    preds += [SGBMPredictor(cfg.sgbm) for b in dict.fromkeys(args.baseline) if b == "sgbm"]
    if not preds:
        raise UserError("nothing to evaluate: pass --checkpoint CKPT and/or --baseline sgbm")
    return preds


def device_line(cfg) -> str:
    """Where checkpoint models run: the device resolved here (in-process), or auto per Ray actor."""
    from booster.runtime.device import torch_device

    if cfg.local:
        return f"Device: {torch_device(cfg.device)}"
    if cfg.device and cfg.device != "auto":
        return f"Device: {cfg.device} on each Ray actor"
    return f"Device: auto on each Ray actor (here it would be {torch_device(None)})"


def result_document(results: list, device: str | None, aggregation: str, tables: list) -> dict:
    """``booster evaluate --json``: per (predictor, benchmark) its summary metrics under both aggregations, the
    pair count, the MLflow run (and whether it was reused), the training run it evaluates, and the files written."""
    return {
        "device": device, "aggregation": aggregation, "tables": [str(t) for t in tables],
        "results": [{
            "predictor": r.predictor, "benchmark": r.benchmark, "pairs": len(r.per_image), "eval_key": r.eval_key,
            "run_id": r.run_id, "reused": r.reused, "train_run_id": r.train_run_id,
            "summary": {agg: {k: float(v) for k, v in m.items()} for agg, m in r.summary.items()},
            "figures": [str(f) for f in r.figures],
        } for r in results],
    }


def run(args: argparse.Namespace) -> int:
    import sys

    from booster.evaluate.protocols import describe_protocols, parse_benchmarks
    from booster.evaluate.report import CONSOLE_METRICS, summary_table, to_text, write_reports
    from booster.evaluate.runner import evaluate_model

    log = sys.stderr if getattr(args, "json", False) else sys.stdout  # --json: stdout holds the document only
    cfg = build_config(args)
    protocols = parse_benchmarks(args.benchmarks)
    predictors = build_predictors(args, cfg)
    device = device_line(cfg) if args.checkpoint else None
    if device:
        print(device, file=log)
    print("Protocols:", file=log)
    print(describe_protocols(protocols), file=log)
    print(file=log)
    results = []
    for pred in predictors:
        for proto in protocols:
            r = evaluate_model(pred, proto, cfg, root=args.root, out_dir=args.out, tracking_uri=args.tracking_uri)
            results.append(r)
            note = " (reused MLflow run)" if r.reused else ""
            run_s = f"  mlflow run {r.run_id}" if r.run_id else ""
            print(f"  {r.predictor} on {r.benchmark}: {len(r.per_image)} pairs{note}{run_s}", file=log)
    agg = cfg.aggregation
    other = "pooled" if agg == "per_image" else "per_image"
    print(file=log)
    print(to_text(summary_table(results, CONSOLE_METRICS, agg), agg), file=log)
    print(file=log)
    print(to_text(summary_table(results, CONSOLE_METRICS, other), other), file=log)
    paths = write_reports(results, args.out, agg)
    print(file=log)
    print(f"tables: {', '.join(str(p) for p in paths)}", file=log)
    for r in results:
        if r.figures:
            print(f"figures {r.benchmark}/{r.predictor}: {', '.join(str(f) for f in r.figures)}", file=log)
    if getattr(args, "json", False):
        import json

        print(json.dumps(result_document(results, device, agg, paths), indent=2))
    return 0
