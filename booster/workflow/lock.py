"""One runner per stage output: an exclusive, non-blocking ``flock`` on ``<stage dir>.lock``.

Two runners (two terminals, or two workflows sharing a stage, such as ``demo`` and ``ablations``) that
would produce the same content-addressed output at the same time would interleave their writes. The
runner therefore takes this lock before it starts a stage and drops it when the stage ends; the
second runner's stage fails at once with a message naming the holder (pid, host, workflow, start
time), and rerunning after the first finishes is a cache hit. The kernel drops a ``flock`` when its
process dies, so a killed runner never leaves a stale lock. Where ``fcntl`` is missing (Windows), no
lock is taken.

The blocking counterpart for short read-modify-writes of a shared file is
:func:`booster.runtime.file_lock.locked`.
"""

from __future__ import annotations

import json
import os
import socket
import time
from pathlib import Path


def lock_path(out_dir: Path) -> Path:
    return Path(out_dir).with_name(Path(out_dir).name + ".lock")


class StageLock:
    """``acquire()`` returns None when this process now holds the lock, else who holds it (a sentence)."""

    def __init__(self, out_dir: Path):
        self.path = lock_path(out_dir)
        self._fd: int | None = None

    def acquire(self, workflow: str, stage_id: str) -> str | None:
        try:
            import fcntl
        except ImportError:  # pragma: no cover - not POSIX
            return None
        self.path.parent.mkdir(parents=True, exist_ok=True)
        fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o644)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            os.close(fd)
            return f"its output is being produced by another runner ({self._holder()}); " \
                   "rerun when that one has finished (the stage will then be a cache hit)"
        os.ftruncate(fd, 0)
        info = {"pid": os.getpid(), "host": socket.gethostname(), "workflow": workflow, "stage": stage_id,
                "started": time.strftime("%Y-%m-%d %H:%M:%S %Z")}
        os.write(fd, json.dumps(info).encode())
        self._fd = fd
        return None

    def _holder(self) -> str:
        try:
            info = json.loads(self.path.read_text() or "{}")
        except (OSError, ValueError):
            info = {}
        if not info:
            return f"lock {self.path}"
        return (f"pid {info.get('pid')} on {info.get('host')}, workflow '{info.get('workflow')}' stage "
                f"'{info.get('stage')}', since {info.get('started')}; lock {self.path}")

    def release(self) -> None:
        if self._fd is not None:
            os.close(self._fd)  # closing the descriptor drops the flock
            self._fd = None

