"""Shared test set-up: offline, quiet, one local Ray cluster for the whole session.

* ``HF_HUB_OFFLINE=1``: foundation models load only from local dirs the tests build.
* ``ray_session``: one local Ray cluster shared by every test that needs Ray (``ray.init`` costs
  seconds). Logical CPUs are oversubscribed (num_cpus=4 on 2 cores) so actor pools + read tasks never
  deadlock; give every Ray test a timeout.
* ``mlflow_uri``: a fresh SQLite tracking store per test.
"""

from __future__ import annotations

import os

import pytest

os.environ.setdefault("HF_HUB_OFFLINE", "1")
os.environ.setdefault("TRANSFORMERS_OFFLINE", "1")
os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")
os.environ.setdefault("MLFLOW_DISABLE_TELEMETRY", "true")
os.environ.setdefault("DO_NOT_TRACK", "1")
os.environ.setdefault("TOKENIZERS_PARALLELISM", "false")
os.environ.setdefault("RAY_DEDUP_LOGS", "0")
os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")  # see booster/cli.py
# Local test clusters listen on loopback only; token auth would need a token file per session.
os.environ.setdefault("RAY_AUTH_MODE", "disabled")

# a real S3 API (moto server) for the object-storage tests: moto_endpoint, s3_env, s3_bucket, ...
# tests.skip_policy: a skip not on tests/allowed_skips.txt fails the run
pytest_plugins = ["tests.storage_fixtures", "tests.skip_policy"]


def pytest_collection_modifyitems(config, items):
    """The ``slow`` tier first, each group in its collection order (a stable sort). Under the README's
    ``-n 2 --dist loadfile --no-loadscope-reorder`` files are handed out in this order, one at a time as a
    worker frees up, so the few long end-to-end files start early and the many short ones fill in around them
    (longest first); pytest-xdist's default order, most tests first, leaves the long files to run alone at the
    end. A serial run only runs in another order: every test is independent of the others."""
    items.sort(key=lambda item: item.get_closest_marker("slow") is None)


@pytest.fixture(scope="session")
def ray_session():
    """A local Ray cluster shared by the whole test session."""
    import ray

    if not ray.is_initialized():
        ray.init(
            num_cpus=4,
            include_dashboard=False,
            log_to_driver=False,
            configure_logging=False,
            object_store_memory=512 * 1024 * 1024,
        )
    yield ray


def pytest_sessionfinish(session, exitstatus):
    try:
        import ray

        if ray.is_initialized():
            ray.shutdown()
    except Exception:  # noqa: BLE001 - best-effort cleanup at session end
        pass


@pytest.fixture()
def mlflow_uri(tmp_path, monkeypatch):
    """A fresh SQLite MLflow store; MLFLOW_TRACKING_URI points at it for the test."""
    uri = f"sqlite:///{tmp_path / 'mlflow.db'}"
    monkeypatch.setenv("MLFLOW_TRACKING_URI", uri)
    import mlflow

    mlflow.set_tracking_uri(uri)
    yield uri
