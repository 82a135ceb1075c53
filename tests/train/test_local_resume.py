"""`booster train --local` cut off mid-run, then `--resume RUN_DIR --local`: same weights as an uninterrupted run."""

from __future__ import annotations

import json

import pytest
import torch
from safetensors.torch import load_file

from booster.cli import main
from booster.errors import UserError
from booster.train.local import latest_checkpoint, run_local

from .helpers import make_store, tiny_config

pytestmark = pytest.mark.timeout(300)


def test_cut_off_local_run_resumes_to_the_uninterrupted_result(tmp_path, capsys):
    store = make_store(tmp_path / "syn", n=6)
    stores = [{"path": str(store), "ratio": 1}]
    common = dict(steps=6, checkpoint_every=2, model={"name": "stereobase", "config": {"size": "tiny"}})
    ref = run_local(tiny_config(stores, tmp_path / "ref", name="r", **common))

    cut = tiny_config(stores, tmp_path / "cut", name="r", fail_at_step=5, fail_rank=0, fail_mode="raise",
                      **common)
    with pytest.raises(RuntimeError, match="injected failure at step 5"):
        run_local(cut)
    run_dir = tmp_path / "cut" / "r"
    assert latest_checkpoint(run_dir).name == "checkpoint_00000004"
    with pytest.raises(UserError, match="--resume"):  # starting it again by accident is refused
        run_local(cut)
    assert main(["train", "--resume", str(run_dir), "--local"]) == 0
    out = capsys.readouterr().out
    assert "resuming" in out and "checkpoint_00000004" in out
    assert latest_checkpoint(run_dir).name == "checkpoint_00000006"
    a = load_file(str(run_dir / "checkpoint_00000006" / "model.safetensors"))
    b = load_file(str(ref.checkpoint_dir) + "/model.safetensors")
    assert a.keys() == b.keys()
    for k in a:
        torch.testing.assert_close(a[k], b[k], rtol=0, atol=0, msg=k)
    assert json.loads((run_dir / "booster_run.json").read_text())["config"]["name"] == "r"


def test_resume_of_a_folder_that_is_not_a_run_is_one_line(tmp_path, capsys):
    assert main(["train", "--resume", str(tmp_path), "--local"]) == 2
    assert "not a training run directory" in capsys.readouterr().err


def test_a_cut_off_local_run_on_s3_resumes_from_the_bucket(s3_bucket, s3_env, tmp_path):
    """``output_dir=s3://...`` with the in-process trainer (``local: true``): the run file, the checkpoints
    (each with its manifest) and the fault marker are written to the bucket, and ``--resume s3://... --local``
    continues at the bucket's newest complete checkpoint, not from the start."""
    from tests.storage_fixtures import bucket_keys

    store = make_store(tmp_path / "syn", n=4)
    run_dir = f"{s3_bucket}/train/r"
    cut = tiny_config([{"path": str(store), "ratio": 1}], f"{s3_bucket}/train", name="r", steps=4,
                      checkpoint_every=2, keep_checkpoints=1, fail_at_step=3, fail_rank=0, fail_mode="raise",
                      model={"name": "stereobase", "config": {"size": "tiny"}})
    with pytest.raises(RuntimeError, match="injected failure at step 3"):
        run_local(cut)
    bucket = s3_bucket.removeprefix("s3://")
    keys = bucket_keys(s3_env, bucket)
    assert {"train/r/booster_run.json", "train/.fault-injected-r-step3", "train/r/checkpoint_00000002/checkpoint.json",
            "train/r/checkpoint_00000002/model.safetensors"} <= set(keys), keys
    assert latest_checkpoint(run_dir).chosen == f"{run_dir}/checkpoint_00000002"

    res = run_local(None, resume=run_dir)
    assert res.metrics["resumed_from"] == 2 and res.metrics["step"] == 4
    assert res.run_dir == run_dir and res.checkpoint_dir == f"{run_dir}/checkpoint_00000004"
    after = bucket_keys(s3_env, bucket)  # keep_checkpoints=1: step 2 was removed once step 4 was complete
    assert sorted({k.split("/")[2] for k in after if k.startswith("train/r/checkpoint_")}) == ["checkpoint_00000004"]
    assert latest_checkpoint(run_dir).chosen == res.checkpoint_dir  # complete: its manifest verifies
    assert sorted(p.name for p in tmp_path.iterdir()) == ["syn"]  # nothing written locally
