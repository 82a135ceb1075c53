"""booster.tracking on its own: one meaning per tag, stage runs vs. work runs, evaluation-run linking."""

from __future__ import annotations

from types import SimpleNamespace

import pytest
from mlflow import MlflowClient

from booster import tracking as T
from booster.tracking import tags
from booster.tracking.evaluation import find_evaluation, log_evaluation_run


def test_every_tag_name_is_distinct_and_namespaced():
    names = {k: v for k, v in vars(tags).items() if k.startswith("TAG_") or k == "PARENT_RUN_TAG"}
    assert len(set(names.values())) == len(names), "two constants name one tag"
    assert all(v.startswith(("booster.", "mlflow.")) for v in names.values())
    assert all(getattr(T, k) == v for k, v in names.items())  # re-exported on booster.tracking


def test_disabled_workflow_tracker_does_nothing():
    wf = SimpleNamespace(name="w")  # nothing else is touched when tracking is off
    tr = T.WorkflowTracker(wf, None, enabled=False)
    assert (tr.client, tr.uri, tr.parent) == (None, None, None)
    stage = SimpleNamespace(id="a", key="k")
    assert tr.stage_run(stage, cache_hit=False, input_runs=[], out_dir="/x") is None
    assert tr.close_orphans(stage, "KILLED") == []
    tr.datasets(None, stage, {}, "/x", {})
    tr.finish("r", "FAILED", "boom")


def test_stage_runs_carry_id_and_kind_not_stage(mlflow_uri):
    client = T.get_client(mlflow_uri)
    parent = T.start_workflow_run(client, "wf-exp", "wf", file="wf.yaml", params={"sets": "-"})
    rid = T.create_stage_run(client, parent, workflow="wf", stage_id="evaluate", kind="evaluate", config_hash="h",
                             output_key="k", output_dir="/o", cache_hit=False, input_runs=["", "r1"],
                             extra_tags={"arm": "A", "x.y": 1}, config={"a": {"b": 2}, "c": {}})
    run = client.get_run(rid)
    t = run.data.tags
    assert T.TAG_STAGE not in t  # booster.stage is for training/evaluation runs only
    assert (t[T.TAG_STAGE_ID], t[T.TAG_KIND], t[T.PARENT_RUN_TAG]) == ("evaluate", "evaluate", parent)
    assert t[T.TAG_INPUT_RUNS] == "r1" and t[T.TAG_ARM] == "A" and t["x.y"] == "1"
    assert run.data.params == {"a.b": "2", "c": "{}"}
    hit = T.create_stage_run(client, parent, workflow="wf", stage_id="s", kind="toy", config_hash="h",
                             output_key="k", output_dir="/o", cache_hit=True, input_runs=[], cached_from=rid,
                             config={"a": 1})
    assert client.get_run(hit).data.params == {} and client.get_run(hit).data.tags[T.TAG_CACHED_FROM] == rid


def _log(tmp_path, **kw):
    (tmp_path / "art").mkdir(exist_ok=True)
    (tmp_path / "art" / "summary.json").write_text("{}")
    return log_evaluation_run(run_name="eval-x", tags={T.TAG_EVAL_KEY: kw.pop("key", "k1")}, params={"p": {"q": 1}},
                              metrics={"m": 0.5}, artifact_dir=tmp_path / "art", **kw)


def test_evaluation_run_is_child_of_a_training_run_in_the_store(mlflow_uri, tmp_path):
    client = MlflowClient(mlflow_uri)
    train_exp = T.experiment_id(client, "train-exp")
    train = client.create_run(train_exp, run_name="train").info.run_id
    rid = _log(tmp_path, train_run_id=train, tracking_uri=mlflow_uri)
    run = client.get_run(rid)
    assert run.info.status == "FINISHED" and run.info.experiment_id == train_exp
    assert run.data.tags[T.PARENT_RUN_TAG] == train and run.data.tags[T.TAG_TRAIN_RUN] == train
    assert run.data.tags[T.TAG_STAGE] == "evaluate" and run.data.tags["mlflow.runName"] == "eval-x"
    assert run.data.params == {"p.q": "1"} and run.data.metrics == {"m": 0.5}
    assert [a.path for a in client.list_artifacts(rid)] == ["summary.json"]
    assert find_evaluation("k1", mlflow_uri).info.run_id == rid and find_evaluation("other", mlflow_uri) is None


def test_evaluation_run_of_an_unknown_training_run_is_only_tagged(mlflow_uri, tmp_path):
    rid = _log(tmp_path, key="k2", train_run_id="0" * 32, experiment="ev-exp", tracking_uri=mlflow_uri)
    client = MlflowClient(mlflow_uri)
    run = client.get_run(rid)
    assert client.get_experiment(run.info.experiment_id).name == "ev-exp"
    assert T.PARENT_RUN_TAG not in run.data.tags and run.data.tags[T.TAG_INPUT_RUNS] == "0" * 32


def test_logging_that_fails_part_way_leaves_a_failed_run_not_a_finished_one(mlflow_uri, tmp_path):
    with pytest.raises(ValueError):
        log_evaluation_run(run_name="bad", tags={T.TAG_EVAL_KEY: "k3"}, params={}, metrics={"m": "not a number"},
                           artifact_dir=tmp_path, tracking_uri=mlflow_uri)
    assert find_evaluation("k3", mlflow_uri) is None  # never reused
    client = MlflowClient(mlflow_uri)
    runs = client.search_runs([T.experiment_id(client, "booster-evaluate")], f"tags.`{T.TAG_EVAL_KEY}` = 'k3'")
    assert [r.info.status for r in runs] == ["FAILED"]
