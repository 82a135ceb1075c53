"""Storage errors. :mod:`booster.storage.messages` turns what pyarrow, boto3 and the OS raise into them."""

from __future__ import annotations

from booster.errors import DataError


class StorageError(DataError):
    """A location cannot be read or written: missing bucket, bad credentials, unreachable endpoint, full or
    read-only disk, no permission. The message names the location and what to do. ``reason``: the cause alone
    (``"no space left (...): free space and rerun"``), for a caller that names a larger whole it was writing."""

    def __init__(self, message: str, reason: str | None = None):
        super().__init__(message)
        self.reason = reason


class LeaseHeld(StorageError):
    """Another live writer holds the lease on this folder."""
