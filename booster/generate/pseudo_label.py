"""Add monocular pseudo-labels (``mono``) to an existing store, for the DSSI loss on sparse real data.

The input store is only read. The labelled store is written the way ingest and generation write theirs
(``docs/contracts.md``, "Commit protocol"): the driver lists the work, the workers (:class:`PseudoLabelWorker`)
read their rows, run Depth Anything and write complete shards under names no other attempt uses
(:func:`booster.data.shard_sink.shard_results`), and the driver merges what they return into the manifest
(:class:`~booster.data.shard_sink.ManifestAssembler`). A unit of work is a run of consecutive input rows, at
most ``shard_size`` long (default: the input's largest shard), and becomes one output shard; the finished
manifest lists the shards in the input's order, so row ``i`` is the same sample before and after.

How it runs (``PseudoLabelConfig.workers``):

* ``0``: in this process, without Ray (or with a loaded ``backend``, as the tests do);
* ``N >= 1``: a Ray Data actor pool (:func:`~booster.generate.config.actor_pool_strategy`: ``workers``, or
  ``min_workers`` .. ``max_workers``), each actor with ``gpus_per_worker`` GPUs (default: 1 when the cluster has
  GPUs) on the nodes ``accelerator_resource`` names; the actors write the shards themselves.

Where the result goes:

* ``out`` given (local, ``file://``, ``s3://``, ``gs://``): a new store there; the input stays as it is. Rerun with
  the same settings to resume: the manifest says which ids are done (the assembler's resume), nothing else is
  redone;
* no ``out``, a local store: a safe rewrite in place. The new store is written to the sibling
  ``<store>.pseudo-label.partial`` (resumable the same way), then swapped in: the original is renamed to
  ``<store>.pseudo-label.old``, the new one to ``<store>``, and the old one deleted. If anything fails before the
  swap, the original store is untouched; if the process dies between the two renames, rerunning finds ``.old``
  + ``.partial`` (complete) and finishes the swap;
* no ``out``, a remote store: refused (an object store cannot rename), with a message asking for ``--out``.
"""

from __future__ import annotations

import json
from concurrent.futures import ThreadPoolExecutor

import numpy as np

from booster import storage
from booster.data.manifest import Manifest
from booster.generate.config import PseudoLabelConfig, actor_pool_strategy
from booster.runtime.digest import digest_json

PARTIAL, OLD = ".pseudo-label.partial", ".pseudo-label.old"
MARKER = 0.001  # amount of accelerator_resource an actor asks for: it only names the nodes (as fanout's)
READ_THREADS = 16  # shards whose first id the final ordering reads at once (object stores: one request each)


class PseudoLabelWorker:
    """Ray Data actor (or a plain object, in-process): units of input rows -> one complete labelled shard each,
    written by this worker into ``out_dir``.

    A batch has columns ``start`` and ``stop`` (input row numbers, one unit per row of the batch); the return is
    :func:`~booster.data.shard_sink.shard_results`' columns, one ``shard`` row per unit."""

    def __init__(self, cfg_json: str, src: str, out_dir: str, store_hash: str, backend=None):
        from booster.data.store_reader import StereoStore
        from booster.generate.depth import build_depth_backend

        self.cfg = PseudoLabelConfig.model_validate_json(cfg_json)
        self.src = StereoStore(src)
        self.out_dir, self.store_hash = out_dir, store_hash
        self.backend = backend or build_depth_backend("depth_anything", model=self.cfg.model,
                                                      short_side=self.cfg.short_side, batch_size=self.cfg.batch_size,
                                                      device=self.cfg.device, dtype=self.cfg.dtype)

    def label(self, start: int, stop: int) -> list[dict]:
        """Encoded rows ``start`` .. ``stop - 1`` of the input with ``mono`` filled (kept where a sample has
        one, unless ``overwrite``)."""
        from booster.data.schema import encode_sample

        samples = [self.src[i] for i in range(start, stop)]
        todo = [s for s in samples if self.cfg.overwrite or s.mono is None]
        if todo:
            for s, m in zip(todo, self.backend([s.left for s in todo])):  # the backend batches by batch_size
                s.mono = m.astype(np.float32)
                s.provenance = {**s.provenance, "mono_model": self.cfg.model, "mono_short_side": self.cfg.short_side}
        return [encode_sample(s) for s in samples]

    def __call__(self, batch: dict) -> dict:
        from booster.data.shard_sink import shard_results

        parts = [shard_results(self.out_dir, self.label(int(a), int(b)), self.store_hash)
                 for a, b in zip(batch["start"], batch["stop"])]
        return {k: np.concatenate([p[k] for p in parts]) for k in parts[0]}


