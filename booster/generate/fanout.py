"""Ray Data fan-out of the generator: read -> mono depth -> scale/mask/warp -> inpaint -> Parquet store.

::

    from_items(todo) -> map_batches(read_batch)                       CPU tasks (fractional CPUs)
                     -> map_batches(DepthStage, ActorPoolStrategy)     actors, a GPU each where there is one
                     -> map_batches(warp_batch)                        CPU tasks
                     -> map_batches(InpaintStage, ActorPoolStrategy)   actors (GPU for SD); encode rows
                     -> driver: StoreWriter.add_encoded / .reject      shards + manifest

Resumable: the writer reopens the store (same job hash), ``done_ids`` are skipped, and because every
sample depends only on (config, seed, id) and the order is preserved, finishing after a kill gives the
same samples as an uninterrupted run. The same code runs on local Ray and on a cluster (``ray job
submit``): the driver connects to ``RAY_ADDRESS`` when set.
"""

from __future__ import annotations

import hashlib
import json
import pickle
import time
from pathlib import Path

from booster.generate.config import GenerateConfig
from booster.generate.stages import DepthStage, InpaintStage, read_batch, warp_batch


def job_hash(cfg: GenerateConfig, inputs_desc: dict) -> str:
    """Store hash: the generator config plus what the inputs are (root / procedural count and shape)."""
    payload = json.dumps({"gen": cfg.content_hash(), "inputs": inputs_desc}, sort_keys=True).encode()
    return hashlib.sha256(payload).hexdigest()[:16]


def _gpus_per_worker(cfg: GenerateConfig) -> float:
    """GPUs per model actor: the configured value, else an even share of the cluster's GPUs (at most 1)
    between the actors that run models (Depth Anything, SD), so both pools can start on one GPU."""
    import ray

    if cfg.gpus_per_worker is not None:
        return float(cfg.gpus_per_worker)
    total = float(ray.cluster_resources().get("GPU", 0))
    need = (cfg.depth_workers if cfg.depth == "depth_anything" else 0) + (cfg.inpaint_workers if cfg.inpaint == "sd" else 0)
    if total <= 0 or need == 0:
        return 0.0
    return min(1.0, total / need)


def preflight_models(cfg: GenerateConfig) -> None:
    """Fail in the driver, with a clear message, when a model the actors need cannot be found."""
    import os

    from booster.errors import ConfigError

    needed = []
    if cfg.depth == "depth_anything":
        needed.append(("depth_model", cfg.depth_model, "depth: given"))
    if cfg.inpaint == "sd":
        needed.append(("sd_model", cfg.sd_model, "inpaint: telea"))
    offline = os.environ.get("HF_HUB_OFFLINE", "").lower() in ("1", "true", "yes")
    for field, model, alt in needed:
        p = Path(model).expanduser()
        if p.exists():
            if not (p / "config.json").exists() and not (p / "model_index.json").exists():
                raise ConfigError(f"{field}: {p} is not a saved model directory (no config.json / model_index.json)")
            continue
        if model.startswith(("/", ".", "~")):
            raise ConfigError(f"{field}: local model directory {p} does not exist")
        if offline:
            try:
                from huggingface_hub import snapshot_download

                snapshot_download(model, local_files_only=True)
            except Exception:  # noqa: BLE001
                raise ConfigError(f"{field}: '{model}' is not in the Hugging Face cache and HF_HUB_OFFLINE is set; "
                                  f"give a local directory, allow downloads, or use {alt}") from None


