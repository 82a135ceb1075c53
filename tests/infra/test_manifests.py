"""infra/: every manifest parses, and images, resources and entrypoints agree with the code."""

from __future__ import annotations

import json
import re
import shlex
from pathlib import Path

import pytest
import yaml

from booster import strict_yaml
from booster.cli import build_parser

ROOT = Path(__file__).resolve().parents[2]
INFRA = ROOT / "infra"
IMAGE = "ghcr.io/booster-stereo/booster:0.1.0"
WORKFLOWS = sorted((ROOT / "workflows").glob("*.yaml"))


def _load(rel: str):
    return yaml.safe_load((INFRA / rel).read_text())


def _containers(spec: dict) -> list[dict]:
    groups = [spec["headGroupSpec"], *spec["workerGroupSpecs"]]
    return [c for g in groups for c in g["template"]["spec"]["containers"]]


def _kuberay_groups(spec: dict) -> dict[str, dict[str, float]]:
    """group name -> resources it advertises (GPU from num-gpus, custom from the JSON in `resources`)."""
    out = {}
    for g in spec["workerGroupSpecs"]:
        p = g.get("rayStartParams", {})
        res = {}
        if "num-gpus" in p:
            res["GPU"] = float(p["num-gpus"])
        if "resources" in p:
            res.update(json.loads(json.loads(p["resources"])))  # KubeRay wants a quoted JSON string
        limits = g["template"]["spec"]["containers"][0]["resources"]["limits"]
        assert float(limits.get("nvidia.com/gpu", 0)) == res.get("GPU", 0.0), f"{g['groupName']}: num-gpus != GPU limit"
        out[g["groupName"]] = {**res, "_max": g["maxReplicas"]}
    return out


def _launcher_groups(cfg: dict) -> dict[str, dict[str, float]]:
    return {n: {**t["resources"], "_max": t["max_workers"]} for n, t in cfg["available_node_types"].items()
            if n != cfg["head_node_type"]}


def _cluster_variants():
    rc = _load("kuberay/raycluster.yaml")
    job = _load("kuberay/rayjob.yaml")
    return {
        "ray/cluster.yaml": _launcher_groups(_load("ray/cluster.yaml")),
        "kuberay/raycluster.yaml": _kuberay_groups(rc["spec"]),
        "kuberay/rayjob.yaml": _kuberay_groups(job["spec"]["rayClusterSpec"]),
    }


def test_every_infra_yaml_parses():
    files = sorted(INFRA.rglob("*.yaml"))
    assert len(files) >= 5
    for f in files:
        docs = list(yaml.safe_load_all(f.read_text()))
        assert docs and all(isinstance(d, dict) for d in docs), f


def test_one_image_everywhere():
    assert _load("ray/cluster.yaml")["docker"]["image"] == IMAGE
    for spec in (_load("kuberay/raycluster.yaml")["spec"], _load("kuberay/rayjob.yaml")["spec"]["rayClusterSpec"]):
        assert {c["image"] for c in _containers(spec)} == {IMAGE}
    assert _load("mlflow/docker-compose.yaml")["services"]["mlflow"]["image"] == IMAGE
    dockerfile = (INFRA / "docker" / "Dockerfile").read_text()
    assert f"-t {IMAGE}" in dockerfile and IMAGE in (INFRA / "README.md").read_text()


def test_ray_versions_match_the_installed_ray():
    import ray

    version = ray.__version__
    dockerfile = (INFRA / "docker" / "Dockerfile").read_text()
    assert re.search(rf"^FROM rayproject/ray:{re.escape(version)}-py3\d+-gpu$", dockerfile, re.M), dockerfile[:300]
    assert f'"ray[data,train,default]=={version}"' in dockerfile
    assert _load("kuberay/raycluster.yaml")["spec"]["rayVersion"] == version
    assert _load("kuberay/rayjob.yaml")["spec"]["rayClusterSpec"]["rayVersion"] == version


def test_dockerfile_installs_the_package_and_its_runtime_dependencies():
    """Dependencies come from pyproject.toml itself (no second list to drift), torch from the CUDA index,
    and the package is installed from the copied source."""
    dockerfile = (INFRA / "docker" / "Dockerfile").read_text()
    assert "COPY --chown=ray:users pyproject.toml setup.py README.md ./" in dockerfile
    # pyproject's
    extras = re.search(r'pip install --no-cache-dir -c constraints/tested.txt "\.\[([a-z,]+)\]" ', dockerfile)
    assert extras, dockerfile
    import tomllib

    declared = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["optional-dependencies"]
    # what the cluster's jobs use: the tracking server's clients, SD, the fast kernels, gs:// storage
    assert {"server", "sd", "fast", "gcs"} <= set(extras.group(1).split(",")) <= set(declared)
    import torch

    tested_torch = torch.__version__.split("+")[0]  # the CUDA build of the torch the tests run
    assert f'"torch=={tested_torch}"' in dockerfile and "whl/cpu" not in dockerfile
    assert "COPY --chown=ray:users booster ./booster" in dockerfile
    assert "COPY --chown=ray:users workflows ./workflows" in dockerfile  # the shipped experiments
    assert "pip install --no-cache-dir --no-deps ." in dockerfile
    assert dockerfile.index("pyproject.toml setup.py README.md") < dockerfile.index("COPY --chown=ray:users booster ")
    ignored = (ROOT / ".dockerignore").read_text().split()
    assert {".venv", "runs", ".git"} <= set(ignored)


