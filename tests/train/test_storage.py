"""Training storage through booster.storage: local paths, file:// and s3:// (a real S3 API, the moto
server) for the run file, resume and Ray Train's storage keywords."""

from __future__ import annotations

import json
import pickle

import pytest

from booster import storage
from booster.errors import UserError
from booster.train.config import TrainConfig
from booster.train.driver import (
    RUN_FILE,
    _read_run_file,
    create_run,
    final_checkpoint,
    ray_storage,
    reopen_run,
    worker_runtime_env,
)


def _cfg(root: str, tmp_path) -> TrainConfig:
    return TrainConfig(output_dir=root, name="run-a", mlflow={"enabled": False}, stores=[{"path": str(tmp_path)}],
                       model={"config": {"size": "tiny"}})


@pytest.mark.parametrize("as_uri", [False, True])
def test_run_file_round_trips_through_the_storage(tmp_path, as_uri):
    root = (tmp_path / "store").as_uri() if as_uri else str(tmp_path / "store")
    cfg = _cfg(root, tmp_path)
    run_dir = storage.join(storage.normalize(root), "run-a")
    create_run(cfg, run_dir, None, resume_hint="--resume X")
    assert (tmp_path / "store" / "run-a" / RUN_FILE).is_file()  # really written where the URI points
    assert json.loads((tmp_path / "store" / "run-a" / RUN_FILE).read_text())["config"]["name"] == "run-a"
    assert _read_run_file(run_dir)["config"]["output_dir"] == root
    again, run_id, uri = reopen_run(run_dir, ["steps=7"])
    assert again.name == "run-a" and again.steps == 7 and again.output_dir == str(tmp_path / "store")
    with pytest.raises(UserError, match="already exists"):
        create_run(cfg, run_dir, None, resume_hint="--resume X")
    with pytest.raises(UserError, match="not a training run directory"):
        _read_run_file(storage.join(storage.normalize(root), "nope"))


def test_run_file_and_ray_keywords_on_s3(s3_bucket, s3_env, tmp_path):
    root = f"{s3_bucket}/train"
    run_dir = storage.join(root, "run-a")
    create_run(_cfg(root, tmp_path), run_dir, None, resume_hint="--resume X")
    assert json.loads(storage.read_text(f"{run_dir}/{RUN_FILE}"))["config"]["output_dir"] == root
    again, _, _ = reopen_run(run_dir + "/", ["steps=3"])
    assert again.output_dir == root and again.name == "run-a" and again.steps == 3
    kw = ray_storage(root)  # Ray Train gets the filesystem (custom endpoint) and the path inside it
    assert kw["storage_path"] == root.removeprefix("s3://")
    assert type(kw["storage_filesystem"]).__name__ == "S3FileSystem"
    # Ray pickles it into its controller and workers, whose environment may lack this one's AWS keys: the copy
    # carries the endpoint and the keys themselves (without them a delete there is refused: 403)
    carried = pickle.loads(pickle.dumps(kw["storage_filesystem"])).__reduce__()[1][0]
    assert (carried["access_key"], carried["secret_key"]) == ("testing", "testing")
    assert carried["endpoint_override"] == s3_env.removeprefix("http://") and carried["scheme"] == "http"
    assert ray_storage(str(tmp_path)) == {"storage_path": str(tmp_path)}

    class Ckpt:  # what Ray's Checkpoint.path looks like on S3: no scheme
        path = f"{root.removeprefix('s3://')}/run-a/checkpoint_00000004"

    assert final_checkpoint(run_dir, Ckpt()) == f"{run_dir}/checkpoint_00000004"
    assert final_checkpoint(run_dir, None) is None


def test_ray_train_workers_get_the_drivers_storage_and_tracking_environment_and_nothing_else():
    env = {"AWS_ENDPOINT_URL": "http://127.0.0.1:9", "AWS_ACCESS_KEY_ID": "k", "HOME": "/h", "PATH": "/bin",
           "MLFLOW_TRACKING_URI": "http://10.0.0.5:5000", "MLFLOW_TRACKING_USERNAME": "alice",
           "MLFLOW_TRACKING_PASSWORD": "pw", "MLFLOW_EXPERIMENT_NAME": "x", "HF_TOKEN": "hf", "SECRET": "s"}
    # rank 0's metric sink logs in to the tracking server with the driver's login: a cluster joined with
    # ray.init(address=...) was started without it
    assert worker_runtime_env(env) == {"env_vars": {
        "AWS_ENDPOINT_URL": "http://127.0.0.1:9", "AWS_ACCESS_KEY_ID": "k", "MLFLOW_TRACKING_URI": "http://10.0.0.5:5000",
        "MLFLOW_TRACKING_USERNAME": "alice", "MLFLOW_TRACKING_PASSWORD": "pw", "HF_TOKEN": "hf"}}
    assert worker_runtime_env({"HOME": "/h"}) == {}  # no runtime env of its own: Ray reuses idle workers


def test_multi_day_default_survives_more_than_one_failure():
    assert TrainConfig.model_fields["max_failures"].default >= 5
    assert TrainConfig(max_failures=-1, stores=[{"path": "/x"}], model={"config": {"size": "tiny"}}).max_failures == -1
