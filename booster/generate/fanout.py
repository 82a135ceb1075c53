"""Ray Data fan-out of the generator: read -> mono depth -> scale/mask/warp -> inpaint -> Parquet store.

::

    from_items(todo) -> map_batches(read_batch)                       CPU tasks (fractional CPUs)
                     -> map_batches(DepthStage, ActorPoolStrategy)     actors on the accelerator resource
                     -> map_batches(warp_batch)                        CPU tasks
                     -> map_batches(InpaintStage, ActorPoolStrategy)   actors (accelerator for SD); encode rows
                     -> map_batches(write_batch)                       CPU tasks: complete shards, named by
                                                                       their ids (booster.data.shard_sink)
                     -> driver: ManifestAssembler                      merges the writers' returns

After a classical fill (telea, ns, background, none) the fill actor writes its own shards instead
(``writer: auto``, :func:`fill_worker_writes`): it takes ``shard_size`` rows per call, and the encoded bytes
never leave its process. After SD, writer tasks on the CPU nodes do it, so the accelerator never waits on
a disk.

Arrays travel as tensor columns (booster.generate.stages), blocks are sized by Ray's byte target, and
the order is not preserved: every sample depends only on (config, seed, id), and a shard's name and
bytes only on its ids. Resumable: the assembler reopens the store (same store hash), ``done_ids`` are
skipped; finishing after a kill stores every input once, each row bit-identical to an uninterrupted
run. The same code runs on local Ray and on a cluster (``ray job submit``): the driver connects to
``RAY_ADDRESS`` when set.
"""

from __future__ import annotations

import time
from collections.abc import Mapping

from booster.generate.config import GenerateConfig, actor_pool_strategy
from booster.generate.stages import (
    DepthStage,
    InpaintStage,
    read_batch,
    warp_batch,
    write_batch,
)
from booster.runtime.digest import digest_json


def job_hash(cfg: GenerateConfig, inputs_desc: dict) -> str:
    """Store hash: the generator config plus what the inputs are (image root, or procedural shape).

    Which subset of the inputs a job takes (``limit``, a procedural count) is not part of it: jobs on
    disjoint subsets write into one store, and a larger ``--limit`` continues a store."""
    inputs = {k: v for k, v in inputs_desc.items() if k not in ("limit", "procedural")}
    return digest_json({"gen": cfg.content_hash(), "inputs": inputs}, 16)


def _gpus_per_worker(cfg: GenerateConfig, resources: Mapping[str, float] | None = None) -> float:
    """GPUs per model actor: the configured value, else an even share of the cluster's GPUs (at most 1)
    between the actors that run models (Depth Anything, SD), so both pools can start on one GPU.
    ``resources``: the cluster's totals (``ray.cluster_resources()`` when None)."""
    if cfg.gpus_per_worker is not None:
        return float(cfg.gpus_per_worker)
    if resources is None:
        import ray

        resources = ray.cluster_resources()
    total = float(resources.get("GPU", 0))
    need = ((cfg.depth.pool_size[1] if cfg.depth.backend == "depth_anything" else 0)  # the most actors
            + (cfg.inpaint.pool_size[1] if cfg.inpaint.method == "sd" else 0))
    if total <= 0 or need == 0:
        return 0.0
    return min(1.0, total / need)


def preflight_models(cfg: GenerateConfig) -> None:
    """Fail in the driver, with a clear message, when a model the actors need cannot be found."""
    import os

    from booster import storage
    from booster.errors import ConfigError

    needed = []
    if cfg.depth.backend == "depth_anything":
        needed.append(("depth.model", cfg.depth.model, "depth: given"))
    if cfg.inpaint.method == "sd":
        needed.append(("inpaint.sd.model", cfg.inpaint.sd.model, "inpaint: telea"))
    offline = os.environ.get("HF_HUB_OFFLINE", "").lower() in ("1", "true", "yes")
    for field, model, alt in needed:
        p = storage.normalize(model)  # a local folder (~ expanded), or a hub id that names none
        if storage.exists(p):
            if not any(storage.exists(storage.join(p, f)) for f in ("config.json", "model_index.json")):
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


_MARKER = 0.001  # amount of a custom resource a stage asks for: it only says which nodes may run the stage


def fill_worker_writes(cfg: GenerateConfig) -> bool:
    """Whether the inpaint actors write the shards themselves (``writer``; ``auto``: unless the fill is SD)."""
    if cfg.writer == "auto":
        return cfg.inpaint.method != "sd"
    return cfg.writer == "fill_worker"


