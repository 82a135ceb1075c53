"""A two-node Ray cluster and an MLflow server on this machine, for the slow infra tests, following
infra/README.md's recipe: ``ray start --head`` plus a second ``ray start --address=...`` node (its own
dashboard-agent, runtime-env-agent and metrics ports, so the job agents do not collide), and a real
``mlflow server`` over HTTP.

Every process is started with ``--block`` in its own session (``start_new_session``, i.e. setsid) and is
stopped by signalling *that* session's process group: never ``ray stop``, which stops every Ray on the
machine, other engineers' test clusters included. Each cluster has its own temp dir, HOME and auth token.
"""

from __future__ import annotations

import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import urllib.request
from dataclasses import dataclass, field
from pathlib import Path

BIN = Path(sys.executable).parent
AGENT_PORT_FLAGS = ("dashboard-agent-listen-port", "dashboard-agent-grpc-port", "runtime-env-agent-port",
                    "metrics-export-port", "node-manager-port", "object-manager-port")


HEAD_PORT_FLAGS = (*AGENT_PORT_FLAGS, "ray-client-server-port")


def free_ports(n: int) -> list[int]:
    """``n`` distinct free ports. Every socket stays bound until all are picked: ports drawn one at a time,
    each socket closed before the next, can come back equal (seen: the client server and the runtime-env
    agent on one port, and a head that never came up)."""
    socks = [socket.socket() for _ in range(n)]
    try:
        for s in socks:
            s.bind(("127.0.0.1", 0))
        return [s.getsockname()[1] for s in socks]
    finally:
        for s in socks:
            s.close()


def free_port() -> int:
    return free_ports(1)[0]


def _stop_session(proc: subprocess.Popen, grace: float = 30.0) -> None:
    """SIGTERM the process group ``proc`` leads (its own session), then SIGKILL what is left."""
    for sig in (signal.SIGTERM, signal.SIGKILL):
        try:
            os.killpg(proc.pid, sig)
        except ProcessLookupError:
            return
        deadline = time.time() + grace
        while time.time() < deadline and _session_pids(proc.pid):
            time.sleep(0.5)
        if not _session_pids(proc.pid):
            break
    try:
        proc.wait(10)
    except subprocess.TimeoutExpired:
        pass


def _session_pids(sid: int) -> list[int]:
    """Live processes whose session id is ``sid`` (read from /proc)."""
    out = []
    for d in Path("/proc").iterdir():
        if not d.name.isdigit():
            continue
        try:
            stat = (d / "stat").read_text()
        except OSError:
            continue
        fields = stat[stat.rindex(")") + 2:].split()
        if fields[0] != "Z" and int(fields[3]) == sid:  # state, ppid, pgrp, session
            out.append(int(d.name))
    return out


def session_processes(sid: int, name: str) -> list[int]:
    """pids in session ``sid`` whose command line contains ``name`` (e.g. "raylet")."""
    found = []
    for pid in _session_pids(sid):
        try:
            argv = Path(f"/proc/{pid}/cmdline").read_bytes().split(b"\0")
        except OSError:
            continue
        if argv and Path(argv[0].decode(errors="replace")).name == name:
            found.append(pid)
    return found


