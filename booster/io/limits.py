"""The pixel-count limit: images whose header claims more pixels than this are refused BEFORE decoding.

A small file can claim a huge size (a crafted PNG header, or a 30000x30000 one-bit PNG of a few
hundred kB that decodes to 2.7 GB of RGB). Every reader in :mod:`booster.io` opens the file, reads only
the header, and raises :class:`~booster.errors.DataError` when ``width * height`` exceeds the limit.

The limit, in pixels (not bytes), is, in order of precedence:

1. the value set by :func:`pixel_limit` (a context manager; ``IngestConfig.max_pixels`` uses it),
2. the environment variable ``BOOSTER_MAX_IMAGE_PIXELS`` (an integer),
3. :data:`DEFAULT_MAX_PIXELS` = 100 000 000 (100 MP: 10000x10000; the largest benchmark image,
   Middlebury full-size, is about 6 MP).

OpenImageIO has its own, separate guard: a header that claims an image far larger than the file could
hold (e.g. 2.5 GB from a 74-byte PNG) already fails in ``ImageInput.open`` ("... probably a corrupt or
malicious header"); this limit covers everything below that and is the one users can set.
"""

from __future__ import annotations

import contextlib
import contextvars
import os
from typing import Iterator

from booster.errors import ConfigError, DataError

DEFAULT_MAX_PIXELS = 100_000_000
ENV_VAR = "BOOSTER_MAX_IMAGE_PIXELS"

_LIMIT: contextvars.ContextVar[int | None] = contextvars.ContextVar("booster_max_pixels", default=None)


def max_pixels() -> int:
    """The pixel-count limit in force (see the module docstring for the order of precedence)."""
    v = _LIMIT.get()
    if v is not None:
        return v
    env = os.environ.get(ENV_VAR, "").strip()
    if env:
        try:
            n = int(env.replace("_", ""))
        except ValueError:
            raise ConfigError(f"environment variable {ENV_VAR}={env!r} is not an integer pixel count") from None
        if n < 1:
            raise ConfigError(f"environment variable {ENV_VAR}={env!r} must be >= 1")
        return n
    return DEFAULT_MAX_PIXELS


@contextlib.contextmanager
def pixel_limit(n: int | None) -> Iterator[int]:
    """Within the block, refuse images with more than ``n`` pixels (``None``: keep the current limit)."""
    if n is not None and int(n) < 1:
        raise ConfigError(f"max_pixels must be >= 1, got {n}")
    token = _LIMIT.set(int(n) if n is not None else _LIMIT.get())
    try:
        yield max_pixels()
    finally:
        _LIMIT.reset(token)


def check_pixel_count(path: str | os.PathLike, width: int, height: int, what: str = "image") -> None:
    """DataError naming ``path`` if a header's ``width x height`` is over the limit (or not positive)."""
    w, h = int(width), int(height)
    if w <= 0 or h <= 0:
        raise DataError(f"{path}: {what} header claims a size of {w}x{h} pixels")
    limit = max_pixels()
    if w * h > limit:
        raise DataError(
            f"{path}: {what} header claims {w}x{h} = {w * h / 1e6:.1f} MP, over the limit of {limit / 1e6:g} MP "
            f"(refused before decoding; raise max_pixels or {ENV_VAR} if the image is genuine)"
        )


# deflate's largest expansion: a 258-byte match coded in about 2 bits, so 1 byte of stream holds at most 1032
DEFLATE_MAX_RATIO = 1032


def check_deflate_payload(path: str | os.PathLike, width: int, height: int, bits_per_pixel: int, file_size: int,
                          what: str = "PNG") -> None:
    """DataError naming ``path`` if a PNG header claims more pixel data than its file could hold.

    A PNG's rows (``bits_per_pixel`` each pixel, at least one sample of the stored bit depth, plus one filter
    byte a row) are deflate-compressed inside the file, so they cannot exceed :data:`DEFLATE_MAX_RATIO` times
    the file's size. A header that claims more is corrupt or malicious; refusing it here keeps the decoder from
    allocating the claimed image (a 200-byte file claiming 9000x9000 16-bit pixels would cost 162 MB) before it
    finds the data missing. A genuine file always passes, however well it compresses.
    """
    row_bytes = 1 + (int(width) * max(1, int(bits_per_pixel)) + 7) // 8
    claimed = int(height) * row_bytes
    if claimed > DEFLATE_MAX_RATIO * int(file_size) + 4096:
        raise DataError(
            f"{path}: {what} header claims {width}x{height} pixels ({claimed / 1e6:.1f} MB of rows once inflated) "
            f"from a {file_size} byte file, more than deflate can hold; the header is corrupt or malicious"
        )
