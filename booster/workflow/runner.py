"""Run a workflow: stages in dependency order, independent ones concurrently as Ray tasks.

The runner only submits stages whose inputs are complete and waits with ``ray.wait``; Ray does the
scheduling. A complete output (DONE marker with the same key) is served from cache: its MLflow child
run links to the run that produced it. A failed stage fails its dependents; the rest still finishes.
``local=True`` runs the stages one by one in this process (no Ray), for debugging.
"""

from __future__ import annotations

import os
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

from booster.workflow.execute import StagePayload, execute_stage, previous_attempt
from booster.workflow.lock import StageLock
from booster.workflow.outputs import StageOutput, index_path, read_done, read_index, stage_dir, write_json_atomic
from booster.workflow.spec import ResolvedStage, Workflow


@dataclass
class StageResult:
    stage_id: str
    status: str  # ran | resumed | cached | failed | upstream_failed
    key: str
    out_dir: str
    run_id: str | None = None  # this run's MLflow child run
    produced_by: str | None = None  # run that produced the output (== run_id unless cached)
    seconds: float = 0.0
    error: str | None = None
    log: str | None = None
    result: dict[str, Any] = field(default_factory=dict)


@dataclass
class RunSummary:
    workflow: str
    workflow_run_id: str | None
    stages: dict[str, StageResult]
    tracking_uri: str | None

    @property
    def ok(self) -> bool:
        return all(r.status in ("ran", "resumed", "cached") for r in self.stages.values())

    def failures(self) -> list[StageResult]:
        return [r for r in self.stages.values() if r.status in ("failed", "upstream_failed")]

    def table(self) -> str:
        w = max([len(s) for s in self.stages] + [5])
        lines = [f"{'stage':<{w}}  {'status':<15} {'seconds':>8}  run"]
        for r in self.stages.values():
            lines.append(f"{r.stage_id:<{w}}  {r.status:<15} {r.seconds:>8.1f}  {r.run_id or '-'}")
        return "\n".join(lines)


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


def _short_config(s: ResolvedStage, limit: int = 300) -> str:
    import json

    txt = json.dumps(s.config.model_dump(mode="json", exclude_defaults=True), sort_keys=True, separators=(",", ":"))
    return txt if len(txt) <= limit else txt[: limit - 3] + "..."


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

    def finish(self, run_id: str | None, status: str, note: str | None = None) -> None:
        if self.client is None or run_id is None:
            return
        if note:
            self.client.set_tag(run_id, "booster.error", note[:4000])
        self.client.set_terminated(run_id, status=status)


def _ensure_ray(address: str | None):
    """Join ``address`` / ``$RAY_ADDRESS`` (a cluster, which may autoscale) or start a local cluster.
    Returns (ray, fixed): ``fixed`` = the cluster cannot grow (a missing resource will never appear)."""
    import ray

    from booster.runtime.ray_session import ensure_ray

    return ray, ensure_ray(address).fixed


def _refuse_node_local_paths(wf: Workflow, tracking_uri: str | None, track: bool, address: str | None) -> None:
    """On a joined cluster of several nodes, refuse (before anything is written) a tracking store or an
    output dir that only one node can see (:mod:`booster.workflow.cluster_checks`)."""
    from booster.errors import ConfigError
    from booster.workflow.cluster_checks import multi_node_problems

    joins = address or os.environ.get("RAY_ADDRESS")
    if not joins:
        return
    ray, _ = _ensure_ray(address)
    nodes = sum(1 for n in ray.nodes() if n.get("Alive"))
    uri = tracking_uri or os.environ.get("MLFLOW_TRACKING_URI")
    problems = multi_node_problems(nodes, uri, wf.spec.output_dir, track)
    if problems:
        raise ConfigError(f"{wf.path}: the Ray cluster has {nodes} nodes: " + "; ".join(problems))


def _check_resources(s: ResolvedStage, available: dict[str, float]) -> str | None:
    need = {"CPU": s.resources.cpu, "GPU": s.resources.gpu, **s.resources.custom}
    for name, amount in need.items():
        if amount and available.get(name, 0.0) < amount:
            return (
                f"stage '{s.id}' asks for {amount} {name} but the Ray cluster has {available.get(name, 0.0)}: "
                f"start workers that provide '{name}' (see infra/) or lower stages.{s.id}.resources"
            )
    return None


