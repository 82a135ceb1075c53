"""The runtime env and command line `booster submit` hands to `ray job submit`, and what it refuses.

`ray job submit` does not forward the submitting shell's environment: a variable reaches the job only
through the runtime env. These pure functions add the tracking and object-store settings of this shell
(:func:`booster.runtime.remote_env.remote_env`: the tracking login, every ``AWS_*`` variable and the
Hugging Face token, plus any variables named with ``--env``) to the runtime
env file's ``env_vars``. The values are secrets (a tracking password, S3 keys): nothing here prints or logs
a value, and `booster submit` hands the runtime env to Ray in a private file (mode 0600, removed after the
submit) rather than on the command line, where every local user could read it in ``ps``.

Refused before anything is submitted (:func:`submission_problems`): a tracking URI on loopback or in a
SQLite file when the job runs on another machine, and for every job a node-local tracking store or a
relative ``output_dir`` (the job's working dir is Ray's read-only unpacked copy, on whichever node runs the
driver). The job also carries :data:`booster.workflow.cluster_checks.SUBMITTED_JOB_ENV`, so the workflow
runner applies the same checks inside the job whatever the live node count.
"""

from __future__ import annotations

import ipaddress
import json
import socket
from pathlib import Path
from typing import Mapping
from urllib.parse import urlparse

from booster import strict_yaml
from booster.errors import UserError
from booster.runtime.remote_env import remote_env
from booster.tracking import GIT_COMMIT_ENV, git_commit
from booster.workflow.cluster_checks import SUBMITTED_JOB_ENV, output_dir_problem, tracking_uri_problem

TRACKING_ENV = "MLFLOW_TRACKING_URI"
#: where `ray job submit` goes without --address or $RAY_ADDRESS
DEFAULT_JOB_ADDRESS = "http://127.0.0.1:8265"


def forwarded_env(env: Mapping[str, str], extra: list[str]) -> dict[str, str]:
    """The variables of ``env`` a job gets: :func:`~booster.runtime.remote_env.remote_env` and the names in ``extra``
    (UserError naming an ``extra`` variable that is unset; the message never holds a value)."""
    out = remote_env(env)
    for name in extra:
        if name not in env:
            raise UserError(f"--env {name}: the variable is not set in this shell")
        out[name] = env[name]
    return out


