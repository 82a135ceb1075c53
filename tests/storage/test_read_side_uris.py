"""The read side on object storage (issue 29): PFM, PLY, calibration, checkpoints, weights and an evaluation's
outputs go through booster.storage, so an ``s3://`` location (the moto server) gives the same bytes as a local
folder; ``find_pairs`` finds the same pairs (and warnings) in a bucket as in the local folder. Images and dataset
roots on object storage: ``tests/data/test_sources_s3.py``; single-view generation inputs:
``tests/generate/test_inputs_s3.py``."""

from __future__ import annotations

import json

import numpy as np
import pytest

from booster import storage
from tests.evaluate.helpers import MEMORY_PROTOCOL, three_samples
from tests.storage_fixtures import bucket_keys

CALIB = "cam0=[1000 0 320; 0 1000 240; 0 0 1]\ncam1=[1000 0 330; 0 1000 240; 0 0 1]\ndoffs=10\nbaseline=120\n"


@pytest.mark.timeout(60)
def test_pfm_ply_and_calibration_on_s3_are_the_local_bytes(s3_bucket, tmp_path):
    from booster.io import encode_pfm, read_pfm, write_pfm
    from booster.io.calibration import read_calibration
    from booster.io.pointcloud import write_ply

    arr = np.arange(12, dtype=np.float32).reshape(3, 4) / 4  # exact in float32
    uri = f"{s3_bucket}/io/d.pfm"
    assert write_pfm(uri, arr) == uri  # a remote writer hands back the URI
    assert storage.read_bytes(uri) == encode_pfm(arr) == write_pfm(tmp_path / "d.pfm", arr).read_bytes()
    np.testing.assert_array_equal(read_pfm(uri), arr)

    pts, cols = np.array([[0, 1, 2], [3, 4, 5]], np.float32), np.array([[1, 2, 3], [4, 5, 6]], np.uint8)
    write_ply(f"{s3_bucket}/io/c.ply", pts, cols)
    assert storage.read_bytes(f"{s3_bucket}/io/c.ply") == write_ply(tmp_path / "c.ply", pts, cols).read_bytes()

    storage.write_text(f"{s3_bucket}/io/calib.txt", CALIB)
    c = read_calibration(f"{s3_bucket}/io/calib.txt")
    assert (c.fx, c.cx, c.baseline, c.doffs) == (1000.0, 320.0, 0.12, 10.0)  # baseline given in mm


@pytest.mark.timeout(60)
def test_a_checkpoint_on_s3_has_the_local_bytes_and_loads_the_same_weights(s3_bucket, tmp_path):
    import torch
    from safetensors.torch import save_file

    from booster.evaluate.predictors import CheckpointPredictor
    from booster.models import build_model, load_checkpoint, save_checkpoint

    torch.manual_seed(0)
    model = build_model("stereobase", {"size": "tiny"})  # no transformers import: built in a fraction of a second
    local = save_checkpoint(model, tmp_path / "ck")
    uri = save_checkpoint(model, f"{s3_bucket}/runs/ck")
    assert uri == f"{s3_bucket}/runs/ck" and local == tmp_path / "ck"
    # the file safetensors' own writer makes, byte for byte, in both places
    state = {k: v.detach().cpu().contiguous() for k, v in model.state_dict().items()}
    save_file(state, str(tmp_path / "reference.safetensors"), metadata={"name": model.name})
    reference = (tmp_path / "reference.safetensors").read_bytes()
    assert storage.read_bytes(f"{uri}/model.safetensors") == (local / "model.safetensors").read_bytes() == reference
    assert storage.read_text(f"{uri}/model.json") == (local / "model.json").read_text()

    back = load_checkpoint(uri).state_dict()
    assert back.keys() == state.keys() and all(torch.equal(back[k], v) for k, v in state.items())
    remote_pred, local_pred = CheckpointPredictor(uri), CheckpointPredictor(local)
    assert remote_pred.identity() == local_pred.identity() and remote_pred.name == local_pred.name


