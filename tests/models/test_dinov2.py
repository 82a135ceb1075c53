"""DINOv2 through the user path: a tiny random transformers model saved with save_pretrained and loaded
by directory name, as a user would pass facebook/dinov2-small."""

import pytest
import torch

from booster.errors import ConfigError
from booster.models import build_model, load_checkpoint, save_checkpoint
from booster.models.config import DinoConfig
from booster.models.dinov2 import DinoV2Encoder

TINY = dict(hidden_size=32, num_hidden_layers=2, num_attention_heads=2, mlp_ratio=2, patch_size=14, image_size=56)


def _save_tiny(tmp_path, registers=0):
    from transformers import Dinov2Config, Dinov2Model, Dinov2WithRegistersConfig, Dinov2WithRegistersModel

    torch.manual_seed(0)
    if registers:
        vit = Dinov2WithRegistersModel(Dinov2WithRegistersConfig(num_register_tokens=registers, **TINY))
    else:
        vit = Dinov2Model(Dinov2Config(**TINY))
    d = tmp_path / ("dino-reg" if registers else "dino")
    vit.save_pretrained(d)
    return d, vit.eval()


@pytest.mark.parametrize("registers", [0, 4])
def test_saved_model_loads_through_from_pretrained(tmp_path, registers):
    d, vit = _save_tiny(tmp_path, registers)
    enc = DinoV2Encoder(DinoConfig(path=str(d)))
    for k, v in vit.state_dict().items():
        assert torch.equal(enc.vit.state_dict()[k], v), k
    x = torch.randn(1, 3, 64, 96)
    tok = enc(x)
    assert tok.shape == (1, 32, 2, 3)
    # the map is the model's patch tokens (registers and CLS dropped) on the 14/32-resized image
    small = torch.nn.functional.interpolate(x, size=(28, 42), mode="bilinear", align_corners=False, antialias=True)
    ref = vit(pixel_values=small).last_hidden_state[:, 1 + registers:]
    torch.testing.assert_close(tok, ref.transpose(1, 2).reshape(1, 32, 2, 3))


def test_backbone_kind_loads_the_same_weights(tmp_path):
    d, vit = _save_tiny(tmp_path)
    model_map = DinoV2Encoder(DinoConfig(path=str(d)))(torch.ones(1, 3, 64, 64))
    back = DinoV2Encoder(DinoConfig(path=str(d), kind="backbone"))
    assert type(back.vit).__name__ == "Dinov2Backbone"
    torch.testing.assert_close(back(torch.ones(1, 3, 64, 64)), model_map)  # both: last layer after layernorm


def test_missing_path_is_a_config_error(tmp_path):
    with pytest.raises(ConfigError, match="cannot load DINOv2"):
        DinoV2Encoder(DinoConfig(path=str(tmp_path / "nope")))


def test_booster_with_pretrained_dino_checkpoints_without_the_path(tmp_path):
    d, vit = _save_tiny(tmp_path)
    model = build_model("booster", {"size": "tiny", "hybrid": {"dino": {"path": str(d)}}}).eval()
    assert torch.equal(model.encoder.dino.vit.embeddings.patch_embeddings.projection.weight,
                       vit.embeddings.patch_embeddings.projection.weight)
    left, right = torch.rand(1, 3, 64, 96) * 255, torch.rand(1, 3, 64, 96) * 255
    with torch.no_grad():
        ref = model(left, right, iters=2)["disp"]
    save_checkpoint(model, tmp_path / "ckpt")
    for f in d.iterdir():  # the DINOv2 folder is gone: the checkpoint must be self-contained
        f.unlink()
    d.rmdir()
    again = load_checkpoint(tmp_path / "ckpt")
    with torch.no_grad():
        assert torch.equal(again(left, right, iters=2)["disp"], ref)
