"""MLflow for training runs (driver side + the rank-0 metric sink).

The driver creates the run before the workers start (so a restarted worker group, or ``--resume``,
keeps logging into the same run), and logs:

* tags ``booster.stage=train``, ``booster.config_hash``, ``booster.model`` (and ``mlflow.parentRunId``
  when ``mlflow.parent_run_id`` is set, e.g. by a workflow);
* params: the whole TrainConfig, flattened (``optimizer``-style dotted keys);
* artifacts: ``config/train.yaml`` (the resolved config) and the original config file if given;
* dataset inputs: one metadata-only MLflow dataset per store (digest = manifest hash; context
  ``train`` / ``validation``);
* at the end: ``model/model.safetensors`` + ``model/model.json`` of the final checkpoint, and the same
  files as a LoggedModel (see :func:`log_final_model`).

Rank 0 logs metrics through :class:`MetricSink` (an ``MlflowClient`` bound to the run id).

The training config is duck-typed (no import of ``booster.train``): ``cfg.mlflow`` (``tracking_uri``,
``experiment``, ``run_name``, ``parent_run_id``), ``cfg.model.name``, ``cfg.stores[*].path``,
``cfg.validation_store``, and the methods ``config_hash()``, ``run_name()``, ``store_name(i)``,
``model_dump(mode=)``, ``to_yaml(path)`` of a TrainConfig.
"""

from __future__ import annotations

import tempfile
from pathlib import Path
from typing import Any

from booster.tracking.client import (
    experiment_id,
    finish_run,
    get_client,
    log_metrics,
    log_params,
    resolve_tracking_uri,
    source_tags,
)
from booster.tracking.lineage import log_dataset
from booster.tracking.tags import (
    PARENT_RUN_TAG,
    TAG_CHECKPOINT,
    TAG_CONFIG_HASH,
    TAG_LOGGED_MODEL,
    TAG_MODEL,
    TAG_MODEL_FORMAT,
    TAG_STAGE,
)

STAGE = "train"  # the booster.stage of a training run
MODEL_FILES = ("model.safetensors", "model.json")


def start_training_run(cfg, config_path: str | None = None) -> tuple[str, str]:
    """Create the MLflow run of a training (``cfg``: a TrainConfig); return ``(run_id, tracking_uri)``."""
    client = get_client(cfg.mlflow.tracking_uri)
    uri = resolve_tracking_uri(cfg.mlflow.tracking_uri)
    exp_id = experiment_id(client, cfg.mlflow.experiment)
    tags = {**source_tags(), TAG_STAGE: STAGE, TAG_CONFIG_HASH: cfg.config_hash(), TAG_MODEL: cfg.model.name}
    if cfg.mlflow.parent_run_id:
        tags[PARENT_RUN_TAG] = cfg.mlflow.parent_run_id
    run = client.create_run(exp_id, run_name=cfg.mlflow.run_name or cfg.run_name(), tags=tags)
    run_id = run.info.run_id
    log_params(client, run_id, cfg.model_dump(mode="json"))
    with tempfile.TemporaryDirectory() as tmp:
        p = Path(tmp) / "train.yaml"
        cfg.to_yaml(p)
        client.log_artifact(run_id, str(p), artifact_path="config")
    if config_path:
        client.log_artifact(run_id, str(config_path), artifact_path="config/original")
    for i, s in enumerate(cfg.stores):
        log_dataset(client, run_id, s.path, cfg.store_name(i), context="train")
    if cfg.validation_store:
        log_dataset(client, run_id, cfg.validation_store, Path(cfg.validation_store).name, "validation")
    return run_id, uri


def log_final_model(run_id: str, uri: str, checkpoint_dir: str | Path, metrics: dict[str, Any]) -> str:
    """Final weights + model.json as artifacts under ``model/``, final metrics with the ``final/`` prefix,
    and the same two files as an MLflow LoggedModel (READY, source run = this run, listed as the run's
    output), so the model shows up in MLflow's model views. Returns the LoggedModel id.

    A LoggedModel and not ``mlflow.pytorch.log_model``: that needs ``torch.export`` of the whole
    forward pass, which the iterative GRU refinement does not export; the safetensors checkpoint is what
    ``booster predict`` / ``booster evaluate`` load."""
    import shutil

    from mlflow.entities import LoggedModelOutput

    client = get_client(uri)
    d = Path(checkpoint_dir)
    for name in MODEL_FILES:
        client.log_artifact(run_id, str(d / name), artifact_path="model")
    step = int(metrics.get("step", 0))
    numeric = {f"final/{k}": float(v) for k, v in metrics.items() if isinstance(v, (int, float))}
    if numeric:
        log_metrics(client, run_id, numeric, step=step)
    client.set_tag(run_id, TAG_CHECKPOINT, str(d))
    run = client.get_run(run_id)
    model = client.create_logged_model(
        run.info.experiment_id, name=run.data.tags.get(TAG_MODEL) or "booster", source_run_id=run_id,
        tags={**source_tags(), TAG_MODEL_FORMAT: "safetensors"}, model_type="booster-stereo")
    with tempfile.TemporaryDirectory() as tmp:
        for name in MODEL_FILES:
            shutil.copy2(d / name, Path(tmp) / name)
        client.log_model_artifacts(model.model_id, tmp)
    client.finalize_logged_model(model.model_id, "READY")
    client.log_outputs(run_id, models=[LoggedModelOutput(model.model_id, step)])
    client.set_tag(run_id, TAG_LOGGED_MODEL, model.model_id)
    return model.model_id


def finish(run_id: str, uri: str, status: str = "FINISHED") -> None:
    finish_run(get_client(uri), run_id, status)


class MetricSink:
    """``sink(metrics, step)``: log a dict of floats to one MLflow run (used on rank 0)."""

    def __init__(self, run_id: str, uri: str) -> None:
        self.run_id = run_id
        self.uri = uri
        self._client = None

    def __call__(self, metrics: dict[str, float], step: int) -> None:
        if self._client is None:
            self._client = get_client(self.uri)
        log_metrics(self._client, self.run_id, metrics, step=step)
