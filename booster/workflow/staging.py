"""Local working copies of remote stage outputs, for stage code that needs POSIX files (a local training run,
the evaluation's tables and figures, a checkpoint to load).

* :func:`download_tree` copies a folder (a URI or local path) into a local folder;
* :func:`local_input` yields a local folder holding a location's files: the location itself when it is
  local, a temporary download when it is remote;
* :func:`local_output` yields a local folder to write into: the location itself when it is local, a
  temporary folder whose files are uploaded to the location (each one whole, :func:`booster.storage.write_bytes`)
  when the block ends without an error — before the stage's DONE marker, which the runner writes last.
"""

from __future__ import annotations

import contextlib
import os
import tempfile
from typing import Iterator

from booster import storage


def download_tree(location: str, local_dir: str | os.PathLike) -> os.PathLike:
    """Every file under ``location`` copied to the same relative path under ``local_dir``; that folder (a
    ``pathlib.Path``)."""
    dst = storage.local_path(local_dir)
    storage.makedirs(dst)
    for e in storage.list_dir(location):
        src = storage.join(location, e.name)
        if e.is_dir:
            download_tree(src, dst / e.name)
        else:
            (dst / e.name).write_bytes(storage.read_bytes(src))
    return dst


def upload_tree(local_dir: str | os.PathLike, location: str) -> int:
    """Every file under ``local_dir`` written to the same relative path under ``location``; the count."""
    n = 0
    root = str(storage.local_path(local_dir))
    for dirpath, _, files in os.walk(root):
        rel = os.path.relpath(dirpath, root)
        parts = [] if rel == os.curdir else rel.split(os.sep)
        for name in sorted(files):
            storage.write_bytes(storage.join(location, *parts, name), storage.read_bytes(os.path.join(dirpath, name)))
            n += 1
    return n


@contextlib.contextmanager
def local_input(location: str) -> Iterator[os.PathLike]:
    """A local folder (``pathlib.Path``) holding the files of ``location``."""
    if not storage.is_remote(location):
        yield storage.local_path(location)
        return
    with tempfile.TemporaryDirectory(prefix="booster-in-") as tmp:
        yield download_tree(location, os.path.join(tmp, storage.basename(location)))


@contextlib.contextmanager
def local_output(location: str) -> Iterator[os.PathLike]:
    """A local folder (``pathlib.Path``) whose files end up at ``location`` when the block succeeds."""
    if not storage.is_remote(location):
        storage.makedirs(location)
        yield storage.local_path(location)
        return
    with tempfile.TemporaryDirectory(prefix="booster-out-") as tmp:
        yield storage.local_path(tmp)
        upload_tree(tmp, location)
