"""Model checkpoints: ``model.safetensors`` (the state dict) + ``model.json`` (name, config and what is
needed to rebuild the architecture offline, e.g. the DINOv2 transformers config). The folder is a local path or a
URI (``s3://``, ``gs://``): both files go through :mod:`booster.storage`, each written whole or not at all."""

from __future__ import annotations

import json
import os

import torch

from booster import storage
from booster.errors import DataError
from booster.models.registry import build_model
from booster.models.state_dict import describe_mismatch

WEIGHTS = "model.safetensors"
META = "model.json"
FORMAT_VERSION = 1


def save_checkpoint(model, directory: str | os.PathLike) -> os.PathLike | str:
    """Write ``model.safetensors`` and ``model.json`` into ``directory`` (created); returns the dir (a local Path,
    or the URI)."""
    from safetensors.torch import save

    d = storage.normalize(directory)
    storage.makedirs(d)
    state = {k: v.detach().cpu().contiguous() for k, v in model.state_dict().items()}
    storage.write_bytes(storage.join(d, WEIGHTS), save(state, metadata={"name": model.name}))
    meta = {"format_version": FORMAT_VERSION, "name": model.name, "config": model.config.model_dump(mode="json"),
            **model.extra_state_json()}
    storage.write_text(storage.join(d, META), json.dumps(meta, indent=2, sort_keys=True))
    return storage.local_or_uri(d)


def read_meta(directory: str | os.PathLike) -> dict:
    d = storage.normalize(directory)
    if not storage.is_dir(d):
        raise DataError(f"checkpoint directory not found: {d} (expected a folder with {WEIGHTS} and {META})")
    for name in (WEIGHTS, META):
        f = storage.join(d, name)
        if not storage.exists(f) or storage.is_dir(f):
            raise DataError(f"{d}: missing {name} (a checkpoint folder holds {WEIGHTS} and {META})")
    meta_file = storage.join(d, META)
    try:
        meta = json.loads(storage.read_text(meta_file))
    except json.JSONDecodeError as err:
        raise DataError(f"{meta_file}: not valid JSON ({err})") from None
    if "name" not in meta or "config" not in meta:
        raise DataError(f"{meta_file}: needs 'name' and 'config'")
    return meta


def load_weights_into(model, directory: str | os.PathLike, map_location: str | torch.device = "cpu") -> None:
    """Load a checkpoint's weights into ``model``; the keys and shapes must match exactly, else a
    :class:`DataError` naming what differs."""
    from safetensors.torch import load

    d = storage.normalize(directory)
    weights = storage.join(d, WEIGHTS)
    try:
        state = load(storage.read_bytes(weights))
    except Exception as err:  # noqa: BLE001 - SafetensorError, StorageError: a damaged or non-safetensors file
        raise DataError(f"{weights}: not a readable safetensors file ({type(err).__name__}: {err}); "
                        "weights are only ever read as safetensors") from None
    if str(map_location) != "cpu":
        state = {k: v.to(map_location) for k, v in state.items()}
    diff = describe_mismatch(model.state_dict(), state)
    if diff:
        raise DataError(f"checkpoint {d} does not fit the '{getattr(model, 'name', type(model).__name__)}' "
                        f"architecture built from its model.json:\n{diff}")
    model.load_state_dict(state, strict=True)


def load_checkpoint(directory: str | os.PathLike, map_location: str | torch.device = "cpu"):
    """Rebuild the model named in ``model.json`` and load ``model.safetensors`` into it (eval mode)."""
    meta = read_meta(directory)
    extra = {k: v for k, v in meta.items() if k not in ("name", "config", "format_version")}
    model = build_model(meta["name"], meta["config"], extra=extra, load_weights=False)
    load_weights_into(model, directory, map_location)
    return model.to(map_location).eval()
