"""A folder's tree, top down, as ``os.walk`` gives it: ``(folder, dir_names, file_names)`` for the folder and
every folder below it.

* local: ``os.walk`` itself (symlinks to folders listed but not entered; errors, a missing folder included, end
  the walk quietly);
* object storage: one recursive listing of the prefix (S3: a paginated ``ListObjectsV2``, 1000 keys a request,
  instead of a request per folder), grouped by folder. The folders are those of the keys (GCS's listing names
  no folders, S3's does) and any folder marker objects. A missing prefix yields nothing.

Either way the caller may prune or reorder ``dir_names`` in place to steer the walk, as with ``os.walk``.
Folder locations are strings (:func:`booster.storage.location.join` of the top and the relative folder).
"""

from __future__ import annotations

import os
from typing import Iterator

from booster.storage.filesystems import filesystem
from booster.storage.location import is_remote, join, normalize
from booster.storage.messages import fs_errors, translate

Step = tuple[str, list[str], list[str]]


def walk(location: str | os.PathLike) -> Iterator[Step]:
    """``(folder location, dir names, file names)`` top down from ``location`` (module docstring); names in the
    order the filesystem gives them (sorted by name on object storage)."""
    loc = normalize(location)
    if not is_remote(loc):
        yield from os.walk(loc)
        return
    children = _remote_children(loc)
    if children is None:
        return
    yield from _steps(loc, "", children)


def _remote_children(loc: str) -> dict[str, tuple[list[str], list[str]]] | None:
    """Relative folder ("" = the top) -> (dir names, file names), from one recursive listing; None when nothing
    is there."""
    from pyarrow import fs

    filesystem_, base = filesystem(loc)
    try:
        infos = filesystem_.get_file_info(fs.FileSelector(base, recursive=True, allow_not_found=True))
        if not infos and filesystem_.get_file_info(base).type != fs.FileType.Directory:
            return None  # no such prefix (an existing one with no keys below it is an empty folder)
    except fs_errors() as err:
        raise translate(err, loc, "listing") from None
    children: dict[str, tuple[list[str], list[str]]] = {"": ([], [])}

    def folder(rel: str) -> tuple[list[str], list[str]]:
        """The entry of folder ``rel``, made (and named in its parent's dir names) when first seen."""
        if rel not in children:
            parent, _, name = rel.rpartition("/")
            folder(parent)[0].append(name)
            children[rel] = ([], [])
        return children[rel]

    prefix = base.rstrip("/") + "/"
    for info in infos:
        rel = info.path[len(prefix):] if info.path.startswith(prefix) else ""
        if not rel:
            continue
        if info.type == fs.FileType.Directory:
            folder(rel)
        else:
            parent, _, name = rel.rpartition("/")
            folder(parent)[1].append(name)
    for dirs, files in children.values():
        dirs.sort()
        files.sort()
    return children


def _steps(top: str, rel: str, children: dict[str, tuple[list[str], list[str]]]) -> Iterator[Step]:
    dirs, files = children.get(rel, ([], []))
    dirs = list(dirs)
    yield (join(top, rel) if rel else top), dirs, list(files)
    for name in dirs:  # after the caller saw (and maybe pruned or sorted) them
        sub = f"{rel}/{name}" if rel else name
        if sub in children:
            yield from _steps(top, sub, children)