@dataclass
class TwoNodeCluster:
    """Head (``head_cpus``) + a second node (``second_cpus``, custom resource ``second_node``: 1)."""

    head_cpus: int = 2
    second_cpus: int = 2
    root: Path = field(default_factory=lambda: Path(tempfile.mkdtemp(prefix="b2n-", dir="/tmp")))  # short: unix sockets
    env: dict[str, str] = field(default_factory=dict)
    gcs: str = ""
    dashboard: str = ""
    head: subprocess.Popen | None = None
    second: subprocess.Popen | None = None
    replacements: list[subprocess.Popen] = field(default_factory=list)

    def ray(self, *args: str, timeout: float = 120, **kw) -> subprocess.CompletedProcess:
        return subprocess.run([str(BIN / "ray"), *args], env=self.env, capture_output=True, text=True, timeout=timeout,
                              **kw)

    def start(self, base_env: dict[str, str] | None = None, timeout: float = 180) -> "TwoNodeCluster":
        home = self.root / "home"
        home.mkdir(parents=True, exist_ok=True)
        env = {k: v for k, v in (base_env or os.environ).items() if not k.startswith("RAY_")}
        env.update(HOME=str(home), PATH=f"{BIN}:{env.get('PATH', '')}", RAY_USAGE_STATS_ENABLED="0",
                   MLFLOW_DISABLE_TELEMETRY="true", PYTHONUNBUFFERED="1")
        self.env = env
        gen = self.ray("get-auth-token", "--generate")  # token auth is Ray's default: this cluster's own token
        assert gen.returncode == 0, gen.stderr[-2000:]
        # every port of both nodes in one draw, so no two of them can be the same
        ports = free_ports(2 + len(HEAD_PORT_FLAGS) + len(AGENT_PORT_FLAGS))
        gcs_port, dash_port = ports[0], ports[1]
        self.gcs, self.dashboard = f"127.0.0.1:{gcs_port}", f"http://127.0.0.1:{dash_port}"
        head_ports = [f"--{n}={q}" for n, q in zip(HEAD_PORT_FLAGS, ports[2:2 + len(HEAD_PORT_FLAGS)])]
        self.head = subprocess.Popen(
            [str(BIN / "ray"), "start", "--head", "--block", f"--port={gcs_port}", "--node-ip-address=127.0.0.1",
             "--dashboard-host=127.0.0.1", f"--dashboard-port={dash_port}", "--include-dashboard=true",
             f"--num-cpus={self.head_cpus}", f"--temp-dir={self.root / 'ray'}", "--disable-usage-stats", *head_ports],
            env=env, stdout=open(self.root / "head.log", "wb"), stderr=subprocess.STDOUT, start_new_session=True)
        self._wait(lambda: self.ray("job", "list", "--address", self.dashboard, timeout=60).returncode == 0,
                   timeout, "the head's job server")
        second_ports = [f"--{n}={q}" for n, q in zip(AGENT_PORT_FLAGS, ports[2 + len(HEAD_PORT_FLAGS):])]
        self.second = subprocess.Popen(
            [str(BIN / "ray"), "start", "--block", f"--address={self.gcs}", "--node-ip-address=127.0.0.1",
             f"--num-cpus={self.second_cpus}", '--resources={"second_node": 1}', "--disable-usage-stats",
             *second_ports],
            env=env, stdout=open(self.root / "second.log", "wb"), stderr=subprocess.STDOUT, start_new_session=True)
        self._wait(lambda: self.alive_nodes() >= 2, timeout, "the second node")
        return self

    def alive_nodes(self) -> int:
        code = ("import ray; ray.init(address='%s', log_to_driver=False); "
                "print('ALIVE', sum(1 for n in ray.nodes() if n['Alive']))" % self.gcs)
        run = subprocess.run([sys.executable, "-c", code], env=self.env, capture_output=True, text=True, timeout=120)
        # only the marked line: Ray may print warnings (lagging heartbeats, ...) to stdout as well
        counts = [line.split()[1] for line in run.stdout.splitlines() if line.startswith("ALIVE ")]
        return int(counts[-1]) if run.returncode == 0 and counts else 0

    def start_replacement_second(self, timeout: float = 180) -> subprocess.Popen:
        """Start another node with the second node's CPUs and ``second_node`` resource (after the first was
        lost); stopped with the cluster."""
        ports = free_ports(len(AGENT_PORT_FLAGS))
        proc = subprocess.Popen(
            [str(BIN / "ray"), "start", "--block", f"--address={self.gcs}", "--node-ip-address=127.0.0.1",
             f"--num-cpus={self.second_cpus}", '--resources={"second_node": 1}', "--disable-usage-stats",
             *[f"--{n}={q}" for n, q in zip(AGENT_PORT_FLAGS, ports)]],
            env=self.env, stdout=open(self.root / "replacement.log", "wb"), stderr=subprocess.STDOUT,
            start_new_session=True)
        self.replacements.append(proc)
        self._wait(lambda: self.alive_nodes() >= 2, timeout, "the replacement node", watch=("head", "replacement"))
        return proc

    def kill_second_raylet(self) -> int:
        """SIGKILL the second node's raylet (its workers die with it); returns its pid."""
        (pid,) = session_processes(self.second.pid, "raylet")
        os.kill(pid, signal.SIGKILL)
        return pid

    def _wait(self, ready, timeout: float, what: str, watch: tuple[str, ...] = ("head", "second")) -> None:
        deadline = time.time() + timeout
        procs = {"head": (self.head, "head.log"), "second": (self.second, "second.log"),
                 "replacement": (self.replacements[-1] if self.replacements else None, "replacement.log")}
        while not ready():
            for p, log in (procs[w] for w in watch):
                if p is not None and p.poll() is not None:
                    raise RuntimeError(f"{log} exited: {(self.root / log).read_text()[-3000:]}")
            if time.time() > deadline:
                raise TimeoutError(f"{what} did not come up in {timeout:.0f} s")
            time.sleep(2)

    def working_dir_report(self, checkout: Path) -> str:
        """What each node's unpacked job working dir (``runtime_resources/working_dir_files/_ray_pkg_*``, one
        folder the nodes share) lacks of ``checkout``'s ``booster/*.py``, and the runtime-env agents' log lines
        about those packages: appended to a failed job's assertion, so a job that could not import the project
        says whether the package or the import was at fault."""
        want = {p.relative_to(checkout) for p in (checkout / "booster").rglob("*.py")}
        lines = []
        for pkg in sorted(self.root.rglob("working_dir_files/_ray_pkg_*")):
            if pkg.is_dir():
                have = {p.relative_to(pkg) for p in (pkg / "booster").rglob("*.py")}
                lines.append(f"{pkg.name}: {len(have)} of {len(want)} booster/*.py; "
                             f"missing {sorted(map(str, want - have))[:10]}")
        for log in sorted(self.root.rglob("runtime_env_agent*.log")):
            lines += [f"{log.name}: {line}" for line in log.read_text(errors="replace").splitlines()
                      if "_ray_pkg_" in line][-20:]
        return "\n".join(lines) or "no unpacked working dir on the nodes"

    def stop(self) -> None:
        for p in (*self.replacements, self.second, self.head):
            if p is not None:
                _stop_session(p)
        shutil.rmtree(self.root, ignore_errors=True)

    def __enter__(self) -> "TwoNodeCluster":
        return self

    def __exit__(self, *exc) -> None:
        self.stop()


