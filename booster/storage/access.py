"""The pre-flight check that a location can be used, before a job writes anything: a missing bucket, wrong
credentials, an unreachable endpoint, a read-only folder or a permission error become one line naming the
location and what to do (:class:`StorageError`), and nothing that stays is written."""

from __future__ import annotations

import os
import uuid

from booster.storage.commit import create_once
from booster.storage.errors import StorageError
from booster.storage.files import remove
from booster.storage.filesystems import filesystem
from booster.storage.location import is_remote, join, normalize
from booster.storage.messages import fs_errors, translate


def _nearest_existing(path: str) -> str:
    while not os.path.exists(path):
        up = os.path.dirname(path)
        if up == path:
            break
        path = up
    return path


def check_access(location: str, write: bool = True) -> None:
    """Raise StorageError unless ``location`` can be read (and, with ``write``, written)."""
    loc = normalize(location)
    if not is_remote(loc):
        base = _nearest_existing(loc)
        if not os.path.isdir(base):
            raise StorageError(f"{loc}: {base} is a file, not a folder: choose another location")
        if write:
            probe = os.path.join(base, f".booster-access-{uuid.uuid4().hex}")
            try:
                with open(probe, "wb"):
                    pass
            except OSError as err:
                raise translate(err, loc, f"writing (probed {base})") from None
            os.unlink(probe)
        return
    from pyarrow import fs

    filesystem_, path = filesystem(loc)
    bucket = path.split("/", 1)[0]
    try:
        info = filesystem_.get_file_info(bucket)
    except fs_errors() as err:
        raise translate(err, loc, "checking") from None
    if info.type == fs.FileType.NotFound:
        raise StorageError(f"{loc}: the bucket '{bucket}' does not exist (create it, or fix the bucket name)")
    if write:
        probe = join(loc, f".booster-access-{uuid.uuid4().hex}")
        create_once(probe, b"")
        remove(probe)
