"""What a running stage sees besides its config and inputs: its output dir, resume flag, log, MLflow run."""

from __future__ import annotations

import logging
import os
from dataclasses import dataclass, field
from typing import IO, Any, Iterable


@dataclass
class StageContext:
    stage_id: str
    kind: str
    key: str
    out_dir: str  # a URI or local path: write every output file under it; DONE.json is added afterwards
    resume: bool  # True: out_dir holds a partial output of an earlier, cut-off attempt
    log_stream: IO[str]
    run_id: str | None = None  # the stage's MLflow run (None when tracking is off)
    tracking_uri: str | None = None
    workflow_run_id: str | None = None
    logger: logging.Logger = field(default_factory=lambda: logging.getLogger("booster.stage"))

    def path(self, *parts: str) -> str:
        """The location of a file or folder of this stage's output (``storage.join(out_dir, *parts)``)."""
        from booster import storage

        return storage.join(self.out_dir, *parts)

    def log(self, msg: str) -> None:
        self.logger.info(msg)

    def progress(self, iterable: Iterable[Any], total: int | None = None, desc: str | None = None):
        """tqdm progress bar written to the stage log."""
        from tqdm.auto import tqdm

        return tqdm(iterable, total=total, desc=desc or self.stage_id, file=self.log_stream, mininterval=1.0)

    def _client(self):
        if not (self.run_id and self.tracking_uri):
            return None
        from booster.tracking.client import get_client

        return get_client(self.tracking_uri)

    def log_metrics(self, metrics: dict[str, float], step: int | None = None) -> None:
        client = self._client()
        if client is None:
            return
        from booster.tracking import log_metrics

        log_metrics(client, self.run_id, metrics, step=step)

    def log_params(self, params: dict[str, Any]) -> None:
        client = self._client()
        if client is None:
            return
        from booster.tracking import log_params

        log_params(client, self.run_id, params)

    def set_tags(self, tags: dict[str, str]) -> None:
        client = self._client()
        if client is None:
            return
        for k, v in tags.items():
            client.set_tag(self.run_id, k, str(v))

    def log_artifact(self, path: str | os.PathLike, artifact_path: str | None = None) -> None:
        """Log the file at ``path`` (a local path or a URI) as an artifact of the stage's run."""
        client = self._client()
        if client is None:
            return
        from booster.tracking.lineage import log_remote_artifact

        log_remote_artifact(client, self.run_id, path, artifact_path)
