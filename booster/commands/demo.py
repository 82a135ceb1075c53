"""`booster demo`: the embedded zero-shot workflow, end to end, with nothing downloaded.

Runs the packaged ``workflows/demo.yaml`` on local Ray with a SQLite MLflow store: procedural synthetic scenes,
procedural single-view images through DiffMFS (given depth, edge-aware mask, TELEA fill), a sparse
pseudo-labelled "real" source, training of the ``booster`` model (small preset, fixed step budget),
zero-shot evaluation on held-out procedural scenes and scikit-image's real Middlebury motorcycle pair
against OpenCV SGBM. Ends with the results table, the figure paths and the MLflow UI command.
Rerunning reuses every finished stage (content-addressed outputs).
"""

from __future__ import annotations

import argparse

NAME = "demo"
HELP = "run the embedded zero-shot demo workflow (no downloads; about 15 min on 2 CPU cores)"
DESCRIPTION = __doc__


def default_workflow() -> str:
    """The packaged ``workflows/demo.yaml`` (works from a wheel, an image, any directory)."""
    from booster.workflow.packaged import packaged_workflows

    return packaged_workflows()["demo"]


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--workflow", default=None, metavar="FILE",
                   help="workflow file to run (default: the packaged demo workflow)")
    p.add_argument("--quick", action="store_true",
                   help="the 'tiny' profile: a seconds-to-minutes smoke version of the same workflow")
    p.add_argument("--set", dest="sets", action="append", default=[], metavar="KEY=VALUE",
                   help="workflow override, e.g. --set steps=600 (see `booster workflow --help`)")
    p.add_argument("--tracking-uri", default=None,
                   help="MLflow tracking URI (default $MLFLOW_TRACKING_URI, else runs/mlflow.db)")
    p.add_argument("--report", default="runs/demo-report", metavar="DIR",
                   help="where the results table and comparison charts are written (default runs/demo-report)")
    p.add_argument("--local", action="store_true", help="run stages one by one in this process, without Ray")


def _pngs(folder: str) -> list[str]:
    """Every ``*.png`` under ``folder`` (a local path or a URI), in path order, outside ``pred`` folders."""
    from booster import storage

    found: list[str] = []
    for e in storage.list_dir(folder):
        loc = storage.join(folder, e.name)
        if e.is_dir:
            if e.name != "pred":
                found.extend(_pngs(loc))
        elif e.name.endswith(".png"):
            found.append(loc)
    return found


def _figures(summary) -> list[str]:
    """The figures the stages wrote (their locations)."""
    return [f for res in summary.stages.values() if res.out_dir for f in _pngs(res.out_dir)]


def run(args: argparse.Namespace) -> int:
    from booster import storage
    from booster.errors import UserError
    from booster.tracking import resolve_tracking_uri
    from booster.workflow.compare import compare
    from booster.workflow.runner import run_workflow
    from booster.workflow.spec import load_workflow

    path = args.workflow or default_workflow()
    if not storage.exists(path) or storage.is_dir(path):
        raise UserError(f"demo workflow not found: {path} (pass --workflow FILE)")
    sets = (["scale=tiny"] if args.quick else []) + list(args.sets)
    wf = load_workflow(path, sets)
    uri = resolve_tracking_uri(args.tracking_uri)
    print(f"BooSTer demo: workflow {path} ({'tiny profile' if args.quick else 'demo scale'}), "
          f"{len(wf.stages)} stages, outputs under {wf.output_root}", flush=True)
    summary = run_workflow(wf, local=args.local, tracking_uri=uri, track=True)
    print()
    print(summary.table())
    if not summary.ok:
        for f in summary.failures():
            print(f"FAILED {f.stage_id}: {f.error}")
        return 1
    report = compare(wf.experiment or wf.name, tracking_uri=uri, out_dir=args.report,
                     workflow_run_id=summary.workflow_run_id)
    print()
    print(report["markdown"])
    figs = _figures(summary)
    print("Figures:")
    for f in figs + list(report.get("charts", [])):
        print(f"  {f}")
    print(f"Tables: {storage.join(args.report, 'tables.md')}")
    print("MLflow UI (then open http://127.0.0.1:5000):")
    print(f"  .venv/bin/mlflow ui --backend-store-uri {uri} --host 127.0.0.1 --port 5000")
    return 0
