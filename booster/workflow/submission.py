"""The runtime env and command line `booster submit` hands to `ray job submit`.

`ray job submit` does not forward the submitting shell's environment: a variable reaches the job only
through the runtime env. These pure functions add the MLflow tracking URI (and any variables named with
``--env``) to the runtime env file's ``env_vars`` and pass the result as ``--runtime-env-json``, so
nothing is written to a file.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Mapping

from booster import strict_yaml
from booster.errors import UserError
from booster.tracking import GIT_COMMIT_ENV, git_commit

TRACKING_ENV = "MLFLOW_TRACKING_URI"


def job_runtime_env(runtime_env_file: str | Path | None, env: Mapping[str, str], tracking_uri: str | None,
                    forward: list[str], working_dir: str | None) -> dict:
    """The runtime env file's content with ``env_vars`` extended by the tracking URI (``tracking_uri``,
    else ``env[MLFLOW_TRACKING_URI]``), the git commit of this checkout (``BOOSTER_GIT_COMMIT``, which
    tags the job's runs) and every name in ``forward`` (taken from ``env``).

    Raises UserError when no tracking URI is known or a forwarded variable is unset."""
    base: dict = {}
    if runtime_env_file is not None:
        path = Path(runtime_env_file)
        if not path.is_file():
            raise UserError(f"runtime env file not found: {path} "
                            "(pass --runtime-env FILE, e.g. infra/ray/runtime_env.yaml)")
        base = strict_yaml.load(path.read_text()) or {}
    uri = tracking_uri or env.get(TRACKING_ENV)
    if not uri:
        raise UserError(f"no MLflow tracking URI to give the job: export {TRACKING_ENV}=http://<server>:5000 "
                        "or pass --tracking-uri (the job cannot see this shell's environment)")
    env_vars = {str(k): str(v) for k, v in (base.get("env_vars") or {}).items()}
    env_vars[TRACKING_ENV] = uri
    commit, dirty = git_commit()  # the job's working dir has no .git: its runs are tagged from this
    if commit:
        env_vars[GIT_COMMIT_ENV] = f"{commit}-dirty" if dirty else commit
    for name in forward:
        if name not in env:
            raise UserError(f"--env {name}: the variable is not set in this shell")
        env_vars[name] = env[name]
    out = {**base, "env_vars": env_vars}
    if working_dir is not None:
        out["working_dir"] = working_dir
    return out


def submit_argv(ray_exe: str, runtime_env: dict, entrypoint: list[str], *, address: str | None,
                submission_id: str | None, no_wait: bool) -> list[str]:
    """``ray job submit ... --runtime-env-json JSON -- ENTRYPOINT`` as an argv list."""
    if not entrypoint:
        raise UserError("nothing to submit: give the job's command after --, e.g. "
                        "booster submit -- booster workflow run demo --set output_dir=/mnt/shared/booster")
    argv = [ray_exe, "job", "submit"]
    if address:
        argv += ["--address", address]
    if submission_id:
        argv += ["--submission-id", submission_id]
    if no_wait:
        argv.append("--no-wait")
    argv += ["--runtime-env-json", json.dumps(runtime_env, sort_keys=True), "--", *entrypoint]
    return argv