def test_worker_groups_exist_in_every_cluster_definition():
    for name, groups in _cluster_variants().items():
        assert set(groups) == {"gpu-generate", "gpu-train", "cpu-warp"}, name
        assert groups["gpu-generate"].get("GPU", 0) >= 1 and groups["gpu-train"].get("GPU", 0) >= 1, name
        assert groups["cpu-warp"].get("GPU", 0) == 0, name


@pytest.mark.parametrize("wf_path", WORKFLOWS, ids=lambda p: p.name)
def test_stage_resource_requests_are_provided(wf_path):
    """Paper scale (no profile): every custom resource a stage asks for exists on some worker group of
    every cluster definition, and GPU work fits the GPU groups."""
    from booster.workflow.placement import stage_demand
    from booster.workflow.spec import load_workflow

    wf = load_workflow(wf_path)
    for name, groups in _cluster_variants().items():
        for s in wf.stages.values():
            for res, amount in s.resources.custom.items():
                hosts = [g for g, r in groups.items() if r.get(res, 0) >= amount]
                assert hosts, f"{wf_path.name}: stage {s.id} asks for '{res}', which no group of {name} provides"
            if s.resources.gpu:
                assert any(r.get("GPU", 0) >= s.resources.gpu for r in groups.values()), (name, s.id)
            cfg = s.config
            if s.kind == "train" and cfg.train.get("use_gpu"):
                workers = cfg.train.get("workers", 1)
                gpus = sum(r.get("GPU", 0) * r["_max"] for g, r in groups.items() if g == "gpu-train")
                assert gpus >= workers, (f"{wf_path.name}: {s.id} wants {workers} GPU workers; "
                                         f"{name} gpu-train has {gpus}")
                if "gpu_train" in s.resources.custom:
                    assert groups["gpu-train"].get("GPU", 0) >= 1
            if s.kind == "generate_diffmfs" and (cfg.generate.gpus_per_worker or 0) > 0:
                assert groups["gpu-generate"].get("GPU", 0) >= cfg.generate.gpus_per_worker, (name, s.id)
            for b in stage_demand(s)[1:]:  # the actor pools and Ray Train's workers (the task: above)
                if b.gpu > 0:  # GPU work is pinned to a node group, so the autoscaler starts no other GPU type
                    assert b.custom, f"{wf_path.name}: {s.id}'s {b.what} asks for a GPU but names no node group"
                for res in b.custom:
                    hosts = [g for g, r in groups.items() if r.get(res, 0) > 0]
                    assert hosts, f"{wf_path.name}: {s.id}'s {b.what} asks for '{res}', which no group of {name} has"
                    assert any(_fits(b.resources(), groups[g]) for g in hosts), (
                        f"{wf_path.name}: {s.id}'s {b.what} {b.resources()} fits no node of {hosts} in {name}")


def _kuberay_capacity(spec: dict):
    """The node types of a RayCluster spec at maxReplicas: CPUs from num-cpus or the container's CPU limit."""
    from booster.workflow.placement import NodeType

    out = []
    for g, n in [(spec["headGroupSpec"], 1), *((w, w["maxReplicas"]) for w in spec["workerGroupSpecs"])]:
        p = g.get("rayStartParams", {})
        limits = g["template"]["spec"]["containers"][0]["resources"]["limits"]
        res = {"CPU": float(p.get("num-cpus", limits["cpu"])), "GPU": float(p.get("num-gpus", 0))}
        if "resources" in p:
            res.update(json.loads(json.loads(p["resources"])))
        out.append(NodeType(g.get("groupName", "head"), res, n))
    return out


@pytest.mark.parametrize("wf_path", WORKFLOWS, ids=lambda p: p.name)
def test_every_stage_can_be_placed_on_every_cluster_definition(wf_path):
    """Paper scale: no stage asks for a bundle no node type holds, or for more at once than the cluster at its
    largest has (booster.workflow.placement; concurrent stages may still queue)."""
    from booster.workflow.placement import capacity_from_cluster_yaml, never_placeable, workflow_demands
    from booster.workflow.spec import load_workflow

    demands = workflow_demands(load_workflow(wf_path))
    job = _load("kuberay/rayjob.yaml")
    for name, cap in {"ray/cluster.yaml": capacity_from_cluster_yaml(_load("ray/cluster.yaml")),
                      "kuberay/raycluster.yaml": _kuberay_capacity(_load("kuberay/raycluster.yaml")["spec"]),
                      "kuberay/rayjob.yaml": _kuberay_capacity(job["spec"]["rayClusterSpec"])}.items():
        assert never_placeable(demands, cap) == [], name


