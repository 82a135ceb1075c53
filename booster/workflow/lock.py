"""One runner per stage output: an exclusive claim on ``<stage dir>.lock`` while the stage runs.

Two runners (two terminals, or two workflows sharing a stage, such as ``demo`` and ``ablations``) that
would produce the same content-addressed output at the same time would interleave their writes. The
runner therefore takes this lock before it starts a stage and drops it when the stage ends; the
second runner's stage fails at once with a message naming the holder, and rerunning after the first
finishes is a cache hit.

* A local output: an exclusive, non-blocking ``flock`` on the file ``<stage dir>.lock``, holding the
  holder's pid, host, workflow and start time (:func:`booster.storage.lock.try_flock`). The kernel drops a
  ``flock`` when its process dies, so a killed runner never leaves a stale lock. Where ``fcntl`` is missing
  (Windows), no lock is taken.
* A remote output (``s3://``, ``gs://``: no flock there): a :class:`booster.storage.Lease` on the folder
  ``<stage dir>.lock`` with a time to live of :data:`LEASE_TTL_S`, renewed by a thread every
  :data:`RENEW_EVERY_S` while the stage runs. A runner that died leaves a lease that expires; the next
  runner takes it over, and the takeover is logged (by ``booster.storage.lease``).

Whatever the lock, the stage's DONE marker is created once (:func:`booster.workflow.outputs.write_done`),
so even two runners that both got to run one stage cannot both commit it.

The blocking counterpart for short read-modify-writes of a shared local file is
:func:`booster.storage.lock.locked`.
"""

from __future__ import annotations

import json
import logging
import os
import socket
import threading
import time

from booster import storage
from booster.storage.lock import try_flock

log = logging.getLogger(__name__)

LEASE_TTL_S = 600.0
RENEW_EVERY_S = 120.0


def lock_path(out_dir: str) -> str:
    return str(out_dir).rstrip("/") + ".lock"


class StageLock:
    """``acquire()`` returns None when this process now holds the lock, else who holds it (a sentence)."""

    def __init__(self, out_dir: str, ttl_s: float = LEASE_TTL_S, renew_every_s: float = RENEW_EVERY_S):
        self.path = lock_path(out_dir)
        self.remote = storage.is_remote(self.path)
        self.ttl_s, self.renew_every_s = ttl_s, renew_every_s
        self._fd: int | None = None
        self._lease: storage.Lease | None = None
        self._stop = threading.Event()
        self._renewer: threading.Thread | None = None

    def acquire(self, workflow: str, stage_id: str) -> str | None:
        if self.remote:
            return self._acquire_lease(workflow, stage_id)
        info = {"pid": os.getpid(), "host": socket.gethostname(), "workflow": workflow, "stage": stage_id,
                "started": time.strftime("%Y-%m-%d %H:%M:%S %Z")}
        fd = try_flock(self.path, json.dumps(info).encode())
        if fd is None:
            return f"its output is being produced by another runner ({self._holder()}); " \
                   "rerun when that one has finished (the stage will then be a cache hit)"
        self._fd = fd
        return None

    def _acquire_lease(self, workflow: str, stage_id: str) -> str | None:
        owner = f"{socket.gethostname()}:{os.getpid()}:{workflow}/{stage_id}:{os.urandom(4).hex()}"
        try:
            self._lease = storage.Lease.acquire(self.path, owner=owner, ttl_s=self.ttl_s)
        except storage.LeaseHeld as held:
            return (f"its output is being produced by another runner ({held}); rerun when that one has "
                    "finished (the stage will then be a cache hit)")
        self._renewer = threading.Thread(target=self._renew, name=f"lease-{stage_id}", daemon=True)
        self._renewer.start()
        return None

    def _renew(self) -> None:
        while not self._stop.wait(self.renew_every_s):
            try:
                self._lease.renew()
            except storage.LeaseHeld as err:
                log.warning("%s: %s", self.path, err)
                return
            except storage.StorageError as err:  # transient: the lease outlives a few missed renewals
                log.warning("%s: could not renew the lease (%s); retrying", self.path, err)

    def _holder(self) -> str:
        try:
            info = json.loads(storage.read_text(self.path) or "{}")
        except (storage.StorageError, ValueError):
            info = {}
        if not info:
            return f"lock {self.path}"
        return (f"pid {info.get('pid')} on {info.get('host')}, workflow '{info.get('workflow')}' stage "
                f"'{info.get('stage')}', since {info.get('started')}; lock {self.path}")

    def still_held(self) -> bool:
        """Whether this lock is still this runner's (a lease may have expired and been taken over)."""
        if self._lease is not None:
            return self._lease.still_held()
        return self._fd is not None

    def release(self) -> None:
        if self._fd is not None:
            os.close(self._fd)  # closing the descriptor drops the flock
            self._fd = None
        if self._lease is not None:
            self._stop.set()
            if self._renewer is not None:
                self._renewer.join(5.0)
            try:
                self._lease.release()
            except storage.StorageError as err:  # it expires on its own
                log.warning("%s: could not release the lease (%s); it expires in %.0f s", self.path, err,
                            self.ttl_s)
            self._lease = None
