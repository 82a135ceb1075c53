"""MLflow lineage of workflow runs: parent run, linked stage runs, datasets, cache hits pointing at producers."""

from __future__ import annotations

import json

from mlflow import MlflowClient

from booster import tracking as T
from booster.workflow.runner import run_workflow
from booster.workflow.spec import load_workflow
from tests.workflow.helpers import toy_doc, write_doc


def _children(client, parent):
    exp = client.get_run(parent).info.experiment_id
    runs = client.search_runs([exp], f"tags.`mlflow.parentRunId` = '{parent}'")
    return {r.data.tags[T.TAG_STAGE_ID]: r for r in runs}


def test_stage_runs_are_linked_and_cache_hits_point_to_producers(tmp_path, mlflow_uri):
    p = write_doc(tmp_path, toy_doc(tmp_path))
    wf = load_workflow(p, ["scale=tiny"])
    s1 = run_workflow(wf, local=True, tracking_uri=mlflow_uri, echo=lambda m: None)
    client = MlflowClient(mlflow_uri)
    parent = client.get_run(s1.workflow_run_id)
    assert parent.info.status == "FINISHED" and parent.data.tags[T.TAG_WORKFLOW] == "toy"
    assert client.get_experiment(parent.info.experiment_id).name == "toy-exp"
    kids = _children(client, s1.workflow_run_id)
    assert set(kids) == {"a", "b", "total", "only_a"}
    for sid, r in kids.items():
        assert r.data.tags[T.TAG_CACHE_HIT] == "false"
        assert r.data.tags[T.TAG_CONFIG_HASH] == wf.stages[sid].config.config_hash()
        assert r.data.tags[T.TAG_OUTPUT_KEY] == wf.stages[sid].key
        assert r.info.status == "FINISHED"
    assert set(kids["total"].data.tags[T.TAG_INPUT_RUNS].split(",")) == {kids["a"].info.run_id, kids["b"].info.run_id}
    assert kids["total"].data.metrics["total"] == 612.0
    assert kids["a"].data.params["start"] == "0" and kids["a"].data.params["count"] == "3"

    # datasets: 'total' consumed a and b (context = input name); 'a' produced its store
    total_inputs = client.get_run(kids["total"].info.run_id).inputs.dataset_inputs
    assert sorted(d.dataset.name for d in total_inputs) == ["a", "b"]
    assert {t.value for d in total_inputs for t in d.tags if t.key == "mlflow.data.context"} == {"values"}
    a_out = client.get_run(kids["a"].info.run_id).inputs.dataset_inputs
    assert [json.loads(d.dataset.profile)["rows"] for d in a_out] == [3]
    assert [f.path for f in client.list_artifacts(kids["a"].info.run_id, "dataset")] == ["dataset/manifest.json"]

    # rerun: every stage a cache hit linking to the run that produced it; no metrics re-logged
    s2 = run_workflow(load_workflow(p, ["scale=tiny"]), local=True, tracking_uri=mlflow_uri, echo=lambda m: None)
    kids2 = _children(client, s2.workflow_run_id)
    for sid, r in kids2.items():
        assert r.data.tags[T.TAG_CACHE_HIT] == "true"
        assert r.data.tags[T.TAG_CACHED_FROM] == kids[sid].info.run_id
        assert r.data.metrics == {} and r.data.params == {}
    # lineage still names the producing runs, not the cache-hit placeholders
    assert set(kids2["total"].data.tags[T.TAG_INPUT_RUNS].split(",")) == {kids["a"].info.run_id, kids["b"].info.run_id}


def test_failed_stage_run_is_marked_failed(tmp_path, mlflow_uri):
    doc = toy_doc(tmp_path)
    doc["stages"]["b"]["config"]["fail"] = True
    p = write_doc(tmp_path, doc)
    s = run_workflow(load_workflow(p, ["scale=tiny"]), local=True, tracking_uri=mlflow_uri, echo=lambda m: None)
    client = MlflowClient(mlflow_uri)
    kids = _children(client, s.workflow_run_id)
    assert kids["b"].info.status == "FAILED" and "asked to fail" in kids["b"].data.tags["booster.error"]
    assert "total" not in kids  # never started: no fake run
    assert client.get_run(s.workflow_run_id).info.status == "FAILED"
