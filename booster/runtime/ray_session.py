"""Starting or joining Ray: the one place BooSTer calls ``ray.init``, and Ray Data context settings.

Rules used here:

1. Ray already initialised in this process (a test session, a notebook, a Ray job's driver): use it as is.
2. Else an address (the argument, then ``$RAY_ADDRESS``): join that cluster. It may autoscale, so a
   resource missing now can still appear. The cluster's nodes were started with their own environment, so
   this driver's tracking login and ``AWS_*`` variables (:func:`booster.runtime.remote_env.remote_env`) go
   into the job's runtime env, and every task and actor it starts reaches the stores as this process does.
   Not inside a submitted job (``RAY_JOB_CONFIG_JSON_ENV_VAR`` set): the job's runtime env holds them already
   (``booster submit``), and Ray refuses to merge the same variable twice.
3. Else start a local cluster with logical CPUs oversubscribed (at least 4): stage tasks, Ray Data actor
   pools and Ray Train workers nest, and on a 2-core machine whole-CPU requests would deadlock. Its size is
   fixed: a missing resource never appears.

Usage stats are off unless the user turned them on. Driver logs stay quiet unless asked for.
"""

from __future__ import annotations

import os
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Any, Iterator, Mapping

from booster.runtime.remote_env import remote_env

#: set by Ray in a submitted job's driver (ray._private.runtime_env.constants): the job's runtime env
JOB_CONFIG_ENV = "RAY_JOB_CONFIG_JSON_ENV_VAR"
#: logical CPUs a local cluster gets at least (see rule 3)
MIN_LOCAL_CPUS = 4


@dataclass(frozen=True)
class RaySession:
    started: bool  # this call started or joined Ray (False: it was already initialised)
    fixed: bool  # the cluster cannot grow (a local cluster started in this process)


def ensure_ray(address: str | None = None, *, log_to_driver: bool = False, local_cpus: int | None = None) -> RaySession:
    """Start or join Ray following the rules above; returns what happened."""
    import ray

    addr = address or os.environ.get("RAY_ADDRESS")
    if ray.is_initialized():  # rule 1
        return RaySession(started=False, fixed=not addr)
    os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")
    if addr:  # rule 2
        ray.init(address=addr, log_to_driver=log_to_driver, configure_logging=False, **joined_runtime_env(os.environ))
        return RaySession(started=True, fixed=False)
    cpus = local_cpus or max(MIN_LOCAL_CPUS, os.cpu_count() or 1)  # rule 3
    ray.init(num_cpus=cpus, include_dashboard=False, log_to_driver=log_to_driver, configure_logging=False)
    return RaySession(started=True, fixed=True)


def joined_runtime_env(env: Mapping[str, str]) -> dict[str, Any]:
    """``ray.init`` keywords for a driver that joins a cluster (rule 2): ``runtime_env`` with the
    :func:`~booster.runtime.remote_env.remote_env` variables of ``env``; nothing inside a submitted job or when
    there are none (a runtime env of its own makes Ray start workers for it instead of reusing idle ones)."""
    if JOB_CONFIG_ENV in env:
        return {}
    env_vars = remote_env(env)
    return {"runtime_env": {"env_vars": env_vars}} if env_vars else {}


@contextmanager
def data_context(**settings: Any) -> Iterator[Any]:
    """Set Ray Data context settings for the block and restore them after: a name of
    ``DataContext.execution_options`` (``preserve_order``) is set there, any other on the ``DataContext``
    itself (``enable_progress_bars``).

    ``with data_context(preserve_order=True): ...``
    """
    import ray.data

    ctx = ray.data.DataContext.get_current()
    targets = {k: ctx.execution_options if hasattr(ctx.execution_options, k) else ctx for k in settings}
    saved = {k: getattr(t, k) for k, t in targets.items()}
    try:
        for k, v in settings.items():
            setattr(targets[k], k, v)
        yield ctx
    finally:
        for k, v in saved.items():
            setattr(targets[k], k, v)
