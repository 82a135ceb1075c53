"""Stores on a real S3 API (a moto server): ingest -> info --verify -> torch Dataset equal to a local store;
nothing written under the working directory; a writer SIGKILLed between a shard and its manifest; two
concurrent assemblers; bad buckets, credentials and endpoints refused in one line with nothing written."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import numpy as np
import pytest

from tests.data.helpers import assert_reads_back_like_the_local_store, assert_same, procedural
from tests.storage_fixtures import bucket_keys, free_port, one_line_error

REPO = Path(__file__).resolve().parents[2]
SIZE = ["--height", "32", "--width", "48", "--max-disp", "8"]


def _ingest_argv(out: str, n: int = 8, *extra: str) -> list[str]:
    return ["ingest", "procedural", "--n", str(n), "--shard-size", "3", *SIZE, "--out", out, "--quiet", *extra]


def _bucket(uri: str) -> str:
    return uri.partition("://")[2].split("/", 1)[0]


@pytest.mark.timeout(120)
def test_ingest_to_s3_verifies_and_reads_back_the_same_samples_as_a_local_store(s3_bucket, s3_env, tmp_path,
                                                                                  monkeypatch, capsys):
    from booster.cli import main

    cwd = tmp_path / "cwd"
    cwd.mkdir()
    monkeypatch.chdir(cwd)
    uri = f"{s3_bucket}/stores/proc"
    assert main(_ingest_argv(uri)) == 0
    assert main(_ingest_argv(str(tmp_path / "local"))) == 0
    out = capsys.readouterr().out
    assert f"store {uri}: 8 samples in 3 shard(s)" in out
    keys = bucket_keys(s3_env, _bucket(s3_bucket))
    assert keys == ["stores/proc/manifest.json"] + [f"stores/proc/shard-{k:05d}.parquet" for k in range(3)]

    assert main(["info", uri, "--verify"]) == 0
    out = capsys.readouterr().out
    assert "all 3 shard checksums match" in out and f"store        {uri}" in out and "orphans" not in out

    assert_reads_back_like_the_local_store(uri, str(tmp_path / "local"), 8)
    from booster.train.data import open_store  # a train config's store path is the same URI

    assert [s.id for s in open_store(uri)] == sorted(f"procedural/s0-{i:06d}" for i in range(8))
    assert list(cwd.iterdir()) == []  # nothing under the working directory (no folder named "s3:")


KILL_SCRIPT = textwrap.dedent("""
    import sys, time
    sys.path.insert(0, {repo!r})
    import booster.data.store_writer as sw
    from tests.data.helpers import procedural
    mode = sys.argv[2]
    real_write_table, real_write_manifest = sw.pq.write_table, sw.write_manifest
    calls = {{"shards": 0}}

    def write_table(table, where, **kw):
        calls["shards"] += 1
        if mode == "mid-shard" and calls["shards"] == 3:
            import pyarrow as pa
            buf = pa.BufferOutputStream()
            real_write_table(table, buf, **kw)
            where.write(buf.getvalue().to_pybytes()[:2000])  # half a shard streamed, then SIGKILL
            print("READY", flush=True)
            time.sleep(120)
        return real_write_table(table, where, **kw)

    def write_manifest(store, m):
        if mode == "after-shard" and len(m.shards) == 3:
            print("READY", flush=True)  # shard 3 is in the bucket, the manifest listing it is not
            time.sleep(120)
        return real_write_manifest(store, m)

    sw.pq.write_table, sw.write_manifest = write_table, write_manifest
    w = sw.StoreWriter(sys.argv[1], "h", shard_size=3)
    for i in range(10):
        w.add(procedural(i))
    w.close()
