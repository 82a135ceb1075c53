"""Training checkpoints: a directory that a later run (or a restarted worker group) resumes from.

Layout::

    <dir>/model.safetensors   weights (booster.models.save_checkpoint)
    <dir>/model.json          model name + config (ditto)
    <dir>/state.pt            optimizer, scheduler, sampler position, RNG states, step, MLflow run id
    <dir>/train_config.json   the TrainConfig (canonical JSON)

``state.pt`` holds only tensors, numbers, strings, lists and dicts, and is read with
``torch.load(weights_only=True)``: loading a checkpoint never unpickles arbitrary objects.
RNG states are converted to tensors / plain lists for that reason (numpy's state is an ndarray).
"""

from __future__ import annotations

import json
import os
import random
import shutil
from pathlib import Path
from typing import Any

import numpy as np
import torch

from booster.errors import DataError

STATE_FILE = "state.pt"
CONFIG_FILE = "train_config.json"
FORMAT_VERSION = 1


# ------------------------------------------------------------------------------------- RNG state
def capture_rng_state() -> dict[str, Any]:
    """torch (CPU + CUDA), numpy global and python ``random`` states as weights_only-safe values."""
    kind, keys, pos, has_gauss, cached = np.random.get_state()
    py_version, py_state, py_gauss = random.getstate()
    state = {
        "torch": torch.get_rng_state(),
        "numpy": {"kind": kind, "keys": torch.from_numpy(keys.astype(np.int64)), "pos": int(pos),
                  "has_gauss": int(has_gauss), "cached_gaussian": float(cached)},
        "python": {"version": int(py_version), "state": list(py_state),
                   "gauss": None if py_gauss is None else float(py_gauss)},
    }
    if torch.cuda.is_available():
        state["cuda"] = torch.cuda.get_rng_state_all()
    return state


def restore_rng_state(state: dict[str, Any]) -> None:
    torch.set_rng_state(state["torch"])
    n = state["numpy"]
    np.random.set_state((n["kind"], n["keys"].numpy().astype(np.uint32), n["pos"], n["has_gauss"],
                         n["cached_gaussian"]))
    p = state["python"]
    random.setstate((p["version"], tuple(p["state"]), p["gauss"]))
    if "cuda" in state and torch.cuda.is_available():
        torch.cuda.set_rng_state_all(state["cuda"])


# ------------------------------------------------------------------------------------ save / load
def save_training_checkpoint(
    directory: str | Path,
    model: torch.nn.Module,
    optimizer: torch.optim.Optimizer,
    scheduler: Any,
    step: int,
    sampler_state: dict[str, int],
    config_json: str,
    extra: dict[str, Any] | None = None,
) -> Path:
    """Write a complete checkpoint to ``directory`` (via a temp dir renamed into place)."""
    from booster.models import save_checkpoint

    directory = Path(directory)
    tmp = directory.with_name(directory.name + ".tmp")
    if tmp.exists():
        shutil.rmtree(tmp)
    tmp.mkdir(parents=True)
    save_checkpoint(_unwrap(model), tmp)
    state = {
        "format_version": FORMAT_VERSION,
        "step": int(step),
        "optimizer": optimizer.state_dict(),
        "scheduler": scheduler.state_dict(),
        "sampler": dict(sampler_state),
        "rng": capture_rng_state(),
        "extra": extra or {},
    }
    torch.save(state, tmp / STATE_FILE)
    (tmp / CONFIG_FILE).write_text(config_json)
    if directory.exists():
        shutil.rmtree(directory)
    os.replace(tmp, directory)
    return directory


def read_state(directory: str | Path) -> dict[str, Any]:
    """``state.pt`` of a checkpoint, loaded with ``weights_only=True``."""
    path = Path(directory) / STATE_FILE
    if not path.is_file():
        raise DataError(f"{directory}: not a training checkpoint (no {STATE_FILE}); pass a checkpoint directory")
    try:
        state = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as err:  # noqa: BLE001 - UnpicklingError for anything beyond tensors and plain containers
        first = str(err).strip().splitlines()[0] if str(err).strip() else ""
        raise DataError(f"{path}: refused to load training state ({type(err).__name__}: {first[:160]}); "
                        "state files may hold only tensors and plain Python data") from None
    found = state.get("format_version") if isinstance(state, dict) else type(state).__name__
    if found != FORMAT_VERSION:
        raise DataError(f"{path}: checkpoint format {found} != {FORMAT_VERSION}")
    return state


def load_training_checkpoint(
    directory: str | Path,
    model: torch.nn.Module,
    optimizer: torch.optim.Optimizer | None = None,
    scheduler: Any = None,
    restore_rng: bool = True,
) -> dict[str, Any]:
    """Load weights (strict) into ``model`` and, if given, optimizer/scheduler state; restore RNGs.

    Returns the state dict (``step``, ``sampler``, ``extra``, ...).
    """
    from booster.models.checkpoint import load_weights_into

    directory = Path(directory)
    state = read_state(directory)
    load_weights_into(_unwrap(model), directory, map_location="cpu")
    if optimizer is not None:
        optimizer.load_state_dict(state["optimizer"])
    if scheduler is not None:
        sched = dict(state["scheduler"])
        if "total_steps" in sched and sched["total_steps"] != getattr(scheduler, "total_steps", sched["total_steps"]):
            # resumed with a different number of steps: keep the position, use the new schedule's shape
            sched.pop("total_steps")
            sched.pop("_schedule_phases", None)
        scheduler.load_state_dict(sched)
    if restore_rng:
        restore_rng_state(state["rng"])
    return state


def read_config_json(directory: str | Path) -> dict[str, Any]:
    return json.loads((Path(directory) / CONFIG_FILE).read_text())


def _unwrap(model: torch.nn.Module) -> torch.nn.Module:
    return getattr(model, "module", model)