def job_runtime_env(runtime_env_file: str | Path | None, env: Mapping[str, str], tracking_uri: str | None,
                    forward: list[str], working_dir: str | None) -> dict:
    """The runtime env file's content with ``env_vars`` extended by :func:`forwarded_env`, the tracking URI
    (``tracking_uri``, else ``env[MLFLOW_TRACKING_URI]``), the git commit of this checkout
    (``BOOSTER_GIT_COMMIT``, which tags the job's runs) and :data:`SUBMITTED_JOB_ENV`.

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
    env_vars.update(forwarded_env(env, forward))
    env_vars[TRACKING_ENV] = uri
    env_vars[SUBMITTED_JOB_ENV] = "1"
    commit, dirty = git_commit()  # the job's working dir has no .git: its runs are tagged from this
    if commit:
        env_vars[GIT_COMMIT_ENV] = f"{commit}-dirty" if dirty else commit
    out = {**base, "env_vars": env_vars}
    if working_dir is not None:
        out["working_dir"] = working_dir
    return out


def _host(address: str) -> str:
    """The host of a Ray address (``http://h:8265``, ``ray://h:10001``, ``h:8265``, ``[::1]:8265``)."""
    parsed = urlparse(address if "://" in address else f"//{address}")
    return (parsed.hostname or "").lower()


def is_loopback_host(host: str) -> bool:
    if host in ("localhost", "localhost.localdomain", "ip6-localhost", ""):
        return True
    try:
        ip = ipaddress.ip_address(host)
    except ValueError:
        return host.endswith(".localhost")
    return ip.is_loopback or ip.is_unspecified


def is_this_machine(address: str | None) -> bool:
    """Whether a Ray job address names this machine: loopback, or this host's name or one of its addresses."""
    host = _host(address or DEFAULT_JOB_ADDRESS)
    if is_loopback_host(host):
        return True
    names = {socket.gethostname().lower(), socket.getfqdn().lower()}
    if host in names:
        return True
    try:
        mine = {info[4][0] for name in names for info in socket.getaddrinfo(name, None)}
    except OSError:
        mine = set()
    return host in mine


def loopback_tracking_problem(uri: str, address: str | None) -> str | None:
    """Why a job at ``address`` cannot reach tracking URI ``uri``, or None: a loopback server or a
    SQLite/file store of this machine when the job runs on another one."""
    if is_this_machine(address):
        return None
    parsed = urlparse(uri)
    scheme = parsed.scheme.split("+")[0].lower()
    where = address or DEFAULT_JOB_ADDRESS
    if scheme in ("http", "https") and is_loopback_host((parsed.hostname or "").lower()):
        return (f"tracking URI {uri} is this machine's loopback, but the job runs at {where}, where it names the "
                "job's own node: export MLFLOW_TRACKING_URI=http://<server address every node reaches>:5000")
    if scheme in ("sqlite", "file", ""):
        return (f"tracking URI {uri} is a file on this machine, but the job runs at {where}: "
                "use an http(s):// MLflow server every node reaches")
    return None


def workflow_output_dir(entrypoint: list[str]) -> str | None:
    """The ``output_dir`` a ``booster workflow run FILE [--set ...]`` entrypoint would write to (the last
    ``--set output_dir=`` or the workflow file's own), or None for any other command or a file not found
    here (the job then checks it itself, see :data:`SUBMITTED_JOB_ENV`)."""
    args = list(entrypoint)
    if len(args) < 4 or Path(args[0]).name != "booster" or args[1:3] != ["workflow", "run"]:
        return None
    sets: list[str] = []
    for i, a in enumerate(args):
        if a == "--set" and i + 1 < len(args):
            sets.append(args[i + 1])
        elif a.startswith("--set="):
            sets.append(a.split("=", 1)[1])
    for item in reversed(sets):
        if item.split("=", 1)[0].strip() == "output_dir":
            return item.split("=", 1)[1]
    from booster.workflow.spec import load_workflow

    try:
        return load_workflow(args[3], sets).spec.output_dir
    except (UserError, OSError):
        return None


def submission_problems(runtime_env: dict, entrypoint: list[str], address: str | None) -> list[str]:
    """Every reason the job would write where it cannot, or track where it cannot reach (see the module
    docstring). The messages name URIs and paths, never a credential."""
    uri = runtime_env.get("env_vars", {}).get(TRACKING_ENV)
    found = [tracking_uri_problem(uri)]
    if uri:
        found.append(loopback_tracking_problem(uri, address))
    out = workflow_output_dir(entrypoint)
    if out is not None:
        found.append(output_dir_problem(out))
    return list(dict.fromkeys(p for p in found if p))


def submit_argv(ray_exe: str, runtime_env_file: str, entrypoint: list[str], *, address: str | None,
                submission_id: str | None, no_wait: bool) -> list[str]:
    """``ray job submit ... --runtime-env FILE -- ENTRYPOINT`` as an argv list (``runtime_env_file``: the
    private file :func:`write_private_runtime_env` wrote; the argv holds no variable's value)."""
    if not entrypoint:
        raise UserError("nothing to submit: give the job's command after --, e.g. "
                        "booster submit -- booster workflow run demo --set output_dir=s3://bucket/booster")
    argv = [ray_exe, "job", "submit"]
    if address:
        argv += ["--address", address]
    if submission_id:
        argv += ["--submission-id", submission_id]
    if no_wait:
        argv.append("--no-wait")
    argv += ["--runtime-env", str(runtime_env_file), "--", *entrypoint]
    return argv


def write_private_runtime_env(runtime_env: dict, folder: str | Path) -> Path:
    """``runtime_env`` as JSON (which is YAML, what ``ray job submit --runtime-env`` reads) in a file only
    this user can read, created with mode 0600 (never readable by others, not even for a moment)."""
    import os

    path = Path(folder) / "runtime_env.json"
    fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
    with os.fdopen(fd, "w") as f:
        json.dump(runtime_env, f, sort_keys=True)
    return path
