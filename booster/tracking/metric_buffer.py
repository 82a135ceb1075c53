"""A bounded buffer between a training loop and the tracking server: training never waits for, or fails
because of, the server.

``buffer.add(metrics, step)`` only appends to an in-memory FIFO and returns; one sender thread takes up to
``batch`` entries at a time and calls ``send(entries)``. A send that raises (server down, timeout) leaves
its entries at the head of the queue, and the thread retries after a back-off that doubles from
``retry_min_s`` to ``retry_max_s``; once a send succeeds again the backlog drains in order. The queue holds
at most ``capacity`` entries: when it is full the *oldest* unsent entry is dropped for each new one, each
drop is counted (``dropped``), and the first drop of an outage is logged. The oldest unsent entries may be the
ones in flight: those are marked evicted instead (counted as dropped now); if their send fails they are not
put back, and if it succeeds after all they count as sent and no longer as dropped. ``close(timeout_s)`` sends what is
left for up to ``timeout_s`` seconds; what is still unsent then is counted as dropped and logged.

An entry is ``(key, value, timestamp_ms, step)``. Nothing here knows MLflow (``MetricSink`` in
``booster.tracking.training`` binds ``send`` to an MLflow run), so the logic is tested with a fake sender.
"""

from __future__ import annotations

import logging
import threading
import time
from collections import deque
from typing import Callable

log = logging.getLogger(__name__)

Entry = tuple[str, float, int, int]  # key, value, timestamp (ms), step


class MetricBuffer:
    def __init__(self, send: Callable[[list[Entry]], None], *, capacity: int = 100_000, batch: int = 500,
                 retry_min_s: float = 0.5, retry_max_s: float = 30.0, what: str = "the tracking server"):
        if capacity < 1 or batch < 1:
            raise ValueError("capacity and batch must be >= 1")
        self._send, self.capacity, self.batch = send, capacity, batch
        self.retry_min_s, self.retry_max_s, self.what = retry_min_s, retry_max_s, what
        self._queue: deque[Entry] = deque()
        self._inflight = 0  # entries taken by the sender and not yet confirmed
        self._evicted = 0  # of those, how many (the first ones) a full buffer dropped while they were in flight
        self._cond = threading.Condition()
        self._thread: threading.Thread | None = None
        self._closing = False
        self._deadline = float("inf")
        self.sent = 0  # entries the server accepted
        self.dropped = 0  # entries that never reached it (full buffer, or unsent at close)
        self.failures = 0  # failed send attempts
        self._down_since: float | None = None
        self._dropped_this_outage = False

    # -- the training side -------------------------------------------------------------------------
    def add(self, metrics: dict[str, float], step: int) -> None:
        """Queue ``metrics`` at ``step`` (one timestamp for all); never blocks on the server, never raises
        because of it."""
        ts = int(time.time() * 1000)
        with self._cond:
            if self._closing:
                raise RuntimeError("MetricBuffer.add after close()")
            for key, value in metrics.items():
                if self._unsent() >= self.capacity:  # drop the oldest unsent: in flight first, then queued
                    if self._inflight > self._evicted:
                        self._evicted += 1
                    else:
                        self._queue.popleft()
                    self._drop(1)
                self._queue.append((key, float(value), ts, int(step)))
            if self._thread is None:
                self._thread = threading.Thread(target=self._run, name="metric-buffer", daemon=True)
                self._thread.start()
            self._cond.notify_all()

    def pending(self) -> int:
        with self._cond:
            return self._unsent()

    def _unsent(self) -> int:
        """Entries queued or in flight, less those evicted while in flight (the caller holds the lock)."""
        return len(self._queue) + self._inflight - self._evicted

    def flush(self, timeout_s: float) -> bool:
        """Wait until every queued entry is sent (True) or ``timeout_s`` has passed (False)."""
        end = time.monotonic() + timeout_s
        with self._cond:
            while self._queue or self._inflight:
                left = end - time.monotonic()
                if left <= 0:
                    return False
                self._cond.wait(left)
            return True

    def close(self, timeout_s: float = 60.0) -> None:
        """Send what is left for at most ``timeout_s`` seconds, then stop; count and log what stayed unsent."""
        with self._cond:
            self._closing = True
            self._deadline = time.monotonic() + timeout_s
            self._cond.notify_all()
            thread = self._thread
        if thread is not None:
            thread.join(timeout_s + 1.0)
        with self._cond:
            unsent = self._unsent()
            self._queue.clear()
            self._inflight = self._evicted = 0
            if unsent:
                self.dropped += unsent
                log.warning("%d metric values were never sent: %s stayed unreachable for the %.0f s close() "
                            "waited (%d sent, %d dropped in all)", unsent, self.what, timeout_s, self.sent,
                            self.dropped)
            elif self.dropped:
                log.warning("%d metric values were dropped while %s was unreachable (buffer of %d full); "
                            "%d sent", self.dropped, self.what, self.capacity, self.sent)

    # -- the sender thread -------------------------------------------------------------------------
    def _drop(self, n: int) -> None:
        self.dropped += n
        if not self._dropped_this_outage:
            self._dropped_this_outage = True
            log.warning("metric buffer full (%d values) while %s is unreachable: dropping the oldest values "
                        "(counted; the total is logged when the server is back or training ends)",
                        self.capacity, self.what)

    def _run(self) -> None:
        delay = self.retry_min_s
        while True:
            with self._cond:
                while not self._queue and not self._closing:
                    self._cond.wait()
                if not self._queue or time.monotonic() >= self._deadline:
                    return
                entries = [self._queue.popleft() for _ in range(min(self.batch, len(self._queue)))]
                self._inflight = len(entries)
            try:
                self._send(entries)
            except Exception as err:  # noqa: BLE001 - any failure of the server is retried, never raised
                with self._cond:
                    self._queue.extendleft(reversed(entries[self._evicted:]))  # the evicted ones stay dropped
                    self._inflight = self._evicted = 0
                    self.failures += 1
                    if self._down_since is None:
                        self._down_since = time.monotonic()
                        log.warning("cannot log metrics to %s (%s: %s); buffering them (up to %d values) and "
                                    "retrying; training goes on", self.what, type(err).__name__,
                                    str(err).splitlines()[0][:200] if str(err) else "", self.capacity)
                    wait = min(delay, max(0.0, self._deadline - time.monotonic()))
                    delay = min(delay * 2, self.retry_max_s)
                    self._cond.wait(wait)
                continue
            with self._cond:
                self.dropped -= self._evicted  # they reached the server after all
                self._inflight = self._evicted = 0
                self.sent += len(entries)
                delay = self.retry_min_s
                if self._down_since is not None:
                    log.warning("%s is reachable again after %.0f s: sending the %d buffered metric values "
                                "(%d dropped so far)", self.what, time.monotonic() - self._down_since,
                                len(self._queue) + len(entries), self.dropped)
                    self._down_since = None
                    self._dropped_this_outage = False
                self._cond.notify_all()