def build_dataset(todo: list[dict], cfg: GenerateConfig, donor_items: list[dict], proc_shape=(256, 512),
                  quiet: bool = True):
    """The lazy Ray Data pipeline for ``todo`` items (rows: id, payload = pickled sample, error)."""
    import ray

    ctx = ray.data.DataContext.get_current()
    ctx.execution_options.preserve_order = True
    if quiet:
        ctx.enable_progress_bars = False  # the driver shows its own images/s bar
    cj = cfg.model_dump_json()
    gpus = _gpus_per_worker(cfg)
    bs = cfg.batch_size
    light = min(0.25, cfg.cpus_per_worker)
    ds = ray.data.from_items(todo, override_num_blocks=max(1, min(len(todo), (len(todo) + bs - 1) // bs)))
    ds = ds.map_batches(read_batch_fn, batch_size=bs, num_cpus=light, fn_kwargs={"cfg_json": cj, "proc_shape": proc_shape})
    if cfg.depth == "depth_anything":
        ds = ds.map_batches(DepthStage, batch_size=bs, compute=ray.data.ActorPoolStrategy(size=cfg.depth_workers),
                            num_cpus=cfg.cpus_per_worker, num_gpus=gpus, fn_constructor_kwargs={"cfg_json": cj})
    else:
        ds = ds.map_batches(given_depth_fn, batch_size=bs, num_cpus=light, fn_kwargs={"cfg_json": cj})
    ds = ds.map_batches(warp_batch_fn, batch_size=bs, num_cpus=cfg.cpus_per_worker, fn_kwargs={"cfg_json": cj})
    inpaint_gpus = gpus if cfg.inpaint == "sd" else 0.0
    ds = ds.map_batches(InpaintStage, batch_size=bs, compute=ray.data.ActorPoolStrategy(size=cfg.inpaint_workers),
                        num_cpus=cfg.cpus_per_worker, num_gpus=inpaint_gpus,
                        fn_constructor_kwargs={"cfg_json": cj, "proc_shape": proc_shape,
                                               # only the background fill needs the list of all inputs
                                               "donor_items": donor_items if cfg.inpaint == "background" else None})
    return ds


# module-level task functions (Ray pickles them by reference)
def read_batch_fn(batch, cfg_json, proc_shape):
    return read_batch(batch, cfg_json, proc_shape)


def given_depth_fn(batch, cfg_json):
    return DepthStage(cfg_json)(batch)  # no model: cheap to build per batch


def warp_batch_fn(batch, cfg_json):
    return warp_batch(batch, cfg_json)


def run_generate(items: list[dict], out: str | Path, cfg: GenerateConfig, inputs_desc: dict,
                 proc_shape=(256, 512), progress: bool = True, fail_after: int | None = None,
                 stats: dict | None = None):
    """Generate every item into the store at ``out`` (resuming it if present). Returns the Manifest.

    ``fail_after``: raise after that many new samples were handed to the writer (crash tests).
    ``stats``: filled with n, wall_s, first_result_s (start-up) and steady_rate (images/s after the first).
    """
    import ray
    from tqdm import tqdm

    from booster.data.store import StoreWriter

    if not ray.is_initialized():
        ray.init(configure_logging=False, log_to_driver=False)
    ids = [it["id"] for it in items]
    if len(set(ids)) != len(ids):
        from booster.errors import DataError

        raise DataError("input ids are not unique (two inputs with the same relative path?)")
    preflight_models(cfg)
    with StoreWriter(out, job_hash(cfg, inputs_desc), shard_size=cfg.shard_size, resume=True) as writer:
        done = writer.done_ids
        todo = [it for it in items if it["id"] not in done]
        if todo:
            import ray.data

            ctx = ray.data.DataContext.get_current()
            saved = (ctx.execution_options.preserve_order, ctx.enable_progress_bars)
            try:
                ds = build_dataset(todo, cfg, items, proc_shape)
                bar = tqdm(total=len(todo), unit="img", desc="generate", disable=not progress, smoothing=0.1)
                t0, n, t_first = time.perf_counter(), 0, None
                for batch in ds.iter_batches(batch_size=None, batch_format="numpy", prefetch_batches=1):
                    if t_first is None:
                        t_first, n_first = time.perf_counter(), len(batch["id"])
                    for sid, pay, err in zip(batch["id"], batch["payload"], batch["error"]):
                        if err:
                            writer.reject(str(sid), str(err))
                        else:
                            writer.add_encoded(pickle.loads(pay))  # encoded in the inpaint actor
                        n += 1
                        bar.update(1)
                        if fail_after is not None and n >= fail_after:
                            raise RuntimeError(f"fail_after={fail_after}: simulated crash")
                bar.close()
            finally:
                ctx.execution_options.preserve_order, ctx.enable_progress_bars = saved  # as found
            t_end = time.perf_counter()
            rate = n / max(t_end - t0, 1e-9)
            steady = (n - n_first) / max(t_end - t_first, 1e-9) if t_first is not None and n > n_first else rate
            if stats is not None:
                stats.update(n=n, wall_s=t_end - t0, first_result_s=(t_first or t_end) - t0, steady_rate=steady)
            if progress:
                print(f"generated {n} inputs at {rate:.2f} images/s ({steady:.2f} images/s after start-up)")
        manifest = writer.close()
    return manifest
