"""The pyarrow filesystem behind a location.

* local paths and ``file://``: ``pyarrow.fs.LocalFileSystem``;
* ``s3://``: ``pyarrow.fs.S3FileSystem`` built from the standard AWS environment — ``AWS_ENDPOINT_URL_S3`` or
  ``AWS_ENDPOINT_URL`` for a custom endpoint (MinIO, moto, a cloud's S3 API), ``AWS_REGION`` or
  ``AWS_DEFAULT_REGION`` (else the bucket's region is looked up on AWS, ``us-east-1`` on a custom endpoint).
  ``AWS_ACCESS_KEY_ID`` / ``AWS_SECRET_ACCESS_KEY`` (and ``AWS_SESSION_TOKEN``), when set, are given to the
  filesystem itself, so it carries them when it is pickled into another process (Ray Train's controller and
  workers get ``storage_filesystem`` that way) whose environment may lack them; otherwise pyarrow's usual chain
  (profile, instance profile) in whichever process uses it. Connect and request timeouts are short and
  retries few, so an unreachable endpoint fails in seconds with a message rather than hanging a job;
* ``gs://`` (and ``gcs://``): ``pyarrow.fs.GcsFileSystem`` built from the standard Google environment —
  ``STORAGE_EMULATOR_HOST`` (the variable Google's own client libraries read; ``http://HOST:PORT``, or
  ``HOST:PORT``, taken as http) for a custom endpoint such as an emulator, reached anonymously as those libraries
  do; otherwise Google's application-default credentials (``GOOGLE_APPLICATION_CREDENTIALS``, gcloud's login,
  the instance's service account), resolved in whichever process uses the filesystem. ``GOOGLE_CLOUD_PROJECT``,
  when set, is its project. Retries stop after ``RETRY_TIME_LIMIT_S``, so an unreachable endpoint or a machine
  without credentials fails in seconds (``FileSystem.from_uri("gs://...")`` retries for minutes and, without
  credentials, probes the metadata server first);
* anything else pyarrow knows (``hdfs://``, ``abfs://``): ``pyarrow.fs.FileSystem.from_uri``.

Filesystems are cached per (scheme, bucket, endpoint, region, credentials) for the life of the process.
"""

from __future__ import annotations

import os
from functools import lru_cache
from urllib.parse import urlparse

from booster.storage.location import GCS_SCHEMES, is_remote, normalize, scheme
from booster.storage.messages import translate

CONNECT_TIMEOUT_S = 5.0
REQUEST_TIMEOUT_S = 60.0
MAX_ATTEMPTS = 3
RETRY_TIME_LIMIT_S = 3.0  # GCS: how long a failing request is retried (pyarrow's retry_time_limit, the client's)


#: every variable of the standard AWS environment that decides how a process reaches object storage (endpoint,
#: region, credentials) starts with this: what a job or a Ray worker must be handed to reach it as this process does
STORAGE_ENV_PREFIX = "AWS_"
#: the Google variables that decide how a process reaches GCS and that mean the same on another machine (an
#: endpoint, a project). Not ``GOOGLE_APPLICATION_CREDENTIALS``: it names a key file on this machine, and a node
#: without that file then fails to load it instead of using its own service account
STORAGE_ENV_NAMES = ("STORAGE_EMULATOR_HOST", "GOOGLE_CLOUD_PROJECT")


def s3_endpoint() -> str | None:
    """The custom S3 endpoint URL from the environment, or None for AWS itself."""
    return os.environ.get("AWS_ENDPOINT_URL_S3") or os.environ.get("AWS_ENDPOINT_URL") or None


def s3_region() -> str | None:
    return os.environ.get("AWS_REGION") or os.environ.get("AWS_DEFAULT_REGION") or None


