"""VGG19 feature pyramid, written by hand with torchvision's state-dict layout.

``features`` is an ``nn.Sequential`` whose indices match torchvision's ``vgg19().features``: the 16 convs
are at 0, 2, 5, 7, 10, 12, 14, 16, 19, 21, 23, 25, 28, 30, 32, 34, ReLUs follow each conv and max-pools
sit at 4, 9, 18, 27 (36 is dropped: nothing uses the 1/32 pool). So an ImageNet file in the
``vgg19-dcbb9e9d.pth`` format loads with ``strict=True`` into the features. Taps (after the ReLU):

    relu3_4 = index 17 -> stride 4,  256 ch
    relu4_4 = index 26 -> stride 8,  512 ch
    relu5_4 = index 35 -> stride 16, 512 ch

``width_mult`` scales every width (tests use 1/16); weights load only at 1.0.
"""

from __future__ import annotations

import io
import os

import torch
import torch.nn as nn

from booster import storage
from booster.errors import ConfigError, DataError
from booster.models.state_dict import describe_mismatch

# torchvision's configuration "E": numbers are conv widths, "M" a 2×2 max-pool.
VGG19_LAYOUT: list[int | str] = [64, 64, "M", 128, 128, "M", 256, 256, 256, 256, "M",
                                 512, 512, 512, 512, "M", 512, 512, 512, 512, "M"]
TAPS = {17: 4, 26: 8, 35: 16}  # features index (inclusive) -> stride
LAST_INDEX = 35


class VGG19Features(nn.Module):
    """Image (B,3,H,W), ImageNet-normalised -> [(B,C4,H/4,W/4), (B,C8,H/8,W/8), (B,C16,H/16,W/16)]."""

    def __init__(self, width_mult: float = 1.0):
        super().__init__()
        self.width_mult = width_mult
        layers: list[nn.Module] = []
        cin = 3
        for item in VGG19_LAYOUT:
            if item == "M":
                layers.append(nn.MaxPool2d(2, 2))
            else:
                cout = max(1, int(round(int(item) * width_mult)))
                layers += [nn.Conv2d(cin, cout, 3, padding=1), nn.ReLU(inplace=True)]
                cin = cout
        self.features = nn.Sequential(*layers[: LAST_INDEX + 1])
        self.out_channels = [self.features[i - 1].out_channels for i in TAPS]  # conv before each tap ReLU

    def forward(self, x: torch.Tensor) -> list[torch.Tensor]:
        outs = []
        for i, layer in enumerate(self.features):
            x = layer(x)
            if i in TAPS:
                outs.append(x)
        return outs


def load_vgg19_weights(model: VGG19Features, source: str | os.PathLike | dict[str, torch.Tensor]) -> list[str]:
    """Load a torchvision VGG19 state dict (path to ``.pth``/``.safetensors`` or a dict) into ``model``.

    The ``features.*`` part must match exactly (``strict=True``: every conv weight and bias, with
    torchvision's shapes). ``classifier.*`` keys (the ImageNet head, unused here) are accepted and
    ignored; their names are returned. Any other key is an error.
    """
    if model.width_mult != 1.0:
        raise ConfigError(f"VGG19 weights need width_mult=1.0 (got {model.width_mult}); "
                          "drop vgg.weights or the multiplier")
    if isinstance(source, dict):
        state = source
    else:
        path = storage.normalize(source)  # a local path or a URI
        if not storage.exists(path) or storage.is_dir(path):
            raise DataError(f"VGG19 weights not found: {path} "
                            "(expected torchvision's vgg19-dcbb9e9d.pth or a .safetensors)")
        data = storage.read_bytes(path)
        if os.path.splitext(path)[1] == ".safetensors":
            from safetensors.torch import load

            state = load(data)
        else:
            try:
                state = torch.load(io.BytesIO(data), map_location="cpu", weights_only=True)
            except Exception as err:  # noqa: BLE001 - report any unpickling problem as bad data
                raise DataError(f"{path}: not a readable torch state dict ({err})") from None
    ignored = sorted(k for k in state if k.startswith("classifier."))
    other = sorted(k for k in state if not k.startswith(("classifier.", "features.")))
    if other:
        raise DataError(f"VGG19 state dict has keys outside features.*/classifier.*: {other[:5]}"
                        f"{' ...' if len(other) > 5 else ''} (is this a torchvision vgg19 file?)")
    features = {k: v for k, v in state.items() if k.startswith("features.")}
    diff = describe_mismatch(model.state_dict(), features, limit=5, source="file", sep="; ")
    if diff:
        raise DataError(f"VGG19 weights do not match torchvision's vgg19 layout: {diff}")
    model.load_state_dict(features, strict=True)
    return ignored
