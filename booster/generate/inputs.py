"""Inputs of the generator: image files (hostile ones converted or rejected) or procedural single views.

An input item is a plain dict ``{"id": str, "path": str, "proc_seed": int}`` (``proc_seed >= 0`` means a
procedural image, ``path`` empty). :func:`load_item` turns it into ``(image, depth or None, provenance)``
or raises :class:`InputRejected` with a reason that goes into the store manifest.

* corrupt / truncated / not an image / empty file -> rejected, reason names the decoder error
* smaller than ``min_side`` on either side -> rejected
* more than ``max_pixels`` pixels according to the file header -> rejected before decoding
* larger than ``max_side`` on the long side -> downscaled (area filter), noted in provenance
* grayscale, 16-bit, CMYK, alpha -> converted to 8-bit RGB by :func:`booster.io.read_image`
* an EXIF orientation (phone photos) -> turned upright first; a ``given`` depth file beside the image
  must match the upright image
* ``depth: given`` for files: the depth is a sibling ``<name>.depth.npy`` / ``.depth.pfm`` / ``.depth.exr`` /
  ``.depth.png`` (relative inverse depth, larger = nearer); missing -> rejected

The images folder and an item's ``path`` are locations: a local folder / file, or ``s3://`` / ``gs://``. Items hold
plain location strings (Ray workers read them by that string through :mod:`booster.storage`); a remote image is
fetched once into a temporary local file for OpenImageIO (``storage.local_file``) and every reason names the URI,
never the copy. A store that cannot be asked (credentials, network) raises StorageError: the job stops rather than
reject every input.
"""

from __future__ import annotations

import io
import os

import numpy as np

from booster import storage
from booster.generate.config import GenerateConfig

DEPTH_SUFFIXES = (".depth.npy", ".depth.pfm", ".depth.exr", ".depth.png")


class InputRejected(Exception):
    """The input cannot become a sample; ``str(err)`` is the reason recorded in the manifest."""


def is_depth_file(path: str | os.PathLike) -> bool:
    """Whether the file name of ``path`` ends in one of :data:`DEPTH_SUFFIXES` (any case)."""
    return any(storage.basename(path).lower().endswith(s) for s in DEPTH_SUFFIXES)


def file_items(root: str | os.PathLike) -> list[dict]:
    """One item per image under ``root`` (a local folder or a bucket prefix), sorted; the id is the ``/``-separated
    path relative to root, ``path`` the image's location string (absolute locally, the URI remotely)."""
    from booster.data.sources.single_view import list_images

    base = storage.TreePath(root)
    return [{"id": p.relative_to(base), "path": str(p), "proc_seed": -1}
            for p in list_images(base) if not is_depth_file(p)]


def images_description(images: str | os.PathLike) -> str:
    """The images folder as the job description names it (it enters the store hash): the real path of a local
    folder (symlinks resolved), the normalised URI of a remote one."""
    loc = storage.normalize(images)
    return loc if storage.is_remote(loc) else os.path.realpath(loc)


def procedural_items(n: int, seed: int = 0) -> list[dict]:
    """``n`` procedural single-view inputs; scene seeds derived from (seed, index) by the one seed derivation."""
    from booster.runtime.seeds import stable_seed

    # 63 bits: the seed travels in an int64 column
    return [{"id": f"procedural-sv-{i:06d}", "path": "", "proc_seed": stable_seed(seed, i, "single-view-scene") >> 1}
            for i in range(int(n))]


def select_items(images: str | os.PathLike | None, procedural: int | None, seed: int,
                 limit: int | None = None, proc_shape: tuple[int, int] = (256, 512)) -> tuple[list[dict], dict]:
    """The work list of a generation job and its description (for the manifest): ``procedural`` images
    (with their given depth) or the image files under ``images``, cut to the first ``limit``.
    Raises UserError when a folder holds no image."""
    from booster.errors import UserError

    if procedural is not None:
        items = procedural_items(procedural, seed)
        desc: dict = {"procedural": procedural, "shape": list(proc_shape)}
    else:
        items = file_items(images)
        if not items:
            raise UserError(f"no images (jpg/jpeg/png/webp/tif/tiff) under {images}")
        desc = {"images": images_description(images)}
    if limit is not None:
        items = items[:limit]
        desc["limit"] = limit
    return items, desc


def find_depth(path: str | os.PathLike) -> storage.TreePath | None:
    """The given depth file beside the image ``path`` (local or remote): the first ``<stem><suffix>`` of
    :data:`DEPTH_SUFFIXES` that is a file, else None. One lookup per suffix tried."""
    image = storage.TreePath(path)
    for suf in DEPTH_SUFFIXES:
        cand = image.parent / (image.stem + suf)
        if cand.is_file():
            return cand
    return None