def _fits(ask: dict[str, float], group: dict[str, float]) -> bool:
    return all(group.get(k, 0.0) >= v for k, v in ask.items() if k != "CPU")  # KubeRay CPUs: pod limits


def _booster_command(cmd: str) -> list[str]:
    argv = shlex.split(cmd)
    assert argv[0] == "booster", cmd
    return argv[1:]


def _check_booster_command(argv: list[str]) -> None:
    """The command parses with the real CLI and names a workflow that loads with its --set values."""
    from booster.workflow.spec import load_workflow

    args = build_parser().parse_args(argv)
    assert args.command == "workflow" and args.action == "run"
    wf = load_workflow(args.file, args.sets)  # a path or a packaged workflow's name
    assert wf.stages


def test_entrypoints_are_booster_subcommands():
    import tomllib

    scripts = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["scripts"]
    assert scripts["booster"] == "booster.cli:main"
    _check_booster_command(_booster_command(_load("kuberay/rayjob.yaml")["spec"]["entrypoint"]))
    readme = (INFRA / "README.md").read_text().replace("\\\n", " ")
    submits = re.findall(r"(?:ray job|booster) submit .*?--\s+(booster .+)", readme)
    assert submits
    for cmd in submits:
        _check_booster_command(_booster_command(cmd))
    wf_text = (ROOT / "workflows" / "zero_shot.yaml").read_text()
    assert "ray job submit --working-dir . --runtime-env infra/ray/runtime_env.yaml" in wf_text


def test_runtime_env_ships_code_not_dependencies():
    env = _load("ray/runtime_env.yaml")
    assert env["working_dir"] == "."
    assert not {"pip", "conda", "uv"} & set(env), \
        "dependencies belong in the image (runtime_env pip copies the env per job)"
    assert {".venv", "runs", ".git"} <= set(env["excludes"])
    assert all(isinstance(v, str) for v in env["env_vars"].values())
    job_env = yaml.safe_load(_load("kuberay/rayjob.yaml")["spec"]["runtimeEnvYAML"])
    assert not {"pip", "conda", "uv", "working_dir"} & set(job_env)  # the image has the package and its workflows


SECRETISH = re.compile(r"(PASSWORD|SECRET|TOKEN|ACCESS_KEY)", re.I)


def test_no_secrets_and_loopback_by_default():
    compose = _load("mlflow/docker-compose.yaml")
    for svc_name, svc in compose["services"].items():
        for port in svc.get("ports", []):
            assert str(port).startswith("127.0.0.1:"), f"{svc_name} publishes {port} beyond localhost"
        for k, v in (svc.get("environment") or {}).items():
            if SECRETISH.search(k):
                assert re.fullmatch(r"\$\{[A-Z_]+(:\?[^}]*)?\}", str(v)), \
                    f"{svc_name}.{k} must be a ${{VAR}} reference, not a value"
    assert "--app-name basic-auth" in " ".join(compose["services"]["mlflow"]["command"])
    example = (INFRA / "mlflow" / "mlflow.env.example").read_text()
    assert all(("change-me" in line or "generate" in line or not SECRETISH.search(line.split("=")[0]))
               for line in example.splitlines() if "=" in line and not line.startswith("#"))
    assert "mlflow.env" in (INFRA / "mlflow" / ".gitignore").read_text().split()
    rc = _load("kuberay/raycluster.yaml")["spec"]
    assert rc["headGroupSpec"]["rayStartParams"]["dashboard-host"] == "127.0.0.1"
    for c in _containers(rc):
        assert c["envFrom"] == [{"secretRef": {"name": "booster-mlflow"}}]
        for e in c.get("env", []):  # a secret (HF_TOKEN) only ever by reference to a Secret, never as a value
            assert not SECRETISH.search(e["name"]) or ("value" not in e and "secretKeyRef" in e["valueFrom"]), e
    launcher = _load("ray/cluster.yaml")
    assert "--dashboard-host=127.0.0.1" in " ".join(launcher["head_start_ray_commands"])


