"""The paper's recipe where it lives: batch 8 over 4 GPU workers is 2 per GPU with synchronised BatchNorm;
a per-GPU batch of 1 with trained BatchNorm is refused."""

from __future__ import annotations

import pytest
import torch

from booster.models.registry import build_model
from booster.train.config import TrainConfig


def _cfg(**kw) -> TrainConfig:
    return TrainConfig(stores=[{"path": "/data/s"}], model={"name": "stereobase", "config": {"size": "tiny"}}, **kw)


def test_paper_defaults():
    c = _cfg()
    assert (c.weight_decay, c.grad_clip, c.batch_size, c.steps) == (0.05, 0.1, 8, 600_000)


def test_gpu_data_parallel_syncs_batchnorm_and_needs_two_samples_per_gpu():
    assert _cfg(use_gpu=True, workers=4).use_bn_sync and _cfg(use_gpu=True, workers=4).micro_batch == 2
    assert not _cfg(use_gpu=True, workers=1).use_bn_sync
    assert not _cfg(workers=2).use_bn_sync  # CPU workers: PyTorch syncs BatchNorm on GPUs only
    assert not _cfg(use_gpu=True, workers=4, sync_bn="off").use_bn_sync
    with pytest.raises(ValueError, match="1 sample per forward pass"):
        _cfg(use_gpu=True, workers=8)
    assert _cfg(use_gpu=True, workers=8, freeze_bn=True).micro_batch == 1  # frozen statistics: allowed
    with pytest.raises(ValueError, match="needs use_gpu"):
        _cfg(sync_bn="on")


def test_sync_conversion_keeps_parameter_names():
    model = build_model("stereobase", {"size": "tiny"})
    names = [n for n, _ in model.named_parameters()]
    synced = torch.nn.SyncBatchNorm.convert_sync_batchnorm(model)
    assert any(isinstance(m, torch.nn.SyncBatchNorm) for m in synced.modules())
    assert [n for n, _ in synced.named_parameters()] == names  # checkpoints stay loadable
