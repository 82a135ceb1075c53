"""Locations as strings. A location is a local path (relative or absolute), ``file:///abs``, or a remote URI
``scheme://bucket/key`` (``s3``, ``gs``; any scheme but ``file``). Local locations are normalised to absolute
paths, because work may run in another process or on another node; remote ones are kept as written, less a
trailing ``/``. :func:`local_path` is the only place a user's location becomes a ``pathlib.Path``."""

from __future__ import annotations

import os
import posixpath
from pathlib import Path

from booster.storage.errors import StorageError

#: schemes pyarrow.fs opens that are not the local disk
REMOTE_SCHEMES = ("s3", "gs", "gcs", "hdfs", "abfs", "abfss")
#: the schemes of Google Cloud Storage
GCS_SCHEMES = ("gs", "gcs")


def scheme(location: str | os.PathLike) -> str:
    """``"s3"``, ``"gs"``, ... for a remote URI; ``"file"`` for a local path or ``file://`` URI."""
    s = os.fspath(location)
    head, sep, _ = s.partition("://")
    return head.lower() if sep and head.isalnum() else "file"


def is_remote(location: str | os.PathLike) -> bool:
    return scheme(location) != "file"


def _check_remote(s: str) -> None:
    sch = scheme(s)
    if sch not in REMOTE_SCHEMES:
        raise StorageError(f"{s}: unsupported scheme '{sch}://' (use a local path, file://, s3:// or gs://)")
    bucket = s.partition("://")[2].split("/", 1)[0]
    if not bucket:
        raise StorageError(f"{s}: no bucket in the URI (write {sch}://BUCKET/PREFIX)")


def normalize(location: str | os.PathLike) -> str:
    """Remote: unchanged, without a trailing ``/``. ``file:///x``: ``/x``. Local: absolute (``~`` expanded), a str."""
    s = os.fspath(location)
    if not s:
        raise StorageError("an empty location was given (pass a local path, s3://... or gs://...)")
    if is_remote(s):
        _check_remote(s)
        return s.rstrip("/") if s.rstrip("/").partition("://")[2] else s
    if s.startswith("file://"):
        s = s[len("file://"):]
    return os.path.abspath(os.path.expanduser(s))


def join(location: str | os.PathLike, *parts: str) -> str:
    """``location/part/...``: posix joining for remote URIs, the OS's for local paths (normalised)."""
    s = normalize(location)
    return posixpath.join(s, *parts) if is_remote(s) else os.path.join(s, *parts)


def parent(location: str | os.PathLike) -> str:
    s = normalize(location)
    if is_remote(s):
        head, _, rest = s.partition("://")
        bucket, _, key = rest.partition("/")
        return f"{head}://{bucket}/{posixpath.dirname(key)}".rstrip("/") if key else s
    return os.path.dirname(s)


def basename(location: str | os.PathLike) -> str:
    s = normalize(location)
    return posixpath.basename(s) if is_remote(s) else os.path.basename(s)


def local_path(location: str | os.PathLike) -> Path:
    """The local folder or file a location names. StorageError for a remote URI: the caller needs the local disk
    (a tool that only works on local files), and the message says so."""
    s = os.fspath(location)
    if is_remote(s):
        raise StorageError(f"{s}: this step needs a local path, not a {scheme(s)}:// URI "
                           "(copy the data to a local folder, or pass a local path)")
    return Path(normalize(s))


def local_or_uri(location: str | os.PathLike) -> Path | str:
    """What a writer hands back for a file it wrote: the local ``Path`` for a local location, the normalised URI
    (a str) for a remote one."""
    return normalize(location) if is_remote(location) else local_path(location)
