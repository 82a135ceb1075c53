"""Shards written by many workers at once, and the manifest assembled from what they return.

A worker turns a batch of encoded rows into one complete shard with :func:`write_named_shard`:

* the name is ``shard-<store8>-<ids16>-<attempt12>.parquet``: the store hash, a digest of the shard's ids
  and a random attempt id. Writers never coordinate, and no two attempts (a retried task, a rerun, another
  job) ever write the same name, so an object is written once and never replaced under a reader;
* the Parquet bytes are streamed through ``booster.storage.open_output`` and hashed as they are written (no
  re-read, no second copy in memory): the object appears whole when the write completes, or not at all (a
  crash leaves no object on an object store, only a hidden temp file on a local disk).

The driver keeps a :class:`ManifestAssembler`: it opens (or resumes) the store, knows the ids already done,
takes the :class:`~booster.data.manifest.ShardInfo` and rejects the writers return, and merges them into
``manifest.json``: read, union by shard name, write, under the store's merge lock ``.manifest.lock``
(:func:`booster.storage.lock.locked`: a ``flock`` on a local disk, a ``storage.Lease`` made by conditional
create on an object store). Concurrent jobs writing
disjoint inputs into one store (each with its own assembler) keep each other's entries.

A shard is part of the store once a manifest lists it; readers and resume trust only the manifest. Resume
reads the manifest, then the ``id`` column of each listed shard (to know which inputs are done), checking it
has its recorded size; bytes are not re-hashed (``verify=True``, or ``booster info --verify``, does). A shard
that was written but never listed (a writer killed between its shard and the merge) is an orphan: never read
as data, never adopted, its samples redone; ``booster info`` reports orphans.
"""

from __future__ import annotations

import json
import re
import time
import uuid
import warnings
from collections import Counter
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq

from booster import storage
from booster.data.manifest import (
    MANIFEST_NAME,
    Manifest,
    Reject,
    ShardInfo,
    read_manifest,
    sha256_file,
    write_manifest,
)
from booster.data.schema import SCHEMA, SCHEMA_VERSION
from booster.data.store_writer import open_store_folder, read_ids_sources, remove_dead_temps, write_table_once
from booster.errors import DataError
from booster.runtime.digest import digest_bytes
from booster.runtime.file_lock import locked

NAMED_SHARD_RE = re.compile(r"^shard-([0-9a-f]{8})-([0-9a-f]{16})(?:-([0-9a-f]{12}))?\.parquet$")
MERGE_LOCK = ".manifest.lock"  # local: the flock file; object store: the folder of the merge lease
STALE_TMP_S = 900.0  # a hidden temp file older than this belongs to a dead writer (a shard takes seconds)
OPEN_THREADS = 16  # listed shards whose id columns a resume reads at once (object stores: one request each)


def named_shard(store_hash: str, ids) -> str:
    """``shard-<store8>-<ids16>``: a function of the store and of the set of ids in the shard (the stem of
    every attempt's name, see :func:`attempt_name`)."""
    digest = digest_bytes("\n".join(sorted(map(str, ids))).encode(), 16)
    return f"shard-{store_hash[:8]}-{digest}.parquet"


def attempt_name(store_hash: str, ids) -> str:
    """``shard-<store8>-<ids16>-<attempt12>.parquet``: :func:`named_shard` plus a random attempt id."""
    return named_shard(store_hash, ids).replace(".parquet", f"-{uuid.uuid4().hex[:12]}.parquet")


def write_named_shard(out_dir, rows: list[dict], store_hash: str, row_group_size: int = 1) -> ShardInfo:
    """Write encoded rows (:data:`~booster.data.schema.SCHEMA`) as one complete shard under a fresh attempt
    name; returns its entry (sha256 of the bytes written). The rows are written in the order given.
    Raises DataError for no rows or rows that do not fit the schema."""
    if not rows:
        raise DataError("write_named_shard: no rows to write")
    name = attempt_name(store_hash, (r["id"] for r in rows))
    try:
        table = pa.Table.from_pylist(rows, schema=SCHEMA)
    except (pa.ArrowException, TypeError, ValueError) as err:
        raise DataError(f"shard {name}: rows do not fit the store schema ({err})") from None
    sha, size = write_table_once(table, storage.join(storage.normalize(str(out_dir)), name), row_group_size)
    return ShardInfo(name=name, rows=len(rows), sha256=sha, size_bytes=size)


