"""booster.storage on the local disk, on a real S3 API (moto server) and on a GCS JSON API (gcp-storage-emulator):
the same calls, the same results; whole-or-absent writes; exclusive creates with one winner; leases; one-line
errors for bad locations. GCS-only behaviour is in test_gcs.py."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import threading
import time

import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from booster import storage
from booster.storage.filesystems import clear_cache
from tests.storage_fixtures import bucket_keys, free_port, gcs_keys

#: the fixture of a fresh bucket, per scheme
BUCKET_FIXTURES = {"s3": "s3_bucket", "gs": "gcs_bucket"}


@pytest.fixture(params=["local", "s3", "gs"])
def root(request, tmp_path):
    """A folder on each filesystem: a tmp dir, a fresh moto bucket, or a fresh bucket on the GCS emulator."""
    if request.param == "local":
        return str(tmp_path / "root")
    clear_cache()
    return request.getfixturevalue(BUCKET_FIXTURES[request.param]) + "/prefix"


# ------------------------------------------------------------------------------------------- locations
def test_locations_normalise_join_and_split(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert storage.normalize("s3://b-x/k/") == "s3://b-x/k"
    assert storage.normalize("rel/dir") == str(tmp_path / "rel" / "dir")
    assert storage.normalize("file:///abs/x") == "/abs/x"
    assert storage.join("s3://bucket/a", "b", "c.json") == "s3://bucket/a/b/c.json"
    assert storage.join("rel", "x") == str(tmp_path / "rel" / "x")
    assert storage.parent("s3://bucket/a/b") == "s3://bucket/a" and storage.parent("s3://bucket/a") == "s3://bucket"
    assert storage.basename("gs://bucket/a/b.parquet") == "b.parquet"
    assert storage.is_remote("s3://x/y") and storage.is_remote("gs://x") and not storage.is_remote("/x")
    assert not storage.is_remote("file:///x") and not storage.is_remote("C:rel")
    assert storage.local_path("rel") == tmp_path / "rel"
    with pytest.raises(storage.StorageError, match="needs a local path"):
        storage.local_path("s3://bucket/x")
    with pytest.raises(storage.StorageError, match="unsupported scheme 'ftp://'"):
        storage.normalize("ftp://host/x")
    with pytest.raises(storage.StorageError, match="no bucket"):
        storage.normalize("s3:///key")


# ---------------------------------------------------------------------------------------- file round trips
def test_write_read_list_remove_round_trip(root):
    a, b = storage.join(root, "a.bin"), storage.join(root, "sub", "b.txt")
    assert not storage.exists(a) and storage.list_dir(root) == []
    storage.write_bytes(a, b"\x00\x01payload")
    storage.write_text(b, "héllo")
    assert storage.read_bytes(a) == b"\x00\x01payload" and storage.read_text(b) == "héllo"
    assert storage.size(a) == 9 and storage.exists(b)
    storage.write_bytes(a, b"replaced")  # replaces, whole
    assert storage.read_bytes(a) == b"replaced"
    names = [(e.name, e.is_dir) for e in storage.list_dir(root)]
    assert names == [("a.bin", False), ("sub", True)]
    assert storage.is_dir(storage.join(root, "sub")) and not storage.is_dir(a)
    storage.remove(a)
    storage.remove(a)  # missing_ok
    with pytest.raises(storage.StorageError, match="a.bin"):
        storage.remove(a, missing_ok=False)
    storage.remove_tree(storage.join(root, "sub"))
    assert storage.list_dir(root) == []


def test_open_output_streams_a_parquet_file_and_open_input_reads_it(root):
    loc = storage.join(root, "t.parquet")
    table = pa.table({"id": [f"s{i}" for i in range(100)], "v": list(range(100))})
    with storage.open_output(loc) as f:
        pq.write_table(table, f, row_group_size=10)
    with storage.open_input(loc) as f:
        back = pq.ParquetFile(f).read()
    assert back.equals(table)


def test_a_raising_writer_leaves_nothing_behind(root):
    loc = storage.join(root, "half.parquet")
    with pytest.raises(RuntimeError):
        with storage.open_output(loc) as f:
            f.write(b"PAR1 half a shard")
            raise RuntimeError("writer died")
    assert not storage.exists(loc)
    assert [e.name for e in storage.list_dir(root)] == []  # no temp file either


def test_a_killed_local_writer_leaves_only_a_hidden_temp_file(tmp_path):
    target = tmp_path / "big.bin"
    code = textwrap.dedent(f"""
        import os, time
        from booster import storage
        with storage.open_output({str(target)!r}) as f:
            f.write(b"x" * 1000); f.flush(); print("written", flush=True); time.sleep(60)
    """)
    proc = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True)
    assert proc.stdout.readline().strip() == "written"
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait(timeout=30)
    assert not target.exists()
    assert [p.name.startswith(".big.bin.tmp-") for p in tmp_path.iterdir()] == [True]


# ------------------------------------------------------------------------------------------ create_once
def test_create_once_creates_only_once(root):
    loc = storage.join(root, "DONE.json")
    assert storage.create_once(loc, b"first") is True
    assert storage.create_once(loc, b"second") is False
    assert storage.read_bytes(loc) == b"first"


def test_create_once_has_exactly_one_winner_among_concurrent_writers(root):
    loc = storage.join(root, "marker")
    wins: list[int] = []
    barrier = threading.Barrier(8)

    def race(i: int) -> None:
        barrier.wait()
        if storage.create_once(loc, f"writer {i}".encode()):
            wins.append(i)

    threads = [threading.Thread(target=race, args=(i,)) for i in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=60)
    assert not any(t.is_alive() for t in threads)
    assert len(wins) == 1 and storage.read_text(loc) == f"writer {wins[0]}"


# ------------------------------------------------------------------------------------------------ leases
def test_a_live_lease_refuses_a_second_writer_and_release_frees_it(root):
    first = storage.Lease.acquire(root, owner="a", ttl_s=300)
    assert first.still_held()
    with pytest.raises(storage.LeaseHeld, match="another writer holds it \\(a,"):
        storage.Lease.acquire(root, owner="b", ttl_s=300)
    first.renew()
    assert first.still_held()
    first.release()
    assert not first.still_held()
    with storage.Lease.acquire(root, owner="b", ttl_s=300) as second:
        assert second.still_held() and second.generation > first.generation


def test_an_expired_lease_is_taken_over_and_logged_and_its_holder_learns_it(root, caplog):
    stale = storage.Lease.acquire(root, owner="dead-writer", ttl_s=0.2)
    time.sleep(0.3)
    with caplog.at_level("WARNING"):
        fresh = storage.Lease.acquire(root, owner="new-writer", ttl_s=300)
    assert "taking over the expired lease of dead-writer" in caplog.text
    assert fresh.still_held() and not stale.still_held()
    with pytest.raises(storage.LeaseHeld, match="taken over"):
        stale.renew()


def test_concurrent_takeovers_of_an_expired_lease_have_one_winner(root):
    storage.Lease.acquire(root, owner="dead", ttl_s=0.1)
    time.sleep(0.2)
    held, refused = [], []
    barrier = threading.Barrier(6)

    def take(i: int) -> None:
        barrier.wait()
        try:
            held.append(storage.Lease.acquire(root, owner=f"w{i}", ttl_s=300))
        except storage.LeaseHeld:
            refused.append(i)

    threads = [threading.Thread(target=take, args=(i,)) for i in range(6)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=60)
    assert not any(t.is_alive() for t in threads)
    assert len(held) == 1 and len(refused) == 5 and held[0].still_held()


# -------------------------------------------------------------------------------------------- bad input
def test_access_check_names_a_missing_bucket(s3_env):
    clear_cache()
    with pytest.raises(storage.StorageError, match=r"s3://no-such-bucket-here/x: the bucket 'no-such-bucket-here' "
                                                   r"does not exist"):
        storage.check_access("s3://no-such-bucket-here/x")


def test_access_check_names_an_unreachable_endpoint(monkeypatch):
    monkeypatch.setenv("AWS_ENDPOINT_URL", f"http://127.0.0.1:{free_port()}")  # nothing listens there
    monkeypatch.setenv("AWS_ACCESS_KEY_ID", "k")
    monkeypatch.setenv("AWS_SECRET_ACCESS_KEY", "s")
    monkeypatch.setenv("AWS_DEFAULT_REGION", "us-east-1")
    clear_cache()
    t0 = time.monotonic()
    with pytest.raises(storage.StorageError, match=r"s3://some-bucket/x: .*cannot reach the object store at "
                                                   r"http://127.0.0.1:\d+: check AWS_ENDPOINT_URL"):
        storage.check_access("s3://some-bucket/x")
    assert time.monotonic() - t0 < 30  # gives up in seconds, not minutes


def test_access_check_names_refused_credentials(s3_refuses_credentials):
    clear_cache()
    with pytest.raises(storage.StorageError, match="s3://any-bucket/x: .*access denied: check AWS_ACCESS_KEY_ID"):
        storage.check_access("s3://any-bucket/x")


def test_access_check_writes_nothing(root):
    storage.check_access(root)
    assert storage.list_dir(root) == []
    if root.startswith("s3://"):
        endpoint = os.environ["AWS_ENDPOINT_URL"]
        assert bucket_keys(endpoint, root[5:].split("/")[0]) == []
    if root.startswith("gs://"):
        assert gcs_keys(os.environ["STORAGE_EMULATOR_HOST"], root[5:].split("/")[0]) == []


def test_access_check_names_a_read_only_folder(tmp_path):
    if os.geteuid() == 0:
        # root ignores permission bits: a path under a regular file is refused the same way for everyone
        blocker = tmp_path / "file"
        blocker.write_text("x")
        with pytest.raises(storage.StorageError, match="is a file, not a folder"):
            storage.check_access(str(blocker / "out"))
        return
    ro = tmp_path / "ro"
    ro.mkdir(mode=0o555)
    with pytest.raises(storage.StorageError, match="permission denied"):
        storage.check_access(str(ro / "out"))
