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
    assert enc(torch.randn(1, 3, 64, 96)).shape == (1, 32, 2, 3)  # the 1/32 grid of a 64x96 input
    # A constant image is the same constant at any size, whatever the resampling: the encoder's map must be
    # the model's own patch tokens (CLS and registers dropped) on the 28x42 = (2x14)x(3x14) image, in
    # row-major patch order.
    x = torch.full((1, 3, 64, 96), 0.3)
    seq = vit(pixel_values=torch.full((1, 3, 28, 42), 0.3)).last_hidden_state  # (1, 1 + R + 6, 32)
    assert seq.shape[1] == 1 + registers + 6
    patches = seq[0, 1 + registers:]  # (6, 32)
    tok = enc(x)[0]  # (32, 2, 3)
    for i in range(2):
        for j in range(3):
            torch.testing.assert_close(tok[:, i, j], patches[3 * i + j])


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
