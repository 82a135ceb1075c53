"""A blocking, exclusive ``flock`` on a lock file, for short read-modify-writes of a file several processes
share (a store's manifest, a workflow's index). The kernel drops it when the holder dies, so a killed process
never leaves a stale lock. Without ``fcntl`` (not POSIX) the block runs unlocked."""

from __future__ import annotations

import os
from contextlib import contextmanager
from pathlib import Path
from typing import Iterator


@contextmanager
def locked(lock_file: str | Path) -> Iterator[None]:
    """Hold ``lock_file`` (created if missing) exclusively for the block."""
    try:
        import fcntl
    except ImportError:  # pragma: no cover - not POSIX
        yield
        return
    p = Path(lock_file)
    p.parent.mkdir(parents=True, exist_ok=True)
    fd = os.open(p, os.O_RDWR | os.O_CREAT, 0o644)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX)
        yield
    finally:
        os.close(fd)  # closing the descriptor drops the flock
