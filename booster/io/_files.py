"""Shared file checks for the readers and writers: a file that is missing, not a file or empty is a DataError.

Locations go through :mod:`booster.storage`. Every reader takes :func:`check_readable_location`, which accepts a
local path and ``s3://`` / ``gs://`` (one lookup for a remote object); OpenImageIO then gets a local file name from
``storage.local_file`` (a temporary copy of a remote object). :func:`check_readable` is the local check alone (it
refuses a remote URI with one line).
"""

from __future__ import annotations

import os

from booster import storage
from booster.errors import DataError


def check_readable(path: str | os.PathLike, what: str = "file") -> os.PathLike:
    """``path`` as a local Path (``storage.local_path``); DataError naming it if it is missing, a directory or
    zero bytes; StorageError (a DataError) for a remote URI."""
    p = storage.local_path(path)
    if not p.exists():
        if p.is_symlink():  # exists() follows links: a dangling link or a loop lands here
            raise DataError(f"{p}: {what} is a broken symlink or a symlink loop (points to {_link_target(p)})")
        raise DataError(f"{p}: {what} not found (check the path)")
    if not p.is_file():
        raise DataError(f"{p}: expected a file ({what}), found a directory or special file")
    if p.stat().st_size == 0:
        raise DataError(f"{p}: {what} is empty (0 bytes); the file is corrupt or was not fully written")
    return p


def check_readable_location(path: str | os.PathLike, what: str = "file") -> str:
    """The normalised location of a file to read: local (checked as :func:`check_readable`) or remote (an object
    that exists and is not empty, from one ``storage.info`` lookup)."""
    if not storage.is_remote(path):
        return str(check_readable(path, what))
    loc = storage.normalize(path)
    found = storage.info(loc)
    if found.kind == "missing":
        raise DataError(f"{loc}: {what} not found (check the URI)")
    if found.kind == "dir":
        raise DataError(f"{loc}: expected a file ({what}), found a folder")
    if found.size == 0:
        raise DataError(f"{loc}: {what} is empty (0 bytes); the file is corrupt or was not fully written")
    return loc


def _link_target(p) -> str:
    try:
        return str(p.readlink())
    except OSError:  # pragma: no cover
        return "?"


def check_writable_parent(path: str | os.PathLike) -> os.PathLike:
    """``path`` as a local Path; DataError if its parent directory does not exist (for writers that need a local
    file name)."""
    p = storage.local_path(path)
    if not p.parent.is_dir():
        raise DataError(f"{p}: cannot write, directory {p.parent} does not exist (create it first)")
    return p


def check_writable_location(path: str | os.PathLike) -> str:
    """The normalised location of a file to write as bytes: local (its folder must exist, as
    :func:`check_writable_parent`), or remote (object stores have no folders to check)."""
    if storage.is_remote(path):
        return storage.normalize(path)
    return str(check_writable_parent(path))
