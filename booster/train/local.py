"""Single-process training without Ray (``booster train --local``): the same per-worker loop, one
worker, checkpoints written to ``<output_dir>/<name>/checkpoint_XXXXXXXX``, the same MLflow logging."""

from __future__ import annotations

import json
from pathlib import Path

from booster.errors import UserError
from booster.train.config import TrainConfig
from booster.train.driver import RUN_FILE, TrainResult


def run_local(cfg: TrainConfig, config_path: str | None = None) -> TrainResult:
    from booster.train import tracking as ttrack
    from booster.train.loop import WorkerContext, train_worker

    if cfg.workers != 1:
        cfg = cfg.model_copy(update={"workers": 1})
        TrainConfig.model_validate(cfg.model_dump())  # batch divisibility re-checked
    from booster.train.data import check_stores

    check_stores(cfg)
    run_dir = Path(cfg.output_dir).resolve() / cfg.run_name()
    if (run_dir / RUN_FILE).exists():
        raise UserError(f"run directory {run_dir} already exists; set a different `name`")
    run_id = uri = None
    if cfg.mlflow.enabled:
        run_id, uri = ttrack.start_training_run(cfg, config_path)
    run_dir.mkdir(parents=True, exist_ok=True)
    (run_dir / RUN_FILE).write_text(json.dumps(
        {"config": cfg.model_dump(mode="json"), "mlflow_run_id": run_id, "tracking_uri": uri}, indent=2))
    last: dict = {}

    def report(metrics, path):
        last.update(metrics, checkpoint=path)

    sink = ttrack.MetricSink(run_id, uri) if run_id else None
    try:
        train_worker(cfg, WorkerContext(report=report, log_metrics=sink, checkpoint_root=str(run_dir),
                                         train_run_id=run_id))
    except BaseException:
        if run_id:
            ttrack.finish(run_id, uri, "FAILED")
        raise
    ckpt = last.pop("checkpoint", None)
    if run_id and ckpt:
        ttrack.log_final_model(run_id, uri, ckpt, last)
        ttrack.finish(run_id, uri)
    return TrainResult(run_dir=str(run_dir), checkpoint_dir=ckpt, mlflow_run_id=run_id, metrics=last)
