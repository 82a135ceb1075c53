"""What a workflow run on a multi-node Ray cluster must not rely on: a store or directory that only the
submitting node (or the job's unpacked working dir) can see.

Pure functions; the runner calls :func:`multi_node_problems` once it knows how many nodes are alive, and
for a job `booster submit` started (:data:`SUBMITTED_JOB_ENV` set) whatever that count is: a cluster whose
worker groups all have ``min_workers: 0`` has only its head alive when the run starts, and the workers
that join later cannot see the head's disk.
"""

from __future__ import annotations

import posixpath
from urllib.parse import urlparse

#: set to "1" in the env_vars of every job `booster submit` starts (booster.workflow.submission)
SUBMITTED_JOB_ENV = "BOOSTER_SUBMITTED_JOB"

# schemes that name a server or a bucket every node reaches
SHARED_TRACKING_SCHEMES = {"http", "https", "databricks", "postgresql", "mysql", "mssql", "uc"}


def tracking_uri_problem(uri: str | None) -> str | None:
    """Why ``uri`` cannot serve a multi-node run, or None. sqlite files, file stores and bare paths live
    on one node (inside a `ray job submit` job: in Ray's read-only copy of the working dir)."""
    if not uri:
        return ("no MLflow tracking URI is set, so runs would go to a SQLite file on one node: export "
                "MLFLOW_TRACKING_URI=http://<tracking server>:5000 (or pass --tracking-uri)")
    scheme = urlparse(uri).scheme.split("+")[0].lower()
    if scheme in SHARED_TRACKING_SCHEMES or uri == "databricks":
        return None
    kind = "a SQLite file" if scheme == "sqlite" else "a local path" if scheme in ("", "file") else f"'{scheme}:'"
    return (f"tracking URI {uri} is {kind}, which other nodes (and a submitted job's working dir) cannot share: "
            "use an http(s):// MLflow server or a database URI such as postgresql://...")


def output_dir_problem(output_dir: str) -> str | None:
    """Why ``output_dir`` (as written in the workflow or ``--set``) cannot serve a multi-node run, or None."""
    if "://" in output_dir or posixpath.isabs(output_dir) or output_dir.startswith("~"):
        return None
    return (f"output_dir {output_dir!r} is relative: each node (and a submitted job) would resolve it in its own "
            "working directory; set an absolute path on a filesystem every node mounts, "
            "e.g. --set output_dir=/mnt/shared/booster")


def multi_node_problems(n_nodes: int, tracking_uri: str | None, output_dir: str, track: bool,
                        submitted: bool = False) -> list[str]:
    """Every reason a run on ``n_nodes`` alive nodes would write where other nodes cannot read (none for
    a single node, unless the run is a ``submitted`` job, which may gain nodes at any time)."""
    if n_nodes <= 1 and not submitted:
        return []
    found = [output_dir_problem(output_dir)]
    if track:
        found.append(tracking_uri_problem(tracking_uri))
    return [p for p in found if p]