def run_workflow(
    wf: Workflow,
    *,
    local: bool = False,
    tracking_uri: str | None = None,
    track: bool = True,
    ray_address: str | None = None,
    echo: Callable[[str], None] | None = None,
) -> RunSummary:
    echo = echo or (lambda m: print(m, flush=True))
    if not local:
        _refuse_node_local_paths(wf, tracking_uri, track, ray_address)
    tracker = _Tracker(wf, tracking_uri, track)
    index = read_index(wf.output_root, wf.name)
    index["_last_workflow_run"] = tracker.parent or f"local-{int(time.time())}"
    wf_run = index["_last_workflow_run"]
    write_json_atomic(index_path(wf.output_root, wf.name), index)

    results: dict[str, StageResult] = {}
    outputs: dict[str, StageOutput] = {}
    locks: dict[str, StageLock] = {}  # stage id -> the lock on its output, held while it runs
    t_start = time.time()

    def stamp() -> str:
        return f"[{time.time() - t_start:7.1f}s]"

    def input_outputs(s: ResolvedStage) -> dict[str, Any]:
        return {n: outputs[r] if isinstance(r, str) else [outputs[x] for x in r] for n, r in s.inputs.items()}

    def input_runs(s: ResolvedStage) -> list[str]:
        return [outputs[d].run_id for d in s.deps if outputs[d].run_id]

    def record(s: ResolvedStage, res: StageResult, done: dict[str, Any] | None) -> None:
        results[s.id] = res
        if done is not None:
            outputs[s.id] = StageOutput(s.id, s.kind, s.key, Path(res.out_dir), done.get("run_id"), done.get("result") or {})
            idx = read_index(wf.output_root, wf.name)
            idx[s.id] = {"key": s.key, "parts": s.key_parts, "run_id": done.get("run_id")}
            idx["_last_workflow_run"] = wf_run
            write_json_atomic(index_path(wf.output_root, wf.name), idx)

    def fail_dependents(sid: str) -> None:
        for dep in wf.dependents(sid):
            if dep in results:
                continue
            d = wf.stages[dep]
            src = results[sid]
            msg = f"upstream stage '{sid}' failed (log: {src.log})" if src.status == "failed" else src.error
            results[dep] = StageResult(dep, "upstream_failed", d.key, str(stage_dir(wf.output_root, d.kind, d.key)), error=msg, log=src.log)
            echo(f"{stamp()} ✗ {dep}: not run, {msg}")
            fail_dependents(dep)

    def on_result(s: ResolvedStage, run_id: str | None, out: dict[str, Any], t0: float) -> None:
        lock = locks.pop(s.id, None)
        if lock is not None:
            lock.release()
        out_dir = str(stage_dir(wf.output_root, s.kind, s.key))
        if out.get("ok"):
            done = out["done"]
            status = "resumed" if out.get("resumed") else "ran"
            tracker.datasets(run_id, s, input_outputs(s), out_dir, done.get("result") or {})
            tracker.finish(run_id, "FINISHED")
            res = StageResult(s.id, status, s.key, out_dir, run_id, done.get("run_id"), time.time() - t0, result=done.get("result") or {}, log=str(Path(out_dir) / "stage.log"))
            record(s, res, done)
            echo(f"{stamp()} ✓ {s.id} {status} in {res.seconds:.1f} s")
        else:
            msg = (
                f"stage '{s.id}' (kind {s.kind}, config {s.config.config_hash()}: {_short_config(s)}) failed: "
                f"{out.get('error')}\n  log: {out.get('log')}"
            )
            tracker.finish(run_id, "FAILED", out.get("error"))
            record(s, StageResult(s.id, "failed", s.key, out_dir, run_id, None, time.time() - t0, msg, out.get("log")), None)
            echo(f"{stamp()} ✗ {msg}")
            fail_dependents(s.id)

    def start(s: ResolvedStage) -> tuple[StagePayload, str | None] | None:
        """Serve from cache (returns None) or prepare the payload and the stage's MLflow run."""
        out_dir = stage_dir(wf.output_root, s.kind, s.key)
        done = read_done(out_dir)
        if done is not None and done.get("key") == s.key:
            tracker.close_orphans(s, "FINISHED")
            run_id = tracker.stage_run(s, cache_hit=True, input_runs=input_runs(s), out_dir=str(out_dir), cached_from=done.get("run_id"))
            tracker.finish(run_id, "FINISHED")
            record(s, StageResult(s.id, "cached", s.key, str(out_dir), run_id, done.get("run_id"), result=done.get("result") or {}, log=str(out_dir / "stage.log")), done)
            echo(f"{stamp()} = {s.id} cached (output {s.key} from run {done.get('run_id')})")
            return None
        lock = StageLock(out_dir)
        holder = lock.acquire(wf.name, s.id)
        if holder is not None:
            on_result(s, None, {"ok": False, "error": holder, "log": None}, time.time())
            return None
        locks[s.id] = lock
        prev = previous_attempt(out_dir) if out_dir.is_dir() else None
        orphans = tracker.close_orphans(s, "KILLED")
        resumed_from = (prev or {}).get("run_id") or (orphans[0] if orphans else None)
        run_id = tracker.stage_run(s, cache_hit=False, input_runs=input_runs(s), out_dir=str(out_dir), resumed_from=resumed_from)
        payload = StagePayload(
            stage_id=s.id, kind=s.kind, key=s.key, config=s.config.model_dump(mode="json"),
            inputs={n: [o.to_json() for o in v] if isinstance(v, list) else v.to_json() for n, v in input_outputs(s).items()},
            out_dir=str(out_dir), imports=list(wf.spec.imports), run_id=run_id, workflow_run_id=wf_run,
            tracking_uri=tracker.uri, code_version=s.key_parts["code_version"], config_hash=s.config.config_hash(),
        )
        echo(f"{stamp()} ▶ {s.id} ({s.kind}) {'resuming' if out_dir.is_dir() else 'started'} -> {out_dir}")
        return payload, run_id

    try:
        if local:
            for s in wf.stages.values():
                if s.id in results:
                    continue
                started = start(s)
                if started is None:
                    continue
                payload, run_id = started
                t0 = time.time()
                on_result(s, run_id, execute_stage(payload), t0)
        else:
            ray = None  # started only when a stage has to run (a fully cached rerun needs no cluster)
            fixed_cluster = True
            available: dict[str, float] = {}
            remote_exec = None
            in_flight: dict[Any, tuple[ResolvedStage, str | None, float]] = {}
            keys_in_flight: set[str] = set()
            while True:
                progressed = False
                for s in wf.stages.values():
                    if s.id in results or any(x[0].id == s.id for x in in_flight.values()):
                        continue
                    if not all(d in outputs for d in s.deps):
                        continue
                    if s.key in keys_in_flight:  # the same output is being produced by another stage id
                        continue
                    if read_done(stage_dir(wf.output_root, s.kind, s.key)) is None:
                        if ray is None:
                            ray, fixed_cluster = _ensure_ray(ray_address)
                            available = ray.cluster_resources()
                            remote_exec = ray.remote(execute_stage)
                        problem = _check_resources(s, available)
                        if problem and fixed_cluster:  # nothing will ever provide it: fail now, not hang
                            on_result(s, None, {"ok": False, "error": problem, "log": None}, time.time())
                            progressed = True
                            continue
                        if problem:  # a cluster that may autoscale: say what we are waiting for
                            echo(f"{stamp()} … {s.id}: waiting for the cluster to provide it ({problem.split(': ')[0]})")
                    started = start(s)
                    progressed = True
                    if started is None:
                        continue
                    payload, run_id = started
                    ref = remote_exec.options(**s.resources.ray_options(), max_retries=s.defn.ray_max_retries,
                                              retry_exceptions=False).remote(payload)
                    in_flight[ref] = (s, run_id, time.time())
                    keys_in_flight.add(s.key)
                if not in_flight:
                    if not progressed:
                        break
                    continue
                ready, _ = ray.wait(list(in_flight), num_returns=1, timeout=HEARTBEAT_S)
                if not ready:  # still running: show where each running stage is
                    for s, _, t0 in in_flight.values():
                        line = last_progress_line(stage_dir(wf.output_root, s.kind, s.key) / "stage.log")
                        echo(f"{stamp()} … {s.id} ({time.time() - t0:.0f} s){': ' + line if line else ''}")
                for ref in ready:
                    s, run_id, t0 = in_flight.pop(ref)
                    keys_in_flight.discard(s.key)
                    try:
                        out = ray.get(ref)
                    except Exception as err:  # worker died (OOM, node lost): report like a stage failure
                        out = {"ok": False, "error": f"{type(err).__name__}: {err}", "log": str(stage_dir(wf.output_root, s.kind, s.key) / 'stage.log')}
                    on_result(s, run_id, out, t0)
    except BaseException:
        if tracker.client is not None and tracker.parent:
            tracker.finish(tracker.parent, "KILLED")
        raise
    finally:
        for lock in locks.values():
            lock.release()

    summary = RunSummary(wf.name, tracker.parent, results, tracker.uri)
    if tracker.client is not None:
        from booster import tracking

        counts: dict[str, int] = {}
        for r in results.values():
            counts[r.status] = counts.get(r.status, 0) + 1
        tracking.log_metrics(tracker.client, tracker.parent, {f"stages_{k}": v for k, v in counts.items()})
        tracker.finish(tracker.parent, "FINISHED" if summary.ok else "FAILED")
    return summary