@dataclass
class MlflowServer:
    """``mlflow server`` with a SQLite backend and a served artifact root, on a free loopback port.

    ``port`` fixes the port (kept across ``stop()`` / ``start()``, so a restarted server has the same URI);
    ``app_name="basic-auth"`` turns on MLflow's basic auth (``env`` then carries ``MLFLOW_AUTH_CONFIG_PATH``);
    ``artifacts`` is the ``--artifacts-destination`` (default ``<root>/artifacts``; e.g. ``s3://bucket/x``
    with the AWS variables in ``env``)."""

    root: Path
    proc: subprocess.Popen | None = None
    uri: str = ""
    port: int = 0
    app_name: str | None = None
    artifacts: str | None = None
    env: dict[str, str] = field(default_factory=dict)

    @property
    def db(self) -> Path:
        return self.root / "server.db"

    def start(self, timeout: float = 120) -> "MlflowServer":
        self.root.mkdir(parents=True, exist_ok=True)
        port = self.port = self.port or free_port()
        env = {k: v for k, v in os.environ.items() if k != "MLFLOW_TRACKING_URI"}
        env.update(MLFLOW_SERVER_ENABLE_JOB_EXECUTION="false", MLFLOW_DISABLE_TELEMETRY="true", **self.env)
        app = ["--app-name", self.app_name] if self.app_name else []
        self.proc = subprocess.Popen(
            [str(BIN / "mlflow"), "server", "--backend-store-uri", f"sqlite:///{self.db}",
             "--artifacts-destination", self.artifacts or str(self.root / "artifacts"), "--host", "127.0.0.1",
             "--port", str(port), "--workers", "1", *app],
            env=env, stdout=open(self.root / "server.log", "ab"), stderr=subprocess.STDOUT, start_new_session=True)
        self.uri = f"http://127.0.0.1:{port}"
        deadline = time.time() + timeout
        while True:
            try:
                with urllib.request.urlopen(f"{self.uri}/health", timeout=5) as r:
                    if r.status == 200:
                        return self
            except OSError:
                pass
            if self.proc.poll() is not None or time.time() > deadline:
                raise RuntimeError(f"mlflow server did not start: {(self.root / 'server.log').read_text()[-3000:]}")
            time.sleep(1)

    def stop(self) -> None:
        if self.proc is not None:
            _stop_session(self.proc, grace=15)

    def __enter__(self) -> "MlflowServer":
        return self

    def __exit__(self, *exc) -> None:
        self.stop()
