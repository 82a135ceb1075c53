"""Files at a location: exists, read, write, list, remove — one set of calls for the local disk and object storage.

Writes are whole-or-absent on every filesystem:

* local: the bytes go to a hidden temporary name in the same folder (``.NAME.tmp-<uuid>``), are fsynced,
  renamed over the target (atomic on POSIX) and the folder is fsynced, so after a crash the file is either the
  old one or the new one, never a mixture, and once the call returns it survives a power loss;
* remote: one object PUT below 10 MB, a multipart upload completed on close above. An object store shows an
  object only once its upload completes, so a killed writer leaves nothing visible.

Bytes are stored and read as given, whatever the name: pyarrow's streams would otherwise (de)compress by the
suffix (``.gz``, ``.bz2``, ``.zst``, ``.lz4``), so a remote ``x.gz`` would differ from the local file.

``open_output`` streams large files (Parquet shards) with the same guarantee: local, a temp file renamed on a
clean exit and removed on an error; remote, a local spool uploaded on a clean exit only (pyarrow's output
streams cannot be aborted, so a raising block must never reach the upload).
"""

from __future__ import annotations

import os
import shutil
import stat
import tempfile
import uuid
from contextlib import contextmanager
from dataclasses import dataclass
from typing import BinaryIO, Iterator

from booster.storage.errors import StorageError
from booster.storage.filesystems import filesystem
from booster.storage.location import GCS_SCHEMES, is_remote, normalize, scheme
from booster.storage.messages import fs_errors, translate

SPOOL_IN_MEMORY_BYTES = 64 << 20  # a remote write below this size is buffered in memory, above it on local disk
TMP_MARK = ".tmp-"


@dataclass(frozen=True)
class Entry:
    """One item of a folder listing: ``name`` (no folder part), ``size`` in bytes (0 for folders), ``is_dir``,
    ``mtime`` (seconds since the epoch, None when the filesystem does not say)."""

    name: str
    size: int
    is_dir: bool
    mtime: float | None


# ------------------------------------------------------------------------------------------- local helpers
def fsync_dir(folder: str) -> None:
    """Make a rename or a new file in ``folder`` durable (no-op where folders cannot be opened)."""
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


