"""Ray Train driver: ``run_training(cfg) -> TrainResult``.

One code path for a laptop and a cluster: a ``TorchTrainer`` with ``cfg.workers`` workers (gloo on
CPU, NCCL with one GPU each when ``use_gpu``), each running :func:`train_loop` = the plain
:func:`booster.train.loop.train_worker` with Ray's rank, device, checkpoint and report wired in.

Runs live in ``<output_dir>/<name>`` (Ray's ``storage_path``/``name``), a local folder or a URI
(``s3://bucket/prefix``): a remote one is handed to Ray Train as ``storage_filesystem`` (built by
:func:`booster.storage.filesystem` from the standard AWS environment, so a custom endpoint works) plus the
path inside it, and the final checkpoint is named by its URI (``<run dir>/<checkpoint dir name>``), never by
Ray's scheme-less ``Checkpoint.path``. The workers get this process's ``AWS_*`` variables and tracking login
(:func:`worker_runtime_env`), so they reach the stores, the storage and the tracking server as the driver
does, whatever environment the cluster was started with. Checkpoints are reported
through ``ray.train.report(checkpoint=...)`` and kept by Ray (``keep_checkpoints``).
``FailureConfig(max_failures)`` restarts a worker group that lost a worker from the last reported
checkpoint; ``run_training(cfg, resume=run_dir)`` (CLI ``--resume``) re-runs the same
``RunConfig(name, storage_path)``, which makes Ray hand the workers the latest checkpoint. The
MLflow run id is stored in ``<run_dir>/booster_run.json`` so a resumed run logs into the same run.

The MLflow run ends FINISHED or FAILED whatever step raises (:func:`booster.tracking.training.failed_on_error`
around everything after the run exists), never RUNNING.
"""

from __future__ import annotations

import json
import logging
import os
import posixpath
import tempfile
from dataclasses import dataclass, field
from typing import Any, Mapping

from booster import storage
from booster.errors import ConfigError, UserError
from booster.runtime.remote_env import remote_env
from booster.train.config import TrainConfig

log = logging.getLogger(__name__)

RUN_FILE = "booster_run.json"


@dataclass
class TrainResult:
    run_dir: str
    checkpoint_dir: str | None  # the last checkpoint (in Ray's storage)
    mlflow_run_id: str | None
    metrics: dict[str, Any] = field(default_factory=dict)


def train_loop(config: dict[str, Any]) -> None:
    """Ray Train per-worker entry point (``train_loop_per_worker``)."""
    import ray.train
    import torch

    from booster.tracking.training import MetricSink
    from booster.train.loop import WorkerContext, train_worker

    cfg = TrainConfig.model_validate(config["config"])
    rctx = ray.train.get_context()
    rank, world = rctx.get_world_rank(), rctx.get_world_size()
    if cfg.use_gpu:
        import ray.train.torch

        device = ray.train.torch.get_device()
    else:
        device = torch.device("cpu")
        torch.set_num_threads(cfg.cpu_threads)

    def report(metrics: dict[str, Any], path: str | None) -> None:
        if path is None:
            ray.train.report(metrics)
        else:
            ray.train.report(metrics, checkpoint=ray.train.Checkpoint.from_directory(path),
                             checkpoint_dir_name=os.path.basename(path))

    sink = None
    if rank == 0 and config.get("mlflow_run_id"):
        sink = MetricSink(config["mlflow_run_id"], config["tracking_uri"])

    try:
        with tempfile.TemporaryDirectory(prefix="booster-train-") as tmp:
            restore = None
            ckpt = ray.train.get_checkpoint()
            if ckpt is not None:
                restore = ckpt.to_directory(os.path.join(tmp, "restore"))
            ctx = WorkerContext(rank=rank, world_size=world, device=device, restore_dir=restore, report=report,
                                log_metrics=sink, checkpoint_root=os.path.join(tmp, "out"),
                                train_run_id=config.get("mlflow_run_id"))
            train_worker(cfg, ctx)
    finally:
        if sink is not None:
            sink.close()  # what the tracking server has not taken yet, sent now (bounded wait)


def _read_run_file(run_dir: str | os.PathLike) -> dict[str, Any]:
    p = storage.join(str(run_dir), RUN_FILE)
    if not storage.exists(p):
        raise UserError(f"{run_dir}: not a training run directory (no {RUN_FILE}); pass the run dir "
                        "<output_dir>/<name> of an earlier `booster train`")
    return json.loads(storage.read_text(p))


def reopen_run(run_dir: str | os.PathLike,
               overrides: list[str] | None = None) -> tuple[TrainConfig, str | None, str | None]:
    """The saved config of a run directory (``overrides`` applied on top) and its MLflow run id and
    tracking URI; the MLflow run is marked RUNNING again, so a resumed run logs into the same run."""
    from booster.config import apply_overrides, parse_config

    run_dir = storage.normalize(run_dir)
    info = _read_run_file(run_dir)
    data = apply_overrides(info["config"], overrides or [])
    # the run dir fixes where the run lives, whatever the saved paths said
    data.update(name=storage.basename(run_dir), output_dir=storage.parent(run_dir))
    cfg = parse_config(TrainConfig, data, source=storage.join(run_dir, RUN_FILE))
    run_id, uri = info.get("mlflow_run_id"), info.get("tracking_uri")
    if run_id:
        from booster import tracking

        tracking.get_client(uri).update_run(run_id, status="RUNNING")
    return cfg, run_id, uri


