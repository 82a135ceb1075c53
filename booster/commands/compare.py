"""`booster compare EXPERIMENT`: the paper's tables from MLflow with the published rows beside (reproduced minus
published), deltas against baselines, bar charts."""

from __future__ import annotations

import argparse

NAME = "compare"
HELP = ("tables (Markdown/CSV) and bar charts of an experiment's evaluation runs: the paper's tables with its "
        "published rows beside, and deltas vs baselines")


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("experiment", help="MLflow experiment name (a workflow's `experiment:`)")
    p.add_argument("--tracking-uri", default=None,
                   help="sqlite:///path/mlflow.db or http://host:5000 (default $MLFLOW_TRACKING_URI or runs/mlflow.db)")
    p.add_argument("--out", default=None,
                   help="folder for tables.md, tables.csv and charts/<benchmark>.png (a local path or s3://...)")
    p.add_argument("--workflow-run", default=None, help="a workflow (parent) run id; default the newest")
    p.add_argument("--allow-partial", action="store_true",
                   help="tabulate a workflow run that is still RUNNING or ended FAILED (refused otherwise)")
    p.add_argument("--json", action="store_true",
                   help="print one JSON document on stdout: the paper tables as data and the measured rows "
                        "(schema: docs/contracts.md)")
    p.add_argument("--metrics", default=None,
                   help="comma-separated metrics (default epe,bad_2,d1; 'all' = every logged metric)")


def compare_document(experiment: str, res: dict) -> dict:
    """``booster compare --json``: the paper tables (:func:`booster.workflow.paper_tables.paper_table` data) and
    every measured value (one record per group, arm, benchmark, metric), plus where the files went."""
    frame = res["frame"]
    measured = frame.astype(object).where(frame.notna(), None).to_dict(orient="records")
    return {"experiment": experiment, "workflow_run": res["workflow_run"], "paper_tables": res["paper_tables"],
            "measured": measured, "csv": str(res["csv"]) if res.get("csv") else None,
            "charts": [str(c) for c in res["charts"]]}


def run(args: argparse.Namespace) -> int:
    from booster.workflow.compare import compare

    res = compare(args.experiment, tracking_uri=args.tracking_uri, out_dir=args.out, workflow_run_id=args.workflow_run,
                  metrics=args.metrics.split(",") if args.metrics else None, allow_partial=args.allow_partial)
    if args.json:
        import json
        import sys

        print(json.dumps(compare_document(args.experiment, res), indent=2, default=str))
        if args.out:
            print(f"wrote {args.out}/tables.md, {args.out}/tables.csv", file=sys.stderr)
        return 0
    print(res["markdown"])
    if args.out:
        print(f"wrote {args.out}/tables.md, {args.out}/tables.csv")
        for c in res["charts"]:
            print(f"chart: {c}")
    return 0
