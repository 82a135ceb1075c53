"""The evaluation runner: predictor x benchmark -> per-image table + summary (+ files, figures, MLflow run).

Pure pieces (:func:`evaluate_pair`, :func:`run_shard`) work without Ray; the Ray
part is only :func:`run_pairs`: one actor per worker (a GPU each when CUDA is present, fractional CPUs
otherwise) loads the predictor once, and shards of ``shard_size`` pairs are handed to the actors as they
free up (``ray.util.ActorPool``), with a tqdm bar over pairs. ``EvalConfig.local`` runs the same shards
in a plain loop in this process.
"""

from __future__ import annotations

import json
import os
import time
from typing import Any

import numpy as np

from booster import storage
from booster.data.sample import StereoSample
from booster.errors import UserError
from booster.evaluate.config import EvalConfig
from booster.evaluate.datasets import PairLoader, loader_for
from booster.evaluate.metrics import AGGREGATIONS, error_histogram, image_stats
from booster.evaluate.predictors import Predictor, predict_cropped
from booster.evaluate.protocols import Protocol, get_protocol
from booster.evaluate.result import EvalResult, npy_bytes, safe_name, write_result_files
from booster.runtime.digest import digest_bytes, digest_json


def evaluate_pair(predictor: Predictor, sample: StereoSample, protocol: Protocol, cfg: EvalConfig
                  ) -> tuple[dict[str, Any], np.ndarray, np.ndarray]:
    """-> (row, histogram counts, prediction). The row holds id, size, sums/counts and this image's metrics."""
    mask = protocol.mask_for(sample)  # (H, W) bool
    t0 = time.perf_counter()
    pred = predict_cropped(predictor, sample)
    dt = time.perf_counter() - t0
    stats = image_stats(pred, sample.disp, mask)
    row: dict[str, Any] = {"id": sample.id, "height": sample.shape[0], "width": sample.shape[1]}
    row.update(stats.to_row())
    row["time_s"] = dt
    hist = error_histogram(pred, sample.disp, mask, cfg.hist_max_err, cfg.hist_bins)
    return row, hist, pred


def run_shard(predictor: Predictor, loader: PairLoader, ids: list[str], protocol: Protocol, cfg: EvalConfig,
              pred_dir: str | None) -> list[tuple[dict[str, Any], np.ndarray]]:
    """Evaluate ``ids`` in order; predictions saved as ``pred_dir/<id>.npy`` when ``pred_dir`` is given."""
    out = []
    for pid in ids:
        t0 = time.perf_counter()
        sample = loader.load(pid)
        load_s = time.perf_counter() - t0
        row, hist, pred = evaluate_pair(predictor, sample, protocol, cfg)
        row["id"] = pid  # the loader's id (a reader may name its sample differently)
        row["load_s"] = load_s
        if pred_dir:
            storage.write_bytes(storage.join(pred_dir, f"{safe_name(pid)}.npy"), npy_bytes(pred))
        out.append((row, hist))
    return out


class _ShardWorker:
    """Ray actor body: holds one ready predictor and evaluates shards."""

    def __init__(self, predictor, loader, protocol, cfg, pred_dir):
        self.args = (loader, protocol, cfg, pred_dir)
        self.predictor = predictor
        self.predictor.setup()

    def run(self, ids):
        loader, protocol, cfg, pred_dir = self.args
        return run_shard(self.predictor, loader, ids, protocol, cfg, pred_dir)


def gpus_per_worker(uses_gpu: bool, requested: float | None, cluster: dict[str, float]) -> float:
    """GPUs each evaluation actor asks Ray for: the configured value, else one when the predictor can use a
    GPU and the *cluster* has one (the driver may run on a CPU-only head node), else none."""
    if requested is not None:
        return requested
    return 1.0 if uses_gpu and cluster.get("GPU", 0) >= 1 else 0.0


