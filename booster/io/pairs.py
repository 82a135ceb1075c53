"""Finding stereo pairs on disk: which file is whose partner, for the common folder layouts.

Layouts (:func:`find_pairs` detects them; the first that matches wins):

* ``files``        LEFT and RIGHT are two image files.
* ``two-folders``  LEFT and RIGHT are folders; images are paired by identical file name.
* ``kitti``        one folder holding ``image_2/`` (left) and ``image_3/`` (right), paired by file name.
* ``scenes``       Middlebury / ETH3D: one scene folder with ``im0.*`` (left) and ``im1.*`` (right), or a
                   folder of such scene folders; a pair is named after its scene folder.
* ``suffix``       one folder of ``NAME_left.* / NAME_right.*`` (or ``NAME_L.* / NAME_R.*``, any case) files.

A file that has no partner, or that is ambiguous (two candidates for one pair, e.g. ``a.png`` and
``a.jpg``), is not paired and is named in one of :attr:`PairScan.warnings` (never dropped silently).
Pure path logic on :class:`booster.storage.TreePath` s: LEFT / RIGHT are local files or folders, or ``s3://`` /
``gs://`` objects or prefixes (one listing per folder looked into, kinds known from it); a pair's files are
TreePaths whose ``str()`` is the location :func:`booster.io.read_image` takes. Nothing here reads pixels.
"""

from __future__ import annotations

import os
import re
from collections import defaultdict
from dataclasses import dataclass, field

from booster import storage
from booster.errors import UserError

IMAGE_SUFFIXES = frozenset({".png", ".jpg", ".jpeg", ".webp", ".tif", ".tiff", ".bmp", ".ppm", ".pgm"})
_SIDE = re.compile(r"^(?P<stem>.+?)[_-](?P<side>left|right|l|r)$", re.IGNORECASE)
Files = list[storage.TreePath]


@dataclass(frozen=True)
class Pair:
    name: str  # output base name, unique within a scan
    # left, right: the files (local or remote locations)
    left: storage.TreePath
    right: storage.TreePath


@dataclass
class PairScan:
    layout: str
    pairs: list[Pair] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)


def _images(folder: storage.TreePath) -> Files:
    """The image files directly in ``folder``, sorted (one listing)."""
    return sorted(p for p in folder.iterdir() if p.is_file() and p.suffix.lower() in IMAGE_SUFFIXES)


def _by_stem(files: Files, scan: PairScan, where: str) -> dict[str, storage.TreePath]:
    """stem -> file; stems shared by several files (a.png + a.jpg) are ambiguous: warned, left out."""
    groups: dict[str, Files] = defaultdict(list)
    for f in files:
        groups[f.stem].append(f)
    out = {}
    for stem, fs in groups.items():
        if len(fs) > 1:
            scan.warnings.append(f"ambiguous in {where}: {', '.join(str(f) for f in fs)} share the name '{stem}'; "
                                 "none of them is used")
        else:
            out[stem] = fs[0]
    return out


def _match_folders(left: storage.TreePath, right: storage.TreePath, scan: PairScan, prefix: str = "") -> None:
    lefts = _by_stem(_images(left), scan, str(left))
    rights = _by_stem(_images(right), scan, str(right))
    for stem in sorted(lefts.keys() - rights.keys()):
        scan.warnings.append(f"no partner: {lefts[stem]} has no image named '{stem}.*' in {right}")
    for stem in sorted(rights.keys() - lefts.keys()):
        scan.warnings.append(f"no partner: {rights[stem]} has no image named '{stem}.*' in {left}")
    scan.pairs += [Pair(prefix + s, lefts[s], rights[s]) for s in sorted(lefts.keys() & rights.keys())]


def _views(folder: storage.TreePath) -> tuple[Files, Files]:
    """The ``im0.*`` and ``im1.*`` images of a scene folder (one listing)."""
    images = _images(folder)
    return tuple([p for p in images if p.stem.lower() == f"im{index}"] for index in (0, 1))


def _is_scene(folder: storage.TreePath) -> bool:
    return any(_views(folder))


def _scene_name(folder: storage.TreePath) -> str:
    """A scene folder's own name: locally that of its real path (``.`` or a link names the folder it is)."""
    return folder.name if folder.remote else storage.basename(os.path.realpath(folder))


