"""``locked(location)``: a blocking, exclusive lock for a short read-modify-write of a shared object (a store's
manifest merge, a workflow's index), on any filesystem.

* local: ``fcntl.flock`` on the lock file ``location`` (created if missing). The kernel drops it when the
  holder dies, so a killed process never leaves a stale lock. Without ``fcntl`` (not POSIX) the block runs
  unlocked.
* remote (``s3://``, ``gs://``): a :class:`~booster.storage.lease.Lease` on the folder ``location`` (a
  conditional create, so of two writers exactly one holds it). A busy lease is waited for; a lease left by a
  killed holder expires after ``ttl_s`` and is then taken over (logged). The holder checks it still holds the
  lease when the block ends, and raises :class:`StorageError` if it was taken over meanwhile (the block ran
  longer than ``ttl_s``), so the caller knows its write may have raced another.
"""

from __future__ import annotations

import os
import random
import time
from contextlib import contextmanager
from typing import Iterator

from booster.storage.errors import LeaseHeld, StorageError
from booster.storage.lease import Lease
from booster.storage.location import is_remote, normalize

LOCK_TTL_S = 120.0  # far above a merge's duration (ms to a few s) and any clock skew between writers


@contextmanager
def locked(location, ttl_s: float = LOCK_TTL_S, timeout_s: float | None = None) -> Iterator[None]:
    """Hold ``location`` exclusively for the block (see the module docstring). ``timeout_s`` (remote): give
    up waiting after this long with StorageError (default: ``ttl_s`` plus a minute, enough for a dead holder's
    lease to expire)."""
    loc = normalize(location)
    if not is_remote(loc):
        with _flock(loc):
            yield
        return
    wait_s = ttl_s + 60.0 if timeout_s is None else float(timeout_s)
    deadline = time.monotonic() + wait_s
    delay = 0.01
    while True:
        try:
            lease = Lease.acquire(loc, ttl_s=ttl_s)
            break
        except LeaseHeld as err:
            if time.monotonic() > deadline:
                raise StorageError(f"{loc}: still locked after {wait_s:.0f} s "
                                   f"({err}); rerun when the other writer is done") from None
            time.sleep(delay * (0.5 + random.random()))
            delay = min(0.5, delay * 2)
    try:
        yield
        if not lease.still_held():
            raise StorageError(f"{loc}: the lock was taken over while held (the block outlasted its "
                               f"{ttl_s:.0f} s lease); rerun to redo the update")
    finally:
        lease.release()


def _open_lock_file(path: str) -> int:
    """A read-write descriptor of the local lock file ``path``, it and its folder created if missing."""
    os.makedirs(os.path.dirname(path), exist_ok=True)
    return os.open(path, os.O_RDWR | os.O_CREAT, 0o644)


def _fcntl():
    """The ``fcntl`` module, or None where it is missing (not POSIX: locks are then not taken)."""
    try:
        import fcntl
    except ImportError:  # pragma: no cover - not POSIX
        return None
    return fcntl


@contextmanager
def _flock(path: str) -> Iterator[None]:
    fcntl = _fcntl()
    if fcntl is None:  # pragma: no cover - not POSIX
        yield
        return
    fd = _open_lock_file(path)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX)
        yield
    finally:
        os.close(fd)  # closing the descriptor drops the flock


def try_flock(location, note: bytes = b"") -> int | None:
    """A non-blocking, exclusive ``flock`` on the local file ``location`` (it and its folder created if missing),
    for a lock held as long as a process runs (a stage's output): the open descriptor that holds it, with
    ``note`` (who holds it) written into the file, or None when another process holds it. ``os.close`` the
    descriptor to release it; the kernel drops it when the holder dies. Without ``fcntl`` (not POSIX) the
    descriptor is returned unlocked."""
    path = normalize(location)
    if is_remote(path):
        raise StorageError(f"{path}: a flock needs a local file (use storage.Lease on object storage)")
    fd = _open_lock_file(path)
    fcntl = _fcntl()
    if fcntl is not None:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            os.close(fd)
            return None
    os.ftruncate(fd, 0)
    os.write(fd, note)
    return fd
