"""gs:// on a GCS JSON API (gcp-storage-emulator, ``tests/gcs_emulator.py``), reached only through the standard
Google environment (``STORAGE_EMULATOR_HOST``). The primitives shared with local and S3 (round trips, create_once,
leases, locks, TreePath) are the parametrised tests of test_storage.py, test_lock.py and test_tree.py; here: what
is GCS's own — the emulator's missing precondition, the filesystem and client built from the environment, deletes,
listings, a store written end to end, and the one-line errors."""

from __future__ import annotations

import os
import pickle
import sys
import time

import pytest

from booster import storage
from booster.storage.filesystems import clear_cache
from tests.data.helpers import assert_reads_back_like_the_local_store
from tests.storage_fixtures import free_port, gcs_admin, gcs_keys, one_line_error

SIZE = ["--height", "32", "--width", "48", "--max-disp", "8"]


def _ingest_argv(out: str, n: int) -> list[str]:
    return ["ingest", "procedural", "--n", str(n), "--shard-size", "3", *SIZE, "--out", out, "--quiet"]


def _bucket(uri: str) -> str:
    return uri.partition("://")[2].split("/", 1)[0]


# ------------------------------------------------------------------------------------------- the emulator
@pytest.mark.timeout(60)
def test_the_bare_emulator_ignores_if_generation_match_and_the_tests_emulator_enforces_it(gcs_bucket, gcs_env):
    """Why tests/gcs_emulator.py adds the precondition: without it no exclusive create can be tested. When a
    gcp-storage-emulator release honours ``ifGenerationMatch``, the first half fails: drop the addition then."""
    from gcp_storage_emulator.server import create_server
    from google.api_core.exceptions import PreconditionFailed

    port = free_port()
    bare = create_server("127.0.0.1", port, in_memory=True, default_bucket="bare")
    bare.start()
    try:
        blob = gcs_admin(f"http://127.0.0.1:{port}").bucket("bare").blob("marker")
        blob.upload_from_string(b"first", if_generation_match=0)
        blob.upload_from_string(b"second", if_generation_match=0)  # GCS answers 412 here; the emulator replaces
        assert blob.download_as_bytes() == b"second"
    finally:
        bare.stop()
    blob = gcs_admin(gcs_env).bucket(_bucket(gcs_bucket)).blob("marker")
    blob.upload_from_string(b"first", if_generation_match=0)
    with pytest.raises(PreconditionFailed):
        blob.upload_from_string(b"second", if_generation_match=0)
    blob.reload()
    blob.upload_from_string(b"third", if_generation_match=blob.generation)  # the live generation: accepted
    assert blob.download_as_bytes() == b"third"


# --------------------------------------------------------------------------------- filesystem and client
def test_the_filesystem_comes_from_storage_emulator_host_is_cached_and_travels_pickled(gcs_bucket, gcs_env,
                                                                                        monkeypatch):
    from pyarrow import fs

    uri = f"{gcs_bucket}/k/x.bin"
    storage.write_bytes(uri, b"payload")
    a, path = storage.filesystem(uri)
    assert isinstance(a, fs.GcsFileSystem) and path == uri[len("gs://"):]
    assert storage.filesystem(f"{gcs_bucket}/other")[0] is a  # one per environment, not per call
    copy = pickle.loads(pickle.dumps(a))  # what Ray hands a worker (Train's storage_filesystem, Data's reads)
    with copy.open_input_stream(path, compression=None) as f:
        assert f.read() == b"payload"
    assert storage.read_bytes(uri.replace("gs://", "gcs://", 1)) == b"payload"  # gcs:// is the same store

    monkeypatch.setenv("STORAGE_EMULATOR_HOST", gcs_env.removeprefix("http://"))  # HOST:PORT, as emulators print it
    b, _ = storage.filesystem(uri)
    assert b is a and storage.read_bytes(uri) == b"payload"  # the same endpoint, so the same filesystem


def test_the_client_is_reused_for_one_environment_and_renewed_when_it_changes(gcs_env, monkeypatch):
    from booster.storage.gcs_client import gcs_client

    a = gcs_client()
    assert gcs_client() is a and a._connection.API_BASE_URL == gcs_env
    monkeypatch.setenv("STORAGE_EMULATOR_HOST", "http://127.0.0.1:9")
    c = gcs_client()
    assert c is not a and c._connection.API_BASE_URL == "http://127.0.0.1:9"
    monkeypatch.setenv("STORAGE_EMULATOR_HOST", gcs_env)
    monkeypatch.setenv("GOOGLE_CLOUD_PROJECT", "other")
    assert gcs_client() is not a and gcs_client().project == "other"


