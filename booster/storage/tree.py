"""A read-only, pathlib-like view of a location, for code that walks a folder tree (the dataset readers): the same
calls on a local folder and on ``s3://`` / ``gs://`` prefixes.

``TreePath(location)`` joins with ``/`` and has ``name``, ``stem``, ``suffix``, ``parent``, ``with_suffix``,
``is_dir()``, ``is_file()``, ``exists()``, ``iterdir()``, ``glob(pattern)`` (one level), ``walk()`` and
``relative_to(other)``. ``str()`` / ``os.fspath()`` give the normalised location string
(:func:`booster.storage.location.normalize`: an absolute path locally, the URI remotely), so a record built from
it holds a plain location that every storage call and reader takes.

* Local: every query is pathlib's, on ``storage.local_path`` (the one place a location becomes a ``Path``), so
  answers are exactly pathlib's (symlinks followed, ``glob`` and ``iterdir`` see every entry).
* Remote: one lookup per query (:func:`~booster.storage.files.info`), except that a child from ``iterdir`` /
  ``glob`` knows its kind from the listing, so ``is_dir()`` / ``is_file()`` on it costs no request (the answer
  is that of the listing, not refreshed). A folder is a key prefix: a missing one lists as empty.

Comparison and sorting are by path parts, as pathlib's (``a/b`` sorts before ``a-b``); equality and hashing by
the location string (a known kind does not count).
"""

from __future__ import annotations

import fnmatch
import os
import posixpath
from functools import total_ordering
from typing import Iterator

from booster.storage.files import info, list_dir
from booster.storage.location import basename, is_remote, join, local_path, normalize, parent
from booster.storage.walk import walk


@total_ordering
class TreePath:
    """A local path or remote URI, read-only (module docstring)."""

    __slots__ = ("_loc", "_kind")

    def __init__(self, location: str | os.PathLike, _kind: str | None = None):
        self._loc = normalize(location)
        self._kind = _kind  # "file" / "dir" when a listing said so (remote only), else None: ask

    # ----------------------------------------------------------------------------------------- names
    def __fspath__(self) -> str:
        return self._loc

    def __str__(self) -> str:
        return self._loc

    def __repr__(self) -> str:
        return f"TreePath({self._loc!r})"

    @property
    def remote(self) -> bool:
        return is_remote(self._loc)

    def __truediv__(self, part: str | os.PathLike) -> TreePath:
        """The location ``part`` below this one (``part`` may hold ``/``-separated folders). ValueError for an
        absolute ``part`` below a URI (it would name a local path)."""
        rel = os.fspath(part)
        if rel.startswith("/") and self.remote:
            raise ValueError(f"{self._loc} / {rel!r}: an absolute path cannot be joined below a URI")
        return TreePath(join(self._loc, rel))

    @property
    def name(self) -> str:
        return basename(self._loc)

    @property
    def suffix(self) -> str:
        """The last ``.ext`` of the name ("" for none, a leading dot is no suffix), as pathlib's."""
        name = self.name
        i = name.rfind(".")
        return name[i:] if 0 < i < len(name) - 1 else ""

    @property
    def stem(self) -> str:
        name, suffix = self.name, self.suffix
        return name[: len(name) - len(suffix)] if suffix else name

    @property
    def parent(self) -> TreePath:
        return TreePath(parent(self._loc))

    def with_suffix(self, suffix: str) -> TreePath:
        """The sibling whose name has ``suffix`` (``".pfm"``, or "" to drop it) instead of this one's."""
        if suffix and (not suffix.startswith(".") or suffix == "." or "/" in suffix):
            raise ValueError(f"invalid suffix {suffix!r}")
        return self.parent / (self.stem + suffix)

    def relative_to(self, other: str | os.PathLike) -> str:
        """This location's path below ``other``, ``/``-separated ("." for ``other`` itself); ValueError when it is
        not below ``other``."""
        base = normalize(other)
        if self._loc == base:
            return "."
        sep = "/" if self.remote else os.sep
        head = base if base.endswith(sep) else base + sep
        if not self._loc.startswith(head):
            raise ValueError(f"{self._loc} is not under {base}")
        rel = self._loc[len(head):]
        return rel if self.remote else rel.replace(os.sep, "/")

    # ----------------------------------------------------------------------------------------- queries
    def is_dir(self) -> bool:
        if self._kind is not None:
            return self._kind == "dir"
        return local_path(self._loc).is_dir() if not self.remote else info(self._loc).kind == "dir"

    def is_file(self) -> bool:
        if self._kind is not None:
            return self._kind == "file"
        return local_path(self._loc).is_file() if not self.remote else info(self._loc).kind == "file"

    def exists(self) -> bool:
        if self._kind is not None:
            return True
        return local_path(self._loc).exists() if not self.remote else info(self._loc).kind != "missing"

    def iterdir(self) -> Iterator[TreePath]:
        """The folder's children. Local: pathlib's ``iterdir`` (OSError when it is not a folder). Remote: one
        listing, sorted by name, each child knowing its kind; nothing for a missing prefix."""
        if not self.remote:
            for p in local_path(self._loc).iterdir():
                yield TreePath(p)
            return
        for e in list_dir(self._loc):
            yield TreePath(posixpath.join(self._loc, e.name), "dir" if e.is_dir else "file")

    def glob(self, pattern: str) -> Iterator[TreePath]:
        """Children whose name matches a one-level ``fnmatch`` pattern (``"*_10.png"``), case-sensitively. Local:
        pathlib's ``glob``; remote: :meth:`iterdir` filtered, one listing. ValueError for a pattern with ``/`` or
        ``**`` (not supported on both)."""
        if not pattern or "/" in pattern or os.sep in pattern or "**" in pattern:
            raise ValueError(f"TreePath.glob takes a one-level pattern, got {pattern!r}")
        if not self.remote:
            for p in local_path(self._loc).glob(pattern):
                yield TreePath(p)
            return
        for child in self.iterdir():
            if fnmatch.fnmatchcase(child.name, pattern):
                yield child

    def walk(self) -> Iterator[tuple[TreePath, list[str], list[str]]]:
        """``(folder, dir names, file names)`` top down, as ``os.walk`` (:func:`booster.storage.walk.walk`: one
        recursive listing on object storage); prune or sort ``dir names`` in place to steer it."""
        for folder, dirs, files in walk(self._loc):
            yield TreePath(folder, None if not self.remote else "dir"), dirs, files

    # ------------------------------------------------------------------------------------- comparison
    def _parts(self) -> list[str]:
        return self._loc.split("/" if self.remote else os.sep)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, TreePath) and self._loc == other._loc

    def __lt__(self, other: TreePath) -> bool:
        if not isinstance(other, TreePath):
            return NotImplemented
        return self._parts() < other._parts()

    def __hash__(self) -> int:
        return hash(self._loc)
