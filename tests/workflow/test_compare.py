"""`booster compare` on a store built with known metrics: values, deltas vs baseline, cache-hit resolution."""

from __future__ import annotations

import pytest
from mlflow import MlflowClient

from booster import storage
from booster import tracking as T
from booster.cli import main
from booster.workflow.compare import compare


def _eval_stage(client, parent, sid, arm, group, baseline, metrics, cached_from=None):
    rid = T.create_stage_run(
        client, parent, workflow="abl", stage_id=sid, kind="evaluate", config_hash="h", output_key="k",
        output_dir="/x", cache_hit=cached_from is not None, input_runs=[], cached_from=cached_from,
        extra_tags={"arm": arm, "group": group, "baseline": baseline},
    )
    if metrics:
        T.log_metrics(client, rid, metrics)
    T.finish_run(client, rid)
    return rid


@pytest.fixture()
def store(mlflow_uri):
    client = MlflowClient(mlflow_uri)
    old = T.start_workflow_run(client, "abl-exp", "abl", file="w.yaml", params={})
    orig = _eval_stage(client, old, "eval_sf", "SF", "mixture", "SF",
                       {"kitti/epe": 2.0, "kitti/bad_2": 20.0, "eth3d/epe": 1.0})
    T.finish_run(client, old)
    new = T.start_workflow_run(client, "abl-exp", "abl", file="w.yaml", params={})
    _eval_stage(client, new, "eval_sf", "SF", "mixture", "SF", None, cached_from=orig)  # served from cache
    _eval_stage(client, new, "eval_mono", "SF+MONO", "mixture", "SF",
                {"kitti/epe": 1.5, "kitti/bad_2": 14.0, "eth3d/epe": 1.25})
    _eval_stage(client, new, "eval_none", "none", "inpainting", "none", {"kitti/epe": 3.0})
    _eval_stage(client, new, "eval_sd", "SD", "inpainting", "none", {"kitti/epe": 2.5})
    T.finish_run(client, new)
    return mlflow_uri, new


def test_tables_and_deltas(store, s3_bucket, tmp_path):
    uri, new = store
    res = compare("abl-exp", tracking_uri=uri, out_dir=tmp_path / "cmp")
    assert res["workflow_run"] == new  # the newest workflow run
    df = res["frame"].set_index(["group", "arm", "benchmark", "metric"])
    assert df.loc[("mixture", "SF", "kitti", "epe"), "value"] == 2.0  # read through cached_from
    assert df.loc[("mixture", "SF+MONO", "kitti", "epe"), "delta"] == pytest.approx(-0.5)
    assert df.loc[("mixture", "SF+MONO", "kitti", "bad_2"), "delta"] == pytest.approx(-6.0)
    assert df.loc[("mixture", "SF+MONO", "eth3d", "epe"), "delta"] == pytest.approx(0.25)
    assert df.loc[("inpainting", "SD", "kitti", "epe"), "delta"] == pytest.approx(-0.5)
    assert df.loc[("mixture", "SF", "kitti", "epe"), "delta"] == 0.0
    md = res["markdown"]
    assert "## mixture" in md and "## inpainting" in md
    assert "| SF+MONO | SF | 1.250 (+0.250) | 1.500 (-0.500) | 14.000 (-6.000) |" in md  # eth3d epe, kitti epe, bad_2
    assert (tmp_path / "cmp" / "tables.csv").read_text().count("\n") == len(res["frame"]) + 1
    assert res["csv"] == tmp_path / "cmp" / "tables.csv"
    charts = sorted(p.name for p in res["charts"])
    assert charts == ["eth3d.png", "kitti.png"]
    assert all(p.stat().st_size > 5000 for p in res["charts"])

    # an out_dir on object storage: the same tables, and the charts, land in the bucket
    remote = compare("abl-exp", tracking_uri=uri, out_dir=f"{s3_bucket}/report/")
    assert remote["csv"] == f"{s3_bucket}/report/tables.csv"
    assert storage.read_text(remote["csv"]) == (tmp_path / "cmp" / "tables.csv").read_text()
    assert storage.read_text(f"{s3_bucket}/report/tables.md") == md
    assert [storage.basename(c) for c in remote["charts"]] == ["eth3d.png", "kitti.png"]
    assert [storage.read_bytes(c) for c in remote["charts"]] == [storage.read_bytes(c) for c in res["charts"]]


def test_cli_and_errors(store, capsys):
    uri, _ = store
    assert main(["compare", "abl-exp", "--tracking-uri", uri, "--metrics", "epe"]) == 0
    out = capsys.readouterr().out
    assert "bad_2" not in out and "kitti epe" in out
    assert main(["compare", "nope", "--tracking-uri", uri]) == 2
    assert "no MLflow experiment 'nope'" in capsys.readouterr().err
