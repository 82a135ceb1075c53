"""Shared file checks for the readers: a path that is missing, not a file or empty is a DataError."""

from __future__ import annotations

from pathlib import Path

from booster.errors import DataError


def check_readable(path: str | Path, what: str = "file") -> Path:
    """Return ``path`` as a Path; raise DataError naming it if it is missing, a directory or zero bytes."""
    p = Path(path)
    if not p.exists():
        if p.is_symlink():  # exists() follows links: a dangling link or a loop lands here
            raise DataError(f"{p}: {what} is a broken symlink or a symlink loop (points to {_link_target(p)})")
        raise DataError(f"{p}: {what} not found (check the path)")
    if not p.is_file():
        raise DataError(f"{p}: expected a file ({what}), found a directory or special file")
    if p.stat().st_size == 0:
        raise DataError(f"{p}: {what} is empty (0 bytes); the file is corrupt or was not fully written")
    return p


def _link_target(p: Path) -> str:
    try:
        return str(p.readlink())
    except OSError:  # pragma: no cover
        return "?"


def check_writable_parent(path: str | Path) -> Path:
    """Return ``path`` as a Path; raise DataError if its parent directory does not exist."""
    p = Path(path)
    if not p.parent.is_dir():
        raise DataError(f"{p}: cannot write, directory {p.parent} does not exist (create it first)")
    return p
