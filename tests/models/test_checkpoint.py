"""safetensors + model.json round trips; architecture mismatches are reported by name."""

import json

import pytest
import torch

from booster.errors import DataError
from booster.models import build_model, load_checkpoint, save_checkpoint


@pytest.mark.parametrize("name", ["booster", "stereobase"])
def test_saved_model_reloads_to_identical_outputs(tmp_path, name):
    torch.manual_seed(0)
    model = build_model(name, {"size": "tiny"})
    model.train()  # move BatchNorm running stats away from their initial values
    with torch.no_grad():
        model(torch.rand(2, 3, 64, 64) * 255, torch.rand(2, 3, 64, 64) * 255, iters=1)
    model.eval()
    left, right = torch.rand(1, 3, 70, 90) * 255, torch.rand(1, 3, 70, 90) * 255
    with torch.no_grad():
        ref = model(left, right, iters=2, all_preds=True)
    save_checkpoint(model, tmp_path / "ck")
    meta = json.loads((tmp_path / "ck" / "model.json").read_text())
    assert meta["name"] == name and meta["config"]["size"] == "tiny"
    again = load_checkpoint(tmp_path / "ck")
    assert not again.training and again.config == model.config
    with torch.no_grad():
        out = again(left, right, iters=2, all_preds=True)
    for k in ("disp", "init_disp"):
        assert torch.equal(out[k], ref[k])


def test_mismatched_architecture_names_the_differences(tmp_path):
    model = build_model("stereobase", {"size": "tiny"})
    save_checkpoint(model, tmp_path / "ck")
    meta_path = tmp_path / "ck" / "model.json"
    meta = json.loads(meta_path.read_text())
    meta["config"]["refinement"]["hidden_dim"] = 24  # the weights were trained with 16
    meta_path.write_text(json.dumps(meta))
    with pytest.raises(DataError) as err:
        load_checkpoint(tmp_path / "ck")
    msg = str(err.value)
    assert "shape mismatches" in msg and "refinement.context_gates.0.weight" in msg
    assert "checkpoint (48, 16, 3, 3) vs model (72, 24, 3, 3)" in msg
    assert "modules that differ:" in msg and "refinement.update" in msg


def test_missing_and_unexpected_keys_are_listed(tmp_path):
    from safetensors.torch import load_file, save_file

    model = build_model("stereobase", {"size": "tiny"})
    save_checkpoint(model, tmp_path / "ck")
    f = tmp_path / "ck" / "model.safetensors"
    state = load_file(str(f))
    state.pop("refinement.classifier.weight")
    state["extra.weight"] = torch.zeros(2)
    save_file(state, str(f))
    with pytest.raises(DataError, match=r"missing in checkpoint \(1\): refinement.classifier.weight[\s\S]*"
                                        r"unexpected in checkpoint \(1\): extra.weight"):
        load_checkpoint(tmp_path / "ck")


def test_missing_files_are_reported(tmp_path):
    with pytest.raises(DataError, match="not found"):
        load_checkpoint(tmp_path / "none")
    (tmp_path / "half").mkdir()
    (tmp_path / "half" / "model.json").write_text("{}")
    with pytest.raises(DataError, match="missing model.safetensors"):
        load_checkpoint(tmp_path / "half")