def shard_results(out_dir, rows: list[dict], store_hash: str, rejects=()) -> dict:
    """A writer's return to :meth:`ManifestAssembler.add_results`: ``rows`` (encoded; none is fine) written as one
    complete shard (:func:`write_named_shard`) and one result row for it, plus one result row per
    ``(input id, reason)`` in ``rejects``. Columns: ``kind``, ``name``, ``rows``, ``sha256``, ``size_bytes``,
    ``ids`` and ``sources`` (JSON lists), ``reason``, as numpy arrays (a Ray Data batch)."""
    res: dict[str, list] = {k: [] for k in ("kind", "name", "rows", "sha256", "size_bytes", "ids", "sources",
                                            "reason")}

    def emit(kind, name, n=0, sha="", size=0, ids="[]", sources="[]", reason=""):
        for k, v in zip(res, (kind, name, n, sha, size, ids, sources, reason)):
            res[k].append(v)

    for input_id, reason in rejects:
        emit("reject", str(input_id), reason=str(reason))
    if rows:
        info = write_named_shard(out_dir, rows, store_hash)  # whole or absent
        emit("shard", info.name, info.rows, info.sha256, info.size_bytes, json.dumps([r["id"] for r in rows]),
             json.dumps([r["source"] for r in rows]))
    return {k: np.array(v, dtype=np.int64 if k in ("rows", "size_bytes") else object) for k, v in res.items()}


