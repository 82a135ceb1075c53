"""PSMNet (stacked hourglass): shapes, padding, gradients, the paper's parameter count and loss, its SPP pooling,
checkpoints, ONNX, ``booster train``'s loop, and a learning test on procedural scenes."""

import pytest
import torch
import torch.nn.functional as F

from booster.losses import PSMNET_WEIGHTS, SUPERVISION, loss_per_sample, psmnet_loss_per_sample
from booster.models import build_model
from booster.models.spp import window_average
from tests.models import regression_nets as nets

#: Chang & Chen, CVPR 2018: PSMNet (stacked hourglass) has 5.22 M parameters
PAPER_PARAMETERS = 5.22e6


def test_outputs_at_odd_sizes():
    nets.check_shapes("psmnet", n_train_outputs=3)


def test_padding_is_cropped_back():
    nets.check_padding_is_cropped("psmnet")


def test_gradients_reach_every_parameter():
    nets.check_gradients("psmnet")


def test_full_size_has_the_papers_parameter_count():
    n = sum(p.numel() for p in build_model("psmnet").parameters())
    assert abs(n - PAPER_PARAMETERS) <= 0.05 * PAPER_PARAMETERS, n
    assert abs(n - PAPER_PARAMETERS) <= 0.005 * PAPER_PARAMETERS, n  # in fact the same to the paper's 3 digits


def test_window_average_is_psmnets_pooling_where_it_divides_and_defined_where_not():
    x = torch.randn(2, 3, 16, 24)
    torch.testing.assert_close(window_average(x, 8), F.avg_pool2d(x, 8))
    y = torch.arange(12.0).view(1, 1, 1, 12).expand(1, 1, 3, 12).contiguous()  # 3x12, columns 0..11
    out = window_average(y, 8)  # 1x2 windows: columns 0-7, then 8-11 completed by repeating column 11
    assert out.shape == (1, 1, 1, 2)
    torch.testing.assert_close(out.flatten(), torch.tensor([3.5, (8 + 9 + 10 + 11 * 5) / 8]))
    assert window_average(torch.ones(1, 1, 4, 4), 64).shape == (1, 1, 1, 1)  # smaller than the window


def test_loss_weighs_the_three_outputs_half_seven_tenths_one():
    gt = torch.full((2, 1, 8, 8), 10.0)
    valid = torch.ones_like(gt)
    valid[:, :, :, :2] = 0  # these pixels carry a huge error that must not count
    errors = (0.5, 2.0, 4.0)  # smooth L1: 0.5 e^2 below 1 px, e - 0.5 above
    preds = []
    for e in errors:
        p = gt + e
        p[:, :, :, :2] = 1e4
        preds.append(p)
    out = {"disp": preds[-1], "disp_preds": preds}
    terms = psmnet_loss_per_sample(out, gt, valid)
    expect = 0.5 * 0.125 + 0.7 * 1.5 + 1.0 * 3.5
    torch.testing.assert_close(terms["sequence"], torch.full((2,), expect))
    torch.testing.assert_close(terms["epe"], torch.full((2,), 4.0))
    assert terms["valid_px"].tolist() == [48.0, 48.0] and PSMNET_WEIGHTS == (0.5, 0.7, 1.0)
    # what booster train uses: the model's own supervision through the registry
    assert SUPERVISION["psmnet"] is psmnet_loss_per_sample
    total = loss_per_sample(out, {"disp": gt, "valid": valid}, None, model="psmnet")["total"]
    torch.testing.assert_close(total, torch.full((2,), expect))
    with pytest.raises(ValueError, match="3 \\(or 1\\)"):
        psmnet_loss_per_sample({"disp_preds": preds[:2], "disp": preds[1]}, gt, valid)


def test_checkpoint_round_trip(tmp_path):
    nets.check_checkpoint_round_trip("psmnet", tmp_path)


@pytest.mark.slow  # ~15 s on the shared 2-core machine (a procedural store, three steps, a checkpoint)
def test_booster_train_loop_trains_it(tmp_path):
    nets.check_train_loop("psmnet", tmp_path)


@pytest.mark.slow
def test_onnx_export_matches_torch_at_two_sizes(tmp_path):
    nets.check_onnx_parity("psmnet", tmp_path, static=False, other_size=(96, 128))


@pytest.mark.slow
@pytest.mark.timeout(900)
def test_tiny_psmnet_learns_to_match():
    from tests.models.test_learning import train_and_score
    from tests.parallel import map_in_processes

    (epe, best_constant), = map_in_processes(train_and_score, [("psmnet", LEARNING_STEPS)])
    assert epe < 0.85 * best_constant, (epe, best_constant)  # StereoBase's bound (tests/models/test_learning.py)


LEARNING_STEPS = 150  # measured (lr 2e-3, seed 0): 0.846 px against the per-scene best constants' 1.487 (0.57x)
