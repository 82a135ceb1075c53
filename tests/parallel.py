"""Independent single-threaded test workloads run side by side, one fresh process each.

The slow tier has a few tests that train several small models one after another on one thread each (to be
deterministic and to leave the other core alone). Each run is seeded on its own, so running them in
separate processes changes no result, only the wall time: on the 2 CI cores two at once take about half.

Processes are started with ``spawn`` (no forked torch thread pools) and each sets one torch thread before
it runs ``fn``; ``fn`` must be a module-level function of an importable module (``tests.…``), and its
arguments and result must pickle.
"""

from __future__ import annotations

import multiprocessing
import os
from collections.abc import Callable, Iterable
from concurrent.futures import ProcessPoolExecutor
from typing import Any


def _one_thread_then(fn: Callable[..., Any], args: tuple) -> Any:
    import torch

    torch.set_num_threads(1)
    return fn(*args)


def map_in_processes(fn: Callable[..., Any], calls: Iterable[tuple], workers: int | None = None) -> list[Any]:
    """``[fn(*args) for args in calls]``, each call in a worker process with one torch thread; at most
    ``workers`` (default: the CPU count) at once. An exception in a call is raised here."""
    calls = list(calls)
    n = max(1, min(len(calls), workers or os.cpu_count() or 1))
    with ProcessPoolExecutor(max_workers=n, mp_context=multiprocessing.get_context("spawn")) as pool:
        return list(pool.map(_one_thread_then, [fn] * len(calls), calls))
