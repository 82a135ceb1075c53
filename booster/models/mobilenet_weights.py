"""ImageNet MobileNetV2 weights for :class:`booster.models.mobilenetv2.MobileNetV2Features`, from a file in
torchvision's or timm's key layout, loaded strictly.

Both layouts hold the same network as ours (stem 32/2, then the stages of the MobileNetV2 paper's table);
ours stops after the 160-channel stage (stride 32), so the last 320-channel block, the 1×1 head conv to 1280 and
the classifier of an ImageNet file are the *unused head*: accepted and ignored (their names are returned).
Every other key must map onto ours and every key of ours must be given, with the same shape (a BatchNorm's
``num_batches_tracked`` counter excepted: older files lack it, and it only matters for a cumulative-average
momentum, which ours does not use; a missing one keeps the model's value).

Key maps (stage ``i`` = ``STAGES[i]``, block ``j`` within it; ``t`` its expansion):

* torchvision ``mobilenet_v2`` (``mobilenet_v2-b0353104.pth`` / ``-7ebf99e0.pth``): ``features.0.{0,1}`` = our
  ``stem.{0,1}``; ``features.k`` (k = 1 + the block's index over all stages) ``.conv``: for t = 1
  ``0.0, 0.1, 1, 2`` = dw conv, bn, project conv, bn; for t = 6 ``0.0, 0.1, 1.0, 1.1, 2, 3`` = expand conv, bn,
  dw conv, bn, project conv, bn. Unused head: ``features.17`` / ``features.18``, ``classifier``.
* timm ``mobilenetv2_100``: ``conv_stem``, ``bn1`` = stem; ``blocks.i.j``: for t = 1 ``conv_dw, bn1, conv_pw, bn2``;
  for t = 6 ``conv_pw, bn1, conv_dw, bn2, conv_pwl, bn3``. Unused head: ``blocks.6``, ``conv_head``, ``bn2``,
  ``classifier``.

Our block layout: ``stages.i.j.block.{n}.{0 conv, 1 bn}`` with n = the block's convs in order (expand if t > 1,
dw, project).
"""

from __future__ import annotations

import io
import os

import torch

from booster import storage
from booster.errors import ConfigError, DataError
from booster.models.mobilenetv2 import STAGES, MobileNetV2Features
from booster.models.state_dict import describe_mismatch

_BN = ("weight", "bias", "running_mean", "running_var", "num_batches_tracked")
LAYOUTS = ("torchvision", "timm")


#: per conv of a block, in our order n (expand if t > 1, dw, project): (torchvision conv, torchvision bn, timm conv,
#: timm bn), torchvision's names under ``features.k.conv.``, timm's under ``blocks.i.j.``
_BLOCK_NAMES = {
    1: [("0.0", "0.1", "conv_dw", "bn1"), ("1", "2", "conv_pw", "bn2")],
    6: [("0.0", "0.1", "conv_pw", "bn1"), ("1.0", "1.1", "conv_dw", "bn2"), ("2", "3", "conv_pwl", "bn3")],
}


def key_map(layout: str) -> dict[str, str]:
    """{file key: our key} for every parameter and buffer of the stem and the six stages (width 1.0)."""
    if layout not in LAYOUTS:
        raise ValueError(f"unknown MobileNetV2 layout {layout!r}; choose one of {LAYOUTS}")
    out: dict[str, str] = {}

    def put(src_conv: str, src_bn: str, dst: str) -> None:
        out[f"{src_conv}.weight"] = f"{dst}.0.weight"
        for b in _BN:
            out[f"{src_bn}.{b}"] = f"{dst}.1.{b}"

    if layout == "torchvision":
        put("features.0.0", "features.0.1", "stem")
    else:
        put("conv_stem", "bn1", "stem")
    k = 1
    for i, (t, _c, n, _s) in enumerate(STAGES):
        for j in range(n):
            for conv_i, (tv_conv, tv_bn, timm_conv, timm_bn) in enumerate(_BLOCK_NAMES[1 if t == 1 else 6]):
                dst = f"stages.{i}.{j}.block.{conv_i}"
                if layout == "torchvision":
                    put(f"features.{k}.conv.{tv_conv}", f"features.{k}.conv.{tv_bn}", dst)
                else:
                    put(f"blocks.{i}.{j}.{timm_conv}", f"blocks.{i}.{j}.{timm_bn}", dst)
            k += 1
    return out


