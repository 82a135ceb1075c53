"""`booster demo --quick`: the README's first command at toy scale, as a user runs it (a fresh process,
its own local Ray, SQLite MLflow under the working directory)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest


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


@pytest.mark.slow
@pytest.mark.timeout(600)
def test_demo_quick_runs_the_whole_workflow_and_reports(tmp_path):
    env = {k: v for k, v in os.environ.items() if k != "MLFLOW_TRACKING_URI"}
    env["PYTHONUNBUFFERED"] = "1"
    proc = subprocess.run([sys.executable, "-m", "booster.cli", "demo", "--quick"], cwd=tmp_path, env=env,
                          capture_output=True, text=True, timeout=560)
    out = proc.stdout + proc.stderr
    assert proc.returncode == 0, out[-4000:]
    # every stage of the DAG ran, and the results table compares the trained model with SGBM on both benchmarks
    for stage in ("synthetic", "diffmfs", "real_raw", "real", "train", "eval_booster", "eval_booster_real",
                  "eval_sgbm"):
        assert f"\n{stage} " in out, stage
    table = (tmp_path / "runs" / "demo-report" / "tables.md").read_text()
    assert "SGBM" in table and "BooSTer" in table
    assert "middlebury-motorcycle epe" in table and "procedural epe" in table
    assert (tmp_path / "runs" / "mlflow.db").is_file()
    assert "mlflow ui --backend-store-uri sqlite:///" in out
    charts = list((tmp_path / "runs" / "demo-report" / "charts").glob("*.png"))
    assert {c.stem for c in charts} == {"middlebury-motorcycle", "procedural"}

    assert_table_is_the_evaluations_output(out, tmp_path / "runs")

    # a rerun is served from the cache: every stage is a hit, the report is rebuilt
    again = subprocess.run([sys.executable, "-m", "booster.cli", "demo", "--quick"], cwd=tmp_path, env=env,
                           capture_output=True, text=True, timeout=300)
    assert again.returncode == 0, (again.stdout + again.stderr)[-4000:]
    assert again.stdout.count(" cached ") >= 8
