"""The one seed derivation: every per-item random choice (a scene, a sample's alpha, its inpainting noise,
a LiDAR pattern) is seeded by (global seed, item key, purpose) through sha256, so an item can be made
alone, in any process and in any order, and comes out the same every time.

    stable_seed(g, key, salt) = first 8 bytes (little endian) of sha256("<g>|<salt>|<key>")

Python's ``hash()`` is salted per process and never used for this.
"""

from __future__ import annotations

import hashlib

import numpy as np


def stable_seed(global_seed: int, key: str | int, salt: str = "") -> int:
    """64-bit integer from sha256 of ``"<global_seed>|<salt>|<key>"``; identical across processes."""
    payload = f"{int(global_seed)}|{salt}|{key}".encode()
    return int.from_bytes(hashlib.sha256(payload).digest()[:8], "little")


def item_rng(global_seed: int, key: str | int, salt: str = "") -> np.random.Generator:
    """A numpy Generator private to one item and one purpose (``salt``)."""
    return np.random.default_rng(stable_seed(global_seed, key, salt))
