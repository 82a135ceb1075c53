"""The bounded metric buffer between training and the tracking server, with a fake sender that fails N
times: training's call never blocks nor raises, everything arrives in order once the server is back, and
what a full buffer drops is counted and logged. No server, no MLflow."""

from __future__ import annotations

import logging
import threading
import time

import pytest

from booster.tracking.metric_buffer import MetricBuffer

pytestmark = pytest.mark.timeout(60)


class FlakyServer:
    """``send(entries)``: fails the first ``fail`` calls (or while ``down`` is set), else stores them."""

    def __init__(self, fail: int = 0, delay_s: float = 0.0):
        self.fail, self.delay_s = fail, delay_s
        self.down = threading.Event()
        self.calls = 0
        self.got: list[tuple[str, float, int, int]] = []

    def __call__(self, entries):
        self.calls += 1
        time.sleep(self.delay_s)
        if self.calls <= self.fail or self.down.is_set():
            raise ConnectionError("connection refused")
        self.got.extend(entries)


def test_failures_are_retried_and_everything_arrives_in_order(caplog):
    server = FlakyServer(fail=3)
    buf = MetricBuffer(server, batch=7, retry_min_s=0.01, retry_max_s=0.05)
    with caplog.at_level(logging.WARNING, logger="booster.tracking.metric_buffer"):
        for step in range(50):
            buf.add({"loss": step / 10, "lr": 1e-3}, step)
        assert buf.flush(10)
        buf.close(5)
    assert [(k, v, s) for k, v, _, s in server.got] == [(k, v, s) for s in range(50)
                                                          for k, v in (("loss", s / 10), ("lr", 1e-3))]
    assert buf.sent == 100 and buf.dropped == 0 and buf.failures == 3
    assert "cannot log metrics" in caplog.text and "reachable again" in caplog.text


def test_add_never_waits_for_a_slow_or_dead_server():
    server = FlakyServer(delay_s=1.0)
    server.down.set()
    buf = MetricBuffer(server, retry_min_s=0.01)
    t0 = time.perf_counter()
    for step in range(200):
        buf.add({"loss": 1.0}, step)
    assert time.perf_counter() - t0 < 0.5  # 200 calls while every send takes a second and fails
    server.down.clear()
    assert buf.flush(15) and len(server.got) == 200
    buf.close(1)


class GatedServer(FlakyServer):
    """A down server whose first send blocks until ``release`` is set (``entered`` is set once it has begun), so
    a test can fill the buffer while the oldest entries are in flight."""

    def __init__(self):
        super().__init__()
        self.entered, self.release = threading.Event(), threading.Event()

    def __call__(self, entries):
        if not self.entered.is_set():
            self.entered.set()
            assert self.release.wait(10)
        return super().__call__(entries)


@pytest.mark.parametrize("first_send", ["fails", "succeeds"])
def test_a_full_buffer_drops_the_oldest_counts_and_logs_them(first_send, caplog):
    """25 values into a buffer of 10 while the server is down and the first send is held in flight (the oldest
    entries are then in the sender's hands, not in the queue): the newest 10 survive, in order. If the held send
    fails, the entries it carried were among the 15 dropped; if it succeeds after all, they count as sent."""
    server = GatedServer()
    server.down.set()
    buf = MetricBuffer(server, capacity=10, batch=4, retry_min_s=0.01, retry_max_s=0.02)
    with caplog.at_level(logging.WARNING, logger="booster.tracking.metric_buffer"):
        buf.add({"loss": 0.0}, 0)
        assert server.entered.wait(10)  # entry 0 (and maybe up to 3 more) is in flight
        for step in range(1, 25):
            buf.add({"loss": float(step)}, step)
        assert buf.pending() == 10 and buf.dropped == 15
        if first_send == "succeeds":
            server.down.clear()
        server.release.set()
        if first_send == "fails":
            deadline = time.monotonic() + 10
            while buf.failures < 1 and time.monotonic() < deadline:
                time.sleep(0.001)
            assert buf.failures >= 1
            server.down.clear()
        assert buf.flush(10)
        buf.close(5)
    steps = [s for *_, s in server.got]
    held = steps[:steps.index(15)]  # what the held send carried, when it succeeded
    assert steps[len(held):] == list(range(15, 25))  # the newest 10, in order
    if first_send == "fails":
        assert held == [] and buf.dropped == 15 and buf.sent == 10
    else:
        assert held == list(range(len(held))) and 1 <= len(held) <= 4
        assert buf.dropped == 15 - len(held) and buf.sent == 10 + len(held)
    assert "metric buffer full (10 values)" in caplog.text
    assert f"{buf.dropped} metric values were dropped" in caplog.text  # the total, at close


def test_close_gives_up_after_its_timeout_and_counts_the_unsent(caplog):
    server = FlakyServer()
    server.down.set()
    buf = MetricBuffer(server, retry_min_s=0.01, retry_max_s=0.05)
    for step in range(5):
        buf.add({"a": 1.0, "b": 2.0}, step)
    t0 = time.perf_counter()
    with caplog.at_level(logging.WARNING, logger="booster.tracking.metric_buffer"):
        buf.close(0.5)
    assert 0.4 < time.perf_counter() - t0 < 3.0
    assert buf.dropped == 10 and buf.sent == 0 and "10 metric values were never sent" in caplog.text
    with pytest.raises(RuntimeError, match="after close"):
        buf.add({"a": 1.0}, 6)
