"""Run one stage in the current process (a Ray worker, or the driver with ``--local``).

:func:`execute_stage` never raises: it returns ``{"ok": True, "done": <DONE meta>}`` or
``{"ok": False, "error": ..., "traceback": ..., "log": ...}`` so the runner can report a failure with
the stage's name, config and log without unpickling exception types across processes.
"""

from __future__ import annotations

import contextlib
import json
import logging
import os
import shutil
import socket
import time
import traceback
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from booster.workflow.context import StageContext
from booster.workflow.outputs import LOG_NAME, StageOutput, read_done, write_done, write_json_atomic

ATTEMPT_NAME = "ATTEMPT.json"


@dataclass
class StagePayload:
    """Everything a worker needs to run a stage (plain data; pickled to the Ray task)."""

    stage_id: str
    kind: str
    key: str
    config: dict[str, Any]
    inputs: dict[str, Any]  # name -> StageOutput json, or a list of them
    out_dir: str
    imports: list[str] = field(default_factory=list)
    run_id: str | None = None
    workflow_run_id: str | None = None
    tracking_uri: str | None = None
    code_version: str = ""
    config_hash: str = ""


def _inputs(raw: dict[str, Any]) -> dict[str, StageOutput | list[StageOutput]]:
    return {
        k: [StageOutput.from_json(x) for x in v] if isinstance(v, list) else StageOutput.from_json(v)
        for k, v in raw.items()
    }


def previous_attempt(out_dir: Path) -> dict[str, Any] | None:
    p = Path(out_dir) / ATTEMPT_NAME
    try:
        return json.loads(p.read_text()) if p.is_file() else None
    except (OSError, json.JSONDecodeError):
        return None


def execute_stage(payload: StagePayload) -> dict[str, Any]:
    out_dir = Path(payload.out_dir)
    log_path = out_dir / LOG_NAME
    t0 = time.time()
    try:
        from booster.workflow.registry import get_stage, import_stage_modules

        import_stage_modules(payload.imports)
        defn = get_stage(payload.kind)
        cfg = defn.config.model_validate(payload.config)

        done = read_done(out_dir)
        if done is not None and done.get("key") == payload.key:
            return {"ok": True, "done": done, "already_done": True}
        resume = out_dir.is_dir() and defn.resumable
        if out_dir.is_dir() and not defn.resumable:
            shutil.rmtree(out_dir)
        out_dir.mkdir(parents=True, exist_ok=True)
        write_json_atomic(
            out_dir / ATTEMPT_NAME,
            {"run_id": payload.run_id, "pid": os.getpid(), "host": socket.gethostname(), "started": t0},
        )
        with open(log_path, "a", buffering=1) as log:
            handler = logging.StreamHandler(log)
            handler.setFormatter(logging.Formatter("%(asctime)s %(levelname)s %(name)s: %(message)s"))
            root = logging.getLogger()
            root.addHandler(handler)
            old_level = root.level
            root.setLevel(min(old_level, logging.INFO) if old_level else logging.INFO)
            try:
                with contextlib.redirect_stdout(log), contextlib.redirect_stderr(log):
                    print(
                        f"=== stage {payload.stage_id} ({payload.kind}) key={payload.key} "
                        f"{'resume' if resume else 'start'} pid={os.getpid()} run={payload.run_id}",
                        flush=True,
                    )
                    ctx = StageContext(
                        stage_id=payload.stage_id,
                        kind=payload.kind,
                        key=payload.key,
                        out_dir=out_dir,
                        resume=resume,
                        log_stream=log,
                        run_id=payload.run_id,
                        tracking_uri=payload.tracking_uri,
                        workflow_run_id=payload.workflow_run_id,
                        logger=logging.getLogger(f"booster.stage.{payload.stage_id}"),
                    )
                    result = defn.fn(cfg, _inputs(payload.inputs), ctx) or {}
                    if not isinstance(result, dict):
                        raise TypeError(f"stage function returned {type(result).__name__}, expected a dict or None")
                    result = json.loads(json.dumps(result, default=str))
                    metrics = result.get("metrics") or {}
                    if metrics:
                        ctx.log_metrics({k: float(v) for k, v in metrics.items()})
                    print(f"=== stage {payload.stage_id} finished in {time.time() - t0:.1f} s", flush=True)
            finally:
                root.removeHandler(handler)
                root.setLevel(old_level)
        meta = write_done(
            out_dir,
            {
                "key": payload.key,
                "kind": payload.kind,
                "stage_id": payload.stage_id,
                "run_id": payload.run_id,
                "workflow_run_id": payload.workflow_run_id,
                "code_version": payload.code_version,
                "config_hash": payload.config_hash,
                "seconds": round(time.time() - t0, 3),
                "started": t0,
                "ended": time.time(),
                "resumed": resume,
                "result": result,
            },
        )
        return {"ok": True, "done": meta, "resumed": resume}
    except BaseException as err:  # noqa: BLE001 - reported, never swallowed silently
        tb = traceback.format_exc()
        try:
            out_dir.mkdir(parents=True, exist_ok=True)
            with open(log_path, "a") as log:
                log.write(tb)
        except OSError:
            pass
        if isinstance(err, KeyboardInterrupt):
            raise
        return {
            "ok": False,
            "error": f"{type(err).__name__}: {err}",
            "traceback": tb,
            "log": str(log_path),
            "seconds": round(time.time() - t0, 3),
        }
