"""Turn a source (a dataset reader or the procedural generator) into a stereo store.

Pure library code: the ``booster ingest`` command and workflow stages call :func:`ingest`.
Samples that cannot be read or are inconsistent (unreadable file, left/right size mismatch,
disparity size different from the images, ...) are recorded as rejects with their reason and the
ingest goes on.

Two ways to run, the same samples (the store's rows are a function of the config and the id only):

* ``workers = 0``: this process loads, checks and writes every sample (:func:`ingest_items`, one
  :class:`~booster.data.store_writer.StoreWriter`);
* ``workers = N``: the listing stays here (file paths only); a Ray Data pipeline of ``N`` actors
  (:class:`IngestWorker`) decodes, validates, encodes and writes complete shards itself
  (:func:`~booster.data.shard_sink.write_named_shard`) and returns their entries and the rejects; this
  process merges them into the manifest (:class:`~booster.data.shard_sink.ManifestAssembler`). The items
  travel as JSON descriptions (a source's :class:`~booster.data.sources.base.PairRecord`, a procedural
  index), never as pixels.

Either way a store resumes by id: the ids of listed shards and of rejects are skipped without being read
again, and a store begun one way can be finished the other way.
"""

from __future__ import annotations

import dataclasses
import json
import time
from typing import Any, Callable, ClassVar, Iterable

import numpy as np
from pydantic import Field

from booster import storage
from booster.config import Config
from booster.data.manifest import Manifest
from booster.data.procedural import ProceduralConfig, render_scene
from booster.data.sample import StereoSample
from booster.data.store_writer import StoreWriter
from booster.errors import DataError, UserError
from booster.io.limits import pixel_limit
from booster.runtime.digest import digest_json
from booster.runtime.seeds import stable_seed

PROCEDURAL = "procedural"
_MARKER = 0.001  # amount of a custom resource the workers ask for: it only says which nodes may run them


class IngestConfig(Config):
    source: str = Field(description="a booster.data.sources name, or 'procedural'")
    root: str | None = Field(None, description="dataset root (absolute, or an s3:// / gs:// URI); not used by "
                                               "procedural/motorcycle")
    options: dict[str, Any] = Field(default_factory=dict, description="source options (Source.list keywords)")
    n: int | None = Field(None, ge=1, description="at most this many samples (required for procedural)")
    seed: int = Field(0, description="procedural: base seed; scene i uses a seed derived from (seed, i)")
    procedural: ProceduralConfig = Field(default_factory=ProceduralConfig)
    shard_size: int = Field(64, ge=1, description="rows per Parquet shard")
    max_pixels: int | None = Field(None, ge=1,
                                   description="an image whose header claims more pixels (width*height) is rejected "
                                               "before it is decoded; None = $BOOSTER_MAX_IMAGE_PIXELS or "
                                               "booster.io.DEFAULT_MAX_PIXELS (100_000_000 = 100 MP)")
    min_side: int = Field(8, ge=1, description="a sample smaller than this on either side is rejected (px)")
    # Ray fan-out (how the work runs, not what it makes: left out of the store hash and the stage key)
    workers: int = Field(0, ge=0, description="Ray workers that decode, check and write shards; 0 = this process, "
                                              "no Ray")
    cpus_per_worker: float = Field(1.0, gt=0.0, description="logical CPUs each Ray worker asks for")
    cpu_resource: str | None = Field(None, description="custom Ray resource of the nodes the workers run on "
                                     "(infra/ray/cluster.yaml: cpu_warp); None = any node")

    EXECUTION_FIELDS: ClassVar[tuple[str, ...]] = ("workers", "cpus_per_worker", "cpu_resource")

    def store_hash(self) -> str:
        """Hash of what determines the samples (not how many, the shard size, the input limits or how the
        work runs): a store can be resumed with a larger ``n``, another shard size, other limits (inputs
        rejected earlier stay rejected) or another number of workers."""
        dump = self.model_copy(update={"n": None, "shard_size": 64, "max_pixels": None,
                                       "min_side": 8}).model_dump(mode="json")
        for name in self.EXECUTION_FIELDS:  # absent from stores written before they existed: same hash
            dump.pop(name, None)
        return digest_json(dump, 16, salt=type(self).__name__)