def fill_actor_calls(cfg: GenerateConfig) -> int:
    """Calls each inpaint actor runs at once: ``writer_calls`` for a classical fill that writes its own shards
    (while some upload, another computes), else 1 (never SD: a diffusers pipeline's scheduler keeps per-call
    state; and an actor that writes nothing has no upload to hide)."""
    return cfg.writer_calls if fill_worker_writes(cfg) and cfg.inpaint.method != "sd" else 1


def placement(cfg: GenerateConfig, accelerator: bool) -> dict:
    """Ray remote args that put a stage on the nodes the cluster config names: ``accelerator_resource``
    for the Depth Anything / SD actors, ``cpu_resource`` for the CPU stages (none when unset)."""
    name = cfg.accelerator_resource if accelerator else cfg.cpu_resource
    return {"resources": {name: _MARKER}} if name else {}


def check_placement(cfg: GenerateConfig, resources: dict) -> list[str]:
    """Warnings for named resources that no node provides yet (an autoscaler may still add such nodes)."""
    needs = []
    if cfg.depth.backend == "depth_anything" or cfg.inpaint.method == "sd":
        needs.append(("accelerator_resource", cfg.accelerator_resource))
    needs.append(("cpu_resource", cfg.cpu_resource))
    return [f"{field}: no node of this Ray cluster provides '{name}' yet; those stages wait until one does "
            f"(start workers with --resources='{{\"{name}\": 1}}' or unset {field})"
            for field, name in needs if name and resources.get(name, 0) <= 0]


