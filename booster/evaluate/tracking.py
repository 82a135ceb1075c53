"""MLflow glue of the evaluation stage: one run per (predictor, benchmark) evaluation, reuse of identical ones.

Linking (the choice made here): every evaluation run of a checkpoint carries the tag
``booster.train_run_id`` = the training run id read from the checkpoint (``model.json`` / ``metadata.json``,
see ``predictors.read_train_run_id``) and ``booster.input_runs`` = the same id. When that training run is in
the same tracking store, the evaluation run is also made its **child**: it is created in the training run's
experiment with the tag ``mlflow.parentRunId`` (the tag MLflow's UI nests by; ``start_run(parent_run_id=)``
would require the training run to be still active). Runs of predictors with no training run (SGBM, tests)
go to ``EvalConfig.experiment``.

Reuse: the tag ``booster.eval_key`` (runner.eval_key: predictor identity incl. the sha256 of the weights
file, protocol hash, pair-list hash) finds a FINISHED earlier run with identical inputs; its logged
per-image table and summary are returned instead of evaluating again (unless ``--force``).
"""

from __future__ import annotations

import json
import math
import tempfile
from pathlib import Path
from typing import Any

import numpy as np

from booster.tracking import (TAG_BENCHMARK, TAG_CONFIG_HASH, TAG_INPUT_RUNS, TAG_MODEL, TAG_STAGE, TAG_TRAIN_RUN,
                              configure_mlflow, experiment_id, source_tags)

TAG_EVAL_KEY = "booster.eval_key"
TAG_WEIGHTS = "booster.weights_sha256"
TAG_PREDICTOR_KIND = "booster.predictor_kind"
TAG_PARENT = "mlflow.parentRunId"
STAGE = "evaluate"


def find_evaluation(eval_key: str, tracking_uri: str | None = None):
    """The newest FINISHED evaluation run tagged with ``eval_key`` in any experiment, or None."""
    import mlflow

    configure_mlflow(tracking_uri)
    runs = mlflow.search_runs(
        search_all_experiments=True, output_format="list", max_results=1, order_by=["attributes.start_time DESC"],
        filter_string=f"tags.`{TAG_EVAL_KEY}` = '{eval_key}' and attributes.status = 'FINISHED'")
    return runs[0] if runs else None


def load_evaluation(run, protocol, tracking_uri: str | None = None, figures_to: str | Path | None = None):
    """Rebuild an EvalResult (reused=True) from a logged run's per_image.parquet and summary.json;
    the run's figures are copied into ``figures_to`` when given."""
    import mlflow
    import pandas as pd
    from mlflow.tracking import MlflowClient

    from booster.evaluate.result import EvalResult

    configure_mlflow(tracking_uri)
    with tempfile.TemporaryDirectory() as tmp:
        table = pd.read_parquet(mlflow.artifacts.download_artifacts(
            run_id=run.info.run_id, artifact_path="per_image.parquet", dst_path=tmp))
        summary = json.loads(Path(mlflow.artifacts.download_artifacts(
            run_id=run.info.run_id, artifact_path="summary.json", dst_path=tmp)).read_text())
    figures: list[Path] = []
    if figures_to is not None:
        logged = [f.path for f in MlflowClient().list_artifacts(run.info.run_id, "figures")]
        if logged:
            Path(figures_to).mkdir(parents=True, exist_ok=True)
            with tempfile.TemporaryDirectory() as tmp:
                local = Path(mlflow.artifacts.download_artifacts(run_id=run.info.run_id, artifact_path="figures",
                                                                 dst_path=tmp))
                for f in sorted(local.iterdir()):
                    target = Path(figures_to) / f.name
                    target.write_bytes(f.read_bytes())
                    figures.append(target)
    nanify = {a: {k: (math.nan if v is None else float(v)) for k, v in m.items()}
              for a, m in summary["summary"].items()}
    return EvalResult(benchmark=summary["benchmark"], protocol=protocol, predictor=summary["predictor"],
                      identity=summary["identity"], per_image=table, summary=nanify,
                      hist_counts=np.asarray(summary["hist_counts"], np.int64),
                      hist_max_err=float(summary["hist_max_err"]), eval_key=summary["eval_key"],
                      run_id=run.info.run_id, reused=True, train_run_id=run.data.tags.get(TAG_TRAIN_RUN),
                      figures=figures)


