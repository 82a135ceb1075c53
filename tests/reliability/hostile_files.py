"""Builders of hostile input files: bombs, truncations, impostors, loops. Each is cheap to make.

* :func:`png_bytes` writes a PNG chunk by chunk (correct CRCs), so a header can claim any size.
* :func:`bomb_png_bytes` is a *real*, fully decodable 30000x30000 one-bit paletted PNG of ~110 kB
  (2.7 GB once decoded to RGB); :func:`crafted_huge_png` only claims that size in its IHDR.
"""

from __future__ import annotations

import functools
import os
import struct
import zlib
from pathlib import Path

import numpy as np

HUGE = 30000


def _chunk(kind: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)


def png_bytes(width: int, height: int, idat: bytes, bit_depth: int = 8, colour_type: int = 2,
              palette: bytes | None = None) -> bytes:
    """A PNG with the given IHDR and one IDAT chunk (not checked against the size)."""
    ihdr = struct.pack(">IIBBBBB", width, height, bit_depth, colour_type, 0, 0, 0)
    out = b"\x89PNG\r\n\x1a\n" + _chunk(b"IHDR", ihdr)
    if palette is not None:
        out += _chunk(b"PLTE", palette)
    return out + _chunk(b"IDAT", idat) + _chunk(b"IEND", b"")


def crafted_huge_png(width: int = HUGE, height: int = HUGE, bit_depth: int = 8, colour_type: int = 2) -> bytes:
    """A ~100-byte PNG whose header claims ``width x height`` (its pixel data is a few zero rows)."""
    return png_bytes(width, height, zlib.compress(b"\0" * 4096), bit_depth, colour_type)


@functools.lru_cache(maxsize=1)
def bomb_png_bytes(side: int = HUGE) -> bytes:
    """A valid side x side 1-bit paletted PNG (all black): every row is present, ~110 kB on disk."""
    row = b"\0" * (1 + (side + 7) // 8)  # filter byte + packed bits
    comp = zlib.compressobj(9)
    block = comp.compress(row * 1000)  # the same 1000 rows, compressed once...
    body = [block]
    for _ in range(side // 1000 - 1):
        body.append(comp.compress(row * 1000))
    body.append(comp.compress(row * (side % 1000)))
    body.append(comp.flush())
    return png_bytes(side, side, b"".join(body), bit_depth=1, colour_type=3, palette=b"\0\0\0\xff\xff\xff")


def rgb(h: int, w: int, seed: int) -> np.ndarray:
    return np.random.default_rng(seed).integers(0, 256, (h, w, 3), dtype=np.uint8)


def smooth_rgb(h: int, w: int, seed: int) -> np.ndarray:
    """A gradient with mild noise: survives JPEG within a few levels and has texture for warping."""
    rng = np.random.default_rng(seed)
    base = np.linspace(20, 230, w)[None, :, None] * np.ones((h, 1, 3))
    return np.clip(base + rng.normal(0, 12, (h, w, 3)), 0, 255).astype(np.uint8)


def write_png(path: Path, arr: np.ndarray) -> Path:
    import cv2

    path.parent.mkdir(parents=True, exist_ok=True)
    a = arr[..., ::-1] if arr.ndim == 3 else arr
    assert cv2.imwrite(str(path), np.ascontiguousarray(a)), path
    return path


def jpeg_bytes(arr: np.ndarray) -> bytes:
    import cv2

    ok, buf = cv2.imencode(".jpg", np.ascontiguousarray(arr[..., ::-1]), [cv2.IMWRITE_JPEG_QUALITY, 90])
    assert ok
    return buf.tobytes()


def truncate(data: bytes, fraction: float = 0.4) -> bytes:
    return data[: max(1, int(len(data) * fraction))]


def symlink_loop(path: Path) -> Path:
    """``path`` -> itself (opening it fails with ELOOP)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    os.symlink(path.name, path)
    return path


# ----------------------------------------------------------------------- a single-view folder
#: relative path -> what must happen: "ok" or a keyword of the reject reason
def make_single_view_folder(root: Path, h: int = 48, w: int = 64, with_depth: bool = False) -> dict[str, str]:
    """Every hostile case next to good images, in nested folders, with a directory symlink loop."""
    root.mkdir(parents=True, exist_ok=True)
    exp: dict[str, str] = {}
    good = ["a/good0.png", "a/b/good1.png", "good2.jpg"]
    for i, rel in enumerate(good):
        p = root / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        if rel.endswith(".jpg"):
            p.write_bytes(jpeg_bytes(smooth_rgb(h, w, i)))
        else:
            write_png(p, smooth_rgb(h, w, i))
        if with_depth:
            depth = np.tile(np.linspace(0.1, 1.0, w, dtype=np.float32), (h, 1))
            np.save(p.with_name(p.stem + ".depth.npy"), depth)
        exp[rel] = "ok"
    png = (root / good[0]).read_bytes()
    (root / "zero.png").write_bytes(b"")
    exp["zero.png"] = "empty"
    (root / "truncated.png").write_bytes(truncate(png))
    exp["truncated.png"] = "decode"
    (root / "truncated.jpg").write_bytes(truncate(jpeg_bytes(smooth_rgb(h, w, 9)), 0.3))
    exp["truncated.jpg"] = "decode"
    write_png(root / "one.png", rgb(1, 1, 3))
    exp["one.png"] = "too small"
    (root / "huge_header.png").write_bytes(crafted_huge_png())
    exp["huge_header.png"] = "header"
    (root / "bomb.png").write_bytes(bomb_png_bytes())
    exp["bomb.png"] = "header"
    (root / "notes.png").write_text("these are my notes, not a picture\n" * 20)
    exp["notes.png"] = "decode"
    (root / "folder.jpg").mkdir()  # a directory named like an image: not an input at all
    os.symlink("..", root / "a" / "loop")  # a/loop -> root: a directory symlink loop
    symlink_loop(root / "self.png")  # a file symlink to itself: not a readable file, skipped
    return exp
