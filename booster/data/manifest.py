"""The store's manifest: what is in the directory, written atomically as ``manifest.json``."""

from __future__ import annotations

import json
import os
from pathlib import Path

from pydantic import BaseModel, ConfigDict, Field, ValidationError

from booster.data.schema import SCHEMA_VERSION
from booster.errors import DataError
from booster.runtime.digest import digest_file

MANIFEST_NAME = "manifest.json"


class ShardInfo(BaseModel):
    model_config = ConfigDict(extra="forbid")

    name: str = Field(description="file name inside the store directory, e.g. shard-00000.parquet")
    rows: int = Field(ge=0)
    sha256: str = Field(description="hex sha256 of the whole shard file")
    size_bytes: int = Field(ge=0)


class Reject(BaseModel):
    model_config = ConfigDict(extra="forbid")

    id: str
    reason: str


class Manifest(BaseModel):
    model_config = ConfigDict(extra="forbid")

    schema_version: int = SCHEMA_VERSION
    config_hash: str
    shards: list[ShardInfo] = Field(default_factory=list)
    rejected: list[Reject] = Field(default_factory=list)
    source_counts: dict[str, int] = Field(default_factory=dict)
    complete: bool = Field(False, description="True once the writer was closed normally")

    @property
    def rows(self) -> int:
        return sum(s.rows for s in self.shards)


def sha256_file(path: str | Path, chunk: int = 1 << 22) -> str:
    """sha256 hex of a file (a shard's checksum in the manifest)."""
    return digest_file(path, chunk)


def fsync_file(path: str | Path) -> None:
    """Flush a file's data written by any process on this host to the disk (its page-cache pages are shared)."""
    fd = os.open(str(path), os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def fsync_dir(path: str | Path) -> None:
    try:
        fd = os.open(str(path), os.O_RDONLY)
    except OSError:  # pragma: no cover - platforms without directory fds
        return
    try:
        os.fsync(fd)
    except OSError:  # pragma: no cover
        pass
    finally:
        os.close(fd)


def write_manifest(store_dir: str | Path, manifest: Manifest) -> Path:
    """Write ``manifest.json`` atomically (temp file, fsync, rename)."""
    store_dir = Path(store_dir)
    final = store_dir / MANIFEST_NAME
    tmp = store_dir / (MANIFEST_NAME + ".tmp")
    with open(tmp, "w") as f:
        f.write(manifest.model_dump_json(indent=1))
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, final)
    fsync_dir(store_dir)
    return final


def read_manifest(store_dir: str | Path) -> Manifest:
    """Load and check ``manifest.json``; DataError naming the path if it is missing or invalid."""
    store_dir = Path(store_dir)
    path = store_dir / MANIFEST_NAME
    if not store_dir.is_dir():
        raise DataError(f"store directory not found: {store_dir} (expected a directory made by `booster ingest`)")
    if not path.is_file():
        raise DataError(f"not a booster store: {path} is missing "
                        f"(create one with `booster ingest ... --out {store_dir}`)")
    try:
        manifest = Manifest.model_validate(json.loads(path.read_text()))
    except (json.JSONDecodeError, ValidationError, UnicodeDecodeError) as err:
        first = str(err).splitlines()[0]
        raise DataError(f"{path}: not a valid store manifest ({first})") from None
    if manifest.schema_version != SCHEMA_VERSION:
        raise DataError(
            f"{path}: store schema version {manifest.schema_version}, this booster reads version "
            f"{SCHEMA_VERSION}; re-ingest the data with this version"
        )
    return manifest