def read_depth(path: str | os.PathLike) -> np.ndarray:
    """The given depth at ``path`` (local or remote) as float32: a ``.npy`` array (no pickled objects), else a
    disparity file (:func:`booster.io.read_disparity`: PFM / EXR / 16-bit PNG)."""
    loc = storage.normalize(path)
    if storage.basename(loc).endswith(".npy"):
        source = io.BytesIO(storage.read_bytes(loc)) if storage.is_remote(loc) else loc
        return np.load(source, allow_pickle=False).astype(np.float32)
    from booster.io import read_disparity

    return read_disparity(path)


def _resize(a: np.ndarray, h: int, w: int, interp) -> np.ndarray:
    import cv2

    return cv2.resize(a, (w, h), interpolation=interp)


def header_size(path: str | os.PathLike) -> tuple[int, int] | None:
    """(height, width) from the header of the local file ``path`` via OpenImageIO without decoding pixels; None if
    unknown."""
    try:
        import OpenImageIO as oiio

        inp = oiio.ImageInput.open(str(path))
        if inp is None:
            return None
        try:
            spec = inp.spec()
            return int(spec.height), int(spec.width)
        finally:
            inp.close()
    except Exception:  # noqa: BLE001 - the real decode below reports the error
        return None


def input_size(location: str) -> int:
    """The size in bytes of the input file at ``location``; InputRejected when it cannot be opened (a local
    ``stat`` error, a missing or non-file object). StorageError (one line) when the store cannot be asked."""
    if not storage.is_remote(location):
        try:
            return storage.local_path(location).stat().st_size
        except OSError as err:
            raise InputRejected(f"cannot open: {err.strerror or err}") from None
    found = storage.info(location)
    if found.kind == "missing":
        raise InputRejected("cannot open: no such object (check the URI)")
    if found.kind != "file":
        raise InputRejected(f"cannot open: not a file but a {found.kind}")
    return found.size


def decode_input(local: str, location: str, cfg: GenerateConfig) -> np.ndarray:
    """The upright (EXIF orientation) 8-bit RGB pixels of the local file ``local``, which holds the input at
    ``location`` (the same name for a local input); InputRejected when its header claims more than
    ``cfg.max_pixels`` or it cannot be decoded, the reason naming ``location``, never the copy."""
    from booster.io import read_image

    hw = header_size(local)
    if hw is not None and hw[0] * hw[1] > cfg.max_pixels:
        raise InputRejected(f"too large to decode safely: {hw[0]}x{hw[1]} px > max_pixels={cfg.max_pixels}")
    try:
        return read_image(local, orient=True)  # phone photos: upright by their EXIF orientation
    except Exception as err:  # noqa: BLE001 - any decoder failure quarantines the input
        msg = str(err).splitlines()[0] if str(err) else type(err).__name__
        raise InputRejected(f"cannot decode image: {msg.replace(local, location)}") from None


def load_item(item: dict, cfg: GenerateConfig, proc_shape: tuple[int, int] = (256, 512)):
    """-> (image (H, W, 3) uint8, depth (H, W) float32 or None, provenance dict); InputRejected if unusable."""
    import cv2

    if int(item.get("proc_seed", -1)) >= 0:
        from booster.data.procedural import ProceduralConfig, single_view_image

        pc = ProceduralConfig(height=proc_shape[0], width=proc_shape[1])
        img, mono = single_view_image(int(item["proc_seed"]), pc)
        return img, mono, {"input": "procedural", "proc_seed": int(item["proc_seed"])}

    loc = storage.normalize(item["path"])
    prov: dict = {"input": item["id"]}
    if input_size(loc) == 0:
        raise InputRejected("empty file (0 bytes)")
    with storage.local_file(loc) as local:  # OpenImageIO opens files by name: a remote image is fetched once
        img = decode_input(local, loc, cfg)
    h, w = img.shape[:2]
    if min(h, w) < cfg.min_side:
        raise InputRejected(f"too small: {h}x{w} px, need at least {cfg.min_side} px on each side (min_side)")
    depth = None
    if cfg.depth.backend == "given":
        dp = find_depth(loc)
        if dp is None:
            raise InputRejected(f"depth: given, but no {' / '.join(DEPTH_SUFFIXES)} file beside the image")
        try:
            depth = read_depth(dp)
        except Exception as err:  # noqa: BLE001
            if isinstance(err, storage.StorageError) and dp.remote:
                raise  # the store cannot be asked: stop the job rather than reject every input
            first = str(err).splitlines()[0] if str(err) else err
            raise InputRejected(f"cannot read depth {dp.name}: {first}") from None
        if depth.shape[:2] != (h, w):
            raise InputRejected(f"depth {dp.name} is {depth.shape[:2]}, image is {(h, w)}")
        depth = depth if depth.ndim == 2 else depth[..., 0]
    if max(h, w) > cfg.max_side:
        s = cfg.max_side / max(h, w)
        nh, nw = max(1, int(round(h * s))), max(1, int(round(w * s)))
        img = _resize(img, nh, nw, cv2.INTER_AREA)
        if depth is not None:
            depth = _resize(depth.astype(np.float32), nh, nw, cv2.INTER_NEAREST)
        prov["resized_from"] = [h, w]
    return np.ascontiguousarray(img), depth, prov
