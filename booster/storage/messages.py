"""The translation of what pyarrow, boto3 and the OS raise into one :class:`StorageError` line that names the
location, the cause and what to do."""

from __future__ import annotations

import errno
import os

from booster.storage.errors import StorageError
from booster.storage.location import is_remote


def _endpoint() -> str:
    return os.environ.get("AWS_ENDPOINT_URL_S3") or os.environ.get("AWS_ENDPOINT_URL") or "the default AWS endpoint"


#: (fragments of the message, what it means and what to do); first match wins, matched case-insensitively
_REMOTE_CAUSES: tuple[tuple[tuple[str, ...], str], ...] = (
    (("no_such_bucket", "nosuchbucket", "bucket does not exist", "bucket not found"),
     "the bucket does not exist (create it, or fix the bucket name in the URI)"),
    (("invalidaccesskeyid", "invalid_access_key_id", "signaturedoesnotmatch", "signature_does_not_match",
      "access_denied", "accessdenied", "invalidtoken",
      "expiredtoken", "forbidden", "(403)", "unauthenticated", "permission denied", "permission_denied"),
     "access denied: check AWS_ACCESS_KEY_ID / AWS_SECRET_ACCESS_KEY (or the instance profile / service "
     "account) and the bucket policy"),
    (("curlcode: 7", "curlcode: 6", "curlcode: 28", "could not connect", "couldn't connect",
      "could not resolve", "connection refused", "network_connection", "timed out", "timeout",
      "endpointconnectionerror", "connect timeout", "failed to connect"),
     "cannot reach the object store at {endpoint}: check AWS_ENDPOINT_URL and the network"),
)


def describe_remote(message: str) -> str:
    """The cause of a remote filesystem error message, in words (the raw message when nothing matches)."""
    low = message.lower()
    for fragments, cause in _REMOTE_CAUSES:
        if any(f in low for f in fragments):
            return cause.format(endpoint=_endpoint())
    return message.splitlines()[0][:300] if message else "unknown error"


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
    cause = describe_remote(str(err)) if is_remote(location) else (
        describe_local(err) if isinstance(err, OSError) else str(err))
    return StorageError(f"{location}: {action} failed: {cause}", reason=cause)