def procedural_seed(base_seed: int, index: int) -> int:
    """Scene seed of item ``index`` (:func:`booster.runtime.seeds.stable_seed`): well-mixed, so base seeds 0
    and 1 give unrelated scenes."""
    return stable_seed(base_seed, index, "procedural-scene") >> 1  # 63 bits: fits an int64 column


def procedural_id(base_seed: int, index: int) -> str:
    return f"procedural/s{base_seed}-{index:06d}"


def procedural_sample(cfg: IngestConfig, index: int) -> StereoSample:
    s = render_scene(procedural_seed(cfg.seed, index), cfg.procedural)
    s.provenance.update({"base_seed": cfg.seed, "index": index})
    return s


def procedural_items(cfg: IngestConfig) -> list[tuple[str, Callable[[], StereoSample]]]:
    if cfg.n is None:
        raise UserError("procedural ingest needs a sample count (--n N)")
    return [(procedural_id(cfg.seed, i), (lambda i=i: procedural_sample(cfg, i))) for i in range(cfg.n)]


def source_items(cfg: IngestConfig) -> list[tuple[str, Callable[[], StereoSample]]]:
    from booster.data.sources import get_source

    src = get_source(cfg.source)
    records = src.list(cfg.root, **cfg.options)
    if cfg.n is not None:
        records = records[: cfg.n]
    return [(r.id, (lambda r=r: src.load(r))) for r in records]


def item_specs(cfg: IngestConfig) -> list[tuple[str, str]]:
    """The driver's listing for the Ray path: (id, JSON description) per item, in id order. A source's
    item is its PairRecord (file paths, no pixels), a procedural one its index."""
    if cfg.source == PROCEDURAL:
        if cfg.n is None:
            raise UserError("procedural ingest needs a sample count (--n N)")
        return [(procedural_id(cfg.seed, i), json.dumps({"index": i})) for i in range(cfg.n)]
    from booster.data.sources import get_source

    records = get_source(cfg.source).list(cfg.root, **cfg.options)
    if cfg.n is not None:
        records = records[: cfg.n]
    return [(r.id, json.dumps({"record": r.to_dict()})) for r in records]


def reject_reason(err: BaseException) -> str:
    """One line for a sample that could not be stored: the error's first line (with the type's name
    when it is not a data error)."""
    msg = str(err).strip().splitlines()
    reason = msg[0] if msg else ""
    if not isinstance(err, (DataError, ValueError, OSError)):
        reason = f"{type(err).__name__}: {reason}"
    return reason or type(err).__name__


def checked_sample(load: Callable[[], StereoSample], item_id: str, min_side: int) -> StereoSample:
    """The loaded sample under ``item_id``; DataError when it is smaller than ``min_side`` on a side.
    (Shapes, dtypes and sizes are validated when it is encoded.)"""
    sample = load()
    if sample.id != item_id:
        sample = dataclasses.replace(sample, id=item_id)
    h, w = np.shape(sample.left)[:2]
    if min(h, w) < min_side:
        raise DataError(f"too small: {h}x{w} px, need at least {min_side} px on each side (min_side)")
    return sample


def ingest_items(items: Iterable[tuple[str, Callable[[], StereoSample]]], out: str, config_hash: str,
                 shard_size: int = 64, resume: bool = False, progress: bool = True,
                 max_pixels: int | None = None, min_side: int = 1) -> Manifest:
    """Load each (id, loader) not already done into the store at ``out``, in this process; failures
    become rejects.

    ``out`` is a local folder or an ``s3://`` / ``gs://`` URI (checked writable before anything is loaded).
    ``max_pixels``: images whose header claims more pixels are refused before decoding (None: the
    :mod:`booster.io.limits` default); ``min_side``: samples smaller than this on either side are rejected.
    """
    from tqdm.auto import tqdm

    items = list(items)
    with StoreWriter(out, config_hash, shard_size=shard_size, resume=resume) as writer, pixel_limit(max_pixels):
        todo = [(i, f) for i, f in items if i not in writer.done_ids]
        for item_id, load in tqdm(todo, desc=f"ingest -> {storage.basename(out)}", unit="sample", disable=not progress):
            try:
                writer.add(checked_sample(load, item_id, min_side))  # validates: shapes, dtypes, sizes
            except Exception as err:  # noqa: BLE001 - a bad sample must not stop the ingest; the reason is kept
                writer.reject(item_id, reject_reason(err))
        return writer.close()