def _scan_scene(folder: storage.TreePath, scan: PairScan, name: str) -> None:
    im0, im1 = _views(folder)
    if len(im0) == 1 and len(im1) == 1:
        scan.pairs.append(Pair(name, im0[0], im1[0]))
        return
    for label, got in (("im0", im0), ("im1", im1)):
        if len(got) > 1:
            scan.warnings.append(f"ambiguous in {folder}: {', '.join(p.name for p in got)} are all '{label}'; "
                                 "scene skipped")
    if not im0 or not im1:
        have = im0 or im1
        missing = "im1" if im0 else "im0"
        scan.warnings.append(f"no partner: {have[0]} has no {missing}.* beside it; scene skipped")


def _scan_suffix(folder: storage.TreePath, scan: PairScan) -> None:
    sides: dict[str, dict[str, Files]] = defaultdict(lambda: {"left": [], "right": []})
    for f in _images(folder):
        m = _SIDE.match(f.stem)
        if not m:
            scan.warnings.append(f"no partner: {f} is not named NAME_left/NAME_right (or _L/_R); skipped")
            continue
        side = "left" if m["side"].lower() in ("left", "l") else "right"
        sides[m["stem"]][side].append(f)
    for stem in sorted(sides):
        ls, rs = sides[stem]["left"], sides[stem]["right"]
        if len(ls) == 1 and len(rs) == 1:
            scan.pairs.append(Pair(stem, ls[0], rs[0]))
        elif len(ls) > 1 or len(rs) > 1:
            scan.warnings.append(f"ambiguous in {folder}: {', '.join(str(f) for f in ls + rs)} all belong to "
                                 f"pair '{stem}'; none of them is used")
        else:
            scan.warnings.append(f"no partner: {(ls or rs)[0]} has no {'right' if ls else 'left'} view; skipped")


def detect_layout(folder: str | os.PathLike) -> str | None:
    """The single-folder layout of ``folder`` (a local folder or a bucket prefix: ``kitti``, ``scenes``,
    ``suffix``) or None."""
    folder = storage.TreePath(folder)
    if (folder / "image_2").is_dir() and (folder / "image_3").is_dir():
        return "kitti"
    if _is_scene(folder) or any(d.is_dir() and _is_scene(d) for d in folder.iterdir()):
        return "scenes"
    if any(_SIDE.match(p.stem) for p in _images(folder)):
        return "suffix"
    return None


def find_pairs(left: str | os.PathLike, right: str | os.PathLike | None = None) -> PairScan:
    """Pairs for LEFT [RIGHT]: two files, two folders, or one folder in a detected layout; each a local path or an
    ``s3://`` / ``gs://`` location.

    Raises :class:`UserError` when nothing can be paired (naming the locations and the layouts looked for), or when
    one is missing ("not found: LOCATION"); StorageError (one line) when the object store cannot be asked.
    """
    lp = storage.TreePath(left)  # absolute, ~ expanded (or the URI)
    rp = storage.TreePath(right) if right is not None else None
    for p in (lp, rp):
        if p is not None and not p.exists():
            raise UserError(f"not found: {p}")
    if rp is not None:
        if lp.is_file() and rp.is_file():
            return PairScan("files", [Pair(lp.stem, lp, rp)])
        if lp.is_dir() and rp.is_dir():
            scan = PairScan("two-folders")
            _match_folders(lp, rp, scan)
        else:
            raise UserError(f"LEFT and RIGHT must both be files or both be folders (got {lp} and {rp})")
    else:
        if not lp.is_dir():
            raise UserError(f"{lp}: with a single argument give a folder (KITTI image_2/image_3, Middlebury/ETH3D "
                            "im0/im1 scenes, or NAME_left/NAME_right images); for one pair give LEFT and RIGHT files")
        layout = detect_layout(lp)
        if layout is None:
            raise UserError(f"{lp}: no stereo layout found (looked for image_2/ + image_3/, im0/im1 scene folders, "
                            "NAME_left/NAME_right or NAME_L/NAME_R images); or give LEFT and RIGHT folders")
        scan = PairScan(layout)
        if layout == "kitti":
            _match_folders(lp / "image_2", lp / "image_3", scan)
        elif layout == "scenes":
            if _is_scene(lp):
                _scan_scene(lp, scan, _scene_name(lp))
            for d in sorted(d for d in lp.iterdir() if d.is_dir()):
                if _is_scene(d):
                    _scan_scene(d, scan, d.name)
        else:
            _scan_suffix(lp, scan)
    if not scan.pairs:
        detail = f" ({len(scan.warnings)} problem(s), first: {scan.warnings[0]})" if scan.warnings else ""
        where = f"{lp} and {rp}" if rp is not None else str(lp)
        raise UserError(f"no stereo pairs found in {where} (layout '{scan.layout}'){detail}")
    return scan