def build_dataset(todo: list[dict], cfg: GenerateConfig, donor_ref, out: str, store_hash: str,
                  proc_shape=(256, 512), quiet: bool = True):
    """The lazy Ray Data pipeline for ``todo`` items; its rows are what the writers wrote
    (:func:`~booster.generate.stages.write_batch`). ``donor_ref``: ObjectRef of all input items (the
    background fill's donors) or None."""
    import ray

    ctx = ray.data.DataContext.get_current()
    ctx.execution_options.preserve_order = False  # determinism comes from (seed, id), not from the order
    if quiet:
        ctx.enable_progress_bars = False  # the driver shows its own images/s bar
    cj = cfg.model_dump_json()
    gpus = _gpus_per_worker(cfg)
    bs = cfg.batch_size
    light = min(0.25, cfg.cpus_per_worker)
    cpu_at, acc_at = placement(cfg, False), placement(cfg, True)
    # the item list is tiny, so Ray's byte target would make one block of it: cut it into blocks of
    # batch_size items so that the read tasks run in parallel. Later blocks are sized by Ray (bytes).
    ds = ray.data.from_items(todo, override_num_blocks=max(1, min(len(todo), (len(todo) + bs - 1) // bs)))
    ds = ds.map_batches(read_batch_fn, batch_size=bs, num_cpus=light,
                        fn_kwargs={"cfg_json": cj, "proc_shape": proc_shape}, **cpu_at)
    if cfg.depth.backend == "depth_anything":
        ds = ds.map_batches(DepthStage, batch_size=bs, compute=actor_pool_strategy(cfg.depth),
                            num_cpus=cfg.cpus_per_worker, num_gpus=gpus, fn_constructor_kwargs={"cfg_json": cj},
                            **acc_at)
    else:
        ds = ds.map_batches(given_depth_fn, batch_size=bs, num_cpus=light, fn_kwargs={"cfg_json": cj}, **cpu_at)
    ds = ds.map_batches(warp_batch_fn, batch_size=bs, num_cpus=cfg.cpus_per_worker, fn_kwargs={"cfg_json": cj},
                        **cpu_at)
    sd = cfg.inpaint.method == "sd"
    writes = fill_worker_writes(cfg)
    write_to = {"out_dir": str(out), "store_hash": store_hash}
    ds = ds.map_batches(InpaintStage, batch_size=cfg.shard_size if writes else bs,
                        compute=actor_pool_strategy(cfg.inpaint, calls_per_actor=fill_actor_calls(cfg)),
                        num_cpus=cfg.cpus_per_worker, num_gpus=gpus if sd else 0.0,
                        fn_constructor_kwargs={"cfg_json": cj, "proc_shape": proc_shape, "donor_items": donor_ref,
                                               "write_to": write_to if writes else None},
                        **(acc_at if sd else cpu_at))
    if not writes:
        ds = ds.map_batches(write_batch_fn, batch_size=cfg.shard_size, num_cpus=light, fn_kwargs=write_to, **cpu_at)
    return ds


# module-level task functions (Ray pickles them by reference)
def read_batch_fn(batch, cfg_json, proc_shape):
    return read_batch(batch, cfg_json, proc_shape)


def given_depth_fn(batch, cfg_json):
    return DepthStage(cfg_json)(batch)  # no model: cheap to build per batch


def warp_batch_fn(batch, cfg_json):
    return warp_batch(batch, cfg_json)


def write_batch_fn(batch, out_dir, store_hash):
    return write_batch(batch, out_dir, store_hash)


def run_generate(items: list[dict], out: str, cfg: GenerateConfig, inputs_desc: dict,
                 proc_shape=(256, 512), progress: bool = True, fail_after: int | None = None,
                 stats: dict | None = None, verify: bool = False):
    """Generate every item into the store at ``out`` (resuming it if present). Returns the Manifest.

    ``out`` is a local folder (made absolute, so workers on every node name the same one) or an ``s3://`` /
    ``gs://`` URI; the writers stream their shards there through ``booster.storage``.

    Resume trusts a listed shard by its manifest entry (present, recorded size); ``verify=True`` also
    re-hashes every listed shard and redoes the samples of a damaged one.

    Other jobs on disjoint items may write into the same store at the same time. ``fail_after``: raise
    after that many new inputs were written or rejected (crash tests). ``stats``: filled with n, wall_s,
    first_result_s (start-up), steady_rate (images/s after the first result), write_s and write_cpu_s
    (wall and CPU seconds the writers spent writing) and progress ([(seconds since start, inputs done)] per result).
    """
    import ray
    from tqdm import tqdm

    from booster.data.shard_sink import ManifestAssembler
    from booster.runtime.ray_session import data_context, ensure_ray

    ensure_ray()
    ids = [it["id"] for it in items]
    if len(set(ids)) != len(ids):
        from booster.errors import DataError

        raise DataError("input ids are not unique (two inputs with the same relative path?)")
    preflight_models(cfg)
    for msg in check_placement(cfg, ray.cluster_resources()):
        print(f"warning: {msg}")
    store_hash = job_hash(cfg, inputs_desc)
    asm = ManifestAssembler(out, store_hash, verify=verify)
    done = asm.done_ids
    todo = [it for it in items if it["id"] not in done]
    if todo:
        # build_dataset sets the order and the progress bars; they are restored as found afterwards
        with data_context(preserve_order=False, enable_progress_bars=False):
            # the background fill's donors: every input, put in the object store once
            donor_ref = ray.put(items) if cfg.inpaint.method == "background" else None
            ds = build_dataset(todo, cfg, donor_ref, asm.out_dir, store_hash, proc_shape)
            bar = tqdm(total=len(todo), unit="img", desc="generate", disable=not progress, smoothing=0.1)
            t0, n, t_first, n_first, write_s, write_cpu_s = time.perf_counter(), 0, None, 0, 0.0, 0.0
            progress_log: list[tuple[float, int]] = []  # (seconds since start, inputs done)
            try:
                for res in ds.iter_batches(batch_size=None, batch_format="numpy", prefetch_batches=1):
                    k = asm.add_results(res)
                    for i in range(len(res["kind"])):
                        write_s += float(res["write_s"][i])
                        write_cpu_s += float(res["write_cpu_s"][i])
                    if t_first is None:
                        t_first, n_first = time.perf_counter(), k
                    n += k
                    progress_log.append((time.perf_counter() - t0, n))
                    bar.update(k)
                    asm.merge()
                    if fail_after is not None and n >= fail_after:
                        raise RuntimeError(f"fail_after={fail_after}: simulated crash")
            finally:
                asm.merge(force=True)  # whatever was written is listed, also when the job fails
            bar.close()
        t_end = time.perf_counter()
        rate = n / max(t_end - t0, 1e-9)
        steady = (n - n_first) / max(t_end - t_first, 1e-9) if t_first is not None and n > n_first else rate
        if stats is not None:
            stats.update(n=n, wall_s=t_end - t0, first_result_s=(t_first or t_end) - t0, steady_rate=steady,
                         write_s=write_s, write_cpu_s=write_cpu_s, progress=progress_log)
        if progress:
            print(f"generated {n} inputs at {rate:.2f} images/s ({steady:.2f} images/s after start-up)")
    return asm.close()
