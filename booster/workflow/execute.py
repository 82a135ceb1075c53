"""Run one stage in the current process (a Ray worker, or the driver with ``--local``).

:func:`execute_stage` never raises: it returns ``{"ok": True, "done": <DONE meta>}`` or
``{"ok": False, "error": ..., "traceback": ..., "log": ...}`` so the runner can report a failure with
the stage's name, config and log without unpickling exception types across processes.

The output folder is a URI or a local path (:mod:`booster.storage`). The stage log of a remote output is
written to a local temp file while the stage runs and uploaded as ``stage.log`` when it ends (before the
DONE marker, which is always last); a resumed remote stage appends to the log it uploaded before.
"""

from __future__ import annotations

import contextlib
import json
import logging
import os
import socket
import tempfile
import time
import traceback
from dataclasses import dataclass, field
from typing import Any

from booster import storage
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


def previous_attempt(out_dir: str) -> dict[str, Any] | None:
    p = storage.join(str(out_dir), ATTEMPT_NAME)
    try:
        return json.loads(storage.read_text(p)) if storage.exists(p) else None
    except (storage.StorageError, json.JSONDecodeError):
        return None


class _StageLog:
    """Where the stage log is written while the stage runs (``local``), and where it ends up (``location``)."""

    def __init__(self, out_dir: str):
        self.location = storage.join(out_dir, LOG_NAME)
        self.remote = storage.is_remote(out_dir)
        if self.remote:
            fd, tmp = tempfile.mkstemp(prefix="booster-stage-", suffix=".log")
            os.close(fd)
            self.local = tmp
        else:
            self.local = str(storage.local_path(self.location))

    def start(self, resume: bool) -> None:
        """A resumed remote stage continues the log it uploaded before."""
        if self.remote and resume and storage.exists(self.location):
            storage.write_bytes(self.local, storage.read_bytes(self.location))

    def publish(self) -> None:
        """Upload a remote log (a local one is already in place)."""
        if self.remote and storage.exists(self.local):
            storage.write_bytes(self.location, storage.read_bytes(self.local))

    def cleanup(self) -> None:
        if self.remote:
            with contextlib.suppress(storage.StorageError):
                storage.remove(self.local)


def execute_stage(payload: StagePayload) -> dict[str, Any]:
    out_dir = storage.normalize(payload.out_dir)
    stage_log = _StageLog(out_dir)
    log_path = stage_log.local
    t0 = time.time()
    try:
        from booster.workflow.registry import get_stage, import_stage_modules

        import_stage_modules(payload.imports)
        defn = get_stage(payload.kind)
        cfg = defn.config.model_validate(payload.config)

        done = read_done(out_dir)
        if done is not None and done.get("key") == payload.key:
            return {"ok": True, "done": done, "already_done": True}
        partial = storage.is_dir(out_dir)
        resume = partial and defn.resumable
        if partial and not defn.resumable:
            storage.remove_tree(out_dir)
        storage.makedirs(out_dir)
        write_json_atomic(
            storage.join(out_dir, ATTEMPT_NAME),
            {"run_id": payload.run_id, "pid": os.getpid(), "host": socket.gethostname(), "started": t0},
        )
        stage_log.start(resume)
        with storage.local_path(log_path).open("a", buffering=1) as log:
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
        stage_log.publish()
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
        if not meta.pop("committed"):  # another run of this stage committed first: its output stands
            return {"ok": True, "done": meta, "already_done": True, "lost_commit": True}
        return {"ok": True, "done": meta, "resumed": resume}
    except BaseException as err:  # noqa: BLE001 - reported, never swallowed silently
        tb = traceback.format_exc()
        try:
            storage.makedirs(storage.parent(log_path))
            with storage.local_path(log_path).open("a") as log:
                log.write(tb)
            stage_log.publish()
        except (OSError, storage.StorageError):
            pass
        if isinstance(err, KeyboardInterrupt):
            raise
        return {
            "ok": False,
            "error": f"{type(err).__name__}: {err}",
            "traceback": tb,
            "log": stage_log.location,
            "seconds": round(time.time() - t0, 3),
        }
    finally:
        stage_log.cleanup()
