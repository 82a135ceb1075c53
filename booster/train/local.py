"""Single-process training without Ray (``booster train --local``): the same per-worker loop, one
worker, checkpoints written to ``<output_dir>/<name>/checkpoint_XXXXXXXX``, the same MLflow logging.

``--resume RUN_DIR --local`` continues a cut-off local run from its newest complete checkpoint (a
checkpoint is written to a temp name and renamed, so a listed one is whole), in the same MLflow run;
the loop restores weights, optimizer, schedule, sampler position and RNG states, so the result equals
an uninterrupted run.
"""

from __future__ import annotations

import json
import logging
import re
from pathlib import Path

from booster.errors import UserError
from booster.train.config import TrainConfig
from booster.train.driver import RUN_FILE, TrainResult

log = logging.getLogger(__name__)
_CKPT_RE = re.compile(r"^checkpoint_(\d{8})$")


def latest_checkpoint(run_dir: Path) -> Path | None:
    """The complete checkpoint of the highest step in ``run_dir``, or None."""
    from booster.train.checkpoint import STATE_FILE

    found = [(int(m.group(1)), p) for p in Path(run_dir).iterdir()
             if (m := _CKPT_RE.match(p.name)) and (p / STATE_FILE).is_file()]
    return max(found)[1] if found else None


def run_local(cfg: TrainConfig | None, config_path: str | None = None, resume: str | Path | None = None,
              overrides: list[str] | None = None) -> TrainResult:
    from booster.train import tracking as ttrack
    from booster.train.loop import WorkerContext, train_worker

    restore = None
    run_id = uri = None
    if resume is not None:
        from booster.config import apply_overrides, parse_config
        from booster.train.driver import _read_run_file

        run_dir = Path(resume).resolve()
        info = _read_run_file(run_dir)
        data = apply_overrides(info["config"], overrides or [])
        data.update(name=run_dir.name, output_dir=str(run_dir.parent))
        cfg = parse_config(TrainConfig, data, source=str(run_dir / RUN_FILE))
        run_id, uri = info.get("mlflow_run_id"), info.get("tracking_uri")
        restore = latest_checkpoint(run_dir)
        print(f"resuming {run_dir} from {restore.name if restore else 'the start (no complete checkpoint yet)'}",
              flush=True)
    elif cfg is None:
        raise UserError("run_local needs a TrainConfig or resume=<run dir>")
    if cfg.workers != 1:
        cfg = cfg.model_copy(update={"workers": 1})
        TrainConfig.model_validate(cfg.model_dump())  # batch divisibility re-checked
    from booster.train.data import check_stores

    check_stores(cfg)
    run_dir = Path(cfg.output_dir).resolve() / cfg.run_name()
    if resume is None:
        if (run_dir / RUN_FILE).exists():
            raise UserError(f"run directory {run_dir} already exists: continue it with --resume {run_dir} --local, "
                            "or set a different `name`")
        if cfg.mlflow.enabled:
            run_id, uri = ttrack.start_training_run(cfg, config_path)
        run_dir.mkdir(parents=True, exist_ok=True)
        (run_dir / RUN_FILE).write_text(json.dumps(
            {"config": cfg.model_dump(mode="json"), "mlflow_run_id": run_id, "tracking_uri": uri}, indent=2))
    elif run_id:
        from booster import tracking

        tracking.get_client(uri).update_run(run_id, status="RUNNING")
    last: dict = {}

    def report(metrics, path):
        last.update(metrics, checkpoint=path)

    sink = ttrack.MetricSink(run_id, uri) if run_id else None
    try:
        train_worker(cfg, WorkerContext(report=report, log_metrics=sink, checkpoint_root=str(run_dir),
                                         train_run_id=run_id, restore_dir=str(restore) if restore else None))
    except BaseException:
        if run_id:
            ttrack.finish(run_id, uri, "FAILED")
        raise
    ckpt = last.pop("checkpoint", None)
    if run_id and ckpt:
        ttrack.log_final_model(run_id, uri, ckpt, last)
        ttrack.finish(run_id, uri)
    return TrainResult(run_dir=str(run_dir), checkpoint_dir=ckpt, mlflow_run_id=run_id, metrics=last)
