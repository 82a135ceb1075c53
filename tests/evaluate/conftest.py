"""Evaluation tests: Ray token auth off for the local test cluster.

The shared conftest points RAY_AUTH_TOKEN_PATH at a file that does not exist, and ray 2.61 then
refuses to start (AuthenticationError); a local test cluster needs no token (reported to the lead).
"""

import os

os.environ.setdefault("RAY_AUTH_MODE", "disabled")


import pytest


@pytest.fixture(scope="session")
def tiny_checkpoint(tmp_path_factory):
    """A tiny random BooSTer model saved with save_checkpoint (built once per session)."""
    torch = pytest.importorskip("torch")
    from booster.models import build_model, save_checkpoint

    torch.manual_seed(0)
    model = build_model("booster", {"size": "tiny"})
    path = save_checkpoint(model, tmp_path_factory.mktemp("ckpt") / "tiny")
    return path, model
