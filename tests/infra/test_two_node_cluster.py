"""On a real two-node Ray cluster on this machine (tests/infra/local_cluster.py: head + a second
`ray start --address` node with its own agent ports, stopped by process group, never `ray stop`):

* issue 29, test 1: `booster submit` of the demo workflow at `tiny` scale with `output_dir=s3://bucket/run`
  (a moto server) and tracking on an `mlflow server --app-name basic-auth` whose artifacts are proxied to
  the same bucket; the S3 keys and the tracking credentials exist only in the submitting shell, so the job
  has them only because `booster submit` forwarded them, and the password is in no output or log. Stages
  pinned to the second node run there (Ray's state API). Every stage's outputs, the model and the
  LoggedModel's files land in the bucket, nothing is written under the checkout (nor under Ray's unpacked
  copy of it, the job's working dir), a second submit serves every stage from cache, and `booster compare`
  prints the tables from the server; a driver joined to the cluster from that shell (no job) hands its S3 keys to
  its own ingest workers;
* multi-node runs refuse a SQLite tracking URI and a relative output_dir before writing anything;
* `booster generate`, its CPU stages pinned to the second node, survives losing that node's raylet mid-job:
  once a replacement node joins, the same job finishes through Ray's retries, and the store equals an
  uninterrupted run.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
import urllib.request
from pathlib import Path
from urllib.parse import urlparse

import numpy as np
import pytest

from tests.infra.local_cluster import MlflowServer, TwoNodeCluster
from tests.storage_fixtures import bucket_keys

ROOT = Path(__file__).resolve().parents[2]
pytestmark = [pytest.mark.slow, pytest.mark.ray]

PASSWORD = "pw-Hk29-never-shown"
STAGES = ("synthetic", "diffmfs", "real_raw", "real", "train", "eval_booster", "eval_booster_real", "eval_sgbm")
#: folders left out of "what is under the checkout": written by the tools running the tests, never by a job:
#: git's own (.git, others commit), the installed env (.venv), CPython's bytecode (__pycache__, any import
#: writes it), pytest's cache (.pytest_cache), hypothesis' example database (.hypothesis, the property tests of
#: the same session) and ruff's cache (.ruff_cache)
TOOL_FOLDERS = frozenset({".git", ".venv", "__pycache__", ".pytest_cache", ".hypothesis", ".ruff_cache"})


def _booster(*args: str) -> list[str]:
    return [sys.executable, "-m", "booster.cli", *args]


def _sqlite_files(*roots: Path) -> set[Path]:
    found = set()
    for r in roots:
        if r.is_dir():
            found |= {p for p in r.rglob("*.db") if p.is_file()} | {p for p in r.rglob("*.sqlite") if p.is_file()}
    return found


def _paths_under(root: Path) -> set[str]:
    """Every file and folder under ``root`` as a relative path, the :data:`TOOL_FOLDERS` left out. A misplaced
    output always shows here as a new path: stage outputs, run folders and SQLite stores are named by a fresh
    content key or run id, never an existing file."""
    found = set()
    for here, folders, files in os.walk(root):
        folders[:] = [f for f in folders if f not in TOOL_FOLDERS]
        rel = Path(here).relative_to(root)
        found |= {str(rel / name) for name in (*folders, *files)}
    return found


def _ray_state(gcs: str, dashboard: str, env: dict, script: str):
    """Run ``script`` (which sets ``out``) in a driver of the cluster, with ``second`` / ``head`` the ids of the
    alive nodes with and without the ``second_node`` resource; return ``out`` (JSON) from the one stdout line
    that carries it, never from other text."""
    code = (
        "import json, ray\n"
        f"ray.init(address='{gcs}', log_to_driver=False)\n"
        "from ray.util.state import list_actors, list_tasks\n"
        f"dashboard = '{dashboard}'\n"
        "alive = [n for n in ray.nodes() if n['Alive']]\n"
        "second = {n['NodeID'] for n in alive if n['Resources'].get('second_node')}\n"
        "head = {n['NodeID'] for n in alive} - second\n"
        f"{script}\n"
        "print('STATE ' + json.dumps(out))\n")
    run = subprocess.run([sys.executable, "-c", code], env={**env, "RAY_ADDRESS": gcs}, capture_output=True, text=True,
                         timeout=120)
    lines = [line for line in run.stdout.splitlines() if line.startswith("STATE ")]
    assert run.returncode == 0 and lines, f"state query failed (rc {run.returncode}): {run.stderr[-2000:]}"
    return json.loads(lines[-1][len("STATE "):])


def _node_of_stage_tasks(gcs: str, dashboard: str, env: dict) -> set[str]:
    """The roles ('second' / 'head') of the nodes that ran the tasks of execute_stage (Ray's state API)."""
    return set(_ray_state(gcs, dashboard, env, (
        "tasks = list_tasks(address=dashboard, filters=[('func_or_class_name', '=', 'execute_stage')], "
        "limit=1000, detail=True)\n"
        "out = sorted({('second' if t.node_id in second else 'head') for t in tasks})")))


def _work_on_second_node(gcs: str, dashboard: str, env: dict) -> dict:
    """Running tasks and alive actors on the alive second node(s) (Ray's state API, filtered by node id)."""
    return _ray_state(gcs, dashboard, env, (
        "out = {'second_nodes': len(second), 'tasks': [], 'actors': []}\n"
        "for nid in second:\n"
        "    out['tasks'] += [t.name for t in list_tasks(address=dashboard, limit=1000,\n"
        "                     filters=[('node_id', '=', nid), ('state', '=', 'RUNNING')])]\n"
        "    out['actors'] += [a.class_name for a in list_actors(address=dashboard, limit=1000,\n"
        "                      filters=[('node_id', '=', nid), ('state', '=', 'ALIVE')])]"))


def _job_api(cl: TwoNodeCluster, path: str) -> dict:
    """GET ``path`` of the cluster's job REST API with the cluster's token (cheaper than a `ray job` CLI call a
    poll). A job's answer holds its runtime env, credentials included: read fields from it, never print it."""
    token = (cl.root / "home" / ".ray" / "auth_token").read_text().strip()
    req = urllib.request.Request(cl.dashboard + path, headers={"Authorization": f"Bearer {token}"})
    with urllib.request.urlopen(req, timeout=60) as answer:
        return json.loads(answer.read())


def _submit_and_wait(cl: TwoNodeCluster, env: dict, job_id: str, entrypoint: list[str],
                     timeout: float = 1200) -> tuple[str, str, str]:
    """`booster submit --no-wait` of ``entrypoint`` as ``job_id``, from the checkout (its default runtime env
    ships the checkout as the job's working dir); wait for the job to end. Returns (what submit printed, the
    job's last status, the job's logs)."""
    argv = _booster("submit", "--address", cl.dashboard, "--submission-id", job_id, "--no-wait", "--", *entrypoint)
    for _ in range(20):  # the job server can answer before the head's job agent does
        submit = subprocess.run(argv, cwd=ROOT, env=env, capture_output=True, text=True, timeout=300)
        said = submit.stdout + submit.stderr
        if submit.returncode == 0 or "No available agent" not in said:
            break
        time.sleep(3)
    assert submit.returncode == 0, said[-3000:]
    deadline = time.time() + timeout
    while (status := _job_api(cl, f"/api/jobs/{job_id}")["status"]) not in ("SUCCEEDED", "FAILED", "STOPPED"):
        if time.time() > deadline:
            break
        time.sleep(3)
    return said, status, _job_api(cl, f"/api/jobs/{job_id}/logs")["logs"]


def _key_of(artifact_uri: str) -> str:
    """The bucket key under which the server (``--artifacts-destination s3://bucket/mlflow``) keeps a proxied
    ``mlflow-artifacts:/...`` location."""
    assert artifact_uri.startswith("mlflow-artifacts:"), artifact_uri
    return "mlflow/" + urlparse(artifact_uri).path.lstrip("/")


@pytest.mark.timeout(1500)
def test_submitted_demo_on_s3_keeps_its_tracking_on_two_nodes(s3_bucket, s3_env, tmp_path, monkeypatch):
    from mlflow import MlflowClient

    from booster import tracking as T

    bucket = s3_bucket.removeprefix("s3://")
    aws = {k: v for k, v in os.environ.items() if k.startswith("AWS_")}  # s3_env: the moto server's
    auth_ini = tmp_path / "basic_auth.ini"
    auth_ini.write_text(f"[mlflow]\ndefault_permission = READ\ndatabase_uri = sqlite:///{tmp_path / 'auth.db'}\n"
                        f"admin_username = admin\nadmin_password = {PASSWORD}\nauth_cache_ttl_seconds = 60\n")
    server = MlflowServer(tmp_path / "mlflow", app_name="basic-auth", artifacts=f"{s3_bucket}/mlflow",
                          env={**aws, "MLFLOW_S3_ENDPOINT_URL": s3_env, "MLFLOW_AUTH_CONFIG_PATH": str(auth_ini),
                               "MLFLOW_FLASK_SERVER_SECRET_KEY": "test-secret-key"})
    # The nodes have no S3 key and no tracking login: the job gets them only from `booster submit`.
    node_env = {k: v for k, v in os.environ.items() if not k.startswith(("AWS_", "MLFLOW_"))}
    checkout_before = _paths_under(ROOT)
    shown: list[str] = []  # everything the commands and the jobs printed: the password is in none of it
    with server, TwoNodeCluster(head_cpus=2, second_cpus=2) as cl:
        server.start(timeout=240)  # before the nodes: a head's raylet that cannot register in 30 s gives up
        cl.start(base_env=node_env)
        login = {"MLFLOW_TRACKING_URI": server.uri, "MLFLOW_TRACKING_USERNAME": "admin",
                 "MLFLOW_TRACKING_PASSWORD": PASSWORD}
        env = {**cl.env, **aws, **login, "PYTHONPATH": str(ROOT)}  # the submitting shell
        for k, v in login.items():  # and this process's MlflowClient
            monkeypatch.setenv(k, v)
        run = ["python", "-m", "booster.cli", "workflow", "run", "workflows/demo.yaml", "--set", "scale=tiny",
               "--set", f"output_dir={s3_bucket}/run",
               "--set", "stages.synthetic.resources.custom.second_node=0.5",
               "--set", "stages.eval_sgbm.resources.custom.second_node=0.5"]
        job_id = f"booster-2n-{os.getpid()}-{int(time.time())}"
        said, status, logs = _submit_and_wait(cl, env, job_id, run)
        shown += [said, logs]
        print(logs[-6000:])
        assert status == "SUCCEEDED", f"{status}\n{logs[-5000:]}\n{cl.working_dir_report(ROOT)}"
        for sid in STAGES:
            assert f"✓ {sid} ran" in logs, logs[-3000:]
        placed = _node_of_stage_tasks(cl.gcs, cl.dashboard, cl.env)
        print("stage tasks ran on:", placed)
        assert placed == {"second", "head"}, placed

        # every stage's outputs are in the bucket
        keys = bucket_keys(s3_env, bucket)
        done = {k.split("/")[2] + "/" + k.split("/")[3] for k in keys
                if k.startswith("run/stages/") and k.endswith("/DONE.json")}
        assert len(done) == len(STAGES), done  # one output per stage (the evaluations differ in config)
        assert any(k.startswith("run/stages/train/") and k.endswith("model.safetensors") for k in keys)
        assert any(k.startswith("run/stages/ingest_source/") and k.endswith("manifest.json") for k in keys)
        assert "run/index/demo.json" in keys

        # a second submit of the same workflow serves every stage from cache
        said, status, again = _submit_and_wait(cl, env, f"{job_id}-again", run)
        shown += [said, again]
        print(again[-1500:])
        assert status == "SUCCEEDED", f"{status}\n{again[-5000:]}\n{cl.working_dir_report(ROOT)}"
        for sid in STAGES:
            assert f"= {sid} cached" in again and f"✓ {sid} ran" not in again, again[-3000:]

        # refusals: the same cluster, a SQLite URI / a relative output_dir -> exit 2 before writing
        bad = subprocess.run(_booster("workflow", "run", "smoke", "--set", "scale=tiny",
                                      "--set", f"output_dir={s3_bucket}/refused"),
                             cwd=tmp_path,
                             env={**env, "RAY_ADDRESS": cl.gcs, "MLFLOW_TRACKING_URI": f"sqlite:///{tmp_path}/x.db"},
                             capture_output=True, text=True, timeout=300)
        assert bad.returncode == 2 and "SQLite file" in bad.stderr, bad.stderr[-2000:]
        rel = subprocess.run(_booster("workflow", "run", "smoke", "--set", "scale=tiny"),
                             cwd=tmp_path, env={**env, "RAY_ADDRESS": cl.gcs}, capture_output=True, text=True,
                             timeout=300)
        assert rel.returncode == 2 and "output_dir 'runs/workflows' is relative" in rel.stderr, rel.stderr[-2000:]
        shown += [bad.stdout, bad.stderr, rel.stdout, rel.stderr]
        assert not (tmp_path / "x.db").exists() and not (tmp_path / "runs").exists()

        # a driver that joins the cluster from the submitting shell (no job): its ingest workers run on nodes with
        # no S3 key and reach the bucket with the driver's (ensure_ray hands them to the joined job's runtime env)
        joined = subprocess.run(_booster("ingest", "procedural", "--n", "4", "--shard-size", "2", "--height", "32",
                                         "--width", "64", "--workers", "2", "--quiet", "--out", f"{s3_bucket}/joined"),
                                cwd=tmp_path, env={**env, "RAY_ADDRESS": cl.gcs}, capture_output=True, text=True,
                                timeout=300)
        shown += [joined.stdout, joined.stderr]
        assert joined.returncode == 0, joined.stderr[-3000:]
        from booster.data.store import StereoStore

        assert sorted(StereoStore(f"{s3_bucket}/joined").ids) == [f"procedural/s0-{i:06d}" for i in range(4)]

        # the tracking server holds both workflow runs, their stage runs and their artifacts
        client = MlflowClient(server.uri)
        exp = client.get_experiment_by_name("booster-demo")
        runs = client.search_runs([exp.experiment_id], "", max_results=500)
        parents = sorted((r for r in runs if T.PARENT_RUN_TAG not in r.data.tags
                          and r.data.tags.get(T.TAG_WORKFLOW) == "demo"), key=lambda r: r.info.start_time)
        assert len(parents) == 2 and all(p.info.status == "FINISHED" for p in parents), parents
        kids, cached = ({r.data.tags.get(T.TAG_STAGE_ID): r for r in runs
                         if r.data.tags.get(T.PARENT_RUN_TAG) == p.info.run_id} for p in parents)
        assert set(STAGES) <= set(kids) and set(cached) == set(kids), (sorted(kids), sorted(cached))
        assert all(r.info.status == "FINISHED" for r in [*kids.values(), *cached.values()])
        assert all(r.data.tags[T.TAG_CACHE_HIT] == "false" for r in kids.values())
        assert all(r.data.tags[T.TAG_OUTPUT_DIR].startswith(f"{s3_bucket}/run/stages/") for r in kids.values())
        for sid, r in cached.items():  # each cache hit names the first submit's stage run that produced it
            assert r.data.tags[T.TAG_CACHE_HIT] == "true", sid
            assert r.data.tags[T.TAG_CACHED_FROM] == kids[sid].info.run_id, sid
        assert kids["train"].info.artifact_uri.startswith("mlflow-artifacts:"), kids["train"].info.artifact_uri
        all_exps = [e.experiment_id for e in client.search_experiments()]
        evals = client.search_runs(all_exps, f"tags.`{T.TAG_STAGE}` = 'evaluate'", max_results=100)
        assert evals and all(r.info.status == "FINISHED" for r in evals)
        for r in evals:  # per-image tables and protocol, uploaded through the server
            arts = {a.path for a in client.list_artifacts(r.info.run_id)}
            assert {"per_image.parquet", "protocol.json"} <= arts, (r.info.run_name, arts)
        sgbm_stage = kids["eval_sgbm"].info.run_id  # the SGBM baseline's evaluation runs sit inside the workflow run
        sgbm_runs = client.search_runs(all_exps, f"tags.`booster.workflow_stage_run` = '{sgbm_stage}'")
        assert sgbm_runs and all(r.data.tags[T.PARENT_RUN_TAG] == sgbm_stage for r in sgbm_runs)
        with_model = client.search_runs(all_exps, f"tags.`{T.TAG_LOGGED_MODEL}` != ''")
        trained = [r for r in with_model if r.data.tags.get(T.TAG_CHECKPOINT)]  # training runs (evaluations carry
        assert len(trained) == 1, trained  # the id of the model they evaluated, too)
        model = client.get_logged_model(trained[0].data.tags[T.TAG_LOGGED_MODEL])
        assert model.source_run_id == trained[0].info.run_id
        evaluated = {r.data.tags[T.TAG_LOGGED_MODEL] for r in with_model if not r.data.tags.get(T.TAG_CHECKPOINT)}
        assert evaluated <= {r.data.tags[T.TAG_LOGGED_MODEL] for r in trained}  # each names a trained model
        assert all(r.data.tags.get(T.TAG_GIT_COMMIT) for r in [*parents, *kids.values()])
        # written on both nodes as the forwarded login (this test runs as another user)
        assert {r.data.tags.get(T.TAG_USER) for r in [*parents, *kids.values(), *trained, *evals]} == {"admin"}

        # the server keeps those artifacts in the bucket: the run's model, the LoggedModel's files, the tables
        keys = bucket_keys(s3_env, bucket)
        assert f"{_key_of(trained[0].info.artifact_uri)}/model/model.safetensors" in keys, keys
        model_keys = [k for k in keys if k.startswith(_key_of(model.artifact_location) + "/")]
        assert any(k.endswith("model.safetensors") for k in model_keys), model_keys
        for r in evals:
            assert f"{_key_of(r.info.artifact_uri)}/per_image.parquet" in keys, r.info.run_name
        assert not [k for k in keys if k.startswith("refused/")]
        print(f"{len(keys)} keys in {s3_bucket}:\n" + "\n".join(keys))

        # booster compare, run in the checkout, prints the tables from the server
        cmp_out = subprocess.run(_booster("compare", "booster-demo", "--tracking-uri", server.uri,
                                          "--out", str(tmp_path / "report")),
                                 cwd=ROOT, env=env, capture_output=True, text=True, timeout=300)
        shown += [cmp_out.stdout, cmp_out.stderr]
        print(cmp_out.stdout[-3000:])
        assert cmp_out.returncode == 0, cmp_out.stderr[-3000:]
        assert "BooSTer (small)" in cmp_out.stdout and "SGBM" in cmp_out.stdout

        # nothing under the checkout, nor under Ray's unpacked copy of it where the jobs ran (every path of a
        # copy is one of the checkout's), and the password in no output and no log of either node
        checkout_after = _paths_under(ROOT)
        assert checkout_after - checkout_before == set(), sorted(checkout_after - checkout_before)
        copies = [p for d in cl.root.rglob("working_dir_files") for p in d.iterdir()
                  if p.is_dir() and p.name.startswith("_ray_pkg_")]  # not the zip's lock file beside it
        assert copies and all((c / "workflows" / "demo.yaml").is_file() for c in copies), copies
        for c in copies:
            assert _paths_under(c) - checkout_after == set(), sorted(_paths_under(c) - checkout_after)
        assert all(PASSWORD not in text for text in shown)
        ray_logs = [p for d in cl.root.rglob("logs") if d.is_dir() for p in d.rglob("*") if p.is_file()]
        assert ray_logs and not [p for p in ray_logs if PASSWORD.encode() in p.read_bytes()]

    # no SQLite store was written but the server's backend and its users' database
    stray = _sqlite_files(tmp_path) - {server.db, tmp_path / "auth.db"}
    assert stray == set(), sorted(map(str, stray))


def _store_samples(path: Path):
    from booster.data.store import StereoStore

    ids, samples = [], {}
    for s in StereoStore(path):
        ids.append(s.id)
        samples[s.id] = s
    return ids, samples


@pytest.mark.timeout(900)
def test_generate_survives_losing_the_second_nodes_raylet(tmp_path):
    """Every CPU stage of the job is pinned to the second node (cpu_resource: second_node), and Ray's state API
    shows its actors or tasks there before the raylet is killed. With the node lost, nothing can run until a
    node with that resource joins; one does, and the same job finishes through Ray's retries (exit 0) with
    every input once, equal to an uninterrupted run."""
    n = 120  # ~0.6 s an input on 2 loaded cores: work left long after the state check, the kill and its detection
    cfg = tmp_path / "gen.yaml"
    cfg.write_text("inpaint: telea\nshard_size: 2\nbatch_size: 1\ncpus_per_worker: 0.25\nseed: 3\n"
                   "cpu_resource: second_node\n")
    base = ["generate", "--procedural", str(n), "--procedural-size", "64x96", "--config", str(cfg), "--no-progress"]
    with TwoNodeCluster(head_cpus=1, second_cpus=2) as cl:
        cl.start()
        env = {**cl.env, "RAY_ADDRESS": cl.gcs, "PYTHONPATH": str(ROOT)}
        out = tmp_path / "killed"
        proc = subprocess.Popen(_booster(*base, "--out", str(out)), env=env, start_new_session=True,
                                stdout=open(tmp_path / "killed.log", "wb"), stderr=subprocess.STDOUT)
        try:
            deadline = time.time() + 400
            while True:  # the job is under way on the second node: a shard committed, its work placed there
                assert proc.poll() is None, (tmp_path / "killed.log").read_text()[-3000:]
                assert time.time() < deadline, "no shard with work on the second node after 400 s"
                if list(out.glob("shard-*.parquet")):
                    work = _work_on_second_node(cl.gcs, cl.dashboard, cl.env)
                    if work["tasks"] or work["actors"]:
                        break
                time.sleep(0.5)
            assert work["second_nodes"] == 1, work
            assert proc.poll() is None, "generation finished before the node could be lost"
            killed = cl.kill_second_raylet()
            deadline = time.time() + 120
            while cl.alive_nodes() != 1:
                assert time.time() < deadline, "the head never saw the second node die"
                time.sleep(1)
            assert proc.poll() is None, (tmp_path / "killed.log").read_text()[-3000:]  # waiting for the resource
            cl.start_replacement_second()
            rc = proc.wait(timeout=600)
        finally:
            if proc.poll() is None:
                os.killpg(proc.pid, signal.SIGKILL)
        first_log = (tmp_path / "killed.log").read_text()
        print(f"second node's raylet {killed} killed while it ran {work}\n{first_log[-1500:]}")
        assert rc == 0, first_log[-3000:]
        ref = subprocess.run(_booster(*base, "--out", str(tmp_path / "reference")), env=env,
                             capture_output=True, text=True, timeout=600)
        assert ref.returncode == 0, ref.stderr[-3000:]

    ids, got = _store_samples(out)
    ref_ids, want = _store_samples(tmp_path / "reference")
    assert len(ids) == len(set(ids)) == n, f"{len(ids)} rows, {len(set(ids))} distinct, {n} inputs"
    assert sorted(ids) == sorted(ref_ids) == [f"procedural-sv-{i:06d}" for i in range(n)]
    for k in ids:
        for f in ("left", "right", "disp", "nonocc", "mono"):
            assert np.array_equal(getattr(got[k], f), getattr(want[k], f)), (k, f)
