"""The one Arrow schema of the stereo store, and sample <-> row encoding.

Columns (schema version 1):

=========== ================ ==========================================================================
column      Arrow type       content
=========== ================ ==========================================================================
id          string           sample id, unique within a store
source      string           source name (``procedural``, ``kitti2015``, ...)
height      int32            H
width       int32            W
left        binary           PNG bytes of the (H, W, 3) uint8 RGB left image
right       binary           PNG bytes of the right image
disp        binary, null     raw little-endian float32, H*W*4 bytes, row-major; null = no ground truth
valid       binary, null     np.packbits of the (H, W) bool mask, row-major, MSB first; null = absent
nonocc      binary, null     packed bits like ``valid``; null = absent
mono        binary, null     raw little-endian float32 like ``disp``; null = no mono pseudo-label
provenance  string           JSON object
=========== ================ ==========================================================================

Float arrays are raw bytes rather than ``list<float32>`` because decoding is one ``np.frombuffer``
over the Arrow buffer (no per-element conversion) and the bits stay exactly as written (NaN payloads,
-0.0). They are stored uncompressed (see COMPRESSION); masks and strings use ZSTD. The schema version lives in the Arrow
schema metadata under ``booster.schema_version``.
"""

from __future__ import annotations

import json
from typing import Any, Mapping

import cv2
import numpy as np
import pyarrow as pa

from booster.data.sample import StereoSample
from booster.errors import DataError

SCHEMA_VERSION = 1
# Image PNGs: zlib level 1 with the SUB row filter: the fastest lossless choice measured
# (benchmarks/generate.py --encode, 640x480 generated pairs, best of 3 interleaved rounds, shared machine):
# encode 39 ms per image against 66 ms at level 3 SUB (the previous choice), 56-117 ms with libpng's
# adaptive filter, 61 ms unfiltered; decode 16 ms (14 ms at level 3); 535 kB against 519 kB per image
# (+3 %). SUB also decodes faster than adaptive (which picks Paeth, the slowest to undo).
PNG_LEVEL = 1
_PNG_PARAMS = [cv2.IMWRITE_PNG_COMPRESSION, PNG_LEVEL]
if hasattr(cv2, "IMWRITE_PNG_FILTER"):  # OpenCV >= 4.10
    _PNG_PARAMS += [cv2.IMWRITE_PNG_FILTER, cv2.IMWRITE_PNG_FILTER_SUB]

SCHEMA = pa.schema(
    [
        pa.field("id", pa.string(), nullable=False),
        pa.field("source", pa.string(), nullable=False),
        pa.field("height", pa.int32(), nullable=False),
        pa.field("width", pa.int32(), nullable=False),
        pa.field("left", pa.binary(), nullable=False),
        pa.field("right", pa.binary(), nullable=False),
        pa.field("disp", pa.binary(), nullable=True),
        pa.field("valid", pa.binary(), nullable=True),
        pa.field("nonocc", pa.binary(), nullable=True),
        pa.field("mono", pa.binary(), nullable=True),
        pa.field("provenance", pa.string(), nullable=False),
    ],
    metadata={
        "booster.schema_version": str(SCHEMA_VERSION),
        "booster.encoding": json.dumps(
            {"left": "png-rgb8", "right": "png-rgb8", "disp": "f32le-raw", "mono": "f32le-raw",
             "valid": "packbits-msb", "nonocc": "packbits-msb", "provenance": "json"}
        ),
    },
)

COLUMNS = tuple(SCHEMA.names)
# Parquet codec per column. PNGs are already compressed. Raw float32 maps stay uncompressed: ZSTD
# saved ~10 % on dense disparity but cost ~4 ms per 256x512 sample to decompress (the store must read
# at least as fast as PNG/PFM files). Bit masks and the small columns compress well and cheaply.
COMPRESSION = {"id": "ZSTD", "source": "ZSTD", "height": "ZSTD", "width": "ZSTD", "left": "NONE",
               "right": "NONE", "disp": "NONE", "valid": "ZSTD", "nonocc": "ZSTD", "mono": "NONE",
               "provenance": "ZSTD"}


def schema_version_of(schema: pa.Schema) -> int | None:
    meta = schema.metadata or {}
    raw = meta.get(b"booster.schema_version")
    return int(raw) if raw is not None else None