def gcs_endpoint() -> str | None:
    """The custom GCS endpoint URL from ``STORAGE_EMULATOR_HOST`` (``http://`` added when it has no scheme), or
    None for Google itself."""
    host = os.environ.get("STORAGE_EMULATOR_HOST", "").strip().rstrip("/")
    if not host:
        return None
    return host if "://" in host else f"http://{host}"


def gcs_project() -> str | None:
    return os.environ.get("GOOGLE_CLOUD_PROJECT") or None


def _env_credentials() -> tuple[str, str, str | None] | None:
    """(access key id, secret, session token) from the environment, or None when the pair is not set."""
    key_id, secret = os.environ.get("AWS_ACCESS_KEY_ID"), os.environ.get("AWS_SECRET_ACCESS_KEY")
    return (key_id, secret, os.environ.get("AWS_SESSION_TOKEN") or None) if key_id and secret else None


@lru_cache(maxsize=32)
def _s3(bucket: str, endpoint: str | None, region: str | None, credentials: tuple[str, str, str | None] | None):
    from pyarrow import fs

    # allow_delayed_open: an output stream opens no multipart upload until a part's worth (10 MB) is written, so
    # an object below that is one PutObject on close instead of three requests (create, part, complete); a
    # missing bucket or a refused key is then reported on close, which every write here is inside of
    kwargs = dict(connect_timeout=CONNECT_TIMEOUT_S, request_timeout=REQUEST_TIMEOUT_S, allow_delayed_open=True,
                  retry_strategy=fs.AwsStandardS3RetryStrategy(max_attempts=MAX_ATTEMPTS))
    if credentials:  # explicit, so a pickled copy (Ray) carries them to processes without this environment
        kwargs.update(access_key=credentials[0], secret_key=credentials[1], session_token=credentials[2])
    if endpoint:
        url = urlparse(endpoint if "://" in endpoint else f"https://{endpoint}")
        kwargs.update(endpoint_override=url.netloc, scheme=url.scheme or "https")
    if region is None:
        region = "us-east-1" if endpoint else fs.resolve_s3_region(bucket)
    return fs.S3FileSystem(region=region, **kwargs)


@lru_cache(maxsize=8)
def _gcs(endpoint: str | None, project: str | None, credentials_file: str | None):
    """``credentials_file`` (``GOOGLE_APPLICATION_CREDENTIALS``) is only part of the cache key: pyarrow reads it."""
    from datetime import timedelta

    from pyarrow import fs

    kwargs = dict(retry_time_limit=timedelta(seconds=RETRY_TIME_LIMIT_S))
    if project:
        kwargs.update(project_id=project)
    if endpoint:
        url = urlparse(endpoint)
        kwargs.update(anonymous=True, endpoint_override=url.netloc, scheme=url.scheme or "http")
    return fs.GcsFileSystem(**kwargs)


@lru_cache(maxsize=32)
def _from_uri_root(root: str):
    from pyarrow import fs

    return fs.FileSystem.from_uri(root)[0]


def filesystem(location: str):
    """``(pyarrow filesystem, path inside it)`` for a location (see the module docstring)."""
    from pyarrow import fs

    loc = normalize(location)
    if not is_remote(loc):
        return fs.LocalFileSystem(), loc
    sch = scheme(loc)
    rest = loc.partition("://")[2]
    bucket = rest.split("/", 1)[0]
    try:
        if sch == "s3":
            return _s3(bucket, s3_endpoint(), s3_region(), _env_credentials()), rest
        if sch in GCS_SCHEMES:
            return _gcs(gcs_endpoint(), gcs_project(), os.environ.get("GOOGLE_APPLICATION_CREDENTIALS")), rest
        return _from_uri_root(f"{sch}://{bucket}"), rest
    except (OSError, ValueError) as err:
        raise translate(err, loc, "opening") from None


def clear_cache() -> None:
    """Forget the cached filesystems (after the environment's endpoint or credentials changed: tests)."""
    _s3.cache_clear()
    _gcs.cache_clear()
    _from_uri_root.cache_clear()
