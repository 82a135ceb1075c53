"""A local file name for a location, for a library that opens files by name (OpenImageIO): the location itself
when it is local, else a temporary copy of the object's bytes."""

from __future__ import annotations

import os
import posixpath
import tempfile
from contextlib import contextmanager
from typing import Iterator

from booster.storage.files import read_bytes, unlink_quietly
from booster.storage.location import is_remote, normalize


@contextmanager
def local_file(location: str | os.PathLike) -> Iterator[str]:
    """Yield a local file name holding the bytes of ``location``. Local: the (normalised) path itself, nothing
    copied. Remote: a private temporary file with the location's suffix (libraries pick the format by it), its
    bytes fetched with one :func:`~booster.storage.files.read_bytes` (StorageError naming the location when that
    fails), removed when the block ends, whether or not it raised. Error messages that name the temporary file
    should name ``location`` instead: the caller replaces the one by the other."""
    loc = normalize(location)
    if not is_remote(loc):
        yield loc
        return
    data = read_bytes(loc)
    fd, tmp = tempfile.mkstemp(prefix="booster-", suffix=posixpath.splitext(posixpath.basename(loc))[1])
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        yield tmp
    finally:
        unlink_quietly(tmp)
