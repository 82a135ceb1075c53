"""IGEV-Stereo (model ``igev``): shapes and gradients at tiny size, the full model's parameter count against the
paper's, IGEV's own pieces (unscaled all-pairs correlation, separate context heads, its loss), learning on
procedural scenes with StereoBase's bound, and ONNX export with onnxruntime parity."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from booster.losses import resolve_supervision
from booster.models import build_model
from booster.models.geometry import GeometryLookup
from booster.train.config import LossConfig, TrainConfig

#: IGEV-Stereo, Xu et al. CVPR 2023, Table 1 ("Full model", MobileNetV2 100 backbone, GEV at 1/4): 12.60 M
PAPER_PARAMS = 12.60e6


def _pair(b, h, w, seed=0):
    g = torch.Generator().manual_seed(seed)
    return torch.rand(b, 3, h, w, generator=g) * 255, torch.rand(b, 3, h, w, generator=g) * 255


def test_forward_backward_tiny():
    torch.manual_seed(0)
    model = build_model("igev", {"size": "tiny"}).train()
    out = model(*_pair(2, 70, 101), iters=3)
    assert out["disp"].shape == out["init_disp"].shape == (2, 1, 70, 101)
    assert len(out["disp_preds"]) == 3 and torch.equal(out["disp"], out["disp_preds"][-1])
    assert out["init_logits"].shape == (2, model.config.refinement.max_disp // 4, 70 // 4, 101 // 4)
    assert out["init_disp"].min() >= 0 and out["init_disp"].max() <= model.config.refinement.max_disp
    loss = out["init_disp"].mean() + sum(p.mean() for p in out["disp_preds"])
    loss.backward()
    missing = [n for n, p in model.named_parameters() if p.requires_grad and (p.grad is None or not p.grad.any())]
    assert not missing, missing
    with torch.no_grad():
        assert len(model.eval()(*_pair(1, 64, 96))["disp_preds"]) == 1


def test_full_parameter_count_is_the_papers():
    model = build_model("igev", {"size": "full"}, load_weights=False)
    n = sum(p.numel() for p in model.parameters())
    assert abs(n - PAPER_PARAMS) <= 0.05 * PAPER_PARAMS, n
    cfg = model.config.refinement
    assert (cfg.num_groups, cfg.concat_channels, cfg.max_disp, cfg.hidden_dim, cfg.train_iters) == (8, 0, 192, 128, 22)


def test_igev_correlation_is_unscaled_and_the_context_heads_are_separate():
    g = torch.Generator().manual_seed(0)
    left, right = torch.randn(1, 16, 2, 8, generator=g), torch.randn(1, 16, 2, 8, generator=g)
    geo = torch.zeros(1, 1, 4, 2, 8)
    disp = torch.full((1, 1, 2, 8), 2.0)
    raw = GeometryLookup(geo, left, right, levels=1, radius=0, sampler="gather", corr_scale=1.0)(disp)
    scaled = GeometryLookup(geo, left, right, levels=1, radius=0, sampler="gather")(disp)
    x, y = 5, 1  # pixel (y, x) meets right pixel x - 2
    assert raw[0, 1, y, x].item() == pytest.approx(float((left[0, :, y, x] * right[0, :, y, x - 2]).sum()), rel=1e-5)
    assert raw[0, 1, y, x].item() == pytest.approx(4.0 * scaled[0, 1, y, x].item(), rel=1e-5)  # sqrt(16)
    ctx = build_model("igev", {"size": "tiny"}).refinement.context
    hidden_head, context_head = ctx.heads[0]
    assert hidden_head is not context_head and hidden_head[-1].out_channels == context_head[-1].out_channels == 16


def test_igev_trains_with_its_own_loss():
    assert resolve_supervision(LossConfig(), "igev") == "igev"
    assert resolve_supervision(LossConfig(supervision="sequence"), "igev") == "sequence"
    cfg = TrainConfig(stores=[{"path": "/data/s"}], model={"name": "igev", "config": {"size": "tiny"}})
    assert resolve_supervision(cfg.loss, cfg.model.name) == "igev"


@pytest.mark.slow
@pytest.mark.timeout(900)
def test_tiny_igev_learns_to_match(monkeypatch):
    """tests/models/test_learning.py's harness and bound (0.85x the best constant) on its random-dot scenes, with
    IGEV's own loss (the "igev" supervision) and StereoBase's learning rate (2e-3). Measured, seed 0: 0.776 px
    against the per-scene best constants' 1.487 (0.52x)."""
    from tests.models import test_learning as harness

    monkeypatch.setitem(harness.LEARNING_RATES, "igev", 2e-3)
    assert "igev" not in harness.INIT_CE_WEIGHTS  # the harness trains it with its own loss
    threads = torch.get_num_threads()
    torch.set_num_threads(1)  # the harness is single-threaded (deterministic)
    try:
        epe, best_constant = harness.train_and_score("igev")
    finally:
        torch.set_num_threads(threads)
    assert epe < 0.85 * best_constant, (epe, best_constant)


@pytest.mark.slow
def test_onnx_export_matches_torch(tmp_path):
    from booster.export.onnx_export import export_onnx
    from booster.export.onnx_runtime import OnnxPredictor
    from booster.models.inference import predict_batch

    torch.manual_seed(0)
    model = build_model("igev", {"size": "tiny"}).eval()
    result = export_onnx(model, tmp_path / "igev.onnx", iters=2, height=64, width=96)
    assert result.max_abs_diff is not None and result.max_abs_diff <= 0.05
    ort = OnnxPredictor(tmp_path / "igev.onnx")
    rng = np.random.default_rng(0)
    lefts = rng.integers(0, 255, (2, 70, 100, 3), dtype=np.uint8)
    rights = np.roll(lefts, -3, axis=2)
    got = ort.predict_batch(lefts, rights)
    want = predict_batch(model, lefts, rights, iters=2)
    assert got.shape == want.shape == (2, 70, 100)
    assert np.abs(got - want).max() <= 0.05  # the parity bound of tests/predict/test_onnx_parity.py
