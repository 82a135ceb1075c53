"""booster.storage.lock.locked: no lost update among concurrent read-modify-writes, on the local disk (flock)
and on a real S3 API and a GCS emulator (a waited-for Lease); a dead holder's lease is taken over once it
expires."""

from __future__ import annotations

import threading
import time

import pytest

from booster import storage
from booster.storage.lock import locked
from tests.storage.test_storage import BUCKET_FIXTURES


@pytest.fixture(params=["local", "s3", "gs"])
def root(request, tmp_path):
    if request.param == "local":
        return str(tmp_path)
    return request.getfixturevalue(BUCKET_FIXTURES[request.param]) + "/prefix"


@pytest.fixture(params=["s3", "gs"])
def bucket(request):
    return request.getfixturevalue(BUCKET_FIXTURES[request.param])


@pytest.mark.timeout(120)
def test_concurrent_increments_under_the_lock_lose_nothing(root):
    counter, lock = storage.join(root, "counter.txt"), storage.join(root, ".counter.lock")
    storage.write_text(counter, "0")
    errors: list = []

    def bump(times: int) -> None:
        try:
            for _ in range(times):
                with locked(lock):
                    n = int(storage.read_text(counter))
                    time.sleep(0.002)  # widen the window a lost update needs
                    storage.write_text(counter, str(n + 1))
        except Exception as err:  # noqa: BLE001 - reported by the main thread
            errors.append(err)

    ts = [threading.Thread(target=bump, args=(4,)) for _ in range(3)]
    for t in ts:
        t.start()
    for t in ts:
        t.join(timeout=100)
    assert errors == [] and int(storage.read_text(counter)) == 12


@pytest.mark.timeout(60)
def test_a_dead_holders_lease_is_taken_over_after_it_expires(bucket):
    lock = f"{bucket}/.x.lock"
    storage.Lease.acquire(lock, owner="dead-host:1:gone", ttl_s=1.0)  # never released: its holder "died"
    t = time.monotonic()
    with locked(lock, ttl_s=30.0):
        waited = time.monotonic() - t
    assert 0.5 <= waited < 10  # waited for the expiry, then took the lease over
    with pytest.raises(storage.StorageError, match="still locked"):
        storage.Lease.acquire(lock, owner="live-host:2:busy", ttl_s=60.0)
        with locked(lock, timeout_s=0.3):
            pass