class IngestWorker:
    """A Ray Data actor: a batch of (id, spec) items -> at most one complete shard of the good ones, written
    by this worker, and a reject row per bad one.

    Output rows (one per shard, one per reject): ``kind`` (``shard`` / ``reject``), ``name`` (the shard's
    name, or the input id), ``rows``, ``sha256``, ``size_bytes``, ``ids`` and ``sources`` (JSON lists),
    ``reason``, and ``t_start`` / ``t_end`` (epoch seconds) of the call. Plain Python: the Ray path's only
    per-item code, testable without Ray."""

    def __init__(self, cfg_json: str, out_dir: str, store_hash: str):
        self.cfg = IngestConfig.model_validate_json(cfg_json)
        self.out_dir, self.store_hash = out_dir, store_hash
        self.src = None
        if self.cfg.source != PROCEDURAL:
            from booster.data.sources import get_source

            self.src = get_source(self.cfg.source)

    def _loader(self, spec: dict) -> Callable[[], StereoSample]:
        if self.src is None:
            return lambda: procedural_sample(self.cfg, int(spec["index"]))
        from booster.data.sources.base import PairRecord

        record = PairRecord.from_dict(spec["record"])
        return lambda: self.src.load(record)

    def __call__(self, batch: dict) -> dict:
        from booster.data.schema import encode_sample
        from booster.data.shard_sink import shard_results

        t_start = time.time()  # wall clock: comparable between the processes of one machine
        rows, rejects = [], []
        with pixel_limit(self.cfg.max_pixels):
            for item_id, spec in zip(batch["id"], batch["spec"]):
                item_id = str(item_id)
                try:
                    sample = checked_sample(self._loader(json.loads(str(spec))), item_id, self.cfg.min_side)
                    rows.append(encode_sample(sample))  # validates: shapes, dtypes, left/right and disparity sizes
                except Exception as err:  # noqa: BLE001 - a bad sample must not stop the ingest; the reason is kept
                    rejects.append((item_id, reject_reason(err)))
        out = shard_results(self.out_dir, rows, self.store_hash, rejects)  # the shard whole or absent
        out["t_start"] = np.full(len(out["kind"]), t_start)
        out["t_end"] = np.full(len(out["kind"]), time.time())
        return out


