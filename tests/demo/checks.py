"""What a finished `booster demo --quick` must have shown and written: every stage of the DAG, a results table
whose numbers are the evaluations' own, the charts, the MLflow store, and a rerun served from the cache. Used by
tests/infra/test_packaging.py, which runs the demo as a user does: from an installed wheel, in an empty folder."""

from __future__ import annotations

import json
from pathlib import Path

DEMO_STAGES = ("synthetic", "diffmfs", "real_raw", "real", "train", "eval_booster", "eval_booster_real", "eval_sgbm")


def _printed_table(out: str) -> dict[str, dict[str, str]]:
    """arm -> {"<benchmark> <metric>": the printed cell's value} from the Markdown table the demo prints."""
    rows = [ln for ln in out.splitlines() if ln.startswith("| ")]
    header = [c.strip() for c in rows[0].strip("|").split("|")]
    assert header[:2] == ["arm", "baseline"], rows[0]
    table = {}
    for ln in rows[1:]:
        cells = [c.strip() for c in ln.strip("|").split("|")]
        table[cells[0]] = {h: c.split(" (")[0] for h, c in zip(header[2:], cells[2:])}
    return table


def assert_table_is_the_evaluations_output(out: str, runs: Path) -> None:
    """Every number of the printed table is the per-image mean the evaluation itself wrote to its
    summary.json (not a copy kept elsewhere, not a rounded re-computation)."""
    table = _printed_table(out)
    arms = {"eval_booster": "BooSTer (small)", "eval_booster_real": "BooSTer (small)", "eval_sgbm": "SGBM"}
    checked = 0
    for done in (runs / "workflows" / "stages" / "evaluate").glob("*/DONE.json"):
        meta = json.loads(done.read_text())
        arm = arms[meta["stage_id"]]
        for summary in done.parent.glob("*/*/summary.json"):
            s = json.loads(summary.read_text())
            for metric, value in s["summary"]["per_image"].items():
                col = f"{s['benchmark']} {metric}"
                if col in table[arm] and value is not None:
                    assert table[arm][col] == f"{value:.3f}", (arm, col, table[arm][col], value)
                    checked += 1
    assert checked >= 2 * 2 * 3, checked  # two arms x two benchmarks x at least EPE, D1, >2px


def assert_demo_ran_and_reported(out: str, workdir: Path) -> None:
    """``out``: stdout + stderr of a first `booster demo --quick` run in ``workdir``."""
    for stage in DEMO_STAGES:  # every stage of the DAG ran
        assert f"\n{stage} " in out, stage
    # the results table compares the trained model with SGBM on both benchmarks
    table = (workdir / "runs" / "demo-report" / "tables.md").read_text()
    assert "SGBM" in table and "BooSTer" in table
    assert "middlebury-motorcycle epe" in table and "procedural epe" in table
    assert (workdir / "runs" / "mlflow.db").is_file()
    assert "mlflow ui --backend-store-uri sqlite:///" in out
    charts = list((workdir / "runs" / "demo-report" / "charts").glob("*.png"))
    assert {c.stem for c in charts} == {"middlebury-motorcycle", "procedural"}
    assert_table_is_the_evaluations_output(out, workdir / "runs")


def assert_rerun_was_cached(out: str) -> None:
    """``out``: stdout of the same command run again: every stage is a cache hit, the report is rebuilt."""
    assert out.count(" cached ") >= len(DEMO_STAGES), out[-3000:]