def _unused_head(layout: str, key: str) -> bool:
    if layout == "torchvision":
        return key.startswith(("features.17.", "features.18.", "classifier."))
    return key.startswith(("blocks.6.", "conv_head.", "bn2.", "classifier."))


def detect_layout(state: dict[str, torch.Tensor]) -> str:
    if any(k.startswith("features.") for k in state):
        return "torchvision"
    if "conv_stem.weight" in state or any(k.startswith("blocks.") for k in state):
        return "timm"
    raise DataError("MobileNetV2 state dict is neither torchvision's (features.*) nor timm's (conv_stem, blocks.*) "
                    f"layout; first keys: {sorted(state)[:5]}")


def read_state_dict(source: str | os.PathLike) -> dict[str, torch.Tensor]:
    """The state dict in a weights file (a local path or a URI)."""
    path = storage.normalize(source)
    if not storage.exists(path) or storage.is_dir(path):
        raise DataError(f"MobileNetV2 weights not found: {path} (expected torchvision's mobilenet_v2-b0353104.pth, "
                        "timm's mobilenetv2_100 pytorch_model.bin / model.safetensors)")
    data = storage.read_bytes(path)
    if os.path.splitext(path)[1] == ".safetensors":
        from safetensors.torch import load

        return load(data)
    try:
        state = torch.load(io.BytesIO(data), map_location="cpu", weights_only=True)
    except Exception as err:  # noqa: BLE001 - report any unpickling problem as bad data
        raise DataError(f"{path}: not a readable torch state dict ({err})") from None
    if isinstance(state, dict) and isinstance(state.get("state_dict"), dict):
        state = state["state_dict"]
    if not isinstance(state, dict):
        raise DataError(f"{path}: not a state dict (a {type(state).__name__})")
    return state


def load_mobilenet_weights(model: MobileNetV2Features,
                           source: str | os.PathLike | dict[str, torch.Tensor]) -> list[str]:
    """Load an ImageNet MobileNetV2 (a path to ``.pth`` / ``.bin`` / ``.safetensors``, or a state dict) into
    ``model`` strictly; the layout (torchvision or timm) is recognised from the keys. Returns the ignored keys
    of the unused head. DataError naming the keys for anything missing, foreign or of the wrong shape;
    ConfigError for a width multiplier other than 1.0."""
    if model.width_mult != 1.0:
        raise ConfigError(f"MobileNetV2 weights need width_mult=1.0 (got {model.width_mult}); "
                          "drop mobilenet.weights or the multiplier")
    state = source if isinstance(source, dict) else read_state_dict(source)
    layout = detect_layout(state)
    names = key_map(layout)
    ignored = sorted(k for k in state if k not in names and _unused_head(layout, k))
    mapped = {names.get(k, f"<{layout}> {k}"): v for k, v in state.items() if k not in ignored}
    own = model.state_dict()
    for k in own:  # a BatchNorm's step counter is optional (files saved before torch 0.4.1 lack it); unused here
        if k.endswith(".num_batches_tracked") and k not in mapped:
            mapped[k] = own[k]
    diff = describe_mismatch(own, mapped, limit=5, source="file", sep="; ")
    if diff:
        raise DataError(f"MobileNetV2 weights do not match {layout}'s mobilenet v2 layout: {diff}")
    model.load_state_dict(mapped, strict=True)
    return ignored
