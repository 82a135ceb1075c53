"""Run a workflow: stages in dependency order, independent ones concurrently as Ray tasks.

One loop (:func:`drive`) asks the :class:`~booster.workflow.scheduler.Scheduler` what is ready, serves
complete outputs from cache, submits the rest to an executor (``executors.py``: Ray tasks, or this
process with ``local=True``) and records what comes back; Ray does the scheduling of the tasks. A failed
stage fails its dependents; the rest still finishes. The MLflow side is
:class:`booster.tracking.lineage.WorkflowTracker`.
"""

from __future__ import annotations

import os
import time
from typing import Callable

from booster import storage
from booster.tracking.lineage import WorkflowTracker
from booster.workflow.executors import Executor, LocalExecutor, RayExecutor
from booster.workflow.outputs import stage_dir
from booster.workflow.scheduler import RunSummary, Scheduler, StageResult
from booster.workflow.spec import Workflow

__all__ = ["RunSummary", "StageResult", "drive", "last_progress_line", "run_workflow"]


#: seconds between progress lines for running stages
HEARTBEAT_S = 20.0


def last_progress_line(log_path: str | os.PathLike, tail_bytes: int = 4096, width: int = 150) -> str:
    """The newest progress fragment of a local stage log: the text after the last newline or carriage return
    (tqdm redraws its bar with ``\r``), stripped and cut to ``width``; "" when there is no log yet (or the
    log is on object storage, where a running stage's log is not yet uploaded)."""
    try:
        with storage.local_path(log_path).open("rb") as f:
            f.seek(0, os.SEEK_END)
            size = f.tell()
            f.seek(max(0, size - tail_bytes))
            text = f.read().decode("utf-8", errors="replace")
    except (OSError, storage.StorageError):
        return ""
    pieces = [p.strip() for p in text.replace("\r", "\n").split("\n")]
    pieces = [p for p in pieces if p]
    if not pieces:
        return ""
    line = pieces[-1]
    return line if len(line) <= width else line[: width - 3] + "..."


def _refuse_node_local_paths(wf: Workflow, tracking_uri: str | None, track: bool, address: str | None,
                             local: bool = False) -> None:
    """On a joined cluster of several nodes, or in any job `booster submit` started, refuse (before anything
    is written) a tracking store or an output dir that only one node can see
    (:mod:`booster.workflow.cluster_checks`)."""
    from booster.errors import ConfigError
    from booster.workflow.cluster_checks import SUBMITTED_JOB_ENV, multi_node_problems

    uri = tracking_uri or os.environ.get("MLFLOW_TRACKING_URI")
    if os.environ.get(SUBMITTED_JOB_ENV) == "1":
        problems = multi_node_problems(1, uri, wf.spec.output_dir, track, submitted=True)
        if problems:
            raise ConfigError(f"{wf.path}: a submitted job may run on any node: " + "; ".join(problems))
        return
    joins = address or os.environ.get("RAY_ADDRESS")
    if local or not joins:
        return
    import ray

    from booster.runtime.ray_session import ensure_ray

    ensure_ray(address)
    nodes = sum(1 for n in ray.nodes() if n.get("Alive"))
    problems = multi_node_problems(nodes, uri, wf.spec.output_dir, track)
    if problems:
        raise ConfigError(f"{wf.path}: the Ray cluster has {nodes} nodes: " + "; ".join(problems))


def drive(scheduler: Scheduler, executor: Executor, echo: Callable[[str], None]) -> None:
    """Until nothing is ready and nothing runs: serve from cache, submit, wait, complete."""
    while True:
        progressed = False
        for s in scheduler.wf.stages.values():
            if not scheduler.is_ready(s):
                continue
            progressed = True
            if scheduler.serve_from_cache(s):
                continue
            problem = executor.problem(s)
            if problem is not None:
                why, final = problem
                if final:  # nothing will ever provide it: fail now, not hang
                    scheduler.fail(s, why)
                    continue
                echo(f"{scheduler.stamp()} … {s.id}: waiting for the cluster to provide it ({why.split(': ')[0]})")
            sub = scheduler.submit(s)
            if sub is not None:
                executor.start(sub)
            for sid, outcome in executor.poll():  # an in-process executor has finished already
                scheduler.complete(scheduler.wf.stages[sid], outcome)
        if not executor.busy:
            if not progressed:
                return
            continue
        finished = executor.wait(HEARTBEAT_S)
        if not finished:  # still running: show where each running stage is
            for sub in scheduler.running.values():
                out = stage_dir(scheduler.wf.output_root, sub.stage.kind, sub.stage.key)
                # a remote output's log is uploaded when its stage ends: no progress line until then
                line = "" if storage.is_remote(out) else last_progress_line(storage.join(out, "stage.log"))
                echo(f"{scheduler.stamp()} … {sub.stage.id} ({time.time() - sub.started:.0f} s)"
                     f"{': ' + line if line else ''}")
        for sid, outcome in finished:
            scheduler.complete(scheduler.wf.stages[sid], outcome)


def run_workflow(
    wf: Workflow,
    *,
    local: bool = False,
    tracking_uri: str | None = None,
    track: bool = True,
    ray_address: str | None = None,
    echo: Callable[[str], None] | None = None,
) -> RunSummary:
    """Run every stage that is not complete; see the module docstring."""
    echo = echo or (lambda m: print(m, flush=True))
    _refuse_node_local_paths(wf, tracking_uri, track, ray_address, local=local)
    tracker = WorkflowTracker(wf, tracking_uri, track)
    scheduler = Scheduler(wf, tracker, echo)
    executor: Executor = LocalExecutor() if local else RayExecutor(ray_address)
    try:
        drive(scheduler, executor, echo)
    except BaseException:
        if tracker.client is not None and tracker.parent:
            tracker.finish(tracker.parent, "KILLED")
        raise
    finally:
        scheduler.release_all()
    summary = scheduler.summary()
    tracker.close_workflow(summary)
    return summary
