"""Model checkpoints: ``model.safetensors`` (the state dict) + ``model.json`` (name, config and what is
needed to rebuild the architecture offline, e.g. the DINOv2 transformers config)."""

from __future__ import annotations

import json
from pathlib import Path

import torch

from booster.errors import DataError
from booster.models.registry import build_model
from booster.models.state_dict import describe_mismatch

WEIGHTS = "model.safetensors"
META = "model.json"
FORMAT_VERSION = 1


def save_checkpoint(model, directory: str | Path) -> Path:
    """Write ``model.safetensors`` and ``model.json`` into ``directory`` (created); returns the dir."""
    from safetensors.torch import save_file

    d = Path(directory)
    d.mkdir(parents=True, exist_ok=True)
    state = {k: v.detach().cpu().contiguous() for k, v in model.state_dict().items()}
    save_file(state, str(d / WEIGHTS), metadata={"name": model.name})
    meta = {"format_version": FORMAT_VERSION, "name": model.name, "config": model.config.model_dump(mode="json"),
            **model.extra_state_json()}
    tmp = d / (META + ".tmp")
    tmp.write_text(json.dumps(meta, indent=2, sort_keys=True))
    tmp.replace(d / META)
    return d


def read_meta(directory: str | Path) -> dict:
    d = Path(directory)
    if not d.is_dir():
        raise DataError(f"checkpoint directory not found: {d} (expected a folder with {WEIGHTS} and {META})")
    for name in (WEIGHTS, META):
        if not (d / name).is_file():
            raise DataError(f"{d}: missing {name} (a checkpoint folder holds {WEIGHTS} and {META})")
    try:
        meta = json.loads((d / META).read_text())
    except json.JSONDecodeError as err:
        raise DataError(f"{d / META}: not valid JSON ({err})") from None
    if "name" not in meta or "config" not in meta:
        raise DataError(f"{d / META}: needs 'name' and 'config'")
    return meta


def load_weights_into(model, directory: str | Path, map_location: str | torch.device = "cpu") -> None:
    """Load a checkpoint's weights into ``model``; the keys and shapes must match exactly, else a
    :class:`DataError` naming what differs."""
    from safetensors.torch import load_file

    d = Path(directory)
    try:
        state = load_file(str(d / WEIGHTS), device=str(map_location))
    except Exception as err:  # noqa: BLE001 - SafetensorError, OSError: a damaged or non-safetensors file
        raise DataError(f"{d / WEIGHTS}: not a readable safetensors file ({type(err).__name__}: {err}); "
                        "weights are only ever read as safetensors") from None
    diff = describe_mismatch(model.state_dict(), state)
    if diff:
        raise DataError(f"checkpoint {d} does not fit the '{getattr(model, 'name', type(model).__name__)}' "
                        f"architecture built from its model.json:\n{diff}")
    model.load_state_dict(state, strict=True)


def load_checkpoint(directory: str | Path, map_location: str | torch.device = "cpu"):
    """Rebuild the model named in ``model.json`` and load ``model.safetensors`` into it (eval mode)."""
    meta = read_meta(directory)
    extra = {k: v for k, v in meta.items() if k not in ("name", "config", "format_version")}
    model = build_model(meta["name"], meta["config"], extra=extra, load_weights=False)
    load_weights_into(model, directory, map_location)
    return model.to(map_location).eval()
