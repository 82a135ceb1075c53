"""Thin OpenImageIO wrappers: read a file's native pixels, write an (H, W, C) array, errors as DataError.

STACK_NOTES: OIIO must be given (H, W, C) arrays (a 2-D array "succeeds" and writes garbage), and it
reads PFM upside down unless ``pnm:pfmflip`` = 1 (the PFM backend in pfm.py sets it).
"""

from __future__ import annotations

import os
from typing import Any

import numpy as np

from booster import storage
from booster.errors import DataError
from booster.io._files import check_readable_location, check_writable_parent
from booster.io.limits import check_deflate_payload, check_pixel_count


def _oiio():
    import OpenImageIO as oiio

    return oiio


def _last_error(obj: Any = None) -> str:
    oiio = _oiio()
    msg = ""
    if obj is not None:
        try:
            msg = obj.geterror()
        except Exception:  # noqa: BLE001  # pragma: no cover - binding without geterror
            msg = ""
    if not msg:
        msg = oiio.geterror()
    msg = " ".join(str(msg).split())
    return msg or "unknown OpenImageIO error"


def read_native(path: str | os.PathLike, config: dict[str, Any] | None = None, what: str = "image",
                orient: bool = False) -> tuple[np.ndarray, list[str]]:
    """Read the first subimage at its native pixel type.

    Returns ``(pixels, channel_names)`` with pixels (H, W, C) of dtype uint8/uint16/float16/float32/...
    ``path`` is a local file or an ``s3://`` / ``gs://`` object; OpenImageIO opens files by name, so an object's
    bytes are fetched into a temporary local file with the same suffix, removed afterwards
    (``storage.local_file``). The checks are the same either way, and every DataError names ``path``, never the
    copy. ``orient``: turn the pixels upright by the file's EXIF orientation (:mod:`booster.io.orientation`).
    """
    loc = check_readable_location(path, what)
    with storage.local_file(loc) as local:
        pixels, names, orientation = _decode(local, loc, config, what)
    pixels = np.asarray(pixels)
    if pixels.ndim == 2:  # defensive: always (H, W, C)
        pixels = pixels[:, :, None]
    if pixels.ndim != 3:
        raise DataError(f"{loc}: unsupported {what} layout with shape {pixels.shape} (volume images are not supported)")
    if orient and orientation != 1:
        from booster.io.orientation import apply_orientation

        pixels = apply_orientation(pixels, orientation)
    return np.ascontiguousarray(pixels), names


def _decode(local: str, name: str, config: dict[str, Any] | None, what: str) -> tuple[Any, list[str], int]:
    """(pixels, channel names, EXIF orientation) of the local file ``local``; errors name ``name`` (the location
    it holds) wherever OpenImageIO names the file."""

    def error(obj: Any = None) -> str:
        return _last_error(obj).replace(local, name)

    oiio = _oiio()
    cfg = oiio.ImageSpec()
    # keep stored (unassociated) alpha as is: no premultiplication of colour by alpha on read
    cfg.attribute("oiio:UnassociatedAlpha", 1)
    for k, v in (config or {}).items():
        cfg.attribute(k, v)
    inp = oiio.ImageInput.open(local, cfg)
    if inp is None:
        raise DataError(f"{name}: cannot read {what}: {error()}")
    try:
        spec = inp.spec()
        # refuse a huge claimed size from the header alone, before any pixel is decoded
        check_pixel_count(name, spec.width, spec.height * max(1, spec.depth), what)
        if inp.format_name() == "png":  # and no more rows than the file's deflate stream can hold
            bits = spec.get_int_attribute("oiio:BitsPerSample", 0) or spec.format.size() * 8
            check_deflate_payload(name, spec.width, spec.height, bits, storage.size(local), what)
        names = list(spec.channelnames)
        pixels = inp.read_image(format=spec.format)
        if pixels is None:
            raise DataError(f"{name}: cannot read {what} (truncated or corrupt?): {error(inp)}")
        orientation = spec.get_int_attribute("Orientation", 1)
    finally:
        inp.close()
    return pixels, names, orientation


_OIIO_TYPES = {
    np.dtype(np.uint8): "uint8",
    np.dtype(np.uint16): "uint16",
    np.dtype(np.float16): "half",
    np.dtype(np.float32): "float",
}


def write_native(path: str | os.PathLike, pixels: np.ndarray, attributes: dict[str, Any] | None = None) -> os.PathLike:
    """Write an (H, W) or (H, W, C) array of uint8/uint16/float16/float32 with the file's own type."""
    p = check_writable_parent(path)
    arr = np.asarray(pixels)
    if arr.ndim == 2:
        arr = arr[:, :, None]  # (H, W) -> (H, W, 1): OIIO writes garbage for 2-D arrays
    if arr.ndim != 3 or arr.shape[2] not in (1, 2, 3, 4):
        raise DataError(f"{p}: cannot write an array of shape {np.shape(pixels)}; "
                        "expected (H, W) or (H, W, C) with C in 1..4")
    if arr.dtype not in _OIIO_TYPES:
        raise DataError(f"{p}: cannot write dtype {arr.dtype}; expected one of uint8, uint16, float16, float32")
    oiio = _oiio()
    arr = np.ascontiguousarray(arr)
    h, w, c = arr.shape
    spec = oiio.ImageSpec(w, h, c, _OIIO_TYPES[arr.dtype])
    spec.attribute("oiio:UnassociatedAlpha", 1)  # the array's alpha is stored as given, never divided out
    for k, v in (attributes or {}).items():
        spec.attribute(k, v)
    out = oiio.ImageOutput.create(str(p))
    if out is None:
        raise DataError(f"{p}: no writer for this file extension: {_last_error()}")
    try:
        if not out.open(str(p), spec):
            raise DataError(f"{p}: cannot open for writing: {_last_error(out)}")
        if not out.write_image(arr):
            raise DataError(f"{p}: write failed: {_last_error(out)}")
    finally:
        out.close()
    return p
