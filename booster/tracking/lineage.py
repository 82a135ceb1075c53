"""Workflow lineage in MLflow: a workflow run per run of a workflow, a child stage run per stage, the
stores each stage consumed and produced as MLflow datasets, and :class:`WorkflowTracker`, the runner's
MLflow side. Tags: :mod:`booster.tracking.tags`.

This module knows workflows by duck typing only (no import of ``booster.workflow``): a workflow has
``name``, ``experiment``, ``path``, ``sets``, ``output_root`` and ``spec.stages``; a resolved stage has
``id``, ``kind``, ``key``, ``key_parts``, ``tags`` and ``config`` (a Config).
"""

from __future__ import annotations

import json
import os
from typing import Any

from booster import storage
from booster.runtime.digest import digest_bytes
from booster.tracking.client import (
    configure_mlflow,
    experiment_id,
    get_client,
    log_metrics,
    log_params,
    source_tags,
)
from booster.tracking.tags import (
    PARENT_RUN_TAG,
    TAG_CACHE_HIT,
    TAG_CACHED_FROM,
    TAG_CODE_VERSION,
    TAG_CONFIG_HASH,
    TAG_ERROR,
    TAG_INPUT_RUNS,
    TAG_KIND,
    TAG_OUTPUT_DIR,
    TAG_OUTPUT_KEY,
    TAG_RESUMED_FROM,
    TAG_STAGE_ID,
    TAG_STAGE_INDEX,
    TAG_WORKFLOW,
    TAG_WORKFLOW_FILE,
)


def start_workflow_run(client, experiment: str, workflow: str, *, file: str, params: dict[str, str]) -> str:
    """The parent run of one run of ``workflow`` (in ``experiment``); returns its id."""
    exp_id = experiment_id(client, experiment)
    run = client.create_run(
        exp_id, run_name=f"workflow:{workflow}",
        tags={TAG_WORKFLOW: workflow, TAG_WORKFLOW_FILE: file, **source_tags()},
    )
    if params:
        log_params(client, run.info.run_id, params)
    return run.info.run_id


def create_stage_run(
    client,
    parent_run_id: str,
    *,
    workflow: str,
    stage_id: str,
    kind: str,
    config_hash: str,
    output_key: str,
    output_dir: str,
    cache_hit: bool,
    input_runs: list[str],
    cached_from: str | None = None,
    resumed_from: str | None = None,
    extra_tags: dict[str, str] | None = None,
    config: dict | None = None,
) -> str:
    """A child run of ``parent_run_id`` for one stage; on a cache hit it names the run that produced the
    output (``cached_from``) and logs no params. ``extra_tags`` keys without a dot get ``booster.``."""
    parent = client.get_run(parent_run_id)
    tags = {
        PARENT_RUN_TAG: parent_run_id,
        TAG_WORKFLOW: workflow,
        TAG_STAGE_ID: stage_id,
        TAG_KIND: kind,
        TAG_CONFIG_HASH: config_hash,
        TAG_OUTPUT_KEY: output_key,
        TAG_OUTPUT_DIR: output_dir,
        TAG_CACHE_HIT: "true" if cache_hit else "false",
        TAG_INPUT_RUNS: ",".join(r for r in input_runs if r),
        **source_tags(),
    }
    if cached_from:
        tags[TAG_CACHED_FROM] = cached_from
    if resumed_from:
        tags[TAG_RESUMED_FROM] = resumed_from
    for k, v in (extra_tags or {}).items():
        tags[k if "." in k else f"booster.{k}"] = str(v)
    run = client.create_run(parent.info.experiment_id, run_name=stage_id, tags=tags)
    if config and not cache_hit:
        log_params(client, run.info.run_id, config)
    return run.info.run_id


def dataset_entity(path: str | os.PathLike, name: str):
    """A metadata-only MLflow dataset for a stereo store directory: digest = manifest hash, profile =
    the manifest's counts (rows, shards, rejects, per-source counts, config hash)."""
    from mlflow.entities import Dataset

    loc = storage.normalize(str(path))
    manifest_path = storage.join(loc, "manifest.json")
    manifest = json.loads(storage.read_text(manifest_path)) if storage.exists(manifest_path) else {}
    shards = manifest.get("shards", [])
    profile = {
        "rows": sum(int(s.get("rows", 0)) for s in shards),
        "shards": len(shards),
        "rejected": len(manifest.get("rejected", [])),
        "source_counts": manifest.get("source_counts", {}),
        "config_hash": manifest.get("config_hash"),
        "schema_version": manifest.get("schema_version"),
    }
    return Dataset(
        name=name,
        digest=digest_bytes(json.dumps(manifest, sort_keys=True).encode(), 16),
        source_type=storage.scheme(loc) if storage.is_remote(loc) else "local",
        source=json.dumps({"uri": loc}),
        schema=json.dumps({"manifest": "manifest.json", "format": "booster-parquet-store"}),
        profile=json.dumps(profile, sort_keys=True),
    )


