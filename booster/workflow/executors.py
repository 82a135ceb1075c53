"""Where submitted stages run: in this process, or as Ray tasks. Both serve the one loop in ``runner.py``.

An executor answers three things:

* :meth:`Executor.problem`: why a stage cannot run here, and whether that is final (a fixed cluster that
  lacks a resource) or worth waiting for (a cluster that may autoscale); None when it can run;
* :meth:`Executor.start`: begin running a submitted stage;
* :meth:`Executor.wait`: the outcomes that are ready within ``timeout`` seconds, as
  ``(stage id, outcome)`` with the outcome of :func:`booster.workflow.execute.execute_stage`;
  :meth:`Executor.poll` the ones that are ready now, without waiting.
"""

from __future__ import annotations

from typing import Any, Protocol

from booster.workflow.execute import execute_stage
from booster.workflow.scheduler import Running
from booster.workflow.spec import ResolvedStage


class Executor(Protocol):
    def problem(self, s: ResolvedStage) -> tuple[str, bool] | None: ...
    def start(self, sub: Running) -> None: ...
    def wait(self, timeout: float) -> list[tuple[str, dict[str, Any]]]: ...
    def poll(self) -> list[tuple[str, dict[str, Any]]]: ...
    @property
    def busy(self) -> bool: ...


class LocalExecutor:
    """Runs each stage to the end in this process when it is started (``booster workflow run --local``)."""

    def __init__(self) -> None:
        self._done: list[tuple[str, dict[str, Any]]] = []

    def problem(self, s: ResolvedStage) -> tuple[str, bool] | None:
        return None

    def start(self, sub: Running) -> None:
        self._done.append((sub.stage.id, execute_stage(sub.payload)))

    def wait(self, timeout: float) -> list[tuple[str, dict[str, Any]]]:
        return self.poll()

    def poll(self) -> list[tuple[str, dict[str, Any]]]:
        done, self._done = self._done, []
        return done

    @property
    def busy(self) -> bool:
        return bool(self._done)


def missing_resource(s: ResolvedStage, available: dict[str, float]) -> str | None:
    """Why the cluster's resources cannot place the stage's task, or None."""
    need = {"CPU": s.resources.cpu, "GPU": s.resources.gpu, **s.resources.custom}
    for name, amount in need.items():
        if amount and available.get(name, 0.0) < amount:
            return (
                f"stage '{s.id}' asks for {amount} {name} but the Ray cluster has {available.get(name, 0.0)}: "
                f"start workers that provide '{name}' (see infra/) or lower stages.{s.id}.resources"
            )
    return None


class RayExecutor:
    """One Ray task per stage, with the stage's resources; Ray starts (or is joined) at the first stage
    that has to run, so a fully cached rerun needs no cluster. A resumable stage is retried by Ray when
    its worker dies (``StageDef.ray_max_retries``)."""

    def __init__(self, address: str | None = None):
        self.address = address
        self._ray = None
        self._remote = None
        self._fixed = True
        self._available: dict[str, float] = {}
        self._refs: dict[Any, Running] = {}

    def _connect(self) -> None:
        if self._ray is None:
            import ray

            from booster.runtime.ray_session import ensure_ray

            self._fixed = ensure_ray(self.address).fixed
            self._ray = ray
            self._available = ray.cluster_resources()
            self._remote = ray.remote(execute_stage)

    def problem(self, s: ResolvedStage) -> tuple[str, bool] | None:
        self._connect()
        why = missing_resource(s, self._available)
        return None if why is None else (why, self._fixed)

    def start(self, sub: Running) -> None:
        self._connect()
        s = sub.stage
        ref = self._remote.options(**s.resources.ray_options(), max_retries=s.defn.ray_max_retries,
                                   retry_exceptions=False).remote(sub.payload)
        self._refs[ref] = sub

    def poll(self) -> list[tuple[str, dict[str, Any]]]:
        return []  # outcomes are collected by wait()

    def wait(self, timeout: float) -> list[tuple[str, dict[str, Any]]]:
        if not self._refs:
            return []
        ready, _ = self._ray.wait(list(self._refs), num_returns=1, timeout=timeout)
        out = []
        for ref in ready:
            sub = self._refs.pop(ref)
            try:
                outcome = self._ray.get(ref)
            except Exception as err:  # noqa: BLE001 - worker died (OOM, node lost): reported like a stage failure
                outcome = {"ok": False, "error": f"{type(err).__name__}: {err}",
                           "log": f"{sub.payload.out_dir}/stage.log"}
            out.append((sub.stage.id, outcome))
        return out

    @property
    def busy(self) -> bool:
        return bool(self._refs)
