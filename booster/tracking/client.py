"""Where runs go and how they are written: the tracking URI, an ``MlflowClient`` on it (the only MLflow API
BooSTer uses), experiments, artifact locations, params/metrics in batches and the git tags of a run."""

from __future__ import annotations

import functools
import os

from booster import storage
from booster.runtime.dicts import flatten
from booster.tracking.tags import GIT_COMMIT_ENV, TAG_GIT_COMMIT, TAG_GIT_DIRTY, TAG_USER

DEFAULT_TRACKING_DIR = "runs"  # relative to the current directory when the URI is resolved


def resolve_tracking_uri(uri: str | None = None) -> str:
    """``uri`` if given, else ``$MLFLOW_TRACKING_URI``, else a SQLite file ``runs/mlflow.db`` under the CWD."""
    if uri:
        return uri
    env = os.environ.get("MLFLOW_TRACKING_URI")
    if env:
        return env
    storage.makedirs(DEFAULT_TRACKING_DIR)
    return f"sqlite:///{storage.local_path(storage.join(DEFAULT_TRACKING_DIR, 'mlflow.db')).resolve()}"


def configure_mlflow(uri: str | None = None) -> str:
    """Point mlflow at the resolved URI (telemetry off) and return it."""
    os.environ.setdefault("MLFLOW_DISABLE_TELEMETRY", "true")
    import mlflow

    resolved = resolve_tracking_uri(uri)
    mlflow.set_tracking_uri(resolved)
    return resolved


def get_client(uri: str | None = None):
    """An MlflowClient on the resolved URI (telemetry off)."""
    from mlflow import MlflowClient

    return MlflowClient(configure_mlflow(uri))


def experiment_id(client, name: str) -> str:
    """The id of experiment ``name``: restored when deleted, created (artifacts per
    :func:`default_artifact_location`) when missing, also when another process creates it concurrently."""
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
        return (storage.local_path(uri[len("sqlite:///"):]).resolve().parent / "artifacts").as_uri()
    return None


def run_experiment_id(client, run_id: str | None) -> str | None:
    """The experiment of run ``run_id``; None when there is no id or the run is not in this store."""
    if not run_id:
        return None
    try:
        return client.get_run(run_id).info.experiment_id
    except Exception:  # noqa: BLE001 - not in this store (e.g. a checkpoint trained elsewhere): no link
        return None


def log_params(client, run_id: str, params: dict) -> None:
    """``params`` flattened to dotted keys (:func:`booster.runtime.dicts.flatten`), keys cut to 250 and
    values (``str``) to 6000 characters, in batches of 100."""
    from mlflow.entities import Param

    items = [Param(k[:250], str(v)[:6000]) for k, v in flatten(params).items()]
    for i in range(0, len(items), 100):
        client.log_batch(run_id, params=items[i : i + 100])


def log_metrics(client, run_id: str, metrics: dict[str, float], step: int | None = None,
                model_id: str | None = None, dataset: tuple[str, str] | None = None) -> None:
    """``metrics`` (name -> float) at ``step`` (0 when None), one timestamp, in batches of 500; with
    ``model_id`` they are also the metrics of that LoggedModel, on ``dataset`` = (name, digest) if given
    (e.g. a benchmark and its protocol's hash)."""
    import time

    from mlflow.entities import Metric

    ts = int(time.time() * 1000)
    name, digest = dataset or (None, None)
    items = [Metric(k, float(v), ts, step or 0, model_id=model_id, dataset_name=name, dataset_digest=digest)
             for k, v in metrics.items()]
    for i in range(0, len(items), 500):
        client.log_batch(run_id, metrics=items[i : i + 500])


def finish_run(client, run_id: str, status: str = "FINISHED") -> None:
    client.set_terminated(run_id, status=status)


def git_commit() -> tuple[str | None, bool]:
    """(commit, dirty) of the code that runs: ``$BOOSTER_GIT_COMMIT`` (``<sha>`` or ``<sha>-dirty``) when
    set, else ``git`` in the checkout this package was imported from; (None, False) outside a checkout."""
    env = os.environ.get(GIT_COMMIT_ENV)
    if env:
        return env.removesuffix("-dirty"), env.endswith("-dirty")
    return _checkout_commit(os.path.dirname(os.path.realpath(__file__)))  # the package's own source folder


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


def run_user() -> str:
    """Who runs it, as MLflow's own run context says: ``$MLFLOW_TRACKING_USERNAME`` (or the username of
    ``~/.mlflow/credentials``), else the login name (``getpass.getuser()``), else "unknown"."""
    import getpass

    from mlflow.utils.credentials import read_mlflow_creds

    name = read_mlflow_creds().username
    if name:
        return name
    try:
        return getpass.getuser()
    except (ImportError, KeyError, OSError):  # no login name (a container without a passwd entry)
        return "unknown"


def source_tags() -> dict[str, str]:
    """The tags every run (and LoggedModel) BooSTer creates starts from: ``mlflow.user`` (:func:`run_user`;
    MLflow's UI shows it as the run's user) and the git tags ``mlflow.source.git.commit`` (+
    ``booster.git_dirty``) when known."""
    tags = {TAG_USER: run_user()}
    commit, dirty = git_commit()
    if commit:
        tags.update({TAG_GIT_COMMIT: commit, TAG_GIT_DIRTY: "true" if dirty else "false"})
    return tags
