"""The variables a process on another node needs from this shell: the tracking server and its login, the
object store's endpoint and keys (S3's ``AWS_*``; for GCS the endpoint ``STORAGE_EMULATOR_HOST`` and the project
``GOOGLE_CLOUD_PROJECT``), the Hugging Face token.

A Ray cluster's processes see the environment their node was started with, not the shell of the user who
submits a job or runs a driver against the cluster. Three places hand these variables on, all from here:
``booster submit`` (the job's runtime env, :mod:`booster.workflow.submission`), a driver that joins a running
cluster (the job runtime env of ``ray.init(address=...)``, :func:`booster.runtime.ray_session.ensure_ray`: the
ingest, generation and pseudo-label workers write the stores) and Ray Train's ``worker_runtime_env``
(:mod:`booster.train.driver`: rank 0 logs metrics to the tracking server and every worker reads the stores). The
values are secrets (a tracking password, S3 keys): code that uses this never prints or logs a value.

Only values that mean the same on another machine are handed on. ``GOOGLE_APPLICATION_CREDENTIALS`` is not: it
names a key file on this machine, and on a node without that file Google's libraries fail to load it instead of
using the node's own service account; a GCS cluster's nodes carry their own credentials (a service account, or
the key file at the same path in the image).
"""

from __future__ import annotations

from typing import Mapping

from booster.storage.filesystems import STORAGE_ENV_NAMES, STORAGE_ENV_PREFIX

#: forwarded when set: the tracking server, its basic-auth credentials or token, its TLS settings, the S3
#: endpoint MLflow's artifact client uses, a gated Hugging Face model's token (depth / SD / DINOv2), and GCS's
#: endpoint and project (:data:`booster.storage.filesystems.STORAGE_ENV_NAMES`)
NAMES = ("MLFLOW_TRACKING_URI", "MLFLOW_TRACKING_USERNAME", "MLFLOW_TRACKING_PASSWORD", "MLFLOW_TRACKING_TOKEN",
         "MLFLOW_TRACKING_INSECURE_TLS", "MLFLOW_TRACKING_SERVER_CERT_PATH", "MLFLOW_S3_ENDPOINT_URL", "HF_TOKEN",
         *STORAGE_ENV_NAMES)
#: every variable with one of these prefixes is forwarded: the object-storage environment (``AWS_*``)
PREFIXES = (STORAGE_ENV_PREFIX,)


def remote_env(env: Mapping[str, str]) -> dict[str, str]:
    """The variables of ``env`` that a remote process gets: :data:`NAMES` and every :data:`PREFIXES` one."""
    return {k: v for k, v in env.items() if k in NAMES or k.startswith(PREFIXES)}
