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
  files as a pyfunc LoggedModel that ``mlflow.pyfunc.load_model`` / ``mlflow models serve`` use, registered
  as ``mlflow.register`` and with its ONNX graph when ``mlflow.log_onnx`` (see :func:`log_final_model`).

Rank 0 logs metrics through :class:`MetricSink` (an ``MlflowClient`` bound to the run id, behind a bounded
buffer with retries: a tracking-server outage delays metrics, it never stops training).

The checkpoint may be a local folder or a URI (``s3://...``): its files are read through
:mod:`booster.storage`. :func:`failed_on_error` is how every caller makes sure a run never stays RUNNING.

The training config is duck-typed (no import of ``booster.train``): ``cfg.mlflow`` (``tracking_uri``,
``experiment``, ``run_name``, ``parent_run_id``), ``cfg.model.name``, ``cfg.stores[*].path``,
``cfg.validation_store``, and the methods ``config_hash()``, ``run_name()``, ``store_name(i)``,
``model_dump(mode=)``, ``to_yaml(path)`` of a TrainConfig.
"""

from __future__ import annotations

import contextlib
import logging
import os
import tempfile
from typing import Any

from booster import storage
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
from booster.tracking.metric_buffer import MetricBuffer
from booster.tracking.tags import (
    PARENT_RUN_TAG,
    TAG_CHECKPOINT,
    TAG_CONFIG_HASH,
    TAG_LOG_ONNX,
    TAG_LOGGED_MODEL,
    TAG_MODEL,
    TAG_MODEL_FORMAT,
    TAG_ONNX_MODEL,
    TAG_REGISTER_AS,
    TAG_REGISTERED,
    TAG_STAGE,
)

log = logging.getLogger(__name__)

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
    if getattr(cfg.mlflow, "register", None):  # read back by log_final_model, also after a resume
        tags[TAG_REGISTER_AS] = cfg.mlflow.register
    if getattr(cfg.mlflow, "log_onnx", False):
        tags[TAG_LOG_ONNX] = "true"
    run = client.create_run(exp_id, run_name=cfg.mlflow.run_name or cfg.run_name(), tags=tags)
    run_id = run.info.run_id
    with failed_on_error(run_id, uri):
        log_params(client, run_id, cfg.model_dump(mode="json"))
        with tempfile.TemporaryDirectory() as tmp:
            p = os.path.join(tmp, "train.yaml")
            cfg.to_yaml(p)
            client.log_artifact(run_id, p, artifact_path="config")
        if config_path:
            client.log_artifact(run_id, str(config_path), artifact_path="config/original")
        for i, s in enumerate(cfg.stores):
            log_dataset(client, run_id, s.path, cfg.store_name(i), context="train")
        if cfg.validation_store:
            log_dataset(client, run_id, cfg.validation_store, storage.basename(cfg.validation_store), "validation")
    return run_id, uri


def log_final_model(run_id: str, uri: str, checkpoint_dir: str | os.PathLike, metrics: dict[str, Any]) -> str:
    """Final weights + model.json as artifacts under ``model/``, final metrics with the ``final/`` prefix,
    and the same two files as an MLflow LoggedModel (READY, source run = this run, listed as the run's
    output) of the pyfunc flavour, so the model shows up in MLflow's model views and loads with
    ``mlflow.pyfunc.load_model(f"models:/{model_id}")``. Returns the LoggedModel id.

    A pyfunc over the checkpoint and not ``mlflow.pytorch.log_model``: that needs ``torch.export`` of the
    whole forward pass, which the iterative GRU refinement does not export; the safetensors checkpoint is what
    ``booster predict`` / ``booster evaluate`` / the pyfunc model load."""
    client = get_client(uri)
    ckpt = os.fspath(checkpoint_dir)
    with tempfile.TemporaryDirectory(prefix="booster-model-") as tmp:
        files = os.path.join(tmp, "model")  # the checkpoint's model files, local (the checkpoint may be on s3://)
        for name in MODEL_FILES:
            storage.write_bytes(os.path.join(files, name), storage.read_bytes(storage.join(ckpt, name)))
        _log_model_files(client, run_id, ckpt, files, metrics)
        model_id = _log_logged_model(client, run_id, files, metrics)
    return model_id


def _log_model_files(client, run_id: str, ckpt: str, files: str, metrics: dict[str, Any]) -> None:
    for name in MODEL_FILES:
        client.log_artifact(run_id, os.path.join(files, name), artifact_path="model")
    step = int(metrics.get("step", 0))
    numeric = {f"final/{k}": float(v) for k, v in metrics.items() if isinstance(v, (int, float))}
    if numeric:
        log_metrics(client, run_id, numeric, step=step)
    client.set_tag(run_id, TAG_CHECKPOINT, ckpt)


def _log_logged_model(client, run_id: str, files: str, metrics: dict[str, Any]) -> str:
    """The model files as a pyfunc LoggedModel (:mod:`booster.tracking.pyfunc_model`), with its ONNX graph
    and registered when the run's tags ask for it (:func:`start_training_run`)."""
    from booster.tracking.pyfunc_model import log_stereo_model

    tags = client.get_run(run_id).data.tags
    logged = log_stereo_model(
        client, run_id, files, name=tags.get(TAG_MODEL) or "booster", step=int(metrics.get("step", 0)),
        tags={**source_tags(), TAG_MODEL_FORMAT: "safetensors"}, onnx=tags.get(TAG_LOG_ONNX) == "true",
        register=tags.get(TAG_REGISTER_AS))
    client.set_tag(run_id, TAG_LOGGED_MODEL, logged.model_id)
    if logged.onnx_model_id:
        client.set_tag(run_id, TAG_ONNX_MODEL, logged.onnx_model_id)
    if logged.registered:
        client.set_tag(run_id, TAG_REGISTERED, logged.registered)
    return logged.model_id


def finish(run_id: str, uri: str, status: str = "FINISHED") -> None:
    finish_run(get_client(uri), run_id, status)


@contextlib.contextmanager
def failed_on_error(run_id: str | None, uri: str | None):
    """Mark run ``run_id`` FAILED when the block raises (anything, KeyboardInterrupt included), then re-raise.
    A failure to reach the tracking server while doing so is logged, never raised over the real error."""
    try:
        yield
    except BaseException:
        if run_id:
            try:
                finish(run_id, uri, "FAILED")
            except Exception as err:  # noqa: BLE001 - the original error is what the caller must see
                log.warning("could not mark MLflow run %s FAILED: %s: %s", run_id, type(err).__name__, err)
        raise


class MetricSink:
    """``sink(metrics, step)``: log a dict of floats to one MLflow run (used on rank 0), through a
    :class:`~booster.tracking.metric_buffer.MetricBuffer`: the call only queues, a sender thread logs in
    batches and retries while the server is unreachable, so training never waits for it nor fails
    because of it. ``close()`` at the end sends what is left (for up to ``close_timeout_s``)."""

    def __init__(self, run_id: str, uri: str, *, capacity: int = 100_000, close_timeout_s: float = 120.0,
                 retry_max_s: float = 30.0) -> None:
        self.run_id = run_id
        self.uri = uri
        self.close_timeout_s = close_timeout_s
        self._client = None
        self.buffer = MetricBuffer(self._send, capacity=capacity, retry_max_s=retry_max_s,
                                   what="the tracking server")

    def _send(self, entries) -> None:
        from mlflow.entities import Metric

        if self._client is None:
            self._client = get_client(self.uri)
        self._client.log_batch(self.run_id, metrics=[Metric(k, v, ts, step) for k, v, ts, step in entries])

    def __call__(self, metrics: dict[str, float], step: int) -> None:
        self.buffer.add(metrics, step)

    def close(self) -> None:
        self.buffer.close(self.close_timeout_s)