def fsync_file(path: str) -> None:
    fd = os.open(path, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def temp_name(path: str) -> str:
    """A hidden sibling of ``path`` that no other writer uses: ``.NAME.tmp-<uuid>``."""
    folder, name = os.path.split(path)
    return os.path.join(folder, f".{name}{TMP_MARK}{uuid.uuid4().hex}")


def write_synced(path: str, data: bytes) -> None:
    """Write ``data`` to the local file ``path`` and fsync it (no rename: for a file in a private staging folder,
    or a temp name renamed afterwards)."""
    with open(path, "wb") as f:
        f.write(data)
        f.flush()
        os.fsync(f.fileno())


def _write_local(path: str, data: bytes) -> None:
    os.makedirs(os.path.dirname(path), exist_ok=True)
    tmp = temp_name(path)
    try:
        write_synced(tmp, data)
        os.replace(tmp, path)
    except BaseException:
        unlink_quietly(tmp)
        raise
    fsync_dir(os.path.dirname(path))


def unlink_quietly(path: str) -> None:
    try:
        os.unlink(path)
    except OSError:
        pass


# ------------------------------------------------------------------------------------------------ queries
@dataclass(frozen=True)
class Info:
    """What a location holds, from one lookup: ``kind`` is ``"file"``, ``"dir"``, ``"missing"`` or ``"other"`` (a
    local socket, device or fifo); ``size`` in bytes for a file, 0 otherwise. Local lookups follow symlinks (a
    dangling one is ``"missing"``), as ``os.path.exists`` / ``isdir`` / ``isfile`` do."""

    kind: str
    size: int


MISSING = Info("missing", 0)


def info(location: str) -> Info:
    """The :class:`Info` of a location: one ``stat`` locally, one ``get_file_info`` on object storage (S3: a HEAD,
    and a one-key listing when there is no object of that name). StorageError when the store cannot be asked."""
    loc = normalize(location)
    if not is_remote(loc):
        try:
            st = os.stat(loc)
        except (OSError, ValueError):  # what os.path.exists answers False for
            return MISSING
        if stat.S_ISDIR(st.st_mode):
            return Info("dir", 0)
        return Info("file", st.st_size) if stat.S_ISREG(st.st_mode) else Info("other", 0)
    from pyarrow import fs

    filesystem_, path = filesystem(loc)
    try:
        found = filesystem_.get_file_info(path)
    except fs_errors() as err:
        raise translate(err, loc, "looking up") from None
    if found.type == fs.FileType.NotFound:
        return MISSING
    if found.type == fs.FileType.Directory:
        return Info("dir", 0)
    return Info("file", int(found.size or 0)) if found.type == fs.FileType.File else Info("other", 0)


def exists(location: str) -> bool:
    return info(location).kind != "missing"


def is_dir(location: str) -> bool:
    return info(location).kind == "dir"


def size(location: str) -> int:
    loc = normalize(location)
    try:
        if not is_remote(loc):
            return os.path.getsize(loc)
        filesystem_, path = filesystem(loc)
        info = filesystem_.get_file_info(path)
        if info.size is None:
            raise FileNotFoundError(2, "no such object", loc)
        return int(info.size)
    except fs_errors() as err:
        raise translate(err, loc, "reading the size of") from None


def list_dir(location: str) -> list[Entry]:
    """The folder's direct children, sorted by name; [] when the folder does not exist. On GCS through
    google-cloud-storage (:func:`booster.storage.gcs_client.list_folder`: pyarrow's listing leaves out folders)."""
    loc = normalize(location)
    try:
        if not is_remote(loc):
            if not os.path.isdir(loc):
                return []
            out = []
            with os.scandir(loc) as it:
                for e in it:
                    try:
                        st = e.stat(follow_symlinks=True)
                    except FileNotFoundError:  # removed while we listed: not there any more
                        continue
                    out.append(Entry(e.name, 0 if e.is_dir() else st.st_size, e.is_dir(), st.st_mtime))
            return sorted(out, key=lambda e: e.name)
        if scheme(loc) in GCS_SCHEMES:
            from booster.storage.gcs_client import list_folder

            bucket, key = _bucket_key(loc)
            return sorted((Entry(*child) for child in list_folder(loc, bucket, key)), key=lambda e: e.name)
        from pyarrow import fs

        filesystem_, path = filesystem(loc)
        infos = filesystem_.get_file_info(fs.FileSelector(path, recursive=False, allow_not_found=True))
    except fs_errors() as err:
        raise translate(err, loc, "listing") from None
    out = []
    for info in infos:
        mtime = info.mtime.timestamp() if info.mtime is not None else None
        is_folder = info.type == fs.FileType.Directory
        out.append(Entry(info.base_name, 0 if is_folder else int(info.size or 0), is_folder, mtime))
    return sorted(out, key=lambda e: e.name)


# ------------------------------------------------------------------------------------------------- reads
def read_bytes(location: str) -> bytes:
    loc = normalize(location)
    try:
        if not is_remote(loc):
            with open(loc, "rb") as f:
                return f.read()
        filesystem_, path = filesystem(loc)
        if scheme(loc) in GCS_SCHEMES:
            with filesystem_.open_input_stream(path, compression=None) as f:  # the bytes as stored
                return f.read()
        # S3: a random-access file knows its size (one HEAD) and reads it whole in one GET; the input
        # stream's read() would GET it in 256 KB ranges (20 requests for a 4.8 MB shard)
        with filesystem_.open_input_file(path) as f:
            return f.read()
    except fs_errors() as err:
        raise translate(err, loc, "reading") from None


def read_text(location: str) -> str:
    return read_bytes(location).decode("utf-8")


def open_input(location: str):
    """A random-access pyarrow file (``pq.ParquetFile``, ``pq.read_table``, ``.read()``); close it after use."""
    import pyarrow as pa

    loc = normalize(location)
    try:
        if not is_remote(loc):
            return pa.OSFile(loc, "rb")
        filesystem_, path = filesystem(loc)
        return filesystem_.open_input_file(path)
    except fs_errors() as err:
        raise translate(err, loc, "opening") from None


# ------------------------------------------------------------------------------------------------ writes
def write_bytes(location: str, data: bytes) -> None:
    """Replace (or create) the file with ``data``, whole or not at all, durable on return (module docstring)."""
    loc = normalize(location)
    try:
        if not is_remote(loc):
            _write_local(loc, bytes(data))
            return
        filesystem_, path = filesystem(loc)
        with filesystem_.open_output_stream(path, compression=None) as f:
            f.write(data)
    except fs_errors() as err:
        raise translate(err, loc, "writing") from None


def write_text(location: str, text: str) -> None:
    write_bytes(location, text.encode("utf-8"))


@contextmanager
def open_output(location: str) -> Iterator[BinaryIO]:
    """A writable binary stream whose bytes appear at ``location`` only if the block exits cleanly."""
    loc = normalize(location)
    if not is_remote(loc):
        try:
            os.makedirs(os.path.dirname(loc), exist_ok=True)
            tmp = temp_name(loc)
            f = open(tmp, "wb")
        except OSError as err:
            raise translate(err, loc, "writing") from None
        try:
            with f:
                yield f
                f.flush()
                os.fsync(f.fileno())
            os.replace(tmp, loc)
        except OSError as err:
            unlink_quietly(tmp)
            raise translate(err, loc, "writing") from None
        except BaseException:
            unlink_quietly(tmp)
            raise
        fsync_dir(os.path.dirname(loc))
        return
    with tempfile.SpooledTemporaryFile(max_size=SPOOL_IN_MEMORY_BYTES) as spool:
        yield spool
        spool.seek(0)
        try:
            filesystem_, path = filesystem(loc)
            with filesystem_.open_output_stream(path, compression=None) as out:
                shutil.copyfileobj(spool, out, 8 << 20)
        except fs_errors() as err:
            raise translate(err, loc, "writing") from None


def makedirs(location: str) -> None:
    """Create the folder and its parents (a no-op on object stores, where folders are key prefixes)."""
    loc = normalize(location)
    if is_remote(loc):
        return
    try:
        os.makedirs(loc, exist_ok=True)
    except OSError as err:
        raise translate(err, loc, "creating the folder") from None


def _bucket_key(loc: str) -> tuple[str, str]:
    """``(bucket, key)`` of a remote location."""
    bucket, _, key = loc.partition("://")[2].partition("/")
    return bucket, key


@contextmanager
def _removing(loc: str, missing_ok: bool, what: str) -> Iterator[None]:
    """The error rules of :func:`remove` and :func:`remove_tree`: a missing target is fine when ``missing_ok``
    (also when the filesystem reports it some other way), anything else is one StorageError naming ``loc``."""
    try:
        yield
    except FileNotFoundError:
        if not missing_ok:
            raise translate(FileNotFoundError(2, f"no such {what}", loc), loc, "removing") from None
    except Exception as err:  # noqa: BLE001 - OSError from pyarrow, ClientError/BotoCoreError from boto3
        if missing_ok and not exists(loc):
            return
        raise translate(err, loc, "removing") from None


def remove(location: str, missing_ok: bool = True) -> None:
    """Remove one file or object. On S3 through boto3: pyarrow's delete leaves an empty "folder" marker object
    (pyarrow's GCS delete leaves none)."""
    loc = normalize(location)
    with _removing(loc, missing_ok, "file"):
        if not is_remote(loc):
            os.unlink(loc)
            return
        if not missing_ok and not exists(loc):
            raise FileNotFoundError(2, "no such object", loc)
        if scheme(loc) == "s3":
            from booster.storage.s3_client import s3_client

            bucket, key = _bucket_key(loc)
            s3_client().delete_object(Bucket=bucket, Key=key)
            return
        filesystem_, path = filesystem(loc)
        filesystem_.delete_file(path)


def remove_tree(location: str, missing_ok: bool = True) -> None:
    """Remove a folder and everything under it: on object storage every object under the prefix, folder marker
    objects included and none left behind (S3 through boto3, GCS through google-cloud-storage); the bucket itself
    stays, also when ``location`` is a bare bucket."""
    loc = normalize(location)
    with _removing(loc, missing_ok, "folder"):
        if not is_remote(loc):
            shutil.rmtree(loc)
            return
        if not missing_ok and not exists(loc):
            raise FileNotFoundError(2, "no such folder", loc)
        if scheme(loc) == "s3":
            from booster.storage.s3_client import s3_client

            client = s3_client()
            bucket, key = _bucket_key(loc)
            prefix = key.rstrip("/") + "/" if key else ""
            for page in client.get_paginator("list_objects_v2").paginate(Bucket=bucket, Prefix=prefix):
                objects = [{"Key": o["Key"]} for o in page.get("Contents", [])]
                if objects:
                    client.delete_objects(Bucket=bucket, Delete={"Objects": objects, "Quiet": True})
            return
        if scheme(loc) in GCS_SCHEMES:
            from booster.storage.gcs_client import delete_prefix

            delete_prefix(loc, *_bucket_key(loc))
            return
        filesystem_, path = filesystem(loc)
        filesystem_.delete_dir(path)


def rename_folder(source: str, target: str) -> None:
    """Rename the local folder ``source`` to ``target`` (which must not exist) in one step, on the same disk, and
    make it durable (the parent fsynced). Local disks only: an object store has no rename (commit there by writing
    the manifest last, ``docs/contracts.md``), so a remote location raises StorageError."""
    src, dst = normalize(source), normalize(target)
    for loc in (src, dst):
        if is_remote(loc):
            raise StorageError(f"{loc}: an object store cannot rename a folder; write the result to a new "
                               "location instead")
    if os.path.lexists(dst):
        raise StorageError(f"{dst}: cannot rename {src} to it, it exists already")
    try:
        os.rename(src, dst)
    except OSError as err:
        raise translate(err, src, f"renaming to {dst}") from None
    fsync_dir(os.path.dirname(dst))