def batch_rows(n_todo: int, workers: int, shard_size: int) -> int:
    """Items per worker call (= at most one shard): ``shard_size``, smaller when there are too few items to
    give every worker at least two calls (so a short ingest still spreads over the workers)."""
    return max(1, min(shard_size, -(-n_todo // (2 * max(1, workers)))))


def ingest_ray(cfg: IngestConfig, out: str, resume: bool = False, progress: bool = True,
               fail_after: int | None = None, stats: dict | None = None) -> Manifest:
    """:func:`ingest` on ``cfg.workers`` Ray workers (see the module docstring). Joins or starts Ray
    (:func:`booster.runtime.ray_session.ensure_ray`). ``fail_after``: raise after that many items were
    stored or rejected (crash tests). ``stats``: filled with n, wall_s, first_result_s, steady_rate
    (samples/s after the first result) and work_s (from the first worker call's start to the last one's end:
    the ingest without the workers' start-up)."""
    import ray
    from tqdm.auto import tqdm

    from booster.data.manifest import MANIFEST_NAME
    from booster.data.shard_sink import ManifestAssembler
    from booster.data.store_writer import open_store_folder
    from booster.runtime.ray_session import data_context, ensure_ray

    if cfg.workers < 1:
        raise UserError(f"ingest_ray needs workers >= 1, got {cfg.workers} (0 = ingest in this process)")
    specs = item_specs(cfg)
    if not specs:
        raise DataError(f"{cfg.source}: no samples found under {cfg.root}")
    loc = open_store_folder(out)
    if storage.exists(storage.join(loc, MANIFEST_NAME)) and not resume:
        raise DataError(f"{loc} already holds a store; resume it (resume=True / --resume) or pick an empty directory")
    ensure_ray()
    if cfg.cpu_resource and ray.cluster_resources().get(cfg.cpu_resource, 0) <= 0:
        print(f"warning: cpu_resource: no node of this Ray cluster provides '{cfg.cpu_resource}' yet; the ingest "
              f"workers wait until one does (start workers with --resources='{{\"{cfg.cpu_resource}\": 1}}' "
              "or unset cpu_resource)")
    store_hash = cfg.store_hash()
    asm = ManifestAssembler(loc, store_hash)
    done = asm.done_ids
    todo = [{"id": i, "spec": s} for i, s in specs if i not in done]
    t0, n, t_first, n_first, spans = time.perf_counter(), 0, None, 0, []
    if todo:
        bs = batch_rows(len(todo), cfg.workers, cfg.shard_size)
        at = {"resources": {cfg.cpu_resource: _MARKER}} if cfg.cpu_resource else {}
        with data_context(preserve_order=False, enable_progress_bars=False):
            ds = ray.data.from_items(todo, override_num_blocks=-(-len(todo) // bs))
            ds = ds.map_batches(IngestWorker, batch_size=bs, compute=ray.data.ActorPoolStrategy(size=cfg.workers),
                                num_cpus=cfg.cpus_per_worker,
                                fn_constructor_kwargs={"cfg_json": cfg.model_dump_json(), "out_dir": loc,
                                                       "store_hash": store_hash}, **at)
            bar = tqdm(total=len(todo), unit="sample", desc=f"ingest -> {storage.basename(loc)}",
                       disable=not progress)
            try:
                for res in ds.iter_batches(batch_size=None, batch_format="numpy", prefetch_batches=1):
                    k = asm.add_results(res)
                    if len(res["kind"]):
                        spans.append((float(np.min(res["t_start"])), float(np.max(res["t_end"]))))
                    if t_first is None:
                        t_first, n_first = time.perf_counter(), k
                    n += k
                    bar.update(k)
                    asm.merge()
                    if fail_after is not None and n >= fail_after:
                        raise RuntimeError(f"fail_after={fail_after}: simulated crash")
            finally:
                asm.merge(force=True)  # whatever was written is listed, also when the ingest fails
                bar.close()
    t_end = time.perf_counter()
    if stats is not None:
        steady = ((n - n_first) / max(t_end - t_first, 1e-9) if t_first is not None and n > n_first
                  else n / max(t_end - t0, 1e-9))
        work = max(e for _, e in spans) - min(b for b, _ in spans) if spans else 0.0
        stats.update(n=n, wall_s=t_end - t0, first_result_s=(t_first or t_end) - t0, steady_rate=steady, work_s=work)
    return asm.close()


def ingest(cfg: IngestConfig, out: str, resume: bool = False, progress: bool = True) -> Manifest:
    """Build (or resume) the store at ``out`` from ``cfg.source``: in this process (``cfg.workers == 0``) or
    on ``cfg.workers`` Ray workers. Returns the final manifest."""
    if cfg.workers > 0:
        return ingest_ray(cfg, out, resume=resume, progress=progress)
    items = procedural_items(cfg) if cfg.source == PROCEDURAL else source_items(cfg)
    if not items:
        raise DataError(f"{cfg.source}: no samples found under {cfg.root}")
    return ingest_items(items, out, cfg.store_hash(), cfg.shard_size, resume=resume, progress=progress,
                        max_pixels=cfg.max_pixels, min_side=cfg.min_side)
