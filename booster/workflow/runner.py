"""Run a workflow: stages in dependency order, independent ones concurrently as Ray tasks.

One loop (:func:`drive`) asks the :class:`~booster.workflow.scheduler.Scheduler` what is ready, serves
complete outputs from cache, submits the rest to an executor (``executors.py``: Ray tasks, or this
process with ``local=True``) and records what comes back; Ray does the scheduling of the tasks. A failed
stage fails its dependents; the rest still finishes. The MLflow side is ``_Tracker``.
"""

from __future__ import annotations

import os
import time
from pathlib import Path
from typing import Any, Callable

from booster.workflow.executors import Executor, LocalExecutor, RayExecutor
from booster.workflow.outputs import stage_dir
from booster.workflow.scheduler import RunSummary, Scheduler, StageResult
from booster.workflow.spec import ResolvedStage, Workflow

__all__ = ["RunSummary", "StageResult", "drive", "last_progress_line", "run_workflow"]


#: seconds between progress lines for running stages
HEARTBEAT_S = 20.0


def last_progress_line(log_path: str | Path, tail_bytes: int = 4096, width: int = 150) -> str:
    """The newest progress fragment of a stage log: the text after the last newline or carriage return
    (tqdm redraws its bar with ``\r``), stripped and cut to ``width``; "" when there is no log yet."""
    try:
        with open(log_path, "rb") as f:
            f.seek(0, os.SEEK_END)
            size = f.tell()
            f.seek(max(0, size - tail_bytes))
            text = f.read().decode("utf-8", errors="replace")
    except OSError:
        return ""
    pieces = [p.strip() for p in text.replace("\r", "\n").split("\n")]
    pieces = [p for p in pieces if p]
    if not pieces:
        return ""
    line = pieces[-1]
    return line if len(line) <= width else line[: width - 3] + "..."


class _Tracker:
    """MLflow side of a workflow run (all calls no-ops when tracking is off)."""

    def __init__(self, wf: Workflow, uri: str | None, enabled: bool):
        self.wf = wf
        self.client = None
        self.uri = None
        self.parent: str | None = None
        if not enabled:
            return
        from booster import tracking

        self.uri = tracking.configure_mlflow(uri)
        self.client = tracking.get_client(self.uri)
        self.parent = tracking.start_workflow_run(
            self.client, wf.experiment, wf.name, file=str(wf.path),
            params={"sets": " ".join(wf.sets) or "-", "output_dir": str(wf.output_root)},
        )

    def stage_run(self, s: ResolvedStage, *, cache_hit: bool, input_runs: list[str], out_dir: str,
                  cached_from: str | None = None, resumed_from: str | None = None) -> str | None:
        if self.client is None:
            return None
        from booster import tracking

        return tracking.create_stage_run(
            self.client, self.parent, workflow=self.wf.name, stage_id=s.id, kind=s.kind,
            config_hash=s.config.config_hash(), output_key=s.key, output_dir=out_dir, cache_hit=cache_hit,
            input_runs=input_runs, cached_from=cached_from, resumed_from=resumed_from,
            extra_tags={**s.tags, "stage_index": str(list(self.wf.spec.stages).index(s.id)),
                        "code_version": s.key_parts["code_version"]},
            config=s.config.model_dump(mode="json"),
        )

    def datasets(self, run_id: str | None, s: ResolvedStage, inputs: dict[str, Any], out_dir: str,
                 result: dict[str, Any]) -> None:
        """Stores consumed (context = input name) and produced (context = "output")."""
        if self.client is None or run_id is None:
            return
        from booster import tracking

        for name, val in inputs.items():
            for o in val if isinstance(val, list) else [val]:
                if o.dataset_path is not None and (o.dataset_path / "manifest.json").is_file():
                    tracking.log_dataset(self.client, run_id, o.dataset_path, o.stage_id, name)
        rel = result.get("dataset")
        if rel is not None and (Path(out_dir) / rel / "manifest.json").is_file():
            tracking.log_dataset(self.client, run_id, Path(out_dir) / rel, s.id, "output")
            self.client.log_artifact(run_id, str(Path(out_dir) / rel / "manifest.json"), "dataset")

    def close_orphans(self, s: ResolvedStage, status: str) -> list[str]:
        """Stage runs of this output left RUNNING by a runner that was killed: mark them ``status``
        (FINISHED when the output is complete after all, else KILLED). Returns their ids."""
        if self.client is None:
            return []
        from booster import tracking

        exp = self.client.get_run(self.parent).info.experiment_id
        runs = self.client.search_runs(
            [exp], f"tags.`{tracking.TAG_OUTPUT_KEY}` = '{s.key}' and attributes.status = 'RUNNING'", max_results=100
        )
        ids = [r.info.run_id for r in runs if r.data.tags.get(tracking.PARENT_RUN_TAG) != self.parent]
        for rid in ids:
            self.client.set_terminated(rid, status=status)
        return ids

    def close_workflow(self, summary: RunSummary) -> None:
        """Stage counts on the workflow run, which ends FINISHED when every stage succeeded, else FAILED."""
        if self.client is None:
            return
        from booster import tracking

        counts: dict[str, int] = {}
        for r in summary.stages.values():
            counts[r.status] = counts.get(r.status, 0) + 1
        tracking.log_metrics(self.client, self.parent, {f"stages_{k}": v for k, v in counts.items()})
        self.finish(self.parent, "FINISHED" if summary.ok else "FAILED")

    def finish(self, run_id: str | None, status: str, note: str | None = None) -> None:
        if self.client is None or run_id is None:
            return
        if note:
            self.client.set_tag(run_id, "booster.error", note[:4000])
        self.client.set_terminated(run_id, status=status)


def _refuse_node_local_paths(wf: Workflow, tracking_uri: str | None, track: bool, address: str | None) -> None:
    """On a joined cluster of several nodes, refuse (before anything is written) a tracking store or an
    output dir that only one node can see (:mod:`booster.workflow.cluster_checks`)."""
    from booster.errors import ConfigError
    from booster.workflow.cluster_checks import multi_node_problems

    joins = address or os.environ.get("RAY_ADDRESS")
    if not joins:
        return
    import ray

    from booster.runtime.ray_session import ensure_ray

    ensure_ray(address)
    nodes = sum(1 for n in ray.nodes() if n.get("Alive"))
    uri = tracking_uri or os.environ.get("MLFLOW_TRACKING_URI")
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
                line = last_progress_line(stage_dir(scheduler.wf.output_root, sub.stage.kind, sub.stage.key) / "stage.log")
                echo(f"{scheduler.stamp()} … {sub.stage.id} ({time.time() - sub.started:.0f} s){': ' + line if line else ''}")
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
    if not local:
        _refuse_node_local_paths(wf, tracking_uri, track, ray_address)
    tracker = _Tracker(wf, tracking_uri, track)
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