def placement(cfg: PseudoLabelConfig) -> dict:
    """Ray remote args that put the Depth Anything actors on the nodes ``accelerator_resource`` names."""
    return {"resources": {cfg.accelerator_resource: MARKER}} if cfg.accelerator_resource else {}


def _new_hash(old_hash: str, cfg: PseudoLabelConfig) -> str:
    """What the rows depend on (not worker counts or devices), so a partial result resumes across them."""
    return digest_json({"input": old_hash, "model": cfg.model, "short_side": cfg.short_side,
                        "overwrite": cfg.overwrite}, 16, salt="pseudo-label")


def work_units(todo_rows: list[int], size: int) -> list[tuple[int, int]]:
    """Ascending input row numbers -> ``(start, stop)`` runs of consecutive rows, each at most ``size`` long
    (a run never spans a row that is done, so every output shard is a contiguous piece of the input)."""
    units: list[tuple[int, int]] = []
    for r in todo_rows:
        if units and units[-1][1] == r and r - units[-1][0] < size:
            units[-1] = (units[-1][0], r + 1)
        else:
            units.append((r, r + 1))
    return units


def _in_input_order(out: str, positions: dict[str, int], first_row: dict[str, int]) -> Manifest:
    """Rewrite the finished manifest at ``out`` with its shards in the input's row order. ``first_row``: the input
    row of each shard's first sample where known (this run's shards); other shards' ids are read (id column)."""
    from booster.data.manifest import read_manifest, write_manifest
    from booster.data.shard_sink import MERGE_LOCK
    from booster.data.store_writer import read_ids_sources
    from booster.runtime.file_lock import locked

    with locked(storage.join(out, MERGE_LOCK)):
        manifest = read_manifest(out)
        unknown = [s.name for s in manifest.shards if s.name not in first_row]
        with ThreadPoolExecutor(max_workers=READ_THREADS) as pool:
            got = pool.map(lambda name: read_ids_sources(storage.join(out, name))[0], unknown)
            for name, ids in zip(unknown, got):
                first_row[name] = positions.get(ids[0], len(positions)) if ids else len(positions)
        manifest = manifest.model_copy(update={"shards": sorted(manifest.shards, key=lambda s: first_row[s.name])})
        write_manifest(out, manifest)
    return manifest


def _run_on_ray(units: list[tuple[int, int]], cfg: PseudoLabelConfig, worker_kwargs: dict, on_result) -> None:
    """The units on ``cfg.workers`` Ray Data actors; ``on_result`` gets each batch of their returns."""
    import ray
    import ray.data

    from booster.runtime.ray_session import data_context, ensure_ray

    ensure_ray()
    gpus = cfg.gpus_per_worker
    if gpus is None:
        gpus = 1.0 if ray.cluster_resources().get("GPU", 0) > 0 else 0.0
    with data_context(preserve_order=False, enable_progress_bars=False):  # the manifest orders the shards
        ds = ray.data.from_items([{"start": a, "stop": b} for a, b in units], override_num_blocks=len(units))
        ds = ds.map_batches(PseudoLabelWorker, batch_size=1, compute=actor_pool_strategy(cfg),
                            num_cpus=cfg.cpus_per_worker, num_gpus=gpus, fn_constructor_kwargs=worker_kwargs,
                            **placement(cfg))
        for res in ds.iter_batches(batch_size=None, batch_format="numpy", prefetch_batches=1):
            on_result(res)


