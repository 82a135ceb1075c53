"""The google-cloud-storage client, for what pyarrow's GCS filesystem does not do right: the conditional create
(``if_generation_match=0``) of :func:`booster.storage.commit.create_once`, a folder's listing with its subfolders
(:func:`list_folder`) and the deletion of a folder (:func:`delete_prefix`). Same environment as the pyarrow
filesystem (:mod:`booster.storage.filesystems`): ``STORAGE_EMULATOR_HOST`` for a custom endpoint, reached with
anonymous credentials as Google's libraries do for an emulator; application-default credentials otherwise;
``GOOGLE_CLOUD_PROJECT`` as the project.

One client is kept per (endpoint, project, credentials file) of the environment, like the pyarrow filesystems
and the boto3 client: building one resolves the credentials. A changed environment gives a new key, hence a new
client. :func:`call_options` are the timeouts and the retry every call through it takes, so an unreachable
endpoint fails in seconds (the library's default retries for two minutes).

google-cloud-storage is optional (the ``gcs`` extra): it is imported here, when a ``gs://`` location needs it."""

from __future__ import annotations

import os
from functools import lru_cache

from booster.storage.errors import StorageError
from booster.storage.filesystems import (
    CONNECT_TIMEOUT_S,
    REQUEST_TIMEOUT_S,
    RETRY_TIME_LIMIT_S,
    gcs_endpoint,
    gcs_project,
)
from booster.storage.messages import translate


def client_errors(location: str) -> tuple[type[BaseException], ...]:
    """What a call through the client raises for a cause outside the program (an HTTP error, unusable
    credentials, a failed connection), to translate; StorageError naming ``location`` when google-cloud-storage
    is not installed."""
    try:
        import google.cloud.storage  # noqa: F401 - the library itself; google-auth often comes with other packages
        from google.api_core.exceptions import GoogleAPIError
        from google.auth.exceptions import GoogleAuthError
        from requests.exceptions import RequestException
    except ImportError:
        raise StorageError(f"{location}: gs:// needs google-cloud-storage (exclusive creates, listings, deletes): "
                           "pip install 'booster[gcs]'") from None
    return GoogleAPIError, GoogleAuthError, RequestException


def gcs_client():
    """The client for the environment of this process. Building one resolves the credentials: none found, or an
    unreadable key file, raise google.auth's errors (:func:`client_errors`)."""
    return _client(gcs_endpoint(), gcs_project(), os.environ.get("GOOGLE_APPLICATION_CREDENTIALS"))


@lru_cache(maxsize=8)
def _client(endpoint: str | None, project: str | None, credentials_file: str | None):
    from google.cloud import storage

    if endpoint:
        from google.auth.credentials import AnonymousCredentials

        return storage.Client(project=project or "booster", credentials=AnonymousCredentials(),
                              client_options={"api_endpoint": endpoint})
    return storage.Client(project=project)  # application-default credentials (credentials_file among them)


def call_options() -> dict:
    """``timeout=`` and ``retry=`` for a client call: the connect / read timeouts of the S3 clients, and retries
    (of what the library deems retryable) that stop after ``RETRY_TIME_LIMIT_S``."""
    from google.cloud.storage.retry import DEFAULT_RETRY

    return {"timeout": (CONNECT_TIMEOUT_S, REQUEST_TIMEOUT_S), "retry": DEFAULT_RETRY.with_timeout(RETRY_TIME_LIMIT_S)}


def list_folder(location: str, bucket: str, key: str) -> list[tuple[str, int, bool, float | None]]:
    """The direct children of the folder ``key`` of ``bucket`` ("" = its top), as ``(name, size, is_dir, mtime)``:
    the objects as files and the common prefixes as folders, with or without a marker object; [] when neither the
    folder nor the bucket exists. One listing with ``delimiter="/"`` a page.

    pyarrow's own non-recursive GCS listing asks for the same but keeps only the objects, so a folder without a
    marker object (every folder BooSTer or another uploader writes) is missing from it."""
    errors = client_errors(location)
    from google.api_core.exceptions import NotFound

    prefix = f"{key.rstrip('/')}/" if key else ""
    try:
        pages = gcs_client().list_blobs(bucket, prefix=prefix or None, delimiter="/", **call_options())
        out: dict[tuple[str, bool], tuple[str, int, bool, float | None]] = {}
        for blob in pages:
            name = blob.name[len(prefix):]
            if not name or name.endswith("/"):  # the folder's own marker, or a subfolder's (also a prefix)
                if name:
                    out[(name[:-1], True)] = (name[:-1], 0, True, None)
                continue
            created = blob.time_created
            out[(name, False)] = (name, int(blob.size or 0), False, created.timestamp() if created else None)
        for sub in pages.prefixes:
            name = sub[len(prefix):].rstrip("/")
            out.setdefault((name, True), (name, 0, True, None))
    except NotFound:
        return []
    except errors as err:
        raise translate(err, location, "listing") from None
    return list(out.values())


def delete_prefix(location: str, bucket: str, key: str) -> None:
    """Delete every object under the folder ``key`` of ``bucket`` ("" = the whole bucket, which itself stays),
    folder marker objects included; nothing when neither exists. One listing a page of 1,000, then one delete
    request an object.

    Not pyarrow's ``delete_dir``: it raises after deleting the objects when the folder has no marker object, and
    on a bare bucket deletes the bucket."""
    errors = client_errors(location)
    from google.api_core.exceptions import NotFound

    prefix = f"{key.rstrip('/')}/" if key else None
    try:
        client = gcs_client()
        for page in client.list_blobs(bucket, prefix=prefix, **call_options()).pages:
            blobs = list(page)
            if blobs:  # one deleted meanwhile by another writer is gone already: not an error
                client.bucket(bucket).delete_blobs(blobs, on_error=lambda blob: None, **call_options())
    except NotFound:
        return
    except errors as err:
        raise translate(err, location, "removing") from None