def test_without_google_cloud_storage_gs_is_refused_in_one_line_naming_the_extra(gcs_bucket, monkeypatch):
    storage.write_bytes(f"{gcs_bucket}/x/a.bin", b"x")  # pyarrow's part needs no google-cloud-storage
    monkeypatch.setitem(sys.modules, "google.cloud.storage", None)  # not installed
    for call in (lambda: storage.create_once(f"{gcs_bucket}/DONE", b""), lambda: storage.list_dir(gcs_bucket),
                 lambda: storage.remove_tree(f"{gcs_bucket}/x")):
        with pytest.raises(storage.StorageError, match=r"gs://.*: gs:// needs google-cloud-storage .*booster\[gcs\]"):
            call()


# ------------------------------------------------------------------------------------- deletes, listings
def test_remove_tree_leaves_no_object_and_no_marker_and_keeps_the_bucket(gcs_bucket, gcs_env):
    bucket = _bucket(gcs_bucket)
    for rel in ("p/a.bin", "p/sub/b.bin", "p-x/keep.bin", "top.bin"):
        storage.write_bytes(f"{gcs_bucket}/{rel}", b"x")
    filesystem_, _ = storage.filesystem(gcs_bucket)
    filesystem_.create_dir(f"{bucket}/p/made")  # pyarrow's folder marker objects "p/" and "p/made/"
    assert "p/made/" in gcs_keys(gcs_env, bucket)
    assert [(e.name, e.is_dir) for e in storage.list_dir(f"{gcs_bucket}/p")] == [
        ("a.bin", False), ("made", True), ("sub", True)]  # folders with and without a marker, once each
    storage.remove_tree(f"{gcs_bucket}/p")
    assert gcs_keys(gcs_env, bucket) == ["p-x/keep.bin", "top.bin"]  # a sibling sharing the prefix "p" stays
    assert not storage.exists(f"{gcs_bucket}/p")
    storage.remove_tree(f"{gcs_bucket}/p")  # missing_ok
    with pytest.raises(storage.StorageError, match=r"/p: removing failed: no such"):
        storage.remove_tree(f"{gcs_bucket}/p", missing_ok=False)
    storage.remove_tree(gcs_bucket)  # a bare bucket: every object goes, the bucket stays
    assert gcs_keys(gcs_env, bucket) == [] and storage.is_dir(gcs_bucket)
    assert storage.list_dir(f"{gcs_bucket}/p") == [] and storage.list_dir("gs://no-such-bucket-here/x") == []


# ----------------------------------------------------------------------------------------------- a store
@pytest.mark.timeout(120)
def test_ingest_to_gcs_reads_back_the_same_ids_and_arrays_as_a_local_store(gcs_bucket, gcs_env, tmp_path,
                                                                           monkeypatch, capsys):
    from booster.cli import main

    cwd = tmp_path / "cwd"
    cwd.mkdir()
    monkeypatch.chdir(cwd)
    uri = f"{gcs_bucket}/stores/proc"
    assert main(_ingest_argv(uri, 12)) == 0
    assert main(_ingest_argv(str(tmp_path / "local"), 12)) == 0
    assert f"store {uri}: 12 samples in 4 shard(s)" in capsys.readouterr().out
    assert gcs_keys(gcs_env, _bucket(gcs_bucket)) == (
        ["stores/proc/manifest.json"] + [f"stores/proc/shard-{k:05d}.parquet" for k in range(4)])

    assert main(["info", uri, "--verify"]) == 0
    out = capsys.readouterr().out
    assert "all 4 shard checksums match" in out and f"store        {uri}" in out and "orphans" not in out

    assert_reads_back_like_the_local_store(uri, str(tmp_path / "local"), 12)
    assert list(cwd.iterdir()) == []  # nothing under the working directory (no folder named "gs:")


@pytest.fixture()
def ray_reaching_gcs(gcs_env, monkeypatch):
    """The shared local Ray cluster (conftest ``ray_session``'s settings), its job runtime env what a driver that
    joins a cluster gives it (:func:`booster.runtime.ray_session.joined_runtime_env` of this environment). The
    cluster is started without the emulator's variable in its own environment, so its workers reach the emulator
    only if the Google variables are among those forwarded. A cluster started with another runtime env is
    restarted once with this one."""
    import ray

    from booster.runtime.ray_session import joined_runtime_env

    runtime_env = joined_runtime_env(dict(os.environ))["runtime_env"]
    assert runtime_env["env_vars"]["STORAGE_EMULATOR_HOST"] == gcs_env
    if ray.is_initialized() and dict(ray.get_runtime_context().runtime_env.get("env_vars") or {}) != \
            runtime_env["env_vars"]:
        ray.shutdown()
    if not ray.is_initialized():
        monkeypatch.delenv("STORAGE_EMULATOR_HOST")  # the raylet and its workers inherit this process's env
        ray.init(num_cpus=4, include_dashboard=False, log_to_driver=False, configure_logging=False,
                 object_store_memory=512 * 1024 * 1024, runtime_env=runtime_env)
        monkeypatch.setenv("STORAGE_EMULATOR_HOST", gcs_env)
    return ray


