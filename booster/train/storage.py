"""Where training runs live: a local directory or a URI that pyarrow.fs opens (``s3://bucket/prefix``,
``gs://bucket/prefix``, ``file:///abs``), the same forms Ray Train's ``RunConfig(storage_path=...)`` takes.

On a multi-node cluster the storage must be reachable from every training worker: a bucket URI, or a
path on a filesystem every node mounts. Paths are plain strings here; URIs keep their scheme.
"""

from __future__ import annotations

import posixpath
from pathlib import Path


def is_uri(location: str | Path) -> bool:
    return "://" in str(location)


def storage_root(output_dir: str | Path) -> str:
    """A URI unchanged (no trailing slash), a local path made absolute (workers may run elsewhere)."""
    s = str(output_dir)
    return s.rstrip("/") if is_uri(s) else str(Path(s).expanduser().resolve())


def join(root: str, *parts: str) -> str:
    return posixpath.join(root, *parts) if is_uri(root) else str(Path(root, *parts))


def split(location: str) -> tuple[str, str]:
    """(parent, name) of a run directory."""
    if is_uri(location):
        parent, name = posixpath.split(location.rstrip("/"))
        return parent, name
    p = Path(location)
    return str(p.parent), p.name


def _fs(location: str):
    from pyarrow import fs

    return fs.FileSystem.from_uri(location)  # (filesystem, path inside it)


def exists(location: str) -> bool:
    if not is_uri(location):
        return Path(location).exists()
    from pyarrow import fs

    filesystem, path = _fs(location)
    return filesystem.get_file_info(path).type != fs.FileType.NotFound


def read_text(location: str) -> str:
    if not is_uri(location):
        return Path(location).read_text()
    filesystem, path = _fs(location)
    with filesystem.open_input_stream(path) as f:
        return f.read().decode()


def write_text(location: str, text: str) -> None:
    """Write a small file, creating its parent directories."""
    if not is_uri(location):
        Path(location).parent.mkdir(parents=True, exist_ok=True)
        Path(location).write_text(text)
        return
    filesystem, path = _fs(location)
    filesystem.create_dir(posixpath.dirname(path), recursive=True)
    with filesystem.open_output_stream(path) as f:
        f.write(text.encode())