def create_run(cfg: TrainConfig, run_dir: str | os.PathLike, config_path: str | None,
               resume_hint: str) -> tuple[str | None, str | None]:
    """Make a new run directory with its run file (config, MLflow run id, tracking URI) and start the
    MLflow run when tracking is on. An existing run is refused, naming how to continue it."""
    from booster.tracking import training as ttrack

    run_file = storage.join(str(run_dir), RUN_FILE)
    if storage.exists(run_file):
        raise UserError(f"run directory {run_dir} already exists: continue it with {resume_hint}, "
                        "or set a different `name`")
    run_id = uri = None
    if cfg.mlflow.enabled:
        run_id, uri = ttrack.start_training_run(cfg, config_path)
    with ttrack.failed_on_error(run_id, uri):
        storage.write_text(run_file, json.dumps(
            {"config": cfg.model_dump(mode="json"), "mlflow_run_id": run_id, "tracking_uri": uri}, indent=2))
    return run_id, uri


def ray_storage(storage_root: str) -> dict[str, Any]:
    """``RunConfig`` keywords for a run under ``storage_root``: a local folder as it is; a remote URI as
    ``storage_filesystem`` (:func:`booster.storage.filesystem`: the AWS environment's endpoint and
    credentials) and the path inside that filesystem."""
    if not storage.is_remote(storage_root):
        return {"storage_path": storage_root}
    fs, path = storage.filesystem(storage_root)
    return {"storage_path": path, "storage_filesystem": fs}


def worker_runtime_env(env: Mapping[str, str] | None = None) -> dict[str, Any]:
    """Ray Train's ``worker_runtime_env``: the variables of this process (``env``, default ``os.environ``) that
    :func:`booster.runtime.remote_env.remote_env` names, so the workers reach the stores, the fault marker and
    the run's storage with the same endpoint and credentials as this driver, and rank 0's metric sink logs in
    to the tracking server as the driver does. A cluster joined with ``ray.init(address=...)``, or started
    before they were set, does not see this shell's environment. The values are secrets: never logged."""
    env = os.environ if env is None else env
    env_vars = remote_env(env)
    return {"env_vars": env_vars} if env_vars else {}


def final_checkpoint(run_dir: str, checkpoint) -> str | None:
    """The location of Ray's final checkpoint as a URI or local path: ``<run dir>/<its folder name>``
    (Ray's ``Checkpoint.path`` is the path inside its filesystem, without ``s3://``)."""
    if checkpoint is None:
        return None
    return storage.join(run_dir, posixpath.basename(str(checkpoint.path).rstrip("/")))


def run_training(
    cfg: TrainConfig,
    resume: str | os.PathLike | None = None,
    config_path: str | None = None,
    overrides: list[str] | None = None,
) -> TrainResult:
    """Train with Ray Train (see the module docstring). ``resume``: a run directory to continue.

    On resume the run's saved config is used (``overrides`` applied on top, e.g. ``steps=...``); ``cfg``
    may then be None.
    """
    from ray.train import CheckpointConfig, FailureConfig, RunConfig, ScalingConfig
    from ray.train.torch import TorchConfig, TorchTrainer

    from booster.runtime.ray_session import ensure_ray
    from booster.tracking import training as ttrack

    run_id = uri = None
    if resume is not None:
        cfg, run_id, uri = reopen_run(resume, overrides)  # the run is RUNNING again from here
    elif cfg is None:
        raise ConfigError("run_training needs a TrainConfig or resume=<run dir>")

    from booster.train.data import check_stores

    with ttrack.failed_on_error(run_id, uri):
        check_stores(cfg)
    storage_root = storage.normalize(cfg.output_dir)  # a shared path or s3:// / gs:// on a cluster
    name = cfg.run_name()
    run_dir = storage.join(storage_root, name)
    if resume is None:
        run_id, uri = create_run(cfg, run_dir, config_path, resume_hint=f"--resume {run_dir}")

    with ttrack.failed_on_error(run_id, uri):
        ensure_ray(log_to_driver=True)
        resources = {"CPU": cfg.cpus_per_worker}
        if cfg.use_gpu:
            resources["GPU"] = 1
        resources.update(cfg.worker_resources)  # a node group's custom resource (gpu_train)
        trainer = TorchTrainer(
            train_loop,
            train_loop_config={"config": cfg.model_dump(mode="json"), "mlflow_run_id": run_id, "tracking_uri": uri},
            torch_config=TorchConfig(backend="nccl" if cfg.use_gpu else "gloo"),
            scaling_config=ScalingConfig(num_workers=cfg.workers, use_gpu=cfg.use_gpu,
                                         resources_per_worker=resources),
            run_config=RunConfig(
                name=name,
                **ray_storage(storage_root),
                worker_runtime_env=worker_runtime_env(),
                failure_config=FailureConfig(max_failures=cfg.max_failures),
                checkpoint_config=CheckpointConfig(num_to_keep=cfg.keep_checkpoints),
            ),
        )
        result = trainer.fit()
        ckpt_dir = final_checkpoint(run_dir, result.checkpoint)
        metrics = dict(result.metrics or {})
        if run_id and ckpt_dir:
            ttrack.log_final_model(run_id, uri, ckpt_dir, metrics)
        if run_id:
            ttrack.finish(run_id, uri, "FINISHED")
    return TrainResult(run_dir=str(run_dir), checkpoint_dir=ckpt_dir, mlflow_run_id=run_id, metrics=metrics)
