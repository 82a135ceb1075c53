"""MLflow tracking: where runs go, and the tags that link stages, trainings and evaluations.

Tag names (used by train/, evaluate/, workflow/ and `booster compare`):
    booster.stage          stage name (generate, train, evaluate, ...)
    booster.config_hash    Config.config_hash() of the stage config
    booster.cache_hit      "true"/"false" for workflow stages
    booster.input_runs     comma-separated run ids whose outputs this stage consumed
    booster.train_run_id   on evaluation runs: the training run of the evaluated checkpoint
    booster.benchmark      on evaluation runs
    booster.model          model registry name
    booster.code_version   on stage runs: the stage's code version (part of its output key)
    mlflow.source.git.commit  the git commit of the code that ran (MLflow's own tag; see source_tags)
"""

from __future__ import annotations

import functools
import os
from pathlib import Path

DEFAULT_TRACKING_DIR = Path("runs")

TAG_STAGE = "booster.stage"
TAG_CONFIG_HASH = "booster.config_hash"
TAG_CACHE_HIT = "booster.cache_hit"
TAG_INPUT_RUNS = "booster.input_runs"
TAG_TRAIN_RUN = "booster.train_run_id"
TAG_BENCHMARK = "booster.benchmark"
TAG_MODEL = "booster.model"
TAG_CODE_VERSION = "booster.code_version"
TAG_GIT_COMMIT = "mlflow.source.git.commit"
TAG_GIT_DIRTY = "booster.git_dirty"
GIT_COMMIT_ENV = "BOOSTER_GIT_COMMIT"  # set by `booster submit`: a job's working dir has no .git


def resolve_tracking_uri(uri: str | None = None) -> str:
    """``uri`` if given, else ``$MLFLOW_TRACKING_URI``, else a SQLite file ``runs/mlflow.db`` under the CWD."""
    if uri:
        return uri
    env = os.environ.get("MLFLOW_TRACKING_URI")
    if env:
        return env
    DEFAULT_TRACKING_DIR.mkdir(parents=True, exist_ok=True)
    return f"sqlite:///{(DEFAULT_TRACKING_DIR / 'mlflow.db').resolve()}"


def git_commit() -> tuple[str | None, bool]:
    """(commit, dirty) of the code that runs: ``$BOOSTER_GIT_COMMIT`` (``<sha>`` or ``<sha>-dirty``) when
    set, else ``git`` in the checkout this package was imported from; (None, False) outside a checkout."""
    env = os.environ.get(GIT_COMMIT_ENV)
    if env:
        return env.removesuffix("-dirty"), env.endswith("-dirty")
    return _checkout_commit(str(Path(__file__).resolve().parent))


@functools.lru_cache(maxsize=4)
def _checkout_commit(where: str) -> tuple[str | None, bool]:
    import subprocess

    try:
        head = subprocess.run(["git", "-C", where, "rev-parse", "HEAD"], capture_output=True, text=True, timeout=10)
        if head.returncode != 0:
            return None, False
        status = subprocess.run(["git", "-C", where, "status", "--porcelain", "--untracked-files=no"],
                                capture_output=True, text=True, timeout=30)
    except (OSError, subprocess.TimeoutExpired):
        return None, False
    return head.stdout.strip(), bool(status.stdout.strip())


def source_tags() -> dict[str, str]:
    """The git tags of a run: ``mlflow.source.git.commit`` (+ ``booster.git_dirty``) when known."""
    commit, dirty = git_commit()
    if not commit:
        return {}
    return {TAG_GIT_COMMIT: commit, TAG_GIT_DIRTY: "true" if dirty else "false"}


def configure_mlflow(uri: str | None = None) -> str:
    """Point mlflow at the resolved URI (telemetry off) and return it."""
    os.environ.setdefault("MLFLOW_DISABLE_TELEMETRY", "true")
    import mlflow

    resolved = resolve_tracking_uri(uri)
    mlflow.set_tracking_uri(resolved)
    return resolved


# --- workflow runs: a parent run per workflow run, a child run per stage --------------------------

TAG_WORKFLOW = "booster.workflow"  # on parent and stage runs: the workflow name
TAG_WORKFLOW_FILE = "booster.workflow_file"
TAG_STAGE_ID = "booster.stage_id"  # the stage's id in the workflow file (TAG_STAGE holds its kind)
TAG_OUTPUT_KEY = "booster.output_key"  # content address of the stage output
TAG_OUTPUT_DIR = "booster.output_dir"
TAG_CACHED_FROM = "booster.cached_from"  # on a cache hit: the run that produced the output
TAG_RESUMED_FROM = "booster.resumed_from"  # on a resumed stage: the cut-off run it continued
TAG_ARM = "booster.arm"  # comparison arm (from the workflow's stage tags)
TAG_GROUP = "booster.group"  # table/section of a comparison
TAG_BASELINE = "booster.baseline"  # the arm this arm is compared against
TAG_KIND = "booster.kind"
PARENT_RUN_TAG = "mlflow.parentRunId"


