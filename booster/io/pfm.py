"""PFM (Portable Float Map) read/write.

Format: a text header ``PF`` (3 channels) or ``Pf`` (1 channel), then width and height, then a scale
whose sign gives the byte order (negative = little-endian, positive = big-endian; its magnitude is
ignored), each followed by whitespace, then W*H*C float32 values with rows stored **bottom-up**.
In memory the top row comes first.

The default backend is a small numpy codec (exact, clear errors on every header/size problem). The
``oiio`` backend reads through OpenImageIO with ``pnm:pfmflip`` = 1; tests check that both agree
on a file written byte by byte.
"""

from __future__ import annotations

import os
from typing import Literal

import numpy as np

from booster import storage
from booster.errors import DataError
from booster.io._files import check_readable_location, check_writable_location
from booster.io.limits import check_pixel_count

_WS = b" \t\r\n"
_MAX_HEADER = 256


def _header_tokens(data: bytes, p: str | os.PathLike) -> tuple[list[bytes], int]:
    """Split the 4 header tokens (magic, width, height, scale); return them and the data offset."""
    tokens: list[bytes] = []
    i = 0
    n = min(len(data), _MAX_HEADER)
    while len(tokens) < 4:
        while i < n and data[i] in _WS:
            i += 1
        start = i
        while i < n and data[i] not in _WS:
            i += 1
        if start == i or i >= n:
            raise DataError(f"{p}: bad PFM header: expected 'PF'/'Pf', width, height and scale, got {data[:40]!r}")
        tokens.append(data[start:i])
    return tokens, i + 1  # exactly one whitespace byte ends the header


def decode_pfm(data: bytes, path: str | os.PathLike = "<bytes>") -> np.ndarray:
    """Decode PFM bytes -> float32 (H, W) for 'Pf' or (H, W, 3) for 'PF', top row first. ``path`` names the
    file in errors."""
    p = os.fspath(path)
    tokens, offset = _header_tokens(data, p)
    magic, ws, hs, ss = tokens
    if magic not in (b"PF", b"Pf"):
        raise DataError(f"{p}: not a PFM file: magic is {magic[:8]!r}, expected b'PF' or b'Pf'")
    channels = 3 if magic == b"PF" else 1
    try:
        width, height, scale = int(ws), int(hs), float(ss)
    except ValueError:
        raise DataError(f"{p}: bad PFM header: width/height/scale {ws!r} {hs!r} {ss!r} are not numbers") from None
    if width <= 0 or height <= 0:
        raise DataError(f"{p}: bad PFM header: size {width}x{height} must be positive")
    check_pixel_count(p, width, height, "PFM file")
    if scale == 0.0 or not np.isfinite(scale):
        raise DataError(f"{p}: bad PFM header: scale {ss!r} must be a non-zero number (its sign gives the byte order)")
    dtype = np.dtype("<f4") if scale < 0 else np.dtype(">f4")
    count = width * height * channels
    need = count * 4
    have = len(data) - offset
    if have < need:
        raise DataError(f"{p}: truncated PFM: header says {width}x{height}x{channels} floats ({need} bytes), "
                        f"file has {have} data bytes")
    arr = np.frombuffer(data, dtype=dtype, count=count, offset=offset)
    shape = (height, width) if channels == 1 else (height, width, 3)
    # (H, W[, 3]) stored bottom-up -> flip to top row first, native float32
    return np.ascontiguousarray(arr.reshape(shape)[::-1]).astype(np.float32, copy=False)


def encode_pfm(arr: np.ndarray, little_endian: bool = True) -> bytes:
    """Encode float (H, W), (H, W, 1) or (H, W, 3) -> PFM bytes (rows bottom-up)."""
    a = np.asarray(arr)
    if a.ndim == 3 and a.shape[2] == 1:
        a = a[:, :, 0]
    if a.ndim == 2:
        magic = b"Pf"
    elif a.ndim == 3 and a.shape[2] == 3:
        magic = b"PF"
    else:
        raise ValueError(f"PFM holds (H, W) or (H, W, 3) arrays, got shape {np.shape(arr)}")
    if a.shape[0] == 0 or a.shape[1] == 0:
        raise ValueError(f"PFM cannot hold an empty array of shape {a.shape}")
    if not np.issubdtype(a.dtype, np.floating) and not np.issubdtype(a.dtype, np.integer):
        raise ValueError(f"PFM holds numbers, got dtype {a.dtype}")
    h, w = a.shape[:2]
    dtype = "<f4" if little_endian else ">f4"
    header = magic + f"\n{w} {h}\n{-1.0 if little_endian else 1.0}\n".encode()
    return header + np.ascontiguousarray(a[::-1]).astype(dtype).tobytes()


def read_pfm(path: str | os.PathLike, backend: Literal["numpy", "oiio"] = "numpy") -> np.ndarray:
    """Read a PFM file (a local path, or an ``s3://`` / ``gs://`` URI with the numpy backend) -> float32 (H, W) or
    (H, W, 3), top row first. DataError names path + reason."""
    p = check_readable_location(path, "PFM file")
    if backend == "oiio":
        from booster.io._oiio import read_native

        # STACK_NOTES: without pnm:pfmflip OIIO returns the rows upside down
        pixels, _ = read_native(p, config={"pnm:pfmflip": 1}, what="PFM file")
        pixels = pixels.astype(np.float32, copy=False)
        return pixels[:, :, 0] if pixels.shape[2] == 1 else pixels
    if backend != "numpy":
        raise ValueError(f"unknown PFM backend {backend!r}; use 'numpy' or 'oiio'")
    with storage.open_input(p) as f:  # parse the header first: a huge claimed size is refused before the data is read
        head = f.read(_MAX_HEADER)
        try:
            tokens, _ = _header_tokens(head, p)
            w, h = int(tokens[1]), int(tokens[2])
            if tokens[0] in (b"PF", b"Pf") and w > 0 and h > 0:
                check_pixel_count(p, w, h, "PFM file")
        except ValueError:
            pass  # decode_pfm gives the precise header error
        data = head + f.read()
    return decode_pfm(data, p)


def write_pfm(path: str | os.PathLike, arr: np.ndarray, little_endian: bool = True) -> os.PathLike | str:
    """Write float (H, W) or (H, W, 3) as PFM (bottom-up rows; little-endian unless told otherwise), whole or not
    at all (``storage.write_bytes``). Returns the local Path, or the URI of a remote file."""
    p = check_writable_location(path)
    try:
        data = encode_pfm(arr, little_endian=little_endian)
    except ValueError as err:
        raise DataError(f"{p}: {err}") from None
    storage.write_bytes(p, data)
    return storage.local_or_uri(p)
