"""`booster demo --quick`: the README's first command at toy scale, as a user runs it (a fresh process,
its own local Ray, SQLite MLflow under the working directory)."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest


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
    for stage in ("synthetic", "diffmfs", "real_raw", "real", "train", "eval_booster", "eval_sgbm"):
        assert f"\n{stage} " in out, stage
    table = (tmp_path / "runs" / "demo-report" / "tables.md").read_text()
    assert "SGBM" in table and "BooSTer" in table
    assert "middlebury-motorcycle epe" in table and "procedural epe" in table
    assert (tmp_path / "runs" / "mlflow.db").is_file()
    assert "mlflow ui --backend-store-uri sqlite:///" in out
    charts = list((tmp_path / "runs" / "demo-report" / "charts").glob("*.png"))
    assert {c.stem for c in charts} == {"middlebury-motorcycle", "procedural"}

    # a rerun is served from the cache: every stage is a hit, the report is rebuilt
    again = subprocess.run([sys.executable, "-m", "booster.cli", "demo", "--quick"], cwd=tmp_path, env=env,
                           capture_output=True, text=True, timeout=300)
    assert again.returncode == 0, (again.stdout + again.stderr)[-4000:]
    assert again.stdout.count(" cached ") >= 7
