"""MLflow: one run per evaluation, linked to the training run; identical evaluations reused, not duplicated."""

import json

import mlflow
import pytest

from booster.evaluate.config import EvalConfig
from booster.evaluate.datasets import InMemoryLoader
from booster.evaluate.predictors import OraclePredictor, read_train_run_id
from booster.evaluate.runner import evaluate_model
from booster.tracking import TAG_BENCHMARK, TAG_EVAL_KEY, TAG_STAGE, TAG_TRAIN_RUN
from tests.evaluate.helpers import MEMORY_PROTOCOL, three_samples

CFG = EvalConfig(local=True, mlflow=True, figures=True)


def evaluate(pred, cfg=CFG, out=None, samples=None):
    return evaluate_model(pred, MEMORY_PROTOCOL, cfg, loader=InMemoryLoader(samples or three_samples()), out_dir=out)


def eval_runs():
    return mlflow.search_runs(search_all_experiments=True, output_format="list",
                              filter_string=f"tags.`{TAG_STAGE}` = 'evaluate'")


def test_logged_then_reused_then_forced(mlflow_uri, tmp_path):
    pred = OraclePredictor(outlier_box=(0, 8, 0, 16))
    first = evaluate(pred, out=tmp_path / "a")
    assert first.run_id and not first.reused
    run = mlflow.get_run(first.run_id)
    assert run.data.tags[TAG_BENCHMARK] == "memory" and run.data.tags[TAG_EVAL_KEY] == first.eval_key
    assert run.data.metrics["per_image.epe"] == pytest.approx(first.summary["per_image"]["epe"])
    assert run.data.metrics["pooled.d1"] == pytest.approx(first.summary["pooled"]["d1"])
    assert run.data.params["protocol.mask"] == "all_valid"
    arts = {a.path for a in mlflow.MlflowClient().list_artifacts(first.run_id)}
    assert {"per_image.parquet", "per_image.csv", "protocol.json", "protocol.txt", "figures"} <= arts

    again = evaluate(OraclePredictor(outlier_box=(0, 8, 0, 16)), out=tmp_path / "b")  # equal, new object
    assert again.reused and again.run_id == first.run_id
    assert again.summary["pooled"] == first.summary["pooled"]
    assert list(again.per_image["id"]) == list(first.per_image["id"])
    assert (tmp_path / "b" / "memory" / "oracle" / "grid.png").is_file()  # figures copied from the run
    assert len(eval_runs()) == 1

    forced = evaluate(pred, EvalConfig(local=True, mlflow=True, figures=False, force=True))
    assert not forced.reused and forced.run_id != first.run_id
    assert len(eval_runs()) == 2

    # other predictor or other pair list -> new runs
    b = evaluate(OraclePredictor(offset=1.0), EvalConfig(local=True, figures=False))
    c = evaluate(pred, EvalConfig(local=True, figures=False, limit=2))
    assert len({first.run_id, forced.run_id, b.run_id, c.run_id}) == 4 and not (b.reused or c.reused)


def test_child_of_training_run_or_only_tagged(mlflow_uri):
    exp = mlflow.create_experiment("train-exp")
    with mlflow.start_run(experiment_id=exp, run_name="train") as train:
        pass
    pred = OraclePredictor()
    pred.train_run_id = train.info.run_id
    r = evaluate(pred, EvalConfig(local=True, figures=False))
    run = mlflow.get_run(r.run_id)
    assert run.info.experiment_id == exp
    assert run.data.tags[TAG_TRAIN_RUN] == train.info.run_id
    assert run.data.tags["mlflow.parentRunId"] == train.info.run_id

    # a checkpoint trained against another tracking store: tagged, not nested, default experiment
    # (another predictor: the same one would be reused, the reuse key is about weights, not lineage)
    pred = OraclePredictor(offset=0.5)
    pred.train_run_id = "0" * 32
    r = evaluate(pred, EvalConfig(local=True, figures=False, experiment="evals"))
    run = mlflow.get_run(r.run_id)
    assert run.data.tags[TAG_TRAIN_RUN] == "0" * 32 and "mlflow.parentRunId" not in run.data.tags
    assert mlflow.get_experiment(run.info.experiment_id).name == "evals"


def test_read_train_run_id(tmp_path):
    (tmp_path / "model.json").write_text(json.dumps({"name": "booster", "config": {}}))
    assert read_train_run_id(tmp_path) is None
    (tmp_path / "metadata.json").write_text(json.dumps({"metadata": {"mlflow_run_id": "abc"}}))
    assert read_train_run_id(tmp_path) == "abc"
    (tmp_path / "model.json").write_text(json.dumps({"name": "booster", "config": {}, "train_run_id": "xyz"}))
    assert read_train_run_id(tmp_path) == "xyz"


def test_checkpoint_evaluation_is_child_of_its_training_run(mlflow_uri, tiny_checkpoint, tmp_path):
    import shutil

    from booster.evaluate.predictors import CheckpointPredictor
    from booster.evaluate.protocols import get_protocol

    exp = mlflow.create_experiment("training")
    with mlflow.start_run(experiment_id=exp) as train:
        pass
    ck = tmp_path / "ck"
    shutil.copytree(tiny_checkpoint[0], ck)
    (ck / "metadata.json").write_text(json.dumps({"train_run_id": train.info.run_id}))
    proto = get_protocol("procedural", count=1, height=64, width=128)
    cfg = EvalConfig(local=True, figures=False, iters=1)
    r = evaluate_model(CheckpointPredictor(ck), proto, cfg)
    run = mlflow.get_run(r.run_id)
    assert run.data.tags["mlflow.parentRunId"] == train.info.run_id and run.info.experiment_id == exp
    assert run.data.tags["booster.weights_sha256"] == r.identity["weights_sha256"]
    again = evaluate_model(CheckpointPredictor(ck), proto, cfg)  # same weights file content -> reused
    assert again.reused and again.run_id == r.run_id