def test_job_outputs_and_data_are_on_volumes_every_node_mounts():
    argv = _booster_command(_load("kuberay/rayjob.yaml")["spec"]["entrypoint"])
    args = build_parser().parse_args(argv)
    sets = dict(s.split("=", 1) for s in args.sets)
    spec = _load("kuberay/rayjob.yaml")["spec"]["rayClusterSpec"]
    for c in _containers(spec):
        mounts = [m["mountPath"] for m in c["volumeMounts"]]
        assert any(sets["output_dir"].startswith(m + "/") for m in mounts), (c["name"], mounts)
        assert sets["data_root"] in mounts
    opts = " ".join(_load("ray/cluster.yaml")["docker"]["run_options"])
    assert "/mnt/shared:/mnt/shared" in opts and "/data:/data" in opts


def test_every_node_reads_s3_without_keys_and_shares_one_hf_cache():
    """Issue 29, item 6: an instance profile on every launcher node type and a role-annotated service account on
    every KubeRay pod; HF_HOME on the shared volume; HF_TOKEN from an optional Secret; /data really mounted."""
    launcher = _load("ray/cluster.yaml")
    for name, node in launcher["available_node_types"].items():
        assert node["node_config"]["IamInstanceProfile"]["Arn"].startswith("arn:aws:iam::"), name
    assert "-e HF_HOME=/mnt/shared/hf_home" in launcher["docker"]["run_options"]
    init = " ".join(launcher["initialization_commands"])
    assert "mount-s3 --read-only" in init and " /data" in init and "/mnt/shared" in init
    sa = _load("kuberay/serviceaccount.yaml")
    assert sa["kind"] == "ServiceAccount" and sa["metadata"]["annotations"]["eks.amazonaws.com/role-arn"]
    for rel, spec in (("kuberay/raycluster.yaml", _load("kuberay/raycluster.yaml")["spec"]),
                      ("kuberay/rayjob.yaml", _load("kuberay/rayjob.yaml")["spec"]["rayClusterSpec"])):
        groups = [spec["headGroupSpec"], *spec["workerGroupSpecs"]]
        for g in groups:
            pod = g["template"]["spec"]
            assert pod["serviceAccountName"] == sa["metadata"]["name"], rel
            for c in pod["containers"]:
                env = {e["name"]: e for e in c["env"]}
                assert env["HF_HOME"]["value"].startswith("/mnt/shared/")
                assert any(m["mountPath"] == "/mnt/shared" for m in c["volumeMounts"])
                assert env["HF_TOKEN"]["valueFrom"]["secretKeyRef"]["optional"] is True


def test_the_rayjob_is_bounded_and_carries_its_commit():
    job = _load("kuberay/rayjob.yaml")
    assert job["spec"]["backoffLimit"] >= 1 and job["spec"]["activeDeadlineSeconds"] > 600_000 * 0.5  # > 3.5 days
    assert job["metadata"]["annotations"]["booster.io/git-commit"] == "GIT_COMMIT"
    from booster.tracking import GIT_COMMIT_ENV

    assert strict_yaml.load(job["spec"]["runtimeEnvYAML"])["env_vars"][GIT_COMMIT_ENV] == "GIT_COMMIT"
    readme = (INFRA / "README.md").read_text()
    assert 's/GIT_COMMIT/$(git rev-parse HEAD)/' in readme  # the docs say how it is filled in


def test_the_compose_servers_auth_config_is_what_mlflow_reads(tmp_path, monkeypatch):
    """The basic_auth.ini the compose server writes at start, rendered by sh as the container does and read by
    MLflow's own config reader: the admin login comes from the environment, and good logins are cached (without
    the cache every request re-checks the scrypt hash, ~0.3 s of server CPU each: docs/notes/cluster.md)."""
    import subprocess

    from mlflow.server.auth.config import read_auth_config

    script = _load("mlflow/docker-compose.yaml")["services"]["mlflow"]["command"][2]
    render = next(part for part in script.split("&&") if "printf" in part)
    ini = tmp_path / "basic_auth.ini"
    render = render.replace("$$", "$").replace("/auth/basic_auth.ini", shlex.quote(str(ini)))  # compose's $$ is $
    env = {"PATH": "/usr/bin:/bin", "MLFLOW_BACKEND_STORE_URI": f"sqlite:///{tmp_path / 'auth.db'}",
           "MLFLOW_TRACKING_PASSWORD": "pw-from-env"}
    subprocess.run(["/bin/sh", "-c", render], env=env, check=True, timeout=30)
    monkeypatch.setenv("MLFLOW_AUTH_CONFIG_PATH", str(ini))
    monkeypatch.delenv("MLFLOW_AUTH_ADMIN_PASSWORD", raising=False)
    monkeypatch.delenv("MLFLOW_AUTH_ADMIN_USERNAME", raising=False)
    conf = read_auth_config()
    assert (conf.admin_username, conf.admin_password) == ("admin", "pw-from-env")
    assert conf.database_uri == env["MLFLOW_BACKEND_STORE_URI"] and conf.default_permission == "READ"
    assert conf.auth_cache_ttl_seconds > 0
