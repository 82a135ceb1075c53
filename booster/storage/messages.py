"""The translation of what pyarrow, boto3, google-cloud-storage and the OS raise into one :class:`StorageError` line
that names the location, the cause and what to do. Remote causes name the variables of the location's own store:
the AWS ones for ``s3://``, the Google ones for ``gs://``."""

from __future__ import annotations

import errno
import os
import sys

from booster.storage.errors import StorageError
from booster.storage.location import GCS_SCHEMES, is_remote, scheme


def fs_errors() -> tuple[type[BaseException], ...]:
    """What a filesystem call raises for a cause outside the program, to catch and translate: OSError, and
    pyarrow's ArrowException once pyarrow is loaded (GCS reports unusable Google credentials as ArrowException or
    ArrowInvalid, not OSError). A function, so that catching costs no pyarrow import."""
    lib = sys.modules.get("pyarrow.lib")
    return (OSError, lib.ArrowException) if lib is not None else (OSError,)


def _endpoint(sch: str) -> str:
    if sch in GCS_SCHEMES:
        return os.environ.get("STORAGE_EMULATOR_HOST") or "storage.googleapis.com"
    return os.environ.get("AWS_ENDPOINT_URL_S3") or os.environ.get("AWS_ENDPOINT_URL") or "the default AWS endpoint"


_NO_BUCKET = "the bucket does not exist (create it, or fix the bucket name in the URI)"
_NO_BUCKET_FRAGMENTS = ("no_such_bucket", "nosuchbucket", "bucket does not exist", "bucket not found")
_GCS_NO_CREDENTIALS = ("no usable Google credentials: point GOOGLE_APPLICATION_CREDENTIALS at a readable "
                       "service-account key, or run `gcloud auth application-default login` (STORAGE_EMULATOR_HOST "
                       "for an emulator)")
_GCS_DENIED = ("access denied: check the Google credentials (GOOGLE_APPLICATION_CREDENTIALS, gcloud's login or the "
               "service account) and the bucket's IAM permissions")
_UNREACHABLE = ("curlcode: 7", "curlcode: 6", "curlcode: 28", "curl error [7]", "curl error [6]", "curl error [28]",
                "could not connect", "couldn't connect", "could not resolve", "connection refused",
                "network_connection", "timed out", "timeout", "endpointconnectionerror", "connect timeout",
                "failed to connect", "failed to establish a new connection", "max retries exceeded")

#: (fragments of the message, what it means and what to do); first match wins, matched case-insensitively
_S3_CAUSES: tuple[tuple[tuple[str, ...], str], ...] = (
    (_NO_BUCKET_FRAGMENTS, _NO_BUCKET),
    (("invalidaccesskeyid", "invalid_access_key_id", "signaturedoesnotmatch", "signature_does_not_match",
      "access_denied", "accessdenied", "invalidtoken",
      "expiredtoken", "forbidden", "(403)", "unauthenticated", "permission denied", "permission_denied"),
     "access denied: check AWS_ACCESS_KEY_ID / AWS_SECRET_ACCESS_KEY (or the instance profile / service "
     "account) and the bucket policy"),
    (_UNREACHABLE, "cannot reach the object store at {endpoint}: check AWS_ENDPOINT_URL and the network"),
)
_GCS_CAUSES: tuple[tuple[tuple[str, ...], str], ...] = (
    (_NO_BUCKET_FRAGMENTS, _NO_BUCKET),
    # before the unreachable ones: a failed credential lookup names the network error under it
    (("could not create a oauth2 access token", "default credentials were not found", "cannot open credentials file",
      "failed to load service account", "could not automatically determine credentials", "invalid_grant",
      "invalid serviceaccountcredentials"), _GCS_NO_CREDENTIALS),
    (("status code: 401", "status code: 403", "unauthenticated", "permission_denied", "permission denied",
      "forbidden", "unauthorized", "does not have storage.", "access denied", "accessdenied"), _GCS_DENIED),
    (_UNREACHABLE, "cannot reach the object store at {endpoint}: check STORAGE_EMULATOR_HOST and the network"),
)


def _match(message: str, sch: str) -> str | None:
    low = message.lower()
    for fragments, cause in _GCS_CAUSES if sch in GCS_SCHEMES else _S3_CAUSES:
        if any(f in low for f in fragments):
            return cause.format(endpoint=_endpoint(sch))
    return None


def describe_remote(message: str, sch: str = "s3") -> str:
    """The cause of a remote filesystem error message on a ``sch://`` store, in words (the raw message when
    nothing matches)."""
    cause = _match(message, sch)
    if cause is None:
        return message.splitlines()[0][:300] if message else "unknown error"
    return cause


def _http_status(err: BaseException) -> int | None:
    """The HTTP status of a google-cloud-storage error (``.code``), None for other errors."""
    code = getattr(err, "code", None)
    return code if isinstance(code, int) and 100 <= code < 600 else None


def _describe_gcs(err: BaseException, action: str) -> str:
    """A GCS error's cause: google-auth's errors are about credentials; others by their message, else by their
    kind (an emulator answers 404 or 403 with no text)."""
    if type(err).__module__.startswith("google.auth"):  # google-auth: no credentials, an unreadable key, a refresh
        return _GCS_NO_CREDENTIALS
    cause = _match(str(err), "gs")
    if cause is not None:
        return cause
    status = _http_status(err)
    not_found = isinstance(err, FileNotFoundError) or status == 404
    if not_found and action.startswith(("writing", "creating")):
        return _NO_BUCKET  # an object store creates any key: only a missing bucket is not found on a write
    if not_found:
        return "no such object or folder (check the URI; or the bucket does not exist)"
    if status in (401, 403):
        return _GCS_DENIED
    return describe_remote(str(err), "gs")


def describe_local(err: OSError) -> str:
    code = getattr(err, "errno", None)
    if code in (errno.ENOSPC, errno.EFBIG, errno.EDQUOT):
        return "no space left (the disk or quota is full, or the file size limit was reached): free space and rerun"
    if code == errno.EROFS:
        return "the file system is read-only: choose a writable output location"
    if code in (errno.EACCES, errno.EPERM):
        return "permission denied: choose a location you can write, or fix its permissions"
    if code == errno.ENOTDIR:
        return "a part of the path is a file, not a folder"
    if code == errno.ENOENT:
        return "no such file or folder"
    return err.strerror or str(err)


def translate(err: BaseException, location: str, action: str) -> StorageError:
    """A StorageError for ``err`` raised while ``action`` (``"reading"``, ``"writing"``, ...) ``location``."""
    if isinstance(err, StorageError):
        return err
    if not is_remote(location):
        cause = describe_local(err) if isinstance(err, OSError) else str(err)
    elif scheme(location) in GCS_SCHEMES:
        cause = _describe_gcs(err, action)
    else:
        cause = describe_remote(str(err), scheme(location))
    return StorageError(f"{location}: {action} failed: {cause}", reason=cause)
