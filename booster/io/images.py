"""8/16-bit RGB and gray images through OpenImageIO.

* :func:`read_image_raw` keeps the file's dtype and channels: (H, W) for one channel, else (H, W, C).
* :func:`read_image` always gives (H, W, 3) uint8 RGB: gray is repeated, alpha dropped, 16-bit and
  float rescaled, CMYK converted (OIIO converts CMYK JPEG/TIFF to RGB on read; raw C,M,Y,K channels
  are converted here).
* :func:`write_image` writes uint8/uint16 gray (H, W)/(H, W, 1) or RGB(A) (H, W, 3|4).
"""

from __future__ import annotations

import os

import numpy as np

from booster.errors import DataError
from booster.io._oiio import read_native, write_native

_SIXTEEN_BIT_OK = {".png", ".tif", ".tiff", ".pgm", ".ppm", ".pnm"}


def read_image_raw(path: str | os.PathLike) -> np.ndarray:
    """Native pixels: (H, W) if one channel else (H, W, C); dtype as stored (uint8, uint16, float...)."""
    pixels, _ = read_native(path, what="image")
    return pixels[:, :, 0] if pixels.shape[2] == 1 else pixels


def _to_uint8(a: np.ndarray) -> np.ndarray:
    """Any integer/float pixel array -> uint8 with the full range mapped (uint16: /257, float: [0,1])."""
    if a.dtype == np.uint8:
        return a
    if a.dtype == np.uint16:
        return ((a.astype(np.uint32) + 128) // 257).astype(np.uint8)  # exact inverse of v*257
    if np.issubdtype(a.dtype, np.floating):
        f = np.nan_to_num(a.astype(np.float32), nan=0.0, posinf=1.0, neginf=0.0)
        return np.round(np.clip(f, 0.0, 1.0) * 255.0).astype(np.uint8)
    if np.issubdtype(a.dtype, np.integer):
        info = np.iinfo(a.dtype)
        f = (a.astype(np.float64) - info.min) / float(info.max - info.min)
        return np.round(f * 255.0).astype(np.uint8)
    raise TypeError(f"unsupported pixel dtype {a.dtype}")


def to_rgb8(pixels: np.ndarray, channel_names: list[str] | None = None) -> np.ndarray:
    """(H, W) or (H, W, C) pixels -> (H, W, 3) uint8 RGB."""
    a = pixels[:, :, None] if pixels.ndim == 2 else pixels
    names = [n.upper() for n in (channel_names or [])]
    c = a.shape[2]
    if c >= 4 and names[:4] == ["C", "M", "Y", "K"]:
        f = a[:, :, :4].astype(np.float32)
        f = f / 255.0 if a.dtype == np.uint8 else (f / 65535.0 if a.dtype == np.uint16 else f)
        k = 1.0 - f[:, :, 3:4]
        rgb = (1.0 - f[:, :, :3]) * k  # (H, W, 3) in [0, 1]
        return np.round(np.clip(rgb, 0, 1) * 255.0).astype(np.uint8)
    a8 = _to_uint8(a)
    if c in (1, 2):  # gray or gray+alpha
        return np.ascontiguousarray(np.repeat(a8[:, :, :1], 3, axis=2))
    return np.ascontiguousarray(a8[:, :, :3])  # RGB or RGBA (alpha dropped)


def read_image(path: str | os.PathLike, orient: bool = False) -> np.ndarray:
    """Read any image OIIO can decode -> (H, W, 3) uint8 RGB.

    ``orient=True`` turns it upright by its EXIF orientation (for single-view photos; never for the
    views of a stereo pair)."""
    pixels, names = read_native(path, what="image", orient=orient)
    try:
        return to_rgb8(pixels, names)
    except TypeError as err:
        raise DataError(f"{path}: {err}") from None


def write_image(path: str | os.PathLike, arr: np.ndarray) -> os.PathLike:
    """Write a uint8/uint16 gray (H, W)/(H, W, 1) or RGB/RGBA (H, W, 3|4) image; format by extension."""
    p = os.fspath(path)
    suffix = os.path.splitext(p)[1]
    a = np.asarray(arr)
    if a.dtype not in (np.uint8, np.uint16):
        raise DataError(f"{p}: write_image takes uint8 or uint16 pixels, got {a.dtype} "
                        "(use write_exr/write_pfm for floats)")
    if a.ndim not in (2, 3) or (a.ndim == 3 and a.shape[2] not in (1, 3, 4)):
        raise DataError(f"{p}: write_image takes (H, W), (H, W, 1), (H, W, 3) or (H, W, 4), got {a.shape}")
    if a.dtype == np.uint16 and suffix.lower() not in _SIXTEEN_BIT_OK:
        raise DataError(f"{p}: {suffix or 'this format'} cannot hold 16-bit pixels; use .png or .tif")
    return write_native(p, a)