def log_remote_artifact(client, run_id: str, location: str | os.PathLike, artifact_path: str | None) -> None:
    """Log the file at ``location`` (a local path or a URI) as an artifact of ``run_id``: MLflow logs local
    files, so a remote one is copied to a temporary local file first."""
    import tempfile

    if not storage.is_remote(location):
        client.log_artifact(run_id, str(storage.local_path(location)), artifact_path)
        return
    with tempfile.TemporaryDirectory(prefix="booster-artifact-") as tmp:
        local = os.path.join(tmp, storage.basename(location))
        storage.write_bytes(local, storage.read_bytes(location))
        client.log_artifact(run_id, local, artifact_path)


def log_dataset(client, run_id: str, path: str | os.PathLike, name: str, context: str) -> None:
    """Record the store at ``path`` as a dataset input of ``run_id`` (``context``: input name or "output")."""
    from mlflow.entities import DatasetInput, InputTag

    ds = dataset_entity(path, name)
    client.log_inputs(run_id, datasets=[DatasetInput(dataset=ds, tags=[InputTag("mlflow.data.context", context)])])


class WorkflowTracker:
    """MLflow side of a workflow run: the workflow run, its stage runs, their datasets and end states.
    Every call is a no-op when tracking is off (``enabled=False``): then ``client``, ``uri`` and
    ``parent`` are None."""

    def __init__(self, wf, uri: str | None, enabled: bool):
        self.wf = wf
        self.client = None
        self.uri: str | None = None
        self.parent: str | None = None
        if not enabled:
            return
        self.uri = configure_mlflow(uri)
        self.client = get_client(self.uri)
        self.parent = start_workflow_run(
            self.client, wf.experiment, wf.name, file=str(wf.path),
            params={"sets": " ".join(wf.sets) or "-", "output_dir": str(wf.output_root)},
        )

    def stage_run(self, s, *, cache_hit: bool, input_runs: list[str], out_dir: str,
                  cached_from: str | None = None, resumed_from: str | None = None) -> str | None:
        """The stage run of resolved stage ``s`` (its config as params unless a cache hit)."""
        if self.client is None:
            return None
        return create_stage_run(
            self.client, self.parent, workflow=self.wf.name, stage_id=s.id, kind=s.kind,
            config_hash=s.config.config_hash(), output_key=s.key, output_dir=out_dir, cache_hit=cache_hit,
            input_runs=input_runs, cached_from=cached_from, resumed_from=resumed_from,
            extra_tags={**s.tags, TAG_STAGE_INDEX: str(list(self.wf.spec.stages).index(s.id)),
                        TAG_CODE_VERSION: s.key_parts["code_version"]},
            config=s.config.model_dump(mode="json"),
        )

    def datasets(self, run_id: str | None, s, inputs: dict[str, Any], out_dir: str, result: dict[str, Any]) -> None:
        """Stores consumed (context = input name; each input has ``dataset_path`` and ``stage_id``) and
        produced (``result["dataset"]`` under ``out_dir``, context = "output", its manifest as artifact)."""
        if self.client is None or run_id is None:
            return
        for name, val in inputs.items():
            for o in val if isinstance(val, list) else [val]:
                if o.dataset_path is not None and storage.exists(storage.join(o.dataset_path, "manifest.json")):
                    log_dataset(self.client, run_id, o.dataset_path, o.stage_id, name)
        rel = result.get("dataset")
        store = storage.join(out_dir, rel) if rel is not None else None
        if store is not None and storage.exists(storage.join(store, "manifest.json")):
            log_dataset(self.client, run_id, store, s.id, "output")
            log_remote_artifact(self.client, run_id, storage.join(store, "manifest.json"), "dataset")

    def close_orphans(self, s, status: str) -> list[str]:
        """Stage runs of this output left RUNNING by a runner that was killed: mark them ``status``
        (FINISHED when the output is complete after all, else KILLED). Returns their ids."""
        if self.client is None:
            return []
        exp = self.client.get_run(self.parent).info.experiment_id
        runs = self.client.search_runs(
            [exp], f"tags.`{TAG_OUTPUT_KEY}` = '{s.key}' and attributes.status = 'RUNNING'", max_results=100
        )
        ids = [r.info.run_id for r in runs if r.data.tags.get(PARENT_RUN_TAG) != self.parent]
        for rid in ids:
            self.client.set_terminated(rid, status=status)
        return ids

    def close_workflow(self, summary) -> None:
        """Stage counts (``stages_<status>``, from ``summary.stages[*].status``) on the workflow run, which
        ends FINISHED when ``summary.ok``, else FAILED."""
        if self.client is None:
            return
        counts: dict[str, int] = {}
        for r in summary.stages.values():
            counts[r.status] = counts.get(r.status, 0) + 1
        log_metrics(self.client, self.parent, {f"stages_{k}": v for k, v in counts.items()})
        self.finish(self.parent, "FINISHED" if summary.ok else "FAILED")

    def finish(self, run_id: str | None, status: str, note: str | None = None) -> None:
        """End ``run_id`` with ``status``; ``note`` (an error) is kept as ``booster.error``."""
        if self.client is None or run_id is None:
            return
        if note:
            self.client.set_tag(run_id, TAG_ERROR, note[:4000])
        self.client.set_terminated(run_id, status=status)