def _flatten(prefix: str, d: dict[str, Any]) -> dict[str, str]:
    out = {}
    for k, v in d.items():
        key = f"{prefix}.{k}"
        if isinstance(v, dict):
            out.update(_flatten(key, v))
        else:
            out[key] = str(v)[:5000]
    return out


def _train_run_experiment(client, train_run_id: str | None) -> str | None:
    if not train_run_id:
        return None
    try:
        return client.get_run(train_run_id).info.experiment_id
    except Exception:  # not in this store (the checkpoint came from elsewhere)
        return None


def log_evaluation(result, tracking_uri: str | None = None, experiment: str = "booster-evaluate") -> str:
    """Log ``result`` as a new run (metrics of both aggregations, protocol, per-image table, figures);
    returns the run id."""
    import mlflow
    from mlflow.tracking import MlflowClient

    from booster.evaluate.protocols import describe_protocols
    from booster.evaluate.result import write_result_files

    configure_mlflow(tracking_uri)
    client = MlflowClient()
    train_id = result.train_run_id
    exp_id = _train_run_experiment(client, train_id)
    if exp_id is None:  # artifacts beside a SQLite store, not ./mlruns under the CWD
        exp_id = experiment_id(client, experiment)
    tags = {**source_tags(), TAG_STAGE: STAGE, TAG_BENCHMARK: result.benchmark, TAG_CONFIG_HASH: result.protocol.config_hash(),
            TAG_EVAL_KEY: result.eval_key, TAG_MODEL: result.predictor,
            TAG_PREDICTOR_KIND: str(result.identity.get("kind", ""))}
    if result.identity.get("weights_sha256"):
        tags[TAG_WEIGHTS] = result.identity["weights_sha256"]
    if train_id:
        tags[TAG_TRAIN_RUN] = train_id
        tags[TAG_INPUT_RUNS] = train_id
        if _train_run_experiment(client, train_id) is not None:
            tags[TAG_PARENT] = train_id
    run_name = f"eval-{result.benchmark}-{result.predictor}"
    with mlflow.start_run(experiment_id=exp_id, run_name=run_name, tags=tags) as run:
        params = _flatten("protocol", result.protocol.model_dump(mode="json"))
        params.update(_flatten("predictor", result.identity))
        params["n_pairs"] = str(len(result.per_image))
        mlflow.log_params(params)
        metrics = {}
        for agg, vals in result.summary.items():
            for k, v in vals.items():
                if not math.isnan(v):
                    metrics[f"{agg}.{k}"] = float(v)
        metrics["n_pairs_no_valid"] = float((result.per_image["n_valid"] == 0).sum())
        metrics["mean_time_s"] = float(result.per_image["time_s"].mean())
        mlflow.log_metrics(metrics)
        with tempfile.TemporaryDirectory() as tmp:  # one upload of everything
            write_result_files(result, Path(tmp))
            (Path(tmp) / "protocol.txt").write_text(describe_protocols([result.protocol]) + "\n")
            if result.figures:
                (Path(tmp) / "figures").mkdir()
                for fig in result.figures:
                    (Path(tmp) / "figures" / Path(fig).name).write_bytes(Path(fig).read_bytes())
            mlflow.log_artifacts(tmp)
        return run.info.run_id


TAG_WORKFLOW_STAGE_RUN = "booster.workflow_stage_run"


def stage_experiment(tracking_uri: str | None, stage_run_id: str) -> str:
    """The experiment name of a workflow stage run (where its evaluation runs without a training run go)."""
    from mlflow.tracking import MlflowClient

    client = MlflowClient(configure_mlflow(tracking_uri))
    return client.get_experiment(client.get_run(stage_run_id).info.experiment_id).name


def link_to_stage_run(tracking_uri: str | None, eval_run_id: str, stage_run_id: str) -> None:
    """Tag an evaluation run with the workflow stage run that made it; an evaluation with no parent (an
    SGBM baseline: no training run) becomes the stage run's child, so it sits inside its workflow run."""
    from mlflow.tracking import MlflowClient

    client = MlflowClient(configure_mlflow(tracking_uri))
    client.set_tag(eval_run_id, TAG_WORKFLOW_STAGE_RUN, stage_run_id)
    if TAG_PARENT not in client.get_run(eval_run_id).data.tags:
        client.set_tag(eval_run_id, TAG_PARENT, stage_run_id)
