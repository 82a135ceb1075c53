"""Image and disparity files: PFM, 16-bit PNG disparity, EXR, 8/16-bit images (see docs/contracts.md).

Every reader raises :class:`booster.errors.DataError` naming the path and the reason when a file is
missing, empty, truncated or of the wrong type, and refuses (from the header, before decoding) an image
with more pixels than :func:`max_pixels` (see :mod:`booster.io.limits`).
"""

from booster.io.disparity import DISPARITY_EXTENSIONS, read_disparity
from booster.io.exr import read_exr, write_exr
from booster.io.images import read_image, read_image_raw, to_rgb8, write_image
from booster.io.limits import DEFAULT_MAX_PIXELS, max_pixels, pixel_limit
from booster.io.pfm import decode_pfm, encode_pfm, read_pfm, write_pfm
from booster.io.png16 import encode_disparity_uint16, read_disparity_png, write_disparity_png

__all__ = [
    "DEFAULT_MAX_PIXELS",
    "DISPARITY_EXTENSIONS",
    "decode_pfm",
    "encode_disparity_uint16",
    "encode_pfm",
    "read_disparity",
    "read_disparity_png",
    "read_exr",
    "read_image",
    "read_image_raw",
    "max_pixels",
    "pixel_limit",
    "read_pfm",
    "to_rgb8",
    "write_disparity_png",
    "write_exr",
    "write_image",
    "write_pfm",
]
