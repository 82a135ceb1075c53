"""The cross-entropy on the initial disparity distribution: values by hand, block targets, masks, gradient sign."""

from __future__ import annotations

import math

import pytest
import torch

from booster.losses import init_distribution_ce_per_sample, sequence_loss_per_sample


def _uniform_logits(b=1, d4=8, h4=2, w4=3):
    return torch.zeros(b, d4, h4, w4, requires_grad=True)


def test_flat_distribution_costs_log_bins():
    gt = torch.full((1, 1, 8, 12), 10.0)  # 10 px = 2.5 bins at 1/4
    ce = init_distribution_ce_per_sample(_uniform_logits(), gt, torch.ones_like(gt, dtype=torch.bool))
    assert ce.item() == pytest.approx(math.log(8), rel=1e-6)  # any target, q sums to 1


def test_two_bin_target_by_hand():
    # target 2.5 bins -> q = 0.5 on bins 2 and 3; logits put probability p2 = 0.6, p3 = 0.2 there
    probs = torch.tensor([0.05, 0.05, 0.6, 0.2, 0.025, 0.025, 0.025, 0.025])
    logits = probs.log().view(1, 8, 1, 1).expand(1, 8, 2, 3).contiguous()
    gt = torch.full((1, 1, 8, 12), 10.0)
    ce = init_distribution_ce_per_sample(logits, gt, torch.ones_like(gt, dtype=torch.bool))
    assert ce.item() == pytest.approx(-(0.5 * math.log(0.6) + 0.5 * math.log(0.2)), rel=1e-5)


def test_block_target_is_the_mean_of_its_labelled_pixels():
    # one 4x4 block, labels 8 px and 16 px on half its pixels each (mean 12 px = bin 3 exactly), rest unlabelled
    gt = torch.zeros(1, 1, 4, 4)
    mask = torch.zeros_like(gt, dtype=torch.bool)
    gt[0, 0, 0, :2], mask[0, 0, 0, :2] = 8.0, True
    gt[0, 0, 1, :2], mask[0, 0, 1, :2] = 16.0, True
    logits = torch.full((1, 8, 1, 1), -20.0)
    logits[0, 3] = 20.0  # all mass on bin 3
    assert init_distribution_ce_per_sample(logits, gt, mask).item() == pytest.approx(0.0, abs=1e-6)
    logits = torch.full((1, 8, 1, 1), -20.0)
    logits[0, 2] = 20.0  # all mass one bin off: a large cost
    assert init_distribution_ce_per_sample(logits, gt, mask).item() > 10


def test_unlabelled_and_out_of_range_blocks_are_left_out():
    gt = torch.zeros(2, 1, 4, 8)
    mask = torch.zeros_like(gt, dtype=torch.bool)
    gt[0, :, :, :4], mask[0, :, :, :4] = 4.0, True     # sample 0: block 0 labelled (bin 1), block 1 not
    gt[1, :, :, :4], mask[1, :, :, :4] = 100.0, True   # sample 1: beyond the last bin (7 bins * 4 px = 28 px)
    logits = torch.full((2, 8, 1, 2), -20.0)
    logits[:, 1] = 20.0
    ce = init_distribution_ce_per_sample(logits, gt, mask)
    assert ce[0].item() == pytest.approx(0.0, abs=1e-6)  # the unlabelled block would cost 40 if counted
    assert ce[1].item() == 0.0  # nothing kept: 0, as every per-sample term without labels


def test_gradient_raises_the_right_bin_from_a_flat_start():
    gt = torch.full((1, 1, 8, 12), 20.0)  # bin 5 exactly
    logits = _uniform_logits()
    init_distribution_ce_per_sample(logits, gt, torch.ones_like(gt, dtype=torch.bool)).sum().backward()
    g = logits.grad[0, :, 0, 0]  # descent direction is -g
    assert int(torch.argmin(g)) == 5 and g[5] < 0 and bool((g[torch.arange(8) != 5] > 0).all())


def test_weight_adds_the_term_to_init_only_with_logits():
    gt = torch.full((1, 1, 8, 12), 10.0)
    valid = torch.ones_like(gt)
    out = {"disp_preds": [gt + 1.0], "disp": gt + 1.0, "init_disp": gt}  # smooth-L1 of init: 0
    assert sequence_loss_per_sample(out, gt, valid, init_ce_weight=2.0)["init"].item() == 0.0
    out["init_logits"] = torch.zeros(1, 8, 2, 3)
    t = sequence_loss_per_sample(out, gt, valid, init_ce_weight=2.0)
    assert t["init"].item() == pytest.approx(2.0 * math.log(8), rel=1e-6)
    assert sequence_loss_per_sample(out, gt, valid)["init"].item() == 0.0  # weight 0 by default: the paper's loss
