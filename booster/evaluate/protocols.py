"""Benchmark protocols: every choice of *what* is measured, written in one table and printed with results.

A :class:`Protocol` names the pair source, the split/resolution options given to the reader, which
pixels count (all valid ground truth or only non-occluded ones, and the ``gt < max_disp`` cut), and the
search range a classical method needs. :data:`PROTOCOLS` is the one place these choices live;
:func:`describe_protocols` renders them as a table for the console / reports.
"""

from __future__ import annotations

from typing import Literal, Union

import numpy as np
from pydantic import Field

from booster.config import Config
from booster.data.sample import StereoSample
from booster.errors import ConfigError, DataError
from booster.evaluate.metrics import eval_mask

OptionValue = Union[str, int, float, bool]


class Protocol(Config):
    name: str = Field(description="benchmark name used on the command line")
    title: str = Field(description="column heading in the summary table")
    source: str = Field(description="booster.data.sources name, or 'procedural'")
    source_options: dict[str, OptionValue] = Field(default_factory=dict, description="passed to Source.list")
    split: str = Field(description="which pairs (documentation; the reader's options select them)")
    mask: Literal["all_valid", "nonocc"] = Field(description="pixels that count besides valid gt")
    max_disp: float | None = Field(description="only gt < max_disp counts (None = no cut)")
    search_range: int = Field(description="disparity search range for methods that need one (SGBM), px")
    needs_root: bool = True
    root_names: list[str] = Field(default_factory=list,
                                  description="sub-folders of --root tried (in order) before --root itself")
    note: str = ""

    def mask_for(self, sample: StereoSample) -> np.ndarray:
        """(H, W) bool: the pixels this protocol scores on ``sample``."""
        if sample.disp is None:
            raise DataError(f"benchmark '{self.name}': sample '{sample.id}' has no ground truth disparity")
        nonocc = None
        if self.mask == "nonocc":
            if sample.nonocc is None:
                raise DataError(
                    f"benchmark '{self.name}' scores non-occluded pixels but sample '{sample.id}' has no nonocc "
                    f"mask; check the dataset layout under --root")
            nonocc = sample.nonocc
        return eval_mask(sample.disp, max_disp=self.max_disp, valid=sample.valid, nonocc=nonocc)


PROTOCOLS: dict[str, Protocol] = {
    p.name: p
    for p in [
        Protocol(name="kitti2012", title="KITTI12", source="kitti2012", split="training (194 pairs), disp_occ",
                 source_options={"split": "training", "gt": "occ"}, root_names=["kitti2012", "KITTI2012", "kitti12"],
                 mask="all_valid", max_disp=192, search_range=192,
                 note="all valid LiDAR pixels (occluded included)"),
        Protocol(name="kitti2015", title="KITTI15", source="kitti2015", split="training (200 pairs), disp_occ_0",
                 source_options={"split": "training", "gt": "occ"}, root_names=["kitti2015", "KITTI2015", "kitti15"],
                 mask="all_valid", max_disp=192, search_range=192,
                 note="all valid LiDAR pixels (occluded included)"),
        Protocol(name="eth3d", title="ETH3D", source="eth3d", split="two-view training (27 pairs)",
                 source_options={"split": "training"}, root_names=["eth3d", "ETH3D"],
                 mask="nonocc", max_disp=192, search_range=64,
                 note="non-occluded pixels of mask0nocc.png"),
        Protocol(name="middlebury", title="Middlebury", source="middlebury",
                 source_options={"resolution": "H", "split": "training"},
                 root_names=["middlebury", "Middlebury", "MiddEval3"], split="MiddEval3 trainingH (15 pairs)",
                 mask="nonocc", max_disp=None, search_range=256,
                 note="half resolution, non-occluded (mask0nocc), inf gt invalid, no max-disp cut"),
        Protocol(name="drivingstereo", title="DrivingStereo", source="drivingstereo", split="test sequences, half size",
                 source_options={"split": "test", "resolution": "half"}, root_names=["drivingstereo", "DrivingStereo"],
                 mask="all_valid", max_disp=192, search_range=192, note="all valid LiDAR pixels"),
        Protocol(name="middlebury-motorcycle", title="Motorcycle", source="motorcycle",
                 split="scikit-image's Middlebury 2014 Motorcycle pair (500x741)", mask="all_valid",
                 max_disp=None, search_range=64, needs_root=False,
                 note="no occlusion mask ships with the pair: all finite gt pixels count"),
        Protocol(name="procedural", title="Procedural", source="procedural",
                 source_options={"seed_start": 1_000_000, "count": 16, "height": 256, "width": 512},
                 split="held-out seeds 1000000..1000015", mask="all_valid", max_disp=None, search_range=48,
                 needs_root=False, note="exact rendered gt, occluded pixels included"),
    ]
}

ALIASES = {"kitti12": "kitti2012", "kitti15": "kitti2015", "middlebury-h": "middlebury", "motorcycle":
           "middlebury-motorcycle"}


def get_protocol(name: str | Protocol, **source_options: OptionValue) -> Protocol:
    """The protocol called ``name`` (aliases kitti12/kitti15/middlebury-h/motorcycle accepted), with
    ``source_options`` overriding the table's (e.g. a smaller procedural set in tests)."""
    if isinstance(name, Protocol):
        proto = name
    else:
        key = ALIASES.get(name.strip().lower(), name.strip().lower())
        if key not in PROTOCOLS:
            raise ConfigError(f"unknown benchmark '{name}'; choose from {', '.join(PROTOCOLS)}")
        proto = PROTOCOLS[key]
    if source_options:
        proto = proto.model_copy(update={"source_options": {**proto.source_options, **source_options}})
    return proto


def parse_benchmarks(spec: str) -> list[Protocol]:
    """'kitti15,eth3d' -> protocols, in order, duplicates removed."""
    out: list[Protocol] = []
    for part in spec.split(","):
        if part.strip():
            p = get_protocol(part)
            if p.name not in {q.name for q in out}:
                out.append(p)
    if not out:
        raise ConfigError("--benchmarks is empty; give a comma-separated list such as kitti15,eth3d")
    return out


def describe_protocols(protocols: list[Protocol]) -> str:
    """A fixed-width table of the protocol choices, printed with every result."""
    header = ["benchmark", "pairs", "pixels scored", "max_disp", "notes"]
    rows = []
    for p in protocols:
        scored = "valid gt" if p.mask == "all_valid" else "valid gt, non-occluded"
        rows.append([p.name, p.split, scored, "none" if p.max_disp is None else f"< {p.max_disp:g}", p.note])
    widths = [max(len(str(r[i])) for r in rows + [header]) for i in range(len(header))]
    fmt = "  ".join("{:<%d}" % w for w in widths)
    lines = [fmt.format(*header), fmt.format(*["-" * w for w in widths])]
    lines += [fmt.format(*r) for r in rows]
    return "\n".join(lines)