class ManifestAssembler:
    """The driver's view of a store that workers write into (see the module docstring).

    ``store_hash`` must match an existing manifest's ``config_hash`` (DataError otherwise).
    :attr:`done_ids` are the ids stored in listed shards, plus rejected ids. :meth:`add_shard` and
    :meth:`reject` record what writers returned; :meth:`merge` writes the manifest, unless forced at most
    every ``min_interval_s`` seconds and every 20x the time the last merge took (a 600k-image manifest of
    ~10k shards takes tens of ms to rewrite, so merging stays a few % of the driver's time); :meth:`close`
    merges and marks the store complete.

    ``verify=True`` re-hashes every listed shard on open and drops the ones whose bytes differ from
    their entry (their samples are redone): the full check, at the cost of reading the whole store.
    """

    def __init__(self, out_dir, store_hash: str, min_interval_s: float = 0.25, verify: bool = False):
        self.out_dir = open_store_folder(out_dir)
        self.store_hash = store_hash
        self.min_interval_s = float(min_interval_s)
        self.verify = bool(verify)
        self._new_shards: list[ShardInfo] = []
        self._new_sources: Counter = Counter()
        self._new_rejects: dict[str, str] = {}
        self._pending = False
        self._last_merge = -1e9
        self._merge_cost = 0.0
        self.stored_ids: set[str] = set()
        self.rejected_ids: set[str] = set()
        with self._lease():
            self._open()

    def _lease(self):
        return locked(storage.join(self.out_dir, MERGE_LOCK))

    def _loc(self, name: str) -> str:
        return storage.join(self.out_dir, name)

    # ------------------------------------------------------------ open / resume
    def _check_listed(self, info: ShardInfo) -> tuple[list[str], list[str]] | None:
        """(ids, sources) of a listed shard that is present with its recorded size (and sha256 when verifying),
        else None."""
        loc = self._loc(info.name)
        try:
            if self.verify and sha256_file(loc) != info.sha256:
                return None
            with storage.open_input(loc) as f:  # one open for the size and the ids
                if f.size() != info.size_bytes:
                    return None
                t = pq.read_table(f, columns=["id", "source"])
            return t.column("id").to_pylist(), t.column("source").to_pylist()
        except (OSError, pa.ArrowException, DataError):
            return None

    def _open(self) -> None:
        remove_dead_temps(self.out_dir, STALE_TMP_S)  # live writers' temps are younger
        old = read_manifest(self.out_dir) if storage.exists(self._loc(MANIFEST_NAME)) else None
        if old is not None and old.config_hash != self.store_hash:
            raise DataError(f"{self.out_dir} was written with config hash {old.config_hash}, this run has "
                            f"{self.store_hash}; use the same settings to resume, or a new --out directory")
        kept: list[ShardInfo] = []
        sources: Counter = Counter()
        listed = old.shards if old else []
        with ThreadPoolExecutor(max_workers=OPEN_THREADS) as pool:
            checked = list(pool.map(self._check_listed, listed))
        for info, got in zip(listed, checked):
            if got is None or self.stored_ids & set(got[0]):
                what = "size or sha256" if self.verify else "size"
                warnings.warn(f"resume: {info.name} is missing, not of its recorded {what}, or repeats ids; "
                              "its samples will be redone", stacklevel=3)
                continue
            kept.append(info)
            self.stored_ids.update(got[0])
            sources.update(got[1])
        rejected = [r for r in (old.rejected if old else []) if r.id not in self.stored_ids]
        self.rejected_ids = {r.id for r in rejected}
        self.manifest = Manifest(schema_version=SCHEMA_VERSION, config_hash=self.store_hash,
                                 shards=sorted(kept, key=lambda s: s.name), rejected=rejected,
                                 source_counts=dict(sorted(sources.items())), complete=False)
        write_manifest(self.out_dir, self.manifest)

    # ------------------------------------------------------------ public
    @property
    def done_ids(self) -> set[str]:
        return self.stored_ids | self.rejected_ids

    def add_shard(self, info: ShardInfo, ids: list[str], sources: list[str]) -> None:
        """A shard a writer completed (its ids and per-row sources, for the counts and done ids)."""
        dup = self.stored_ids & set(ids)
        if dup:
            raise DataError(f"shard {info.name} repeats stored ids, e.g. '{min(dup)}'")
        self._new_shards.append(info)
        self._new_sources.update(sources)
        self.stored_ids.update(ids)
        for i in ids:
            self._new_rejects.pop(i, None)
        self._pending = True

    def reject(self, input_id: str, reason: str) -> None:
        self._new_rejects[str(input_id)] = " ".join(str(reason).split())
        self.rejected_ids.add(str(input_id))
        self._pending = True

    def add_results(self, res) -> int:
        """One batch of worker results (columns ``kind`` = "shard" | "reject", ``name``, ``rows``, ``sha256``,
        ``size_bytes``, ``ids`` and ``sources`` as JSON lists, ``reason``), as returned by the Ray workers of
        ingest and generation: each shard added, each reject recorded. Returns the inputs the batch accounts for
        (a shard's rows, one per reject)."""
        n = 0
        for i in range(len(res["kind"])):
            if res["kind"][i] == "shard":
                info = ShardInfo(name=str(res["name"][i]), rows=int(res["rows"][i]), sha256=str(res["sha256"][i]),
                                 size_bytes=int(res["size_bytes"][i]))
                self.add_shard(info, json.loads(res["ids"][i]), json.loads(res["sources"][i]))
                n += info.rows
            else:
                self.reject(str(res["name"][i]), str(res["reason"][i]))
                n += 1
        return n

    def merge(self, force: bool = False, complete: bool = False) -> Manifest:
        """Merge what was added since the last merge into ``manifest.json``: under the merge lease, read the
        current manifest, add the new entries, write it (whole). Each new shard is checked to exist first, so
        the manifest never lists an object the driver cannot see."""
        wait = max(self.min_interval_s, 20 * self._merge_cost)
        if not force and not complete and (not self._pending or time.monotonic() - self._last_merge < wait):
            return self.manifest
        t0 = time.monotonic()
        for info in self._new_shards:
            if not storage.exists(self._loc(info.name)):
                raise DataError(f"{self.out_dir}: shard {info.name}, reported written by a worker, is not there "
                                "(is the store on storage every node sees?); rerun the same command to redo "
                                "its samples")
        with self._lease():
            cur = read_manifest(self.out_dir) if storage.exists(self._loc(MANIFEST_NAME)) else self.manifest
            if cur.config_hash != self.store_hash:
                raise DataError(f"{self.out_dir}: manifest config hash changed to {cur.config_hash} during the job")
            shards = {s.name: s for s in cur.shards}
            counts = Counter(cur.source_counts)
            added = [s for s in self._new_shards if s.name not in shards]
            if len(added) == len(self._new_shards):
                counts.update(self._new_sources)
            else:  # some of ours are listed already (merged before a failure): count per shard
                for s in added:
                    counts.update(read_ids_sources(self._loc(s.name))[1])
            shards.update((s.name, s) for s in added)
            rejects = {r.id: r.reason for r in cur.rejected}
            rejects.update(self._new_rejects)
            rejects = {k: v for k, v in rejects.items() if k not in self.stored_ids}
            self.manifest = Manifest(schema_version=SCHEMA_VERSION, config_hash=self.store_hash,
                                     shards=sorted(shards.values(), key=lambda s: s.name),
                                     rejected=[Reject(id=k, reason=v) for k, v in sorted(rejects.items())],
                                     source_counts=dict(sorted(counts.items())), complete=complete)
            write_manifest(self.out_dir, self.manifest)
        self._new_shards, self._new_sources, self._new_rejects = [], Counter(), {}
        self._pending, self._last_merge = False, time.monotonic()
        self._merge_cost = self._last_merge - t0
        return self.manifest

    def close(self) -> Manifest:
        """Final merge; the manifest is marked complete (this job finished normally)."""
        return self.merge(complete=True)