# ---------------------------------------------------------------- encoding

def encode_png(rgb: np.ndarray) -> bytes:
    ok, buf = cv2.imencode(".png", cv2.cvtColor(np.ascontiguousarray(rgb), cv2.COLOR_RGB2BGR), _PNG_PARAMS)
    if not ok:  # pragma: no cover - cv2 fails only on invalid input, which validate() excludes
        raise DataError("could not PNG-encode an image")
    return buf.tobytes()


def _f32(arr: np.ndarray | None) -> bytes | None:
    return None if arr is None else np.ascontiguousarray(arr, dtype="<f4").tobytes()


def _bits(mask: np.ndarray | None) -> bytes | None:
    return None if mask is None else np.packbits(np.ascontiguousarray(mask, dtype=bool).ravel()).tobytes()


def encode_sample(sample: StereoSample, store_mono: bool = True) -> dict[str, Any]:
    """A validated sample -> one row (dict of plain Python values) of :data:`SCHEMA`. ``store_mono=False``
    leaves the mono column null when the reader can derive it (:func:`derived_mono`: a DiffMFS sample)."""
    try:
        sample.validate()
    except ValueError as err:
        raise DataError(str(err)) from None
    h, w = sample.shape
    try:
        prov = json.dumps(sample.provenance, sort_keys=True, allow_nan=True)
    except TypeError as err:
        raise DataError(f"sample '{sample.id}': provenance is not JSON-serialisable ({err})") from None
    return {
        "id": str(sample.id),
        "source": str(sample.source),
        "height": h,
        "width": w,
        "left": encode_png(sample.left),
        "right": encode_png(sample.right),
        "disp": _f32(sample.disp),
        "valid": _bits(sample.valid),
        "nonocc": _bits(sample.nonocc),
        "mono": None if not store_mono and mono_derivable(sample.disp, sample.provenance) else _f32(sample.mono),
        "provenance": prov,
    }


_PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def check_row(row: Mapping[str, Any]) -> None:
    """Check an already-encoded row (e.g. made by :func:`encode_sample` in a worker) without decoding it.

    Raises DataError naming the sample and the column when a column is missing or extra, of the wrong
    type, or of a byte length that does not match height x width. The PNG payloads are checked by
    signature only (decoding them would cost what encoding in the worker saved).
    """
    if not isinstance(row, Mapping):
        raise DataError(f"an encoded row must be a dict of the store columns, got {type(row).__name__}")
    sid = row.get("id", "?")
    missing, extra = set(COLUMNS) - set(row), set(row) - set(COLUMNS)
    if missing or extra:
        raise DataError(f"row '{sid}': columns differ from schema v{SCHEMA_VERSION} "
                        f"(missing {sorted(missing)}, unexpected {sorted(extra)})")
    for col in ("id", "source", "provenance"):
        if not isinstance(row[col], str) or (col != "provenance" and not row[col]):
            raise DataError(f"row '{sid}': column '{col}' must be a non-empty string")
    h, w = row["height"], row["width"]
    if not all(isinstance(v, (int, np.integer)) and not isinstance(v, bool) and v > 0 for v in (h, w)):
        raise DataError(f"row '{sid}': height and width must be positive integers, got {h!r} x {w!r}")
    for col in ("left", "right"):
        if not isinstance(row[col], (bytes, bytearray)) or not bytes(row[col][:8]) == _PNG_MAGIC:
            raise DataError(f"row '{sid}': column '{col}' is not PNG bytes")
    sizes = {"disp": 4 * h * w, "mono": 4 * h * w, "valid": (h * w + 7) // 8, "nonocc": (h * w + 7) // 8}
    for col, size in sizes.items():
        v = row[col]
        if v is None:
            continue
        if not isinstance(v, (bytes, bytearray)) or len(v) != size:
            got = f"{len(v)} bytes" if isinstance(v, (bytes, bytearray)) else type(v).__name__
            raise DataError(f"row '{sid}': column '{col}' must be {size} bytes for {h}x{w}, got {got}")
    try:
        prov = json.loads(row["provenance"])
    except ValueError as err:
        raise DataError(f"row '{sid}': provenance is not JSON ({err})") from None
    if not isinstance(prov, dict):
        raise DataError(f"row '{sid}': provenance must be a JSON object")


# ---------------------------------------------------------------- decoding

_IMREAD_RGB = getattr(cv2, "IMREAD_COLOR_RGB", None)

def decode_png(data, h: int, w: int, what: str) -> np.ndarray:
    """PNG bytes (or any buffer) -> (h, w, 3) uint8 RGB; DataError if broken or of the wrong size."""
    buf = np.frombuffer(data, np.uint8)
    if _IMREAD_RGB is not None:
        img = cv2.imdecode(buf, _IMREAD_RGB)
    else:  # OpenCV < 4.10 has no RGB read flag
        img = cv2.imdecode(buf, cv2.IMREAD_COLOR)
        img = None if img is None else cv2.cvtColor(img, cv2.COLOR_BGR2RGB)
    if img is None or img.shape != (h, w, 3):
        got = "undecodable bytes" if img is None else f"shape {img.shape}"
        raise DataError(f"{what}: expected a ({h}, {w}, 3) PNG image, got {got}")
    return img


def decode_f32(data, h: int, w: int, what: str) -> np.ndarray | None:
    if data is None:
        return None
    arr = np.frombuffer(data, dtype="<f4")
    if arr.size != h * w:
        raise DataError(f"{what}: expected {h * w} float32 values, got {arr.size}")
    return arr.reshape(h, w).astype(np.float32, copy=True)


def decode_bits(data, h: int, w: int, what: str) -> np.ndarray | None:
    if data is None:
        return None
    packed = np.frombuffer(data, dtype=np.uint8)
    if packed.size != (h * w + 7) // 8:
        raise DataError(f"{what}: expected {(h * w + 7) // 8} bytes of packed bits, got {packed.size}")
    return np.unpackbits(packed, count=h * w).reshape(h, w).view(bool)


def _diffmfs_alpha(provenance: Mapping[str, Any]) -> float | None:
    """``provenance.alpha`` of a DiffMFS sample when it is a positive number, else None."""
    alpha = provenance.get("alpha") if provenance.get("generator") == "diffmfs" else None
    return float(alpha) if isinstance(alpha, (int, float)) and alpha > 0 else None


def mono_derivable(disp: np.ndarray | None, provenance: Mapping[str, Any]) -> bool:
    """Whether :func:`derived_mono` gives this sample's mono map (no map is computed to answer)."""
    return disp is not None and _diffmfs_alpha(provenance) is not None


def derived_mono(disp: np.ndarray | None, provenance: Mapping[str, Any]) -> np.ndarray | None:
    """The mono map of a DiffMFS sample stored without one: its disparity is ``alpha * mono`` by construction
    (``provenance.alpha``, :func:`booster.generate.scaling.scale_disparity`), so ``mono = disp / alpha`` (to
    float32 rounding). None for any other sample."""
    if not mono_derivable(disp, provenance):
        return None
    return (disp / np.float32(_diffmfs_alpha(provenance))).astype(np.float32)


def decode_row(row: Mapping[str, Any], where: str = "store row") -> StereoSample:
    """One row of :data:`SCHEMA` (bytes or Arrow buffers as values) -> :class:`StereoSample`. A DiffMFS row
    without a mono column gets the mono map its disparity implies (:func:`derived_mono`)."""
    h, w = int(row["height"]), int(row["width"])
    what = f"{where} '{row['id']}'"
    prov = row["provenance"]
    try:
        provenance = json.loads(prov) if prov else {}
    except json.JSONDecodeError as err:
        raise DataError(f"{what}: provenance is not valid JSON ({err})") from None
    disp = decode_f32(row.get("disp"), h, w, f"{what} disp")
    mono = decode_f32(row.get("mono"), h, w, f"{what} mono")
    return StereoSample(
        id=str(row["id"]),
        source=str(row["source"]),
        left=decode_png(row["left"], h, w, f"{what} left"),
        right=decode_png(row["right"], h, w, f"{what} right"),
        disp=disp,
        valid=decode_bits(row.get("valid"), h, w, f"{what} valid"),
        nonocc=decode_bits(row.get("nonocc"), h, w, f"{what} nonocc"),
        mono=mono if mono is not None else derived_mono(disp, provenance),
        provenance=provenance,
    )
