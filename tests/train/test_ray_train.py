"""End to end on Ray Train: 2 CPU workers (gloo) train the tiny booster model on a procedural store,
the loss falls, rank 1 is killed mid-run (os._exit) and the run completes from its last checkpoint;
then --resume continues the finished run with more steps. MLflow gets params, datasets, metrics, model."""

from __future__ import annotations

from pathlib import Path

import pytest

from .helpers import make_store, tiny_config


@pytest.mark.ray
@pytest.mark.slow
@pytest.mark.timeout(400)
def test_ray_train_two_workers_fault_and_resume(ray_session, mlflow_uri, tmp_path):
    from mlflow import MlflowClient

    from booster import tracking
    from booster.train.driver import run_training

    a = make_store(tmp_path / "synthetic", n=16, seed0=0)
    b = make_store(tmp_path / "real", n=8, seed0=50, sparse=0.7, source="real")
    cfg = tiny_config(
        [{"path": str(a), "ratio": 3, "dssi": False}, {"path": str(b), "ratio": 1}], tmp_path / "runs",
        name="ray-e2e", workers=2, cpus_per_worker=1.0, batch_size=4, steps=16, checkpoint_every=4, lr=2e-3,
        augment={"crop_size": (64, 128), "spatial_prob": 0.0, "erase_prob": 0.0},
        fail_at_step=10, fail_rank=1, fail_mode="exit", max_failures=1, keep_checkpoints=2,
        mlflow={"tracking_uri": mlflow_uri, "experiment": "t-train", "log_every": 2},
    )
    res = run_training(cfg)
    assert res.metrics["step"] == 16
    # the restarted group began at a checkpoint before the kill (normally step 8; Ray may not have
    # registered the newest report when it noticed the dead worker, then it is step 4)
    assert res.metrics["resumed_from"] in (4, 8)
    assert (tmp_path / "runs" / ".fault-injected-ray-e2e-step10").exists()  # the kill did happen
    assert Path(res.checkpoint_dir, "model.safetensors").is_file()

    client = MlflowClient(mlflow_uri)
    run = client.get_run(res.mlflow_run_id)
    assert run.info.status == "FINISHED"
    assert run.data.tags[tracking.TAG_STAGE] == "train"
    assert run.data.tags[tracking.TAG_CONFIG_HASH] == cfg.config_hash()
    assert run.data.tags[tracking.TAG_MODEL] == "booster"
    assert run.data.params["loss.beta"] == "1.0" and run.data.params["workers"] == "2"
    assert {d.dataset.name for d in run.inputs.dataset_inputs} == {"synthetic", "real"}
    arts = {f.path for f in client.list_artifacts(res.mlflow_run_id, "model")}
    assert arts == {"model/model.safetensors", "model/model.json"}
    hist = sorted((m.step, m.value) for m in client.get_metric_history(res.mlflow_run_id, "loss/total"))
    by_step = dict(hist)  # steps after the checkpoint are logged twice (before the kill and after)
    first = (by_step[2] + by_step[4]) / 2
    last = (by_step[14] + by_step[16]) / 2
    assert last < 0.8 * first, hist
    assert {"loss/source/synthetic", "loss/source/real", "lr", "grad_norm", "samples_per_s"} <= set(run.data.metrics)

    # --resume: continue the finished run for 2 more steps, same MLflow run
    res2 = run_training(None, resume=res.run_dir, overrides=["steps=18"])
    assert res2.metrics["step"] == 18 and res2.metrics["resumed_from"] == 16
    assert res2.mlflow_run_id == res.mlflow_run_id
