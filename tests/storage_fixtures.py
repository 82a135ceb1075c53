"""A real S3 API and a GCS JSON API for tests: a moto server and gcp-storage-emulator on 127.0.0.1, reached
exactly as AWS and Google would be.

Fixtures (imported into ``tests/conftest.py``, so every test can ask for them):

* ``moto_endpoint`` (session): a ``moto.server.ThreadedMotoServer`` on a free loopback port, started once
  and stopped at the end of the session; its ``http://127.0.0.1:PORT`` URL.
* ``s3_env``: the standard AWS variables (``AWS_ENDPOINT_URL``, ``AWS_ACCESS_KEY_ID``,
  ``AWS_SECRET_ACCESS_KEY``, ``AWS_DEFAULT_REGION``) pointed at that server for one test (monkeypatch).
* ``s3_bucket``: a fresh, empty bucket on that server for one test; yields its ``s3://name`` URI and
  empties and deletes it afterwards.
* ``s3_refuses_credentials``: while the test runs, the server checks access keys (moto's IAM auth with
  ``INITIAL_NO_AUTH_ACTION_COUNT = 0``), so every request answers 403 InvalidAccessKeyId.

moto accepts any access key by default; bucket names follow S3's rules (3-63 lower-case characters).

GCS, on ``gcp-storage-emulator`` (``tests/gcs_emulator.py``: its own process, in memory, with GCS's
``ifGenerationMatch`` rule added, which the emulator lacks):

* ``gcs_endpoint`` (session): the emulator on a free loopback port, started once, stopped by its process id at
  the end of the session; its ``http://127.0.0.1:PORT`` URL.
* ``gcs_env``: the standard Google variable ``STORAGE_EMULATOR_HOST`` pointed at it for one test (and no
  ``GOOGLE_APPLICATION_CREDENTIALS`` / ``GOOGLE_CLOUD_PROJECT`` from the shell); returns the URL.
* ``gcs_bucket``: a fresh, empty bucket there for one test; yields its ``gs://name`` URI and deletes its objects
  and the bucket afterwards. ``gcs_keys(endpoint, bucket)`` lists a bucket's object names.

The emulator checks no credentials, so refused Google credentials cannot be shown on it.

``one_line_error(capsys, uri, *words)``: the command's stderr is one line naming ``uri`` and holding each word.
"""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import uuid
from pathlib import Path

import pytest

GCS_EMULATOR = Path(__file__).resolve().parent / "gcs_emulator.py"


def one_line_error(capsys, uri: str, *words: str) -> str:
    """What the command wrote to stderr: one line that names ``uri`` and holds each of ``words``."""
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and uri in err, err
    for w in words:
        assert w in err, err
    return err


def free_port() -> int:
    """A TCP port on 127.0.0.1 that nothing listens on right now."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="session")
def moto_endpoint():
    from moto.server import ThreadedMotoServer

    port = free_port()
    server = ThreadedMotoServer(ip_address="127.0.0.1", port=port, verbose=False)
    server.start()
    try:
        yield f"http://127.0.0.1:{port}"
    finally:
        server.stop()


def point_aws_env_at(endpoint: str, monkeypatch) -> str:
    """Set the standard AWS environment of a client of the moto server at ``endpoint`` (for this test); returns
    ``endpoint``."""
    monkeypatch.setenv("AWS_ENDPOINT_URL", endpoint)
    monkeypatch.setenv("AWS_ACCESS_KEY_ID", "testing")
    monkeypatch.setenv("AWS_SECRET_ACCESS_KEY", "testing")
    monkeypatch.setenv("AWS_DEFAULT_REGION", "us-east-1")
    monkeypatch.setenv("AWS_EC2_METADATA_DISABLED", "true")  # no instance-metadata probe for credentials
    for var in ("AWS_PROFILE", "AWS_SESSION_TOKEN", "AWS_ENDPOINT_URL_S3"):
        monkeypatch.delenv(var, raising=False)
    return endpoint


@pytest.fixture()
def s3_env(moto_endpoint, monkeypatch) -> str:
    """The AWS environment of a client of the moto server; returns the endpoint URL."""
    return point_aws_env_at(moto_endpoint, monkeypatch)


def s3_client(endpoint: str):
    import boto3

    return boto3.client("s3", endpoint_url=endpoint, aws_access_key_id="testing",
                        aws_secret_access_key="testing", region_name="us-east-1")


def bucket_keys(endpoint: str, bucket: str) -> list[str]:
    """Every key in ``bucket`` (all pages), sorted."""
    keys: list[str] = []
    for page in s3_client(endpoint).get_paginator("list_objects_v2").paginate(Bucket=bucket):
        keys += [o["Key"] for o in page.get("Contents", [])]
    return sorted(keys)


@pytest.fixture()
def s3_bucket(s3_env):
    """A fresh bucket on the moto server: yields ``s3://<name>``; emptied and deleted afterwards."""
    name = f"booster-test-{uuid.uuid4().hex[:12]}"
    client = s3_client(s3_env)
    client.create_bucket(Bucket=name)
    try:
        yield f"s3://{name}"
    finally:
        for key in bucket_keys(s3_env, name):
            client.delete_object(Bucket=name, Key=key)
        client.delete_bucket(Bucket=name)


