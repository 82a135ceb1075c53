"""Stage outputs on disk: one directory per output key, complete only once ``DONE.json`` is written last.

Layout under a workflow's ``output_dir``::

    stages/<kind>/<key>/            the stage's files (the stage writes here)
    stages/<kind>/<key>/stage.log   everything the stage printed or logged
    stages/<kind>/<key>/DONE.json   {"key", "kind", "stage_id", "run_id", "workflow_run_id", "finished_at",
                                     "code_version", "config_hash", "result"}  -- written atomically, last
    index/<workflow>.json           per stage id: the key and key parts of the last planned run (for
                                    `status` / `plan` to say *why* a stage is stale)

A directory without ``DONE.json`` is a partial output (a run was cut off): the next run resumes in it
(stages declared resumable) or clears it and starts again.
"""

from __future__ import annotations

import json
import os
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

DONE_NAME = "DONE.json"
LOG_NAME = "stage.log"


@dataclass
class StageOutput:
    """A complete output as seen by the stages that consume it."""

    stage_id: str
    kind: str
    key: str
    path: Path
    run_id: str | None = None
    result: dict[str, Any] = field(default_factory=dict)

    @property
    def dataset_path(self) -> Path | None:
        """The stereo store this output holds (a stage returns ``{"dataset": <dir relative to its output>}``)."""
        rel = self.result.get("dataset")
        return None if rel is None else self.path / rel

    def to_json(self) -> dict[str, Any]:
        d = asdict(self)
        d["path"] = str(self.path)
        return d

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> "StageOutput":
        return cls(**{**d, "path": Path(d["path"])})


def stage_dir(output_root: Path, kind: str, key: str) -> Path:
    return Path(output_root) / "stages" / kind.replace("/", "_") / key


def read_done(path: Path) -> dict[str, Any] | None:
    """The DONE marker of an output directory, or None if the output is not complete."""
    marker = Path(path) / DONE_NAME
    if not marker.is_file():
        return None
    try:
        return json.loads(marker.read_text())
    except (OSError, json.JSONDecodeError):
        return None  # a torn marker cannot happen with the atomic write; treat as not done


def output_state(path: Path) -> str:
    """``complete`` (DONE marker), ``partial`` (directory without marker) or ``absent``."""
    p = Path(path)
    if read_done(p) is not None:
        return "complete"
    if p.is_dir():
        return "partial"
    return "absent"


def write_json_atomic(path: Path, data: Any) -> None:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    tmp.write_text(json.dumps(data, indent=2, sort_keys=True, default=str))
    with open(tmp, "rb") as f:
        os.fsync(f.fileno())
    os.replace(tmp, path)


def write_done(path: Path, meta: dict[str, Any]) -> dict[str, Any]:
    """Mark ``path`` complete. Call only after every other file of the output is written."""
    meta = {**meta, "finished_at": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())}
    write_json_atomic(Path(path) / DONE_NAME, meta)
    return meta


def index_path(output_root: Path, workflow: str) -> Path:
    return Path(output_root) / "index" / f"{workflow}.json"


def read_index(output_root: Path, workflow: str) -> dict[str, Any]:
    p = index_path(output_root, workflow)
    if not p.is_file():
        return {}
    try:
        return json.loads(p.read_text())
    except (OSError, json.JSONDecodeError):
        return {}
