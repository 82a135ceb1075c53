"""What every dataset reader shares: the PairRecord, the Source base class and layout helpers.

A :class:`Source` lists a dataset root into :class:`PairRecord` s (cheap: file locations only, no pixels)
and loads one record into a :class:`~booster.data.sample.StereoSample`. A root is a local folder or an ``s3://`` /
``gs://`` prefix, walked as a :class:`booster.storage.TreePath` (the same pathlib-like calls on both), and a
record's files are plain location strings (absolute local paths, or URIs) that :mod:`booster.io` reads from
either. Listing checks the layout (directories) and raises :class:`DataError` naming the expected location;
loading reads the files and raises :class:`DataError` for a missing or corrupt one (ingest records those as
rejects).
"""

from __future__ import annotations

import os
from dataclasses import asdict, dataclass, field
from typing import Any, ClassVar

import numpy as np

from booster import storage
from booster.config import Config, parse_config
from booster.data.sample import StereoSample
from booster.errors import DataError


@dataclass(frozen=True)
class PairRecord:
    """One stereo pair on disk or object storage. Locations are strings so records pickle/JSON cleanly (Ray,
    manifests)."""

    id: str  # stable and unique, e.g. 'kitti2015/000012_10'
    source: str  # registry name of the Source that loads it
    left: str | None
    right: str | None
    disp: str | None = None  # ground-truth disparity of the left view
    nonocc: str | None = None  # file that defines the non-occluded set (noc disparity or mask0nocc)
    meta: dict[str, Any] = field(default_factory=dict)  # per-dataset settings needed by load (e.g. disp_scale)

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> "PairRecord":
        return cls(**d)

    def files(self) -> dict[str, str]:
        named = (("left", self.left), ("right", self.right), ("disp", self.disp), ("nonocc", self.nonocc))
        return {k: v for k, v in named if v}


class NoOptions(Config):
    """A source without options."""


class Source:
    """Base class: subclasses set ``name``, ``options_model`` and implement ``_list`` and ``load``."""

    name: ClassVar[str] = ""
    options_model: ClassVar[type[Config]] = NoOptions
    needs_root: ClassVar[bool] = True

    def options(self, **opts: Any) -> Config:
        """Validate keyword options into this source's pydantic model (ConfigError on a bad one)."""
        return parse_config(self.options_model, opts, source=f"{self.name} options")

    def list(self, root: str | os.PathLike | None = None, **opts: Any) -> list[PairRecord]:
        """All pairs under ``root`` (a local folder, ``s3://`` or ``gs://``) sorted by id; DataError if the root or its
        layout is wrong, StorageError (one line) if the object store cannot be reached."""
        cfg = self.options(**opts)
        if self.needs_root:
            if root is None:
                raise DataError(f"{self.name}: a dataset root is required (pass --root DIR)")
            root = storage.TreePath(root)  # absolute, ~ expanded (or a URI): records work from any cwd / Ray worker
            require_dir(root, f"{self.name} dataset root")
        records = self._list(root if self.needs_root else None, cfg)  # a source without a root ignores one
        ids = [r.id for r in records]
        if len(set(ids)) != len(ids):  # pragma: no cover - a bug in a reader, not user input
            raise RuntimeError(f"{self.name}: duplicate record ids")
        return sorted(records, key=lambda r: r.id)

    def _list(self, root: storage.TreePath | None, cfg: Any) -> list[PairRecord]:
        raise NotImplementedError

    def load(self, record: PairRecord) -> StereoSample:
        raise NotImplementedError

    def __repr__(self) -> str:
        return f"<Source {self.name}>"


def require_dir(path: storage.TreePath, what: str, hint: str = "") -> storage.TreePath:
    """Return ``path`` if it is a directory, else DataError saying which location was expected."""
    if not path.is_dir():
        state = "is a file, not a directory" if path.exists() else "does not exist"
        extra = f"; {hint}" if hint else ""
        raise DataError(f"expected {what} at {path}, but it {state}{extra}")
    return path


def first_existing_dir(root: storage.TreePath, names: list[str]) -> storage.TreePath | None:
    """The first ``root/name`` that is a directory (used for case variants such as Monkaa / monkaa)."""
    for n in names:
        if (root / n).is_dir():
            return root / n
    return None


def files_with_ext(folder: storage.TreePath, exts: tuple[str, ...]) -> list[storage.TreePath]:
    """Plain files directly in ``folder`` whose lower-cased suffix is in ``exts``, sorted by name."""
    return sorted(p for p in folder.iterdir() if p.is_file() and p.suffix.lower() in exts)


def check_same_size(sample: StereoSample, record: PairRecord) -> StereoSample:
    """Validate shapes/dtypes; DataError naming the record's files if left/right/GT sizes differ."""
    try:
        return sample.validate()
    except ValueError as err:
        raise DataError(f"{record.id}: {err} (files: {record.files()})") from None


def mask_equals(mask_path: str, value: int) -> np.ndarray:
    """(H, W) bool: pixels of a gray mask image equal to ``value`` (first channel of a multi-channel file)."""
    from booster.io import read_image_raw

    m = read_image_raw(mask_path)
    if m.ndim == 3:
        m = m[:, :, 0]
    if m.dtype == np.uint16:
        value = value * 257
    return m == value