""")


@pytest.mark.timeout(120)
@pytest.mark.parametrize("mode", ["mid-shard", "after-shard"])
def test_a_writer_killed_between_a_shard_and_its_manifest_leaves_no_half_shard_and_the_rerun_completes(
        s3_bucket, s3_env, tmp_path, mode, capsys):
    from booster.cli import main
    from booster.data.store import StereoStore, StoreWriter, read_manifest

    uri = f"{s3_bucket}/st"
    script = tmp_path / "writer.py"
    script.write_text(KILL_SCRIPT.format(repo=str(REPO)))
    proc = subprocess.Popen([sys.executable, str(script), uri, mode], env=dict(os.environ, OMP_NUM_THREADS="1"),
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True)
    try:
        line = proc.stdout.readline()
        assert line.strip() == "READY", proc.stderr.read()[-2000:]
    finally:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait(timeout=30)
    assert proc.returncode == -signal.SIGKILL
    keys = bucket_keys(s3_env, _bucket(s3_bucket))
    listed = ["st/manifest.json", "st/shard-00000.parquet", "st/shard-00001.parquet"]
    # mid-shard: the half-streamed upload is not visible at all; after-shard: shard 3 is whole but unlisted
    assert keys == (listed if mode == "mid-shard" else listed + ["st/shard-00002.parquet"])
    m = read_manifest(uri)
    assert not m.complete and [s.name for s in m.shards] == ["shard-00000.parquet", "shard-00001.parquet"]
    store = StereoStore(uri)
    assert sorted(store.ids) == [f"p{i:04d}" for i in range(6)]  # readers see what the manifest lists only
    assert store.orphans() == ([] if mode == "mid-shard" else ["shard-00002.parquet"])
    assert main(["info", uri]) == 0
    out = capsys.readouterr().out
    assert ("orphans      1 unlisted shard object(s)" in out) == (mode == "after-shard")

    w = StoreWriter(uri, "h", shard_size=3, resume=True)
    assert w.done_ids == {f"p{i:04d}" for i in range(6)}  # from the manifest; the orphan is not adopted
    for i in range(6, 10):
        w.add(procedural(i))
    m = w.close()
    store = StereoStore(uri, check_sha256=True)
    assert m.complete and sorted(store.ids) == [f"p{i:04d}" for i in range(10)] and len(store) == 10
    assert store.verify() == []
    for i, sid in enumerate(store.ids):
        assert_same(store[i], procedural(int(sid[1:])))
    # the orphan's name is never reused: after it, the rerun's shards take the next free names
    rest = ["shard-00002.parquet", "shard-00003.parquet"] if mode == "mid-shard" else \
        ["shard-00003.parquet", "shard-00004.parquet"]
    assert [s.name for s in m.shards] == ["shard-00000.parquet", "shard-00001.parquet", *rest]


@pytest.mark.timeout(120)
def test_two_concurrent_assemblers_on_s3_list_every_shard_once_and_lose_no_entry(s3_bucket):
    import threading

    from booster.data.manifest import read_manifest
    from booster.data.shard_sink import ManifestAssembler, write_named_shard
    from booster.data.store import StereoStore
    from tests.data.test_store_sink import H, _row

    uri = f"{s3_bucket}/shared"
    a, b = ManifestAssembler(uri, H, min_interval_s=0), ManifestAssembler(uri, H, min_interval_s=0)
    errors: list = []

    def job(asm, start):
        try:
            for k in range(start, 16, 2):
                rows = [_row(k)]
                asm.add_shard(write_named_shard(uri, rows, H), [rows[0]["id"]], ["src"])
                asm.merge()
            asm.reject(f"bad{start}", "why")
            asm.close()
        except Exception as err:  # noqa: BLE001 - reported by the main thread
            errors.append(err)

    ts = [threading.Thread(target=job, args=(a, 0)), threading.Thread(target=job, args=(b, 1))]
    for t in ts:
        t.start()
    for t in ts:
        t.join(timeout=100)
    assert errors == []
    m = read_manifest(uri)
    assert m.rows == 16 and len({s.name for s in m.shards}) == 16 and m.source_counts == {"src": 16}
    assert sorted(r.id for r in m.rejected) == ["bad0", "bad1"] and m.complete
    st = StereoStore(uri)
    assert sorted(st.ids) == [f"s{k:03d}" for k in range(16)]  # each id in exactly one listed shard
    assert st.orphans() == []


@pytest.mark.timeout(60)
def test_a_missing_bucket_is_one_line_exit_2_and_nothing_is_written(s3_env, tmp_path, monkeypatch, capsys):
    from booster.cli import main

    monkeypatch.chdir(tmp_path)
    uri = "s3://no-such-bucket-for-booster/store"
    assert main(_ingest_argv(uri, 2)) == 2
    one_line_error(capsys, uri, "bucket", "does not exist")
    assert main(["info", uri]) == 2
    one_line_error(capsys, uri, "does not exist")
    assert list(tmp_path.iterdir()) == []


@pytest.mark.timeout(60)
def test_refused_credentials_are_one_line_exit_2_and_nothing_is_written(s3_bucket, s3_env, request, tmp_path,
                                                                         monkeypatch, capsys):
    from booster.cli import main

    monkeypatch.chdir(tmp_path)
    uri = f"{s3_bucket}/store"
    with_auth = request.getfixturevalue("s3_refuses_credentials")  # after the bucket exists
    assert with_auth == s3_env
    assert main(_ingest_argv(uri, 2)) == 2
    one_line_error(capsys, uri, "access denied", "AWS_ACCESS_KEY_ID")
    from moto import settings

    settings.INITIAL_NO_AUTH_ACTION_COUNT = float("inf")  # look with a key the server accepts again
    assert bucket_keys(s3_env, _bucket(s3_bucket)) == []
    assert list(tmp_path.iterdir()) == []


@pytest.mark.timeout(60)
def test_an_unreachable_endpoint_gives_up_within_seconds_in_one_line(s3_env, tmp_path, monkeypatch, capsys):
    from booster.cli import main

    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("AWS_ENDPOINT_URL", f"http://127.0.0.1:{free_port()}")  # nothing listens there
    uri = "s3://some-bucket/store"
    t = time.monotonic()
    assert main(_ingest_argv(uri, 2)) == 2
    elapsed = time.monotonic() - t
    one_line_error(capsys, uri, "cannot reach", "AWS_ENDPOINT_URL")
    assert elapsed < 20, f"took {elapsed:.1f} s to give up"
    assert list(tmp_path.iterdir()) == []


def test_a_store_read_is_the_same_through_a_file_uri(tmp_path):
    from booster.data.store import StereoStore, StoreWriter

    with StoreWriter(f"file://{tmp_path / 'st'}", "h", shard_size=2) as w:
        for i in range(3):
            w.add(procedural(i))
    a, b = StereoStore(tmp_path / "st"), StereoStore(f"file://{tmp_path / 'st'}")
    assert a.path == b.path == str(tmp_path / "st") and a.ids == b.ids
    assert np.array_equal(a[2].left, b[2].left)


def test_pseudo_label_refuses_a_remote_store_in_one_line_and_writes_nothing(s3_bucket, s3_env, tmp_path,
                                                                             monkeypatch, capsys):
    from booster.cli import main

    monkeypatch.chdir(tmp_path)
    uri = f"{s3_bucket}/st"
    assert main(_ingest_argv(uri, 2)) == 0
    before = bucket_keys(s3_env, _bucket(s3_bucket))
    assert main(["pseudo-label", uri, "--no-progress"]) == 2
    one_line_error(capsys, uri, "local copy")
    assert bucket_keys(s3_env, _bucket(s3_bucket)) == before and list(tmp_path.iterdir()) == []
