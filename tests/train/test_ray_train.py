"""End to end on Ray Train, with the run on object storage (a real S3 API: the moto server): 2 CPU workers
(gloo) train the tiny booster model on two procedural stores with ``output_dir=s3://bucket/train``; rank 1 is
killed mid-run (os._exit) and Ray restarts the worker group from the newest checkpoint in the bucket; the final
model and the LoggedModel are logged from the bucket and the MLflow run ends FINISHED. Then the run folder is
copied to local disk and ``--resume`` continues it there for 2 more steps (Ray Train on a local
``storage_path``, the same MLflow run): one Ray Train run covers both storages.

The test's Ray cluster was started before the AWS variables were set: the workers reach the bucket only because
the driver hands them its AWS environment (``booster.train.driver.worker_runtime_env``)."""

from __future__ import annotations

import json
import re

import pytest

from tests.storage_fixtures import bucket_keys

from .helpers import make_store, tiny_config


@pytest.mark.ray
@pytest.mark.slow
@pytest.mark.timeout(400)
def test_ray_train_two_workers_fault_and_resume(ray_session, mlflow_uri, tmp_path, s3_bucket, s3_env):
    import pyarrow.fs
    from mlflow import MlflowClient

    from booster import storage, tracking
    from booster.train.checkpoint import read_manifest, scan_checkpoints, verify_checkpoint
    from booster.train.driver import run_training

    bucket = s3_bucket.removeprefix("s3://")
    a = make_store(tmp_path / "synthetic", n=16, seed0=0)
    b = make_store(tmp_path / "real", n=8, seed0=50, sparse=0.7, source="real")
    cfg = tiny_config(
        [{"path": str(a), "ratio": 3, "dssi": False}, {"path": str(b), "ratio": 1}], f"{s3_bucket}/train",
        name="ray-e2e", workers=2, cpus_per_worker=1.0, batch_size=4, steps=16, checkpoint_every=4, lr=2e-3,
        augment={"crop_size": (64, 128), "spatial_prob": 0.0, "erase_prob": 0.0},
        fail_at_step=10, fail_rank=1, fail_mode="exit", max_failures=1, keep_checkpoints=2,
        mlflow={"tracking_uri": mlflow_uri, "experiment": "t-train", "log_every": 2},
    )
    res = run_training(cfg)
    run_dir = f"{s3_bucket}/train/ray-e2e"
    assert res.run_dir == run_dir
    assert res.metrics["step"] == 16
    # the restarted group began at a checkpoint before the kill (normally step 8; Ray may not have
    # registered the newest report when it noticed the dead worker, then it is step 4)
    assert res.metrics["resumed_from"] in (4, 8)

    # everything the run wrote is in the bucket: the run file, the fault marker (the kill did happen), the
    # two newest checkpoints (keep_checkpoints=2: Ray removed the older ones from the bucket), each with its
    # manifest; nothing was written under the test's local folder
    keys = bucket_keys(s3_env, bucket)
    print("bucket:", *keys, sep="\n  ")
    assert "train/ray-e2e/booster_run.json" in keys
    assert "train/.fault-injected-ray-e2e-step10" in keys
    ckpts = sorted({k.split("/")[2] for k in keys if re.match(r"train/ray-e2e/checkpoint_\d{8}/", k)})
    assert ckpts == ["checkpoint_00000012", "checkpoint_00000016"], keys
    for name in ckpts:
        assert {f"train/ray-e2e/{name}/{f}" for f in ("checkpoint.json", "model.safetensors", "model.json",
                                                        "state.pt", "train_config.json")} <= set(keys)
        assert verify_checkpoint(f"{run_dir}/{name}") is None  # sizes and sha256 match the manifest
    assert read_manifest(f"{run_dir}/checkpoint_00000016")["step"] == 16
    assert res.checkpoint_dir == f"{run_dir}/checkpoint_00000016"
    assert scan_checkpoints(run_dir).chosen == res.checkpoint_dir
    assert json.loads(storage.read_text(f"{run_dir}/booster_run.json"))["mlflow_run_id"] == res.mlflow_run_id
    # locally, only the stores and MLflow's own files (its database and artifact folder) are there
    assert {p.name for p in tmp_path.iterdir()} - {"synthetic", "real"} <= {"mlflow.db", "artifacts"}

    client = MlflowClient(mlflow_uri)
    run = client.get_run(res.mlflow_run_id)
    assert run.info.status == "FINISHED"
    assert run.data.tags[tracking.TAG_STAGE] == "train"
    assert run.data.tags[tracking.TAG_CONFIG_HASH] == cfg.config_hash()
    assert run.data.tags[tracking.TAG_MODEL] == "booster"
    assert run.data.tags[tracking.TAG_CHECKPOINT] == res.checkpoint_dir
    assert run.data.params["loss.beta"] == "1.0" and run.data.params["workers"] == "2"
    assert {d.dataset.name for d in run.inputs.dataset_inputs} == {"synthetic", "real"}
    arts = {f.path for f in client.list_artifacts(res.mlflow_run_id, "model")}
    assert arts == {"model/model.safetensors", "model/model.json"}
    logged = client.download_artifacts(res.mlflow_run_id, "model/model.safetensors", str(tmp_path / "dl"))
    with open(logged, "rb") as f:  # the logged weights are the bucket's final checkpoint, byte for byte
        assert f.read() == storage.read_bytes(f"{res.checkpoint_dir}/model.safetensors")
    model = client.get_logged_model(run.data.tags[tracking.TAG_LOGGED_MODEL])
    assert model.source_run_id == res.mlflow_run_id and str(model.status).endswith("READY")
    hist = sorted((m.step, m.value) for m in client.get_metric_history(res.mlflow_run_id, "loss/total"))
    by_step = dict(hist)  # steps after the checkpoint are logged twice (before the kill and after)
    first = (by_step[2] + by_step[4]) / 2
    last = (by_step[14] + by_step[16]) / 2
    assert last < 0.8 * first, hist
    assert {"loss/source/synthetic", "loss/source/real", "lr", "grad_norm", "samples_per_s"} <= set(run.data.metrics)

    # --resume of a copy of the run on local disk (Ray Train with a local storage_path): it continues from the
    # bucket run's newest checkpoint (step 16), not from the start, into the same MLflow run
    fs, path = storage.filesystem(run_dir)
    moved = tmp_path / "moved" / "ray-e2e"
    moved.mkdir(parents=True)
    pyarrow.fs.copy_files(path, str(moved), source_filesystem=fs, destination_filesystem=pyarrow.fs.LocalFileSystem())
    res2 = run_training(None, resume=str(moved), overrides=["steps=18"])
    assert res2.metrics["step"] == 18 and res2.metrics["resumed_from"] == 16
    assert res2.mlflow_run_id == res.mlflow_run_id
    assert res2.checkpoint_dir == str(moved / "checkpoint_00000018")
    assert scan_checkpoints(moved).step == 18
    assert client.get_run(res.mlflow_run_id).info.status == "FINISHED"
    assert bucket_keys(s3_env, bucket) == keys  # the bucket's run is left as it was