@pytest.mark.ray
@pytest.mark.timeout(300)
def test_ingest_on_ray_workers_writes_the_store_to_gcs(gcs_bucket, gcs_env, ray_reaching_gcs, tmp_path, capsys):
    """Two Ray workers decode, check and write the shards into the bucket (``--workers 2``); the store reads back
    as the same command's local store."""
    from booster.cli import main

    uri = f"{gcs_bucket}/stores/on-ray"
    assert main([*_ingest_argv(uri, 12), "--workers", "2"]) == 0, capsys.readouterr().err
    assert main(_ingest_argv(str(tmp_path / "local"), 12)) == 0
    keys = gcs_keys(gcs_env, _bucket(gcs_bucket))
    assert "stores/on-ray/manifest.json" in keys and sum(k.endswith(".parquet") for k in keys) >= 2, keys
    assert_reads_back_like_the_local_store(uri, str(tmp_path / "local"), 12, ordered=False)


# ---------------------------------------------------------------------------------------- one-line errors
@pytest.mark.timeout(60)
def test_a_missing_bucket_is_one_line_exit_2_and_nothing_is_written(gcs_env, tmp_path, monkeypatch, capsys):
    from booster.cli import main

    monkeypatch.chdir(tmp_path)
    uri = "gs://no-such-bucket-for-booster/store"
    assert main(_ingest_argv(uri, 2)) == 2
    one_line_error(capsys, uri, "bucket", "does not exist")
    assert main(["info", uri]) == 2
    one_line_error(capsys, uri, "does not exist")
    with pytest.raises(storage.StorageError, match=f"{uri}/DONE: creating failed: the bucket does not exist"):
        storage.create_once(f"{uri}/DONE", b"")  # through google-cloud-storage: 404 on an upload
    with pytest.raises(storage.StorageError, match=f"{uri}/x: writing failed: the bucket does not exist"):
        storage.write_bytes(f"{uri}/x", b"")  # through pyarrow
    assert list(tmp_path.iterdir()) == []


@pytest.mark.timeout(60)
def test_an_unreachable_endpoint_gives_up_within_seconds_in_one_line(gcs_env, tmp_path, monkeypatch, capsys):
    from booster.cli import main

    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("STORAGE_EMULATOR_HOST", f"http://127.0.0.1:{free_port()}")  # nothing listens there
    clear_cache()
    uri = "gs://some-bucket/store"
    t = time.monotonic()
    assert main(_ingest_argv(uri, 2)) == 2
    elapsed = time.monotonic() - t
    one_line_error(capsys, uri, "cannot reach the object store at http://127.0.0.1:", "STORAGE_EMULATOR_HOST")
    assert elapsed < 20, f"took {elapsed:.1f} s to give up"
    t = time.monotonic()
    with pytest.raises(storage.StorageError, match=f"{uri}/DONE: creating failed: cannot reach"):
        storage.create_once(f"{uri}/DONE", b"")  # google-cloud-storage's retries stop in seconds as well
    assert time.monotonic() - t < 20
    assert list(tmp_path.iterdir()) == []


@pytest.mark.timeout(60)
def test_an_unreadable_credentials_file_is_one_line_exit_2(tmp_path, monkeypatch, capsys):
    """No emulator: Google itself, with GOOGLE_APPLICATION_CREDENTIALS naming a file that is not there. The
    emulator checks no credentials, so a refused key cannot be shown on it; a key that cannot be loaded fails
    before any request, the same here as on any machine."""
    from booster.cli import main

    monkeypatch.chdir(tmp_path)
    monkeypatch.delenv("STORAGE_EMULATOR_HOST", raising=False)
    monkeypatch.setenv("GOOGLE_APPLICATION_CREDENTIALS", str(tmp_path / "missing-key.json"))
    clear_cache()
    uri = "gs://some-bucket/store"
    assert main(_ingest_argv(uri, 2)) == 2
    one_line_error(capsys, uri, "no usable Google credentials", "GOOGLE_APPLICATION_CREDENTIALS")
    with pytest.raises(storage.StorageError, match=f"{uri}/DONE: creating failed: no usable Google credentials"):
        storage.create_once(f"{uri}/DONE", b"")
    with pytest.raises(storage.StorageError, match=f"{uri}: listing failed: no usable Google credentials"):
        storage.list_dir(uri)
    assert list(tmp_path.iterdir()) == []