def label_store(src: str, out: str, cfg: PseudoLabelConfig, progress: bool = True, backend=None,
                fail_after: int | None = None) -> Manifest:
    """Write the store at ``src`` with ``mono`` on every row to ``out`` (created, or resumed when it holds this
    job's partial result; see the module doc). ``src`` is never written. Returns the final Manifest."""
    from tqdm import tqdm

    from booster.data.shard_sink import ManifestAssembler
    from booster.data.store_reader import StereoStore
    from booster.errors import DataError

    src, out = storage.normalize(str(src)), storage.normalize(str(out))
    if not storage.is_remote(src) and not storage.is_dir(src):
        raise DataError(f"no store at {src} (expected a directory with manifest.json)")
    source = StereoStore(src)
    old = source.manifest
    if not old.complete:
        raise DataError(f"store {src} is incomplete (its writer did not finish); finish or resume it first")
    ids = source.ids
    positions = {sid: i for i, sid in enumerate(ids)}
    store_hash = _new_hash(old.config_hash, cfg)
    asm = ManifestAssembler(out, store_hash)
    for r in old.rejected:
        if r.id not in asm.done_ids:
            asm.reject(r.id, r.reason)
    done = asm.done_ids
    todo = [i for i, sid in enumerate(ids) if sid not in done]
    units = work_units(todo, cfg.shard_size or max([s.rows for s in old.shards] or [64]))
    first_row: dict[str, int] = {}
    bar = tqdm(total=len(ids), initial=len(ids) - len(todo), unit="img", desc="pseudo-label", disable=not progress)
    n = 0

    def on_result(res) -> None:
        nonlocal n
        k = asm.add_results(res)
        for i in range(len(res["kind"])):
            if res["kind"][i] == "shard":
                first_row[str(res["name"][i])] = positions[json.loads(res["ids"][i])[0]]
        n += k
        bar.update(k)
        asm.merge()
        if fail_after is not None and n >= fail_after:
            raise RuntimeError(f"fail_after={fail_after}: simulated crash")

    kwargs = {"cfg_json": cfg.model_dump_json(), "src": src, "out_dir": asm.out_dir, "store_hash": store_hash}
    try:
        if units and (backend is not None or cfg.workers == 0):  # in this process
            worker = PseudoLabelWorker(**kwargs, backend=backend)
            for a, b in units:
                on_result(worker({"start": [a], "stop": [b]}))
        elif units:
            _run_on_ray(units, cfg, kwargs, on_result)
    finally:
        asm.merge(force=True)  # whatever was written is listed, also when the job fails
        bar.close()
    manifest = asm.close()
    if manifest.rows != old.rows:
        raise DataError(f"pseudo-label wrote {manifest.rows} rows but {src} has {old.rows}; the input is kept, "
                        f"the result so far is in {out}")
    return _in_input_order(out, positions, first_row)


def _finish_swap(store: str) -> bool:
    """Complete an interrupted in-place swap of a local store; True if one was completed."""
    from booster.data.manifest import MANIFEST_NAME, read_manifest

    partial, old = store + PARTIAL, store + OLD
    if (storage.exists(old) and not storage.exists(store) and storage.exists(storage.join(partial, MANIFEST_NAME))
            and read_manifest(partial).complete):
        storage.rename_folder(partial, store)
        storage.remove_tree(old)
        return True
    if storage.exists(old) and storage.exists(store):
        storage.remove_tree(old)  # swap finished, clean-up did not
    return False


def pseudo_label_store(store, cfg: PseudoLabelConfig, progress: bool = True, backend=None,
                       fail_after: int | None = None, out=None) -> Manifest:
    """Label ``store`` (see the module doc): into a new store at ``out``, or, without ``out``, in place (a local
    store only; UserError for a remote one). Returns the new Manifest.

    ``backend``: a loaded depth backend to use in this process (tests); otherwise ``cfg.workers`` decides.
    ``fail_after``: raise after that many inputs were written (crash tests)."""
    from booster.data.manifest import read_manifest
    from booster.errors import UserError

    src = storage.normalize(str(store))
    if out is not None:
        dst = storage.normalize(str(out))
        if dst == src:
            raise UserError(f"--out {dst} is the input store; give a new location for the labelled store (or leave "
                            "--out away to rewrite a local store in place)")
        return label_store(src, dst, cfg, progress=progress, backend=backend, fail_after=fail_after)
    if storage.is_remote(src):
        raise UserError(f"{src}: pseudo-label cannot rewrite a store on object storage in place (an object store has "
                        "no rename); pass --out URI to write the labelled store to a new location (or run it on a "
                        "local copy of the store)")
    if _finish_swap(src):
        return read_manifest(src)
    partial, old_dir = src + PARTIAL, src + OLD
    manifest = label_store(src, partial, cfg, progress=progress, backend=backend, fail_after=fail_after)
    storage.rename_folder(src, old_dir)
    storage.rename_folder(partial, src)
    storage.remove_tree(old_dir)
    return manifest
