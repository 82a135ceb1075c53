"""How many S3 requests a whole-object write and read cost, counted at a moto server of the test's own.

S3's API bounds them: an object below the multipart threshold is one ``PutObject`` (a multipart upload is three
requests at least: create, part, complete), and a whole object is read with its size (one ``HeadObject``) and one
``GetObject``. On a real bucket each request is a round trip of tens of milliseconds, so every shard, manifest and
done marker pays for each extra one.
"""

from __future__ import annotations

import logging
import re

import pytest

from booster import storage
from tests.storage_fixtures import free_port, point_aws_env_at, s3_client

#: one werkzeug access-log line: "PUT /bucket/key?uploads HTTP/1.1" 200
REQUEST = re.compile(r'"([A-Z]+) /[^ ?"]*(\?[A-Za-z]+)?')


class _Requests(logging.Handler):
    """The (method, first query parameter) of every request the server logged since the last ``take()``."""

    def __init__(self):
        super().__init__()
        self.seen: list[str] = []

    def emit(self, record: logging.LogRecord) -> None:
        found = REQUEST.search(re.sub(r"\x1b\[[0-9;]*m", "", record.getMessage()))
        if found:
            self.seen.append(found.group(1) + (found.group(2) or ""))

    def take(self) -> list[str]:
        out, self.seen = self.seen, []
        return out


@pytest.fixture()
def counted_bucket(monkeypatch):
    """A bucket on a moto server that logs each request: yields (``s3://bucket``, the request counter)."""
    from moto.server import ThreadedMotoServer

    port = free_port()
    server = ThreadedMotoServer(ip_address="127.0.0.1", port=port, verbose=True)  # verbose: the access log
    server.start()
    counter = _Requests()
    log = logging.getLogger("werkzeug")
    level = log.level
    log.addHandler(counter)
    log.setLevel(logging.INFO)
    endpoint = point_aws_env_at(f"http://127.0.0.1:{port}", monkeypatch)
    try:
        s3_client(endpoint).create_bucket(Bucket="counted")
        counter.take()
        yield "s3://counted", counter
    finally:
        log.removeHandler(counter)
        log.setLevel(level)
        server.stop()


@pytest.mark.parametrize("size", [5, 4_800_000])  # a done marker; a 16-row shard of 240x320 samples
def test_an_object_below_the_multipart_threshold_is_one_put(counted_bucket, size):
    bucket, requests = counted_bucket
    data = bytes(range(256)) * (size // 256) + b"x" * (size % 256)
    storage.write_bytes(f"{bucket}/a/object.bin", data)
    assert requests.take() == ["PUT"]
    with storage.open_output(f"{bucket}/a/shard.parquet") as out:  # the shard writers' streaming path
        out.write(data)
    assert requests.take() == ["PUT"]
    assert storage.read_bytes(f"{bucket}/a/shard.parquet") == data


def test_a_whole_object_is_read_with_one_get(counted_bucket):
    bucket, requests = counted_bucket
    data = bytes(range(256)) * 20_000  # 5.1 MB: twenty 256 KB ranges for a stream read
    storage.write_bytes(f"{bucket}/b/object.bin", data)
    requests.take()
    assert storage.read_bytes(f"{bucket}/b/object.bin") == data
    assert requests.take() == ["HEAD", "GET"]


def test_a_write_past_the_part_size_is_a_multipart_upload_that_reads_back_whole(counted_bucket):
    bucket, requests = counted_bucket
    data = bytes(range(251)) * 48_000  # 12 MB, past pyarrow's 10 MB part
    storage.write_bytes(f"{bucket}/c/big.bin", data)
    seen = requests.take()
    assert seen[0] == "POST?uploads" and seen[-1] == "POST?uploadId" and seen.count("PUT?partNumber") == 2, seen
    assert storage.read_bytes(f"{bucket}/c/big.bin") == data


def test_a_missing_bucket_is_still_one_line_naming_the_uri(counted_bucket):
    """The open is delayed to the close (one PUT): the error is raised there, by the same call."""
    with pytest.raises(storage.StorageError) as err:
        storage.write_bytes("s3://no-such-bucket-here/x.bin", b"x")
    message = str(err.value)
    assert "s3://no-such-bucket-here/x.bin" in message and "\n" not in message
    assert "bucket" in message.lower()
    with pytest.raises(storage.StorageError):
        with storage.open_output("s3://no-such-bucket-here/shard.parquet") as out:
            out.write(b"x" * 1000)
