"""``create_once``: the exclusive create that every commit and claim in BooSTer rests on.

Object stores have no atomic rename, so "write it, then rename it into place" does not carry over. What they
do have is a conditional create: the object is written only if no object of that name exists, and of two
concurrent writers exactly one succeeds. The same primitive on each filesystem:

* local (POSIX): the bytes are written and fsynced under a hidden temporary name, then ``os.link``\\ ed to the
  target — a hard link fails with ``EEXIST`` when the target exists, atomically — and the folder is fsynced;
* ``s3://``: ``PutObject`` with ``If-None-Match: *`` (boto3); ``412 PreconditionFailed`` means it exists.
  ``409 ConditionalRequestConflict`` (a concurrent conditional write in flight) is retried;
* ``gs://``: one upload with ``if_generation_match=0`` (google-cloud-storage, :mod:`booster.storage.gcs_client`);
  ``412 Precondition Failed`` means it exists. A failed attempt is retried for a few seconds; a retry of an
  attempt whose answer was lost reads False for an object this call wrote (as on S3), which a lease survives
  (the next acquire finds its own record).

The object is whole when it appears (a single PUT, or a linked, fsynced file), so a reader never sees half a
marker. Used for done markers, commit records and lease generations (``lease.py``).
"""

from __future__ import annotations

import os
import time

from booster.storage.errors import StorageError
from booster.storage.files import fsync_dir, temp_name, unlink_quietly
from booster.storage.location import is_remote, normalize, scheme
from booster.storage.messages import translate
from booster.storage.s3_client import s3_client

CONFLICT_RETRIES = 5


def create_once(location: str, data: bytes) -> bool:
    """Create ``location`` with ``data`` unless it exists. True if this call created it, False if it existed."""
    loc = normalize(location)
    if not is_remote(loc):
        return _create_local(loc, bytes(data))
    sch = scheme(loc)
    bucket, _, key = loc.partition("://")[2].partition("/")
    if not key:
        raise StorageError(f"{loc}: create_once needs an object key, not a bare bucket")
    if sch == "s3":
        return _create_s3(loc, bucket, key, bytes(data))
    if sch in ("gs", "gcs"):
        return _create_gcs(loc, bucket, key, bytes(data))
    raise StorageError(f"{loc}: no exclusive create on {sch}:// (use a local path, s3:// or gs://)")


def _create_local(path: str, data: bytes) -> bool:
    tmp = temp_name(path)
    try:
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(tmp, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        try:
            os.link(tmp, path)
        except FileExistsError:
            return False
    except OSError as err:
        raise translate(err, path, "creating") from None
    finally:
        unlink_quietly(tmp)
    fsync_dir(os.path.dirname(path))
    return True


def _create_s3(loc: str, bucket: str, key: str, data: bytes) -> bool:
    from botocore.exceptions import BotoCoreError, ClientError

    client = s3_client()
    for attempt in range(CONFLICT_RETRIES):
        try:
            client.put_object(Bucket=bucket, Key=key, Body=data, IfNoneMatch="*")
            return True
        except ClientError as err:
            code = err.response.get("Error", {}).get("Code", "")
            status = err.response.get("ResponseMetadata", {}).get("HTTPStatusCode")
            if code == "PreconditionFailed" or status == 412:
                return False
            if (code == "ConditionalRequestConflict" or status == 409) and attempt + 1 < CONFLICT_RETRIES:
                time.sleep(0.05 * 2 ** attempt)
                continue
            raise translate(err, loc, "creating") from None
        except BotoCoreError as err:
            raise translate(err, loc, "creating") from None
    raise StorageError(f"{loc}: creating failed: conditional writes kept conflicting; retry")


def _create_gcs(loc: str, bucket: str, key: str, data: bytes) -> bool:
    from booster.storage.gcs_client import call_options, client_errors, gcs_client

    errors = client_errors(loc)
    from google.api_core.exceptions import PreconditionFailed

    try:
        gcs_client().bucket(bucket).blob(key).upload_from_string(data, if_generation_match=0, **call_options())
        return True
    except PreconditionFailed:
        return False
    except errors as err:
        raise translate(err, loc, "creating") from None
