"""Hand-written VGG19: torchvision state-dict layout (strict load), tap strides and widths."""

import pytest
import torch

from booster.errors import ConfigError, DataError
from booster.models.vgg19 import VGG19Features, load_vgg19_weights

CONV_INDICES = [0, 2, 5, 7, 10, 12, 14, 16, 19, 21, 23, 25, 28, 30, 32, 34]
WIDTHS = [64, 64, 128, 128, 256, 256, 256, 256, 512, 512, 512, 512, 512, 512, 512, 512]


def torchvision_layout_state_dict(seed: int = 0) -> dict[str, torch.Tensor]:
    """The key names and shapes of torchvision's vgg19-dcbb9e9d.pth, written out independently of the model.

    The three classifier matrices (the ImageNet head, 123M values) are zero-stride views so the file
    stays a few bytes for them; their shapes are exact.
    """
    g = torch.Generator().manual_seed(seed)
    sd, cin = {}, 3
    for idx, cout in zip(CONV_INDICES, WIDTHS):
        sd[f"features.{idx}.weight"] = torch.randn(cout, cin, 3, 3, generator=g) * 0.01
        sd[f"features.{idx}.bias"] = torch.randn(cout, generator=g)
        cin = cout
    for idx, (o, i) in zip((0, 3, 6), ((4096, 25088), (4096, 4096), (1000, 4096))):
        sd[f"classifier.{idx}.weight"] = torch.zeros(1).expand(o, i)
        sd[f"classifier.{idx}.bias"] = torch.zeros(1).expand(o)
    return sd


def test_state_dict_keys_are_torchvision_features():
    model = VGG19Features()
    expected = {f"features.{i}.{p}" for i in CONV_INDICES for p in ("weight", "bias")}
    assert set(model.state_dict()) == expected


def test_strict_load_from_a_pth_file(tmp_path):
    sd = torchvision_layout_state_dict()
    path = tmp_path / "vgg19-dcbb9e9d.pth"
    torch.save(sd, path)
    model = VGG19Features()
    ignored = load_vgg19_weights(model, path)
    assert ignored == sorted(k for k in sd if k.startswith("classifier."))
    for k, v in model.state_dict().items():
        assert torch.equal(v, sd[k]), k


def test_taps_have_vgg_strides_and_widths():
    model = VGG19Features()
    outs = model(torch.randn(1, 3, 64, 96))
    assert [tuple(o.shape[1:]) for o in outs] == [(256, 16, 24), (512, 8, 12), (512, 4, 6)]
    assert model.out_channels == [256, 512, 512]
    # the taps are post-ReLU (relu3_4, relu4_4, relu5_4)
    assert all((o >= 0).all() for o in outs)


def test_mismatched_state_dicts_are_named():
    sd = torchvision_layout_state_dict()
    sd["features.0.weight"] = torch.zeros(32, 3, 3, 3)
    del sd["features.34.bias"]
    with pytest.raises(DataError, match=r"features\.34\.bias.*features\.0\.weight"):
        load_vgg19_weights(VGG19Features(), sd)
    with pytest.raises(DataError, match="outside features"):
        load_vgg19_weights(VGG19Features(), {"fc.weight": torch.zeros(1)})
    with pytest.raises(ConfigError, match="width_mult"):
        load_vgg19_weights(VGG19Features(width_mult=0.5), torchvision_layout_state_dict())
