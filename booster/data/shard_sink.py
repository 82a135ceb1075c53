"""Shards written by many workers at once, and the manifest assembled from what they return.

A worker turns a batch of encoded rows into one complete shard with :func:`write_named_shard`:

* the name is derived from the store hash and the shard's ids, ``shard-<store8>-<ids16>.parquet``, so
  writers never coordinate, two jobs on disjoint inputs never collide, and a retried task (same rows)
  writes the same name with the same bytes;
* the Parquet file is written to a hidden temporary name (``.shard-….tmp-<uuid>``), its sha256 taken
  from the bytes as they are written (no re-read, no second copy in memory), and renamed: a crash of the
  writer leaves only a hidden temp file, never a half shard that looks whole;
* with ``sync=False`` (the Ray workers) the writer does not wait for the disk. Durability is a group
  commit: before :meth:`ManifestAssembler.merge` lists a shard, it fsyncs the file and the folder. A shard
  is listed only once its bytes are on disk; one that is renamed but not listed may be torn by a power
  loss, so adopting it on resume checks every page's CRC, not only its schema.

The driver keeps a :class:`ManifestAssembler`: it opens (or resumes) the store, knows the ids already
done, takes the :class:`~booster.data.manifest.ShardInfo` and rejects the writers return, and merges
them into ``manifest.json`` under an exclusive lock (``.manifest.lock``, ``fcntl.flock``) with an atomic
replace. Merging is a union by shard name, so concurrent jobs writing into one store (each with its own
assembler) keep each other's entries.

Resume trusts a listed shard by its manifest entry: the file must exist with the recorded size; its
bytes are not re-hashed (``booster info --verify`` checks every byte against the recorded sha256).
Only its ``id`` column is read, to know which inputs are done. A renamed shard that never reached the
manifest (a kill between rename and merge) is adopted after checking its schema and hashing it.
"""

from __future__ import annotations

import re
import time
import uuid
import warnings
from collections import Counter
from pathlib import Path

import pyarrow as pa
import pyarrow.parquet as pq

from booster.data.manifest import (
    MANIFEST_NAME,
    Manifest,
    Reject,
    ShardInfo,
    fsync_dir,
    fsync_file,
    read_manifest,
    sha256_file,
    write_manifest,
)
from booster.data.schema import SCHEMA, SCHEMA_VERSION
from booster.data.store_writer import read_ids_sources, write_table_atomically
from booster.errors import DataError
from booster.runtime.digest import digest_bytes
from booster.runtime.file_lock import locked

NAMED_SHARD_RE = re.compile(r"^shard-([0-9a-f]{8})-([0-9a-f]{16})\.parquet$")
LOCK_NAME = ".manifest.lock"
TMP_MARK = ".tmp-"
STALE_TMP_S = 900.0  # a hidden temp file older than this belongs to a dead writer (a shard takes seconds)


def named_shard(store_hash: str, ids) -> str:
    """``shard-<store8>-<ids16>.parquet``: a function of the store and of the set of ids in the shard."""
    digest = digest_bytes("\n".join(sorted(map(str, ids))).encode(), 16)
    return f"shard-{store_hash[:8]}-{digest}.parquet"


def write_named_shard(out_dir: str | Path, rows: list[dict], store_hash: str,
                      row_group_size: int = 1, sync: bool = True) -> ShardInfo:
    """Write encoded rows (:data:`~booster.data.schema.SCHEMA`) as one complete shard; returns its entry.

    The rows are written in the order given. Temp name + rename, with the fsyncs when ``sync`` (else the
    assembler's merge does them, see the module docstring); the sha256 is that of the bytes written.
    Raises DataError for no rows or rows that do not fit the schema.
    """
    if not rows:
        raise DataError("write_named_shard: no rows to write")
    out_dir = Path(out_dir)
    name = named_shard(store_hash, (r["id"] for r in rows))
    try:
        table = pa.Table.from_pylist(rows, schema=SCHEMA)
    except (pa.ArrowException, TypeError, ValueError) as err:
        raise DataError(f"shard {name}: rows do not fit the store schema ({err})") from None
    tmp = out_dir / f".{name}{TMP_MARK}{uuid.uuid4().hex[:12]}"
    sha, size = write_table_atomically(table, tmp, out_dir / name, row_group_size, sync=sync)
    return ShardInfo(name=name, rows=len(rows), sha256=sha, size_bytes=size)