def get_client(uri: str | None = None):
    """An MlflowClient on the resolved URI (telemetry off)."""
    from mlflow import MlflowClient

    return MlflowClient(configure_mlflow(uri))


def experiment_id(client, name: str) -> str:
    exp = client.get_experiment_by_name(name)
    if exp is not None:
        if exp.lifecycle_stage == "deleted":
            client.restore_experiment(exp.experiment_id)
        return exp.experiment_id
    try:
        return client.create_experiment(name, artifact_location=default_artifact_location(client))
    except Exception:  # created concurrently by another process
        exp = client.get_experiment_by_name(name)
        if exp is None:
            raise
        return exp.experiment_id


def default_artifact_location(client) -> str | None:
    """For a SQLite store ``.../mlflow.db``: ``file://.../artifacts`` beside it (MLflow's default would be
    ``./mlruns`` under whatever the current directory is). None (server default) otherwise."""
    uri = getattr(getattr(client, "_tracking_client", None), "tracking_uri", "") or ""
    if uri.startswith("sqlite:///"):
        return (Path(uri[len("sqlite:///"):]).resolve().parent / "artifacts").as_uri()
    return None


def start_workflow_run(client, experiment: str, workflow: str, *, file: str, params: dict[str, str]) -> str:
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
    """A child run of ``parent_run_id`` for one stage. On a cache hit, tag the run that produced it."""
    parent = client.get_run(parent_run_id)
    tags = {
        PARENT_RUN_TAG: parent_run_id,
        TAG_WORKFLOW: workflow,
        TAG_STAGE: stage_id,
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
        log_params(client, run.info.run_id, flatten(config))
    return run.info.run_id


def finish_run(client, run_id: str, status: str = "FINISHED") -> None:
    client.set_terminated(run_id, status=status)


def flatten(d: dict, prefix: str = "") -> dict[str, str]:
    out: dict[str, str] = {}
    for k, v in d.items():
        key = f"{prefix}{k}"
        if isinstance(v, dict) and v:
            out.update(flatten(v, key + "."))
        else:
            out[key] = str(v)
    return out


def log_params(client, run_id: str, params: dict) -> None:
    from mlflow.entities import Param

    items = [Param(k[:250], str(v)[:6000]) for k, v in flatten(params).items()]
    for i in range(0, len(items), 100):
        client.log_batch(run_id, params=items[i : i + 100])


def log_metrics(client, run_id: str, metrics: dict[str, float], step: int | None = None) -> None:
    import time

    from mlflow.entities import Metric

    ts = int(time.time() * 1000)
    items = [Metric(k, float(v), ts, step or 0) for k, v in metrics.items()]
    for i in range(0, len(items), 500):
        client.log_batch(run_id, metrics=items[i : i + 500])


def dataset_entity(path: str | Path, name: str):
    """A metadata-only MLflow dataset for a stereo store directory: digest = manifest hash, profile =
    the manifest's counts (rows, shards, rejects, per-source counts, config hash)."""
    import hashlib
    import json

    from mlflow.entities import Dataset

    path = Path(path)
    manifest_path = path / "manifest.json"
    manifest = json.loads(manifest_path.read_text()) if manifest_path.is_file() else {}
    shards = manifest.get("shards", [])
    profile = {
        "rows": sum(int(s.get("rows", 0)) for s in shards),
        "shards": len(shards),
        "rejected": len(manifest.get("rejected", [])),
        "source_counts": manifest.get("source_counts", {}),
        "config_hash": manifest.get("config_hash"),
        "schema_version": manifest.get("schema_version"),
    }
    digest = hashlib.sha256(json.dumps(manifest, sort_keys=True).encode()).hexdigest()[:16]
    return Dataset(
        name=name,
        digest=digest,
        source_type="local",
        source=json.dumps({"uri": str(path.resolve())}),
        schema=json.dumps({"manifest": "manifest.json", "format": "booster-parquet-store"}),
        profile=json.dumps(profile, sort_keys=True),
    )


def log_dataset(client, run_id: str, path: str | Path, name: str, context: str) -> None:
    """Record the store at ``path`` as a dataset input of ``run_id`` (``context``: input name or "output")."""
    from mlflow.entities import DatasetInput, InputTag

    ds = dataset_entity(path, name)
    client.log_inputs(run_id, datasets=[DatasetInput(dataset=ds, tags=[InputTag("mlflow.data.context", context)])])
