"""Evaluation test fixtures (Ray token auth is turned off for local test clusters in tests/conftest.py)."""

import pytest


@pytest.fixture(scope="session")
def tiny_checkpoint(tmp_path_factory):
    """A tiny random BooSTer model saved with save_checkpoint (built once per session)."""
    import torch

    from booster.models import build_model, save_checkpoint

    torch.manual_seed(0)
    model = build_model("booster", {"size": "tiny"})
    path = save_checkpoint(model, tmp_path_factory.mktemp("ckpt") / "tiny")
    return path, model