def actor_count(requested: int, n_shards: int, cpus: float, gpus: float, resources: dict[str, float]) -> int:
    """Actors that can all run at once: an actor that never starts would hold its shard for ever."""
    fit = int(resources.get("CPU", 0) // cpus) if cpus > 0 else requested
    if gpus > 0:
        fit = min(fit, int(resources.get("GPU", 0) // gpus))
    if fit < 1:
        raise UserError(f"the Ray cluster cannot place one evaluation actor ({cpus} CPU, {gpus} GPU; it has "
                        f"{resources.get('CPU', 0)} CPU, {resources.get('GPU', 0)} GPU): lower cpus_per_worker / "
                        f"gpus_per_worker")
    return max(1, min(requested, n_shards, fit))


def run_pairs(predictor: Predictor, loader: PairLoader, ids: list[str], protocol: Protocol, cfg: EvalConfig,
              pred_dir: str | None = None, desc: str = "evaluate") -> list[tuple[dict[str, Any], np.ndarray]]:
    """All ``ids`` through :func:`run_shard`, in shards; results in the order of ``ids``."""
    from tqdm.auto import tqdm

    shards = [ids[i:i + cfg.shard_size] for i in range(0, len(ids), cfg.shard_size)]
    results: list[tuple[dict[str, Any], np.ndarray]] = []
    bar = tqdm(total=len(ids), desc=desc, unit="pair", leave=False)
    try:
        if cfg.local:
            predictor.setup()
            for shard in shards:
                results.extend(run_shard(predictor, loader, shard, protocol, cfg, pred_dir))
                bar.update(len(shard))
        else:
            import ray
            from ray.util import ActorPool

            from booster.runtime.ray_session import ensure_ray

            ensure_ray()
            gpus = gpus_per_worker(predictor.uses_gpu, cfg.gpus_per_worker, ray.cluster_resources())
            worker_cls = ray.remote(num_cpus=cfg.cpus_per_worker, num_gpus=gpus)(_ShardWorker)
            refs = [ray.put(x) for x in (predictor, loader, protocol, cfg)]
            n_actors = actor_count(cfg.num_workers, len(shards), cfg.cpus_per_worker, gpus, ray.cluster_resources())
            actors = [worker_cls.remote(*refs, pred_dir) for _ in range(n_actors)]
            try:
                pool = ActorPool(actors)
                for part in pool.map_unordered(lambda a, s: a.run.remote(s), shards):
                    results.extend(part)
                    bar.update(len(part))
            finally:
                for a in actors:
                    ray.kill(a)
    finally:
        bar.close()
    order = {pid: i for i, pid in enumerate(ids)}
    return sorted(results, key=lambda rh: order[rh[0]["id"]])


def eval_key(predictor: Predictor, protocol: Protocol, ids: list[str]) -> str:
    """What makes two evaluations identical: predictor identity (weights hash, iters, SGBM settings),
    protocol, and the exact pair list. sha256, 24 hex digits."""
    payload = {"predictor": predictor.identity(), "protocol": protocol.config_hash(),
               "pairs": digest_bytes("\n".join(ids).encode())}
    return digest_json(json.loads(json.dumps(payload, default=str)), 24)


def summarize(rows: list[dict[str, Any]]) -> dict[str, dict[str, float]]:
    return {agg: fn(rows) for agg, fn in AGGREGATIONS.items()}


def evaluate_model(predictor: Predictor, benchmark: str | Protocol, cfg: EvalConfig | None = None,
                   root: str | os.PathLike | None = None, out_dir: str | os.PathLike | None = None,
                   loader: PairLoader | None = None, tracking_uri: str | None = None) -> EvalResult:
    """Evaluate ``predictor`` on one benchmark under its protocol.

    ``out_dir``: where ``<benchmark>/`` (tables, predictions, figures) goes; None = nothing written.
    ``loader``: override where pairs come from (default: the protocol's source under ``root``).
    With ``cfg.mlflow`` an identical earlier evaluation (same :func:`eval_key`) is reused unless
    ``cfg.force``; otherwise the evaluation is logged as a new run (see ``booster.evaluate.tracking``).
    """
    import pandas as pd

    cfg = cfg or EvalConfig()
    protocol = get_protocol(benchmark)
    bound = predictor.bind(protocol)
    # test-time iterations and inference scale of model predictors from the config, on one copy
    settings = {k: v for k, v in (("iters", cfg.iters), ("scale", cfg.scale if cfg.scale != 1.0 else None),
                                  ("left_right_check", cfg.left_right_check))
                if v is not None and hasattr(bound, k)}
    if settings:
        import copy

        bound = copy.copy(bound)
        for k, v in settings.items():
            setattr(bound, k, v)
    loader = loader or loader_for(protocol, root)
    ids = loader.ids()[: cfg.limit] if cfg.limit else loader.ids()
    if not ids:
        raise UserError(f"benchmark '{protocol.name}' has no pairs to evaluate")
    key = eval_key(bound, protocol, ids)
    bench_dir = storage.join(out_dir, protocol.name, safe_name(bound.name)) if out_dir is not None else None

    if cfg.mlflow and not cfg.force:
        from booster.evaluate.tracking import find_evaluation, load_evaluation

        run = find_evaluation(key, tracking_uri)
        if run is not None:
            reused = load_evaluation(run, protocol, tracking_uri, figures_to=bench_dir)
            if bench_dir is not None:
                reused.out_dir = storage.local_or_uri(bench_dir)
                write_result_files(reused, bench_dir)
            return reused

    pred_dir = None
    if bench_dir is not None and cfg.keep_predictions:
        pred_dir = storage.join(bench_dir, "pred")
        storage.makedirs(pred_dir)
    outcomes = run_pairs(bound, loader, ids, protocol, cfg, pred_dir,
                         desc=f"{protocol.name} [{bound.name}]")
    rows = [r for r, _ in outcomes]
    hist = np.sum([h for _, h in outcomes], axis=0).astype(np.int64)
    result = EvalResult(benchmark=protocol.name, protocol=protocol, predictor=bound.name, identity=bound.identity(),
                        per_image=pd.DataFrame(rows), summary=summarize(rows), hist_counts=hist,
                        hist_max_err=cfg.hist_max_err, eval_key=key,
                        out_dir=storage.local_or_uri(bench_dir) if bench_dir is not None else None,
                        train_run_id=getattr(bound, "train_run_id", None))
    if bench_dir is not None:
        write_result_files(result, bench_dir)
        if cfg.figures:
            from booster.evaluate.figures import write_figures

            result.figures = write_figures(result, loader, bound, pred_dir)
    if cfg.mlflow:
        from booster.evaluate.tracking import log_evaluation

        result.run_id = log_evaluation(result, tracking_uri, experiment=cfg.experiment)
    return result


def evaluate_benchmarks(predictor: Predictor, benchmarks: list[str | Protocol], cfg: EvalConfig | None = None,
                        root: str | os.PathLike | None = None, out_dir: str | os.PathLike | None = None,
                        tracking_uri: str | None = None) -> list[EvalResult]:
    """:func:`evaluate_model` for each benchmark in turn (each one MLflow run)."""
    return [evaluate_model(predictor, b, cfg, root=root, out_dir=out_dir, tracking_uri=tracking_uri)
            for b in benchmarks]


__all__ = ["evaluate_model", "evaluate_benchmarks", "evaluate_pair", "run_shard", "run_pairs", "eval_key"]
