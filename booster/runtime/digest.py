"""Content digests: the one way BooSTer turns plain data into a stable hex string.

Rules used everywhere a hash names content (config hashes, workflow output keys, code versions):

1. the data is serialised as canonical JSON: keys sorted, no whitespace, NaN refused;
2. an optional ``salt`` (e.g. the config class name) is prefixed as ``"<salt>:"``;
3. sha256 of the UTF-8 bytes, cut to ``length`` hex digits (None = all 64).

Files and byte streams go through :func:`digest_file` and :func:`digest_chunks` (plain sha256 hex).

The same input gives the same digest in every process and on every machine.
"""

from __future__ import annotations

import hashlib
import json
from typing import Any


def canonical_json(data: Any) -> str:
    """``data`` as JSON with sorted keys and no whitespace (the bytes that are hashed)."""
    return json.dumps(data, sort_keys=True, separators=(",", ":"), allow_nan=False)


def digest_bytes(data: bytes | memoryview, length: int | None = None) -> str:
    """sha256 of ``data`` as hex, cut to ``length`` digits."""
    h = hashlib.sha256(data).hexdigest()
    return h if length is None else h[:length]


def digest_file(path, chunk: int = 1 << 22) -> str:
    """sha256 of a file's bytes as hex, read in ``chunk``-byte blocks (stores' shards, weights files)."""
    h = hashlib.sha256()
    with open(path, "rb") as f:
        while block := f.read(chunk):
            h.update(block)
    return h.hexdigest()


def digest_chunks(chunks) -> str:
    """sha256 over an iterable of byte strings, in order (e.g. a state dict's names and tensors)."""
    h = hashlib.sha256()
    for c in chunks:
        h.update(c)
    return h.hexdigest()


def digest_json(data: Any, length: int | None = 16, salt: str = "") -> str:
    """sha256 of ``"<salt>:" + canonical_json(data)`` (no prefix without a salt), cut to ``length`` digits."""
    text = canonical_json(data)
    if salt:
        text = f"{salt}:{text}"
    return digest_bytes(text.encode(), length)