@pytest.mark.timeout(60)
def test_evaluation_outputs_on_s3_equal_the_local_ones(s3_bucket, s3_env, tmp_path):
    import pandas as pd

    from booster.evaluate.config import EvalConfig
    from booster.evaluate.datasets import InMemoryLoader
    from booster.evaluate.predictors import OraclePredictor
    from booster.evaluate.report import write_reports
    from booster.evaluate.runner import evaluate_model

    cfg = EvalConfig(local=True, mlflow=False, figures=True)
    pred = OraclePredictor(outlier_box=(0, 8, 0, 16))
    runs = {where: evaluate_model(pred, MEMORY_PROTOCOL, cfg, loader=InMemoryLoader(three_samples()), out_dir=out)
            for where, out in (("local", tmp_path), ("s3", f"{s3_bucket}/eval"))}
    assert runs["s3"].out_dir == f"{s3_bucket}/eval/memory/oracle"
    assert sorted(storage.basename(f) for f in runs["s3"].figures) == ["error_hist.png", "grid.png"]
    bucket = s3_bucket.removeprefix("s3://")
    names = ["error_hist.png", "grid.png", "per_image.csv", "per_image.parquet", "pred/pair-00.npy",
             "pred/pair-01.npy", "pred/pair-02.npy", "protocol.json", "summary.json"]
    assert bucket_keys(s3_env, bucket) == [f"eval/memory/oracle/{n}" for n in names]
    for name in ("pred/pair-00.npy", "pred/pair-01.npy", "protocol.json", "grid.png", "error_hist.png"):
        assert storage.read_bytes(f"{s3_bucket}/eval/memory/oracle/{name}") == \
            (tmp_path / "memory" / "oracle" / name).read_bytes(), name
    timing = ["time_s", "load_s"]
    remote = pd.read_parquet(storage.open_input(f"{s3_bucket}/eval/memory/oracle/per_image.parquet"))
    pd.testing.assert_frame_equal(remote.drop(columns=timing),
                                  pd.read_parquet(tmp_path / "memory" / "oracle" / "per_image.parquet")
                                  .drop(columns=timing))
    summary = json.loads(storage.read_text(f"{s3_bucket}/eval/memory/oracle/summary.json"))
    assert summary["summary"]["pooled"]["epe"] == runs["local"].summary["pooled"]["epe"]

    written = write_reports([runs["s3"]], f"{s3_bucket}/report")
    assert written == [f"{s3_bucket}/report/summary.md", f"{s3_bucket}/report/summary.csv"]
    assert "| oracle |" in storage.read_text(written[0])


#: a tree of every layout find_pairs detects, unpaired and ambiguous files included (listing reads no pixels)
PAIR_FILES = ["L/a.png", "L/b.png", "L/only_left.png", "R/a.png", "R/b.jpg", "R/b.png", "kitti/image_2/000000_10.png",
              "kitti/image_2/000000_11.png", "kitti/image_3/000000_10.png", "scenes/Motorcycle/im0.png",
              "scenes/Motorcycle/im1.png", "scenes/Motorcycle/calib.txt", "scenes/broken/im0.png",
              "suffix/x_left.png", "suffix/x_right.png", "suffix/y_L.jpg", "suffix/readme.png"]


def test_find_pairs_in_a_bucket_finds_the_local_pairs_and_warnings(s3_bucket, s3_env, tmp_path):
    from booster.errors import UserError
    from booster.io.pairs import find_pairs

    for rel in PAIR_FILES:
        (tmp_path / rel).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / rel).write_bytes(b"")
        storage.write_bytes(f"{s3_bucket}/pairs/{rel}", b"")
    local, uri = str(tmp_path), f"{s3_bucket}/pairs"
    calls = [("L", "R"), ("kitti",), ("scenes",), ("scenes/Motorcycle",), ("suffix",), ("L/a.png", "R/a.png")]
    for args in calls:
        here = find_pairs(*(f"{local}/{a}" for a in args))
        there = find_pairs(*(f"{uri}/{a}" for a in args))
        assert there.layout == here.layout and there.pairs and len(there.pairs) == len(here.pairs), args
        for a, b in zip(here.pairs, there.pairs):
            assert b.name == a.name and (str(b.left), str(b.right)) == (str(a.left).replace(local, uri),
                                                                       str(a.right).replace(local, uri)), args
        assert there.warnings == [w.replace(local, uri) for w in here.warnings], args
    assert [p.name for p in find_pairs(f"{uri}/scenes").pairs] == ["Motorcycle"]
    for args, msg in (((f"{uri}/nowhere",), f"not found: {uri}/nowhere"),
                      ((f"{uri}/L", f"{uri}/R/a.png"), "LEFT and RIGHT must both be files or both be folders")):
        with pytest.raises(UserError) as err:
            find_pairs(*args)
        assert "\n" not in str(err.value) and str(err.value).startswith(msg), str(err.value)
    assert bucket_keys(s3_env, s3_bucket.removeprefix("s3://")) == sorted(f"pairs/{r}" for r in PAIR_FILES)