@pytest.fixture()
def s3_refuses_credentials(s3_env):
    """Every request to the moto server is checked against its (empty) IAM users: 403 for any key. Restored
    when this fixture ends, before an ``s3_bucket`` set up earlier in the test is emptied."""
    from moto import settings

    before = settings.INITIAL_NO_AUTH_ACTION_COUNT
    settings.INITIAL_NO_AUTH_ACTION_COUNT = 0
    try:
        yield s3_env
    finally:
        settings.INITIAL_NO_AUTH_ACTION_COUNT = before


# --------------------------------------------------------------------------------------------------------- GCS
@pytest.fixture(scope="session")
def gcs_endpoint(tmp_path_factory):
    port = free_port()
    work = tmp_path_factory.mktemp("gcs-emulator")
    with open(work / "emulator.log", "wb") as log:
        proc = subprocess.Popen([sys.executable, str(GCS_EMULATOR), str(port)], cwd=work, stdout=subprocess.PIPE,
                                stderr=log, start_new_session=True)
    try:
        line = proc.stdout.readline().decode().strip()
        assert line == "ready", f"the GCS emulator did not start: {(work / 'emulator.log').read_text()[-2000:]}"
        yield f"http://127.0.0.1:{port}"
    finally:
        os.killpg(proc.pid, signal.SIGTERM)
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait(timeout=10)
        proc.stdout.close()


@pytest.fixture()
def gcs_env(gcs_endpoint, monkeypatch) -> str:
    """The Google environment of a client of the emulator; returns its URL."""
    from booster.storage.filesystems import clear_cache

    monkeypatch.setenv("STORAGE_EMULATOR_HOST", gcs_endpoint)
    for var in ("GOOGLE_APPLICATION_CREDENTIALS", "GOOGLE_CLOUD_PROJECT"):
        monkeypatch.delenv(var, raising=False)
    clear_cache()
    return gcs_endpoint


def gcs_admin(endpoint: str):
    """A google-cloud-storage client of the emulator, for the tests' own set-up and checks."""
    from google.auth.credentials import AnonymousCredentials
    from google.cloud import storage

    return storage.Client(project="test", credentials=AnonymousCredentials(), client_options={"api_endpoint": endpoint})


def gcs_keys(endpoint: str, bucket: str) -> list[str]:
    """Every object name in ``bucket``, sorted."""
    return sorted(b.name for b in gcs_admin(endpoint).list_blobs(bucket))


@pytest.fixture()
def gcs_bucket(gcs_env):
    """A fresh bucket on the emulator: yields ``gs://<name>``; its objects and it deleted afterwards."""
    name = f"booster-test-{uuid.uuid4().hex[:12]}"
    client = gcs_admin(gcs_env)
    client.create_bucket(name)
    try:
        yield f"gs://{name}"
    finally:
        bucket = client.bucket(name)
        for blob in client.list_blobs(name):
            blob.delete()
        bucket.delete()