class ManifestAssembler:
    """The driver's view of a store that workers write into (see the module docstring).

    ``store_hash`` must match an existing manifest's ``config_hash`` (DataError otherwise).
    :attr:`done_ids` are the ids stored in listed or adopted shards, plus rejected ids. :meth:`add_shard`
    and :meth:`reject` record what writers returned; :meth:`merge` writes the manifest, unless forced at
    most every ``min_interval_s`` seconds and every 20x the time the last merge took (a 600k-image
    manifest of ~10k shards takes tens of ms to rewrite, so merging stays a few % of the driver's time);
    :meth:`close` merges and marks the store complete.

    ``verify=True`` re-hashes every listed shard on open and drops the ones whose bytes differ from
    their entry (their samples are redone): the full check, at the cost of reading the whole store.
    """

    def __init__(self, out_dir: str | Path, store_hash: str, min_interval_s: float = 0.25, verify: bool = False):
        self.out_dir = Path(out_dir)
        self.store_hash = store_hash
        self.min_interval_s = float(min_interval_s)
        self.verify = bool(verify)
        if self.out_dir.exists() and not self.out_dir.is_dir():
            raise DataError(f"--out {self.out_dir} exists and is not a directory")
        self.out_dir.mkdir(parents=True, exist_ok=True)
        self._new_shards: list[ShardInfo] = []
        self._new_sources: Counter = Counter()
        self._new_rejects: dict[str, str] = {}
        self._pending = False
        self._last_merge = -1e9
        self._merge_cost = 0.0
        self.stored_ids: set[str] = set()
        self.rejected_ids: set[str] = set()
        with locked(self.out_dir / LOCK_NAME):
            self._open()

    # ------------------------------------------------------------ open / resume
    def _open(self) -> None:
        now = time.time()
        for p in self.out_dir.iterdir():  # temp files of dead writers (live ones are younger)
            if p.name.startswith(".") and TMP_MARK in p.name:
                try:
                    if now - p.stat().st_mtime > STALE_TMP_S:
                        p.unlink()
                except FileNotFoundError:
                    pass
        old = read_manifest(self.out_dir) if (self.out_dir / MANIFEST_NAME).exists() else None
        if old is not None and old.config_hash != self.store_hash:
            raise DataError(f"{self.out_dir} was written with config hash {old.config_hash}, this run has "
                            f"{self.store_hash}; use the same settings to resume, or a new --out directory")
        kept: list[ShardInfo] = []
        sources: Counter = Counter(old.source_counts if old else {})
        listed = {s.name: s for s in old.shards} if old else {}
        for info in listed.values():  # trusted by the entry: present with the recorded size
            path = self.out_dir / info.name
            try:
                ok = path.stat().st_size == info.size_bytes and (not self.verify or sha256_file(path) == info.sha256)
                ids = read_ids_sources(path)[0] if ok else []
            except (OSError, pa.ArrowException):
                ok = False
            if not ok:
                what = "size or sha256" if self.verify else "size"
                warnings.warn(f"resume: {info.name} is missing or not of its recorded {what}; "
                              "its samples will be redone",
                              stacklevel=3)
                continue
            kept.append(info)
            self.stored_ids.update(ids)
        if old is not None and len(kept) != len(listed):
            sources = Counter()  # recount from the shards that remain
            for info in kept:
                sources.update(read_ids_sources(self.out_dir / info.name)[1])
        for path in sorted(self.out_dir.glob("shard-*.parquet")):  # renamed, never listed: adopt
            if path.name in listed or not NAMED_SHARD_RE.match(path.name):
                continue
            try:
                ids, srcs = read_ids_sources(path)
                if pq.read_schema(path).remove_metadata() != SCHEMA.remove_metadata() or self.stored_ids & set(ids):
                    raise DataError("foreign or overlapping shard")
                if named_shard(self.store_hash, ids) != path.name:
                    raise DataError("its name does not match its ids and this store's hash")
                pq.read_table(path, page_checksum_verification=True)  # never fsynced: may be torn
            except (DataError, OSError, pa.ArrowException) as err:
                warnings.warn(f"resume: leaving {path.name} out of the manifest ({err})", stacklevel=3)
                continue
            kept.append(ShardInfo(name=path.name, rows=len(ids), sha256=sha256_file(path),
                                  size_bytes=path.stat().st_size))
            self.stored_ids.update(ids)
            sources.update(srcs)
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

    def merge(self, force: bool = False, complete: bool = False) -> Manifest:
        """Merge what was added since the last merge into ``manifest.json`` (locked, atomic replace).

        Group commit: the new shards' files and the folder are fsynced first, so the manifest never lists
        a shard whose bytes a power loss could still take (writers with ``sync=False`` did not wait)."""
        wait = max(self.min_interval_s, 20 * self._merge_cost)
        if not force and not complete and (not self._pending or time.monotonic() - self._last_merge < wait):
            return self.manifest
        t0 = time.monotonic()
        for info in self._new_shards:
            try:
                fsync_file(self.out_dir / info.name)
            except FileNotFoundError:
                raise DataError(f"{self.out_dir}: shard {info.name}, reported written by a worker, is not there "
                                "(is the store on storage every node sees?); rerun the same command to redo "
                                "its samples") from None
        if self._new_shards:
            fsync_dir(self.out_dir)
        with locked(self.out_dir / LOCK_NAME):
            cur = read_manifest(self.out_dir) if (self.out_dir / MANIFEST_NAME).exists() else self.manifest
            if cur.config_hash != self.store_hash:
                raise DataError(f"{self.out_dir}: manifest config hash changed to {cur.config_hash} during the job")
            shards = {s.name: s for s in cur.shards}
            counts = Counter(cur.source_counts)
            added = [s for s in self._new_shards if s.name not in shards]
            if len(added) == len(self._new_shards):
                counts.update(self._new_sources)
            else:  # another assembler listed some of ours already (it adopted them): count per shard
                for s in added:
                    counts.update(read_ids_sources(self.out_dir / s.name)[1])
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
