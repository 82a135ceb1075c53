"""Single-view image folders (the DiffMFS inputs): every image file under a root, recursively.

Extensions jpg/jpeg/png/webp/tif/tiff (any case). Directory symlinks are followed, but a directory
already visited (same device + inode) is not entered again, so symlink loops end. The root is a local folder
(``storage.local_path``; the images are decoded by OpenImageIO, which needs file names).
"""

from __future__ import annotations

import os

from booster import storage
from booster.errors import DataError

IMAGE_EXTENSIONS = (".jpg", ".jpeg", ".png", ".webp", ".tif", ".tiff")


def list_images(root: str | os.PathLike, extensions: tuple[str, ...] = IMAGE_EXTENSIONS) -> list[os.PathLike]:
    """Sorted (by path relative to root) image files (local Paths) under ``root``; DataError if root is not a
    directory."""
    base = storage.local_path(root)  # absolute, ~ expanded
    if not base.is_dir():
        state = "is a file, not a directory" if base.exists() else "does not exist"
        raise DataError(f"expected a folder of images at {base}, but it {state}")
    exts = tuple(e.lower() for e in extensions)
    seen: set[tuple[int, int]] = set()
    found: list[os.PathLike] = []
    for dirpath, dirnames, filenames in os.walk(base, followlinks=True):
        st = os.stat(dirpath)
        key = (st.st_dev, st.st_ino)
        if key in seen:  # reached again through a symlink: do not descend
            dirnames[:] = []
            continue
        seen.add(key)
        dirnames.sort()
        for f in filenames:
            p = base.joinpath(os.path.relpath(dirpath, base), f)
            if p.suffix.lower() in exts and p.is_file():
                found.append(p)
    return sorted(found, key=lambda p: p.relative_to(base).as_posix())
