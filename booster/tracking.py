"""MLflow tracking: where runs go, and the tags that link stages, trainings and evaluations.

Tag names (used by train/, evaluate/, workflow/ and `booster compare`):
    booster.stage          stage name (generate, train, evaluate, ...)
    booster.config_hash    Config.config_hash() of the stage config
    booster.cache_hit      "true"/"false" for workflow stages
    booster.input_runs     comma-separated run ids whose outputs this stage consumed
    booster.train_run_id   on evaluation runs: the training run of the evaluated checkpoint
    booster.benchmark      on evaluation runs
    booster.model          model registry name
"""

from __future__ import annotations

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


def resolve_tracking_uri(uri: str | None = None) -> str:
    """``uri`` if given, else ``$MLFLOW_TRACKING_URI``, else a SQLite file ``runs/mlflow.db`` under the CWD."""
    if uri:
        return uri
    env = os.environ.get("MLFLOW_TRACKING_URI")
    if env:
        return env
    DEFAULT_TRACKING_DIR.mkdir(parents=True, exist_ok=True)
    return f"sqlite:///{(DEFAULT_TRACKING_DIR / 'mlflow.db').resolve()}"


def configure_mlflow(uri: str | None = None) -> str:
    """Point mlflow at the resolved URI (telemetry off) and return it."""
    os.environ.setdefault("MLFLOW_DISABLE_TELEMETRY", "true")
    import mlflow

    resolved = resolve_tracking_uri(uri)
    mlflow.set_tracking_uri(resolved)
    return resolved
