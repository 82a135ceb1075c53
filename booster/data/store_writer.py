"""Write a stereo store: Parquet shards (temp name, then rename) plus an atomically replaced manifest."""

from __future__ import annotations

import hashlib
import os
import re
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
    read_manifest,
    sha256_file,
    write_manifest,
)
from booster.data.sample import StereoSample
from booster.data.schema import COMPRESSION, SCHEMA, SCHEMA_VERSION, check_row, encode_sample
from booster.errors import DataError

SHARD_RE = re.compile(r"^shard-(\d{5,})\.parquet$")
TMP_SUFFIX = ".tmp"


def shard_name(index: int) -> str:
    return f"shard-{index:05d}.parquet"


class _HashingWriter:
    """A write-only file object for ``pq.write_table``: each chunk goes to the file and into a sha256, so a
    shard's checksum costs no second copy of its bytes in memory and no re-read."""

    def __init__(self, raw):
        self.raw, self.sha, self.size, self.closed = raw, hashlib.sha256(), 0, False

    def write(self, data) -> int:
        self.sha.update(data)
        self.size += len(data)
        return self.raw.write(data)

    def tell(self) -> int:
        return self.size

    def flush(self) -> None:
        self.raw.flush()

    def writable(self) -> bool:
        return True

    def readable(self) -> bool:
        return False

    def seekable(self) -> bool:
        return False

    def close(self) -> None:  # the caller closes the real file after its fsync
        self.closed = True


def write_table_atomically(table: pa.Table, tmp: Path, path: Path, row_group_size: int,
                           sync: bool = True) -> tuple[str, int]:
    """Write ``table`` as Parquet to ``tmp`` and rename it to ``path``: a crash of the process leaves only
    ``tmp``, never a partial file under ``path``. Returns (sha256 hex, size in bytes) of the bytes written,
    hashed as they are written.

    ``sync=True`` also fsyncs the file before the rename and the folder after it, so the shard survives a
    power loss. ``sync=False`` leaves that to whoever lists the file in a manifest (group commit, see
    :meth:`booster.data.shard_sink.ManifestAssembler.merge`): the kernel writes the pages back while the
    worker goes on computing, instead of the worker waiting on the disk for each shard."""
    with open(tmp, "wb", buffering=0) as raw:
        out = _HashingWriter(raw)
        pq.write_table(
            table, out, row_group_size=max(1, int(row_group_size)), compression=COMPRESSION,
            use_dictionary=["source"], write_page_checksum=True, write_statistics=["id", "source", "height", "width"],
        )
        if sync:
            os.fsync(raw.fileno())
    os.replace(tmp, path)
    if sync:
        fsync_dir(path.parent)
    return out.sha.hexdigest(), out.size


def write_shard(path: Path, rows: list[dict], row_group_size: int) -> tuple[str, int]:
    """Write rows to ``path`` via ``path.tmp``, durably (see :func:`write_table_atomically`); returns
    (sha256, size)."""
    table = pa.Table.from_pylist(rows, schema=SCHEMA)
    return write_table_atomically(table, path.with_name(path.name + TMP_SUFFIX), path, row_group_size)


def read_ids_sources(path: Path) -> tuple[list[str], list[str]]:
    """The ``id`` and ``source`` columns of one shard (the only columns a resume reads)."""
    t = pq.read_table(path, columns=["id", "source"])
    return t.column("id").to_pylist(), t.column("source").to_pylist()


