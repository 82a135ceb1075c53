"""How two state dicts differ, said so that a person can act on it (checkpoints, pretrained weights files)."""

from __future__ import annotations

import torch


def describe_mismatch(model_state: dict[str, torch.Tensor], file_state: dict[str, torch.Tensor], limit: int = 8,
                      source: str = "checkpoint", sep: str = "\n") -> str:
    """'' if the two state dicts have the same keys and shapes, else the differences: the modules that differ,
    then the keys missing in / unexpected in ``source`` and the shape mismatches, joined by ``sep``."""
    missing = sorted(set(model_state) - set(file_state))
    unexpected = sorted(set(file_state) - set(model_state))
    shapes = [f"{k}: {source} {tuple(file_state[k].shape)} vs model {tuple(model_state[k].shape)}"
              for k in sorted(set(model_state) & set(file_state)) if file_state[k].shape != model_state[k].shape]
    parts = []
    touched = sorted({".".join(k.split(":")[0].split(".")[:2]) for k in missing + unexpected + shapes})
    if touched:
        parts.append(f"modules that differ: {', '.join(touched)}")
    for label, items in ((f"missing in {source}", missing), (f"unexpected in {source}", unexpected),
                         ("shape mismatches", shapes)):
        if items:
            more = f" (+{len(items) - limit} more)" if len(items) > limit else ""
            parts.append(f"{label} ({len(items)}): " + "; ".join(items[:limit]) + more)
    return sep.join(parts)
