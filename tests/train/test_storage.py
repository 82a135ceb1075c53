"""Training storage: local paths and pyarrow.fs URIs (file:// here; s3:// and gs:// take the same path)."""

from __future__ import annotations

import json

import pytest

from booster.errors import UserError
from booster.train import storage
from booster.train.config import TrainConfig
from booster.train.driver import RUN_FILE, _read_run_file, create_run, reopen_run


def test_paths_and_uris(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert storage.storage_root("runs/train") == str(tmp_path / "runs" / "train")
    assert storage.storage_root("s3://bucket/booster/") == "s3://bucket/booster"
    assert storage.join("gs://b/p", "run-1") == "gs://b/p/run-1"
    assert storage.split("s3://bucket/booster/run-1") == ("s3://bucket/booster", "run-1")
    assert storage.split(str(tmp_path / "x" / "run")) == (str(tmp_path / "x"), "run")


@pytest.mark.parametrize("as_uri", [False, True])
def test_run_file_round_trips_through_the_storage(tmp_path, as_uri):
    root = (tmp_path / "store").as_uri() if as_uri else str(tmp_path / "store")
    cfg = TrainConfig(output_dir=root, name="run-a", mlflow={"enabled": False}, stores=[{"path": str(tmp_path)}],
                      model={"config": {"size": "tiny"}})
    run_dir = storage.join(storage.storage_root(root), "run-a")
    create_run(cfg, run_dir, None, resume_hint="--resume X")
    assert (tmp_path / "store" / "run-a" / RUN_FILE).is_file()  # really written where the URI points
    assert json.loads((tmp_path / "store" / "run-a" / RUN_FILE).read_text())["config"]["name"] == "run-a"
    assert _read_run_file(run_dir)["config"]["output_dir"] == root
    again, run_id, uri = reopen_run(run_dir, ["steps=7"])
    assert again.name == "run-a" and again.steps == 7 and again.output_dir == storage.storage_root(root)
    with pytest.raises(UserError, match="already exists"):
        create_run(cfg, run_dir, None, resume_hint="--resume X")
    with pytest.raises(UserError, match="not a training run directory"):
        _read_run_file(storage.join(storage.storage_root(root), "nope"))


def test_multi_day_default_survives_more_than_one_failure():
    assert TrainConfig.model_fields["max_failures"].default >= 5
    assert TrainConfig(max_failures=-1, stores=[{"path": "/x"}], model={"config": {"size": "tiny"}}).max_failures == -1