class StoreWriter:
    """Append samples to a store directory, ``shard_size`` rows per shard.

    ``resume=True`` reopens an existing store written with the same ``config_hash``: complete shards
    (listed in the manifest and matching their checksum, or renamed but not yet listed) are kept,
    temp files are removed, :attr:`done_ids` lists what need not be redone, numbering continues.

    ``row_group_size`` (rows per Parquet row group) defaults to 1: a random read then decodes one
    sample's pages only (0.7 ms of Arrow work at 256x512 against 4.7 ms for 8-row groups, measured).
    """

    def __init__(self, out_dir: str | Path, config_hash: str, shard_size: int = 64, resume: bool = False,
                 row_group_size: int = 1):
        if shard_size < 1:
            raise DataError(f"shard_size must be >= 1, got {shard_size}")
        self.out_dir = Path(out_dir)
        self.shard_size = int(shard_size)
        self.row_group_size = max(1, min(int(row_group_size), self.shard_size))
        self._buffer: list[dict] = []
        self._buffer_ids: set[str] = set()
        self._closed = False
        if self.out_dir.exists() and not self.out_dir.is_dir():
            raise DataError(f"--out {self.out_dir} exists and is not a directory")
        self.out_dir.mkdir(parents=True, exist_ok=True)
        existing = (self.out_dir / MANIFEST_NAME).exists() or any(self._shard_files())
        if existing and not resume:
            raise DataError(f"{self.out_dir} already holds a store; "
                            "resume it (resume=True / --resume) or pick an empty directory")
        self.manifest = Manifest(config_hash=config_hash)
        self._stored_ids: set[str] = set()
        self._sources: Counter = Counter()
        self._next_index = 0
        if existing:
            self._resume(config_hash)
        self._rejected = {r.id: r.reason for r in self.manifest.rejected}

    # ------------------------------------------------------------ resume
    def _shard_files(self):
        return sorted(p for p in self.out_dir.iterdir() if SHARD_RE.match(p.name))

    def _resume(self, config_hash: str) -> None:
        for tmp in self.out_dir.glob(f"*{TMP_SUFFIX}"):
            tmp.unlink()
        old: Manifest | None = None
        if (self.out_dir / MANIFEST_NAME).exists():
            old = read_manifest(self.out_dir)
            if old.config_hash != config_hash:
                raise DataError(
                    f"{self.out_dir} was written with config hash {old.config_hash}, this run has {config_hash}; "
                    "use the same settings to resume, or a new --out directory"
                )
        kept: list[ShardInfo] = []
        listed = {s.name: s for s in old.shards} if old else {}
        for path in self._shard_files():
            info = listed.get(path.name)
            try:
                if info is not None:
                    if path.stat().st_size != info.size_bytes or sha256_file(path) != info.sha256:
                        raise DataError("checksum mismatch")
                    ids, sources = read_ids_sources(path)
                else:  # renamed (so complete) but the manifest update did not happen: adopt it
                    ids, sources = read_ids_sources(path)
                    foreign = pq.read_schema(path).remove_metadata() != SCHEMA.remove_metadata()
                    if foreign or self._stored_ids & set(ids):
                        raise DataError("foreign or overlapping shard")
                    info = ShardInfo(name=path.name, rows=len(ids), sha256=sha256_file(path),
                                     size_bytes=path.stat().st_size)
            except (DataError, OSError, pa.ArrowException) as err:
                warnings.warn(f"resume: dropping {path.name} ({err}); its samples will be redone", stacklevel=3)
                path.unlink()
                continue
            kept.append(info)
            self._stored_ids.update(ids)
            self._sources.update(sources)
        self.manifest = Manifest(
            schema_version=SCHEMA_VERSION, config_hash=config_hash, shards=kept,
            rejected=[r for r in (old.rejected if old else []) if r.id not in self._stored_ids],
            source_counts=dict(self._sources), complete=False,
        )
        if kept:
            self._next_index = max(int(SHARD_RE.match(s.name).group(1)) for s in kept) + 1
        write_manifest(self.out_dir, self.manifest)

    # ------------------------------------------------------------ public
    @property
    def done_ids(self) -> set[str]:
        """Ids already in complete shards, plus rejected ids (neither needs redoing on resume)."""
        return self._stored_ids | set(self._rejected)

    @property
    def rows_written(self) -> int:
        return len(self._stored_ids) + len(self._buffer)

    def add(self, sample: StereoSample) -> None:
        """Encode and buffer a sample; a full buffer becomes a shard. DataError for invalid/duplicate."""
        self._check_open()
        self._check_new(sample.id)
        self._append(encode_sample(sample))

    def add_encoded(self, row: dict) -> None:
        """Buffer a row that :func:`~booster.data.schema.encode_sample` made elsewhere (a Ray worker), so
        that the single writer only writes. The row is checked (columns, types, byte sizes) but not
        decoded; DataError for a malformed or duplicate row, and nothing is buffered then."""
        self._check_open()
        check_row(row)
        self._check_new(row["id"])
        self._append(dict(row))

    def _check_new(self, sid: str) -> None:
        if sid in self._stored_ids or sid in self._buffer_ids:
            raise DataError(f"duplicate sample id '{sid}' in store {self.out_dir}")

    def _append(self, row: dict) -> None:
        self._buffer.append(row)
        self._buffer_ids.add(row["id"])
        self._rejected.pop(row["id"], None)
        if len(self._buffer) >= self.shard_size:
            self.flush()

    def reject(self, input_id: str, reason: str) -> None:
        """Record an input that could not be stored, with the reason (kept in the manifest)."""
        self._check_open()
        self._rejected[str(input_id)] = " ".join(str(reason).split())

    def flush(self) -> None:
        """Write the buffered rows (if any) as the next shard and update the manifest."""
        if self._buffer:
            name = shard_name(self._next_index)
            path = self.out_dir / name
            sha, size = write_shard(path, self._buffer, self.row_group_size)
            info = ShardInfo(name=name, rows=len(self._buffer), sha256=sha, size_bytes=size)
            self.manifest.shards.append(info)
            self._sources.update(r["source"] for r in self._buffer)
            self._stored_ids |= self._buffer_ids
            self._buffer, self._buffer_ids = [], set()
            self._next_index += 1
        self._write_manifest()

    def close(self) -> Manifest:
        """Flush the last partial shard, mark the manifest complete and return it."""
        if not self._closed:
            self.flush()
            self.manifest.complete = True
            self._write_manifest()
            self._closed = True
        return self.manifest

    def _write_manifest(self) -> None:
        self.manifest.rejected = [Reject(id=k, reason=v) for k, v in self._rejected.items()]
        self.manifest.source_counts = dict(sorted(self._sources.items()))
        write_manifest(self.out_dir, self.manifest)

    def _check_open(self) -> None:
        if self._closed:
            raise DataError(f"StoreWriter for {self.out_dir} is closed")

    def __enter__(self) -> "StoreWriter":
        return self

    def __exit__(self, exc_type, exc, tb) -> None:
        if exc_type is None:
            self.close()
        elif not self._closed:
            # the buffered samples are whole: keep them, but leave the store marked incomplete
            self._closed = True
            try:
                self.flush()
            except Exception:  # noqa: BLE001 - do not mask the original error (e.g. a full disk fails twice)
                pass
