"""Single-view image folders (the DiffMFS inputs): every image file under a root, recursively.

Extensions jpg/jpeg/png/webp/tif/tiff (any case). The root is a local folder or an ``s3://`` / ``gs://`` prefix;
the images come back as :class:`booster.storage.TreePath` s, whose ``str()`` is the plain location every reader
takes (OpenImageIO reads a remote one through a temporary local copy).

* local: ``os.walk`` with directory symlinks followed, but a directory already visited (same device + inode) is
  not entered again, so symlink loops end; a name that is not a regular file (a dangling link) is skipped;
* object storage: one recursive listing of the prefix (:meth:`~booster.storage.TreePath.walk`); every key is a
  file, and a key prefix is a folder.
"""

from __future__ import annotations

import os
from typing import Iterator

from booster import storage
from booster.errors import DataError

IMAGE_EXTENSIONS = (".jpg", ".jpeg", ".png", ".webp", ".tif", ".tiff")


def list_images(root: str | os.PathLike, extensions: tuple[str, ...] = IMAGE_EXTENSIONS) -> list[storage.TreePath]:
    """Image files under ``root`` (a local folder or a bucket prefix), sorted by their ``/``-separated path
    relative to root; DataError naming the root if it is not a folder ("does not exist" for a missing prefix)."""
    base = storage.TreePath(root)  # absolute, ~ expanded (or the URI)
    kind = storage.info(base).kind
    if kind != "dir":
        state = "is a file, not a directory" if kind != "missing" else "does not exist"
        raise DataError(f"expected a folder of images at {base}, but it {state}")
    exts = tuple(e.lower() for e in extensions)
    names = _remote_files(base) if base.remote else _local_files(str(base))
    images = [p for p in (base / rel for rel in sorted(names)) if p.suffix.lower() in exts]
    # locally, a name that is not a regular file (a dangling link, a fifo) is skipped: one stat an image, not a name
    return images if base.remote else [p for p in images if p.is_file()]


def _local_files(base: str) -> Iterator[str]:
    """``/``-separated paths, relative to the local folder ``base``, of the names of files below it (symlinks
    followed, each directory entered once; not yet checked to be regular files)."""
    seen: set[tuple[int, int]] = set()
    for dirpath, dirnames, filenames in os.walk(base, followlinks=True):
        st = os.stat(dirpath)
        key = (st.st_dev, st.st_ino)
        if key in seen:  # reached again through a symlink: do not descend
            dirnames[:] = []
            continue
        seen.add(key)
        dirnames.sort()
        rel = os.path.relpath(dirpath, base)
        yield from (f if rel == "." else f"{rel.replace(os.sep, '/')}/{f}" for f in filenames)


def _remote_files(base: storage.TreePath) -> Iterator[str]:
    """``/``-separated paths, relative to the prefix ``base``, of every object below it (one listing)."""
    for folder, _dirs, files in base.walk():
        rel = folder.relative_to(base)
        yield from (f if rel == "." else f"{rel}/{f}" for f in files)
