"""Single-process training without Ray (``booster train --local``): the same per-worker loop, one
worker, checkpoints written to ``<output_dir>/<name>/checkpoint_XXXXXXXX``, the same MLflow logging.

``--resume RUN_DIR --local`` continues a cut-off local run from its newest complete, verified checkpoint
(``booster.train.checkpoint.scan_checkpoints``: the manifest's sizes and sha256 checked; newer folders that
fail are named, with the reason, and left alone), in the same MLflow run; the loop restores weights,
optimizer, schedule, sampler position and RNG states, so the result equals an uninterrupted run. Older
checkpoints beyond ``keep_checkpoints`` are removed after each save has become durable.

``output_dir`` may be a URI (``s3://bucket/prefix``): the run file and every checkpoint are written there
through :mod:`booster.storage` (a checkpoint's objects uploaded with its manifest last), so a cut-off run on
object storage resumes from the bucket like a local one.
"""

from __future__ import annotations

import os

from booster import storage
from booster.errors import UserError
from booster.train.checkpoint import CheckpointScan, scan_checkpoints
from booster.train.config import TrainConfig
from booster.train.driver import TrainResult


def latest_checkpoint(run_dir: str | os.PathLike) -> CheckpointScan:
    """The newest complete, verified checkpoint in ``run_dir`` (``.chosen``, ``.name``, ``.step``; None when
    there is none) and the newer folders skipped, with why (``.skipped``, also logged)."""
    return scan_checkpoints(run_dir)


def run_local(cfg: TrainConfig | None, config_path: str | None = None, resume: str | os.PathLike | None = None,
              overrides: list[str] | None = None) -> TrainResult:
    from booster.tracking import training as ttrack
    from booster.train.loop import WorkerContext, train_worker

    restore = None
    run_id = uri = None
    if resume is not None:
        from booster.train.driver import reopen_run

        run_dir = storage.normalize(resume)
        cfg, run_id, uri = reopen_run(run_dir, overrides)
        scan = latest_checkpoint(run_dir)
        for line in scan.describe():
            print(line, flush=True)
        restore = scan.chosen
        print(f"resuming {run_dir} from {scan.name or 'the start (no complete checkpoint yet)'}", flush=True)
    elif cfg is None:
        raise UserError("run_local needs a TrainConfig or resume=<run dir>")
    if cfg.workers != 1:
        cfg = cfg.model_copy(update={"workers": 1})
        TrainConfig.model_validate(cfg.model_dump())  # batch divisibility re-checked
    from booster.train.data import check_stores

    with ttrack.failed_on_error(run_id, uri):  # a resumed run is RUNNING again
        check_stores(cfg)
    run_dir = storage.join(storage.normalize(cfg.output_dir), cfg.run_name())
    if resume is None:
        from booster.train.driver import create_run

        run_id, uri = create_run(cfg, run_dir, config_path, resume_hint=f"--resume {run_dir} --local")
    last: dict = {}

    def report(metrics, path):
        last.update(metrics, checkpoint=path)

    sink = ttrack.MetricSink(run_id, uri) if run_id else None
    if not cfg.use_gpu:
        import torch

        torch.set_num_threads(cfg.cpu_threads)  # this process may be a Ray task capped at one thread
    with ttrack.failed_on_error(run_id, uri):  # the MLflow run ends FINISHED or FAILED, never RUNNING
        try:
            train_worker(cfg, WorkerContext(report=report, log_metrics=sink, checkpoint_root=str(run_dir),
                                             train_run_id=run_id, restore_dir=restore))
        finally:
            if sink is not None:
                sink.close()  # the metrics the tracking server has not taken yet (bounded wait)
        ckpt = last.pop("checkpoint", None)
        if run_id and ckpt:
            ttrack.log_final_model(run_id, uri, ckpt, last)
        if run_id:
            ttrack.finish(run_id, uri)
    return TrainResult(run_dir=str(run_dir), checkpoint_dir=ckpt, mlflow_run_id=run_id, metrics=last)
