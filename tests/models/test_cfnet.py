"""CFNet: shapes, padding, gradients, the official parameter count and multi-stage loss, the cascade's search
range and sampled volumes, checkpoints, ONNX, ``booster train``'s loop, and a learning test on procedural scenes."""

import pytest
import torch

from booster.losses import CFNET_WEIGHTS, SUPERVISION, cfnet_loss_per_sample, loss_per_sample
from booster.models import build_model
from booster.models.cascade import (
    expectation_and_spread,
    next_search_range,
    sampled_concat,
    sampled_group_correlation,
    uniform_samples,
    warp_right,
)
from booster.models.correlation import groupwise_correlation
from tests.models import regression_nets as nets

#: gallenszl/CFNet models/cfnet.py, CFNet(192) (concat volumes on): 23,051,396 parameters counted over its
#: modules, of which 680,448 sit in two layers its forward pass never calls (hourglassup.combine3, .redir3),
#: which this implementation does not build: 22,370,948 used
OFFICIAL_PARAMETERS = 23_051_396
OFFICIAL_USED_PARAMETERS = 23_051_396 - 680_448
#: the search-range scalars: the official code casts the disparity samples to integers, so no gradient reaches
#: them (nor here); they stay at their initial 0
NO_GRADIENT = ("gamma4", "beta4", "gamma2", "beta2")


def test_outputs_at_odd_sizes():
    nets.check_shapes("cfnet", n_train_outputs=9)


def test_padding_is_cropped_back():
    nets.check_padding_is_cropped("cfnet")


def test_gradients_reach_every_parameter_but_the_range_scalars():
    nets.check_gradients("cfnet", no_gradient=NO_GRADIENT)


def test_full_size_has_the_official_parameter_count():
    n = sum(p.numel() for p in build_model("cfnet").parameters())
    assert abs(n - OFFICIAL_PARAMETERS) <= 0.05 * OFFICIAL_PARAMETERS, n
    assert n == OFFICIAL_USED_PARAMETERS


def test_search_range_is_widened_to_the_minimum_and_clamped():
    mean = torch.tensor([[[[1.0, 10.0]]]])       # (1,1,1,2) coarse disparities
    spread = torch.tensor([[[[0.5, 4.0]]]])
    zero = torch.zeros(1)
    lo, hi = next_search_range(mean, spread, zero, zero, (2, 4), min_width=6.0, max_disp=24.0)
    assert lo.shape == hi.shape == (1, 1, 2, 4)
    # pixel 0: 2 * (1 -/+ 0.5) = [1, 3], widened to width 6 -> [-1, 5] -> clamped [0, 5]
    assert lo[0, 0, 0, 0] == 0 and hi[0, 0, 0, 0] == 5
    # last pixel: 2 * (10 -/+ 4) = [12, 28] is wide enough; clamped to [12, 24]
    assert lo[0, 0, 0, -1] == 12 and hi[0, 0, 0, -1] == 24
    assert (hi - lo >= 5).all()


def test_uniform_samples_are_integers_spanning_the_range():
    lo, hi = torch.full((1, 1, 1, 1), 2.5), torch.full((1, 1, 1, 1), 9.5)
    s = uniform_samples(lo, hi, 6)  # interior 3.5, 4.5, ... 8.5 truncated
    assert s.flatten().tolist() == [2, 3, 4, 5, 6, 7, 8, 10]


def test_sampled_volumes_equal_the_dense_volume_at_those_disparities():
    g = torch.Generator().manual_seed(0)
    left, right = torch.randn(1, 8, 4, 16, generator=g), torch.randn(1, 8, 4, 16, generator=g)
    dense = groupwise_correlation(left, right, 6, groups=2)            # (1,2,6,4,16) at d = 0..5
    samples = torch.randint(0, 6, (1, 3, 4, 16), generator=g).float()   # per-pixel disparities
    sampled = sampled_group_correlation(left, right, samples, groups=2)  # (1,2,3,4,16)
    expect = dense.gather(2, samples.long().unsqueeze(1).expand(1, 2, 3, 4, 16))
    torch.testing.assert_close(sampled, expect)
    warped = warp_right(right, torch.full((1, 1, 4, 16), 3.0))[:, :, 0]
    assert torch.equal(warped[..., 3:], right[..., :13]) and (warped[..., :3] == 0).all()
    cat = sampled_concat(left, right, samples)
    assert cat.shape == (1, 16, 3, 4, 16) and torch.equal(cat[:, :8, 1], left)


def test_expectation_and_spread_of_a_two_point_distribution():
    logits = torch.log(torch.tensor([0.25, 0.75])).view(1, 2, 1, 1)
    values = torch.tensor([2.0, 6.0]).view(1, 2, 1, 1)
    mean, spread = expectation_and_spread(logits, values)
    torch.testing.assert_close(mean.flatten(), torch.tensor([5.0]))
    # variance 0.25 * 9 + 0.75 * 1 = 3
    torch.testing.assert_close(spread.flatten(), torch.tensor([3.0]).sqrt())


def test_loss_is_the_official_nine_weighted_smooth_l1_terms():
    assert CFNET_WEIGHTS == pytest.approx((0.25, 0.35, 0.5, 0.5, 0.7, 1.0, 1.0, 1.4, 2.0))
    gt = torch.full((1, 1, 4, 4), 30.0)
    valid = torch.ones_like(gt)
    preds = [gt + 2.0 * (i + 1) for i in range(9)]  # errors 2, 4, ... 18 px: smooth L1 = e - 0.5
    out = {"disp": preds[-1], "disp_preds": preds}
    expect = sum(w * (2.0 * (i + 1) - 0.5) for i, w in enumerate(CFNET_WEIGHTS))
    torch.testing.assert_close(cfnet_loss_per_sample(out, gt, valid)["sequence"], torch.tensor([expect]))
    assert SUPERVISION["cfnet"] is cfnet_loss_per_sample
    total = loss_per_sample(out, {"disp": gt, "valid": valid}, None, model="cfnet")["total"]
    torch.testing.assert_close(total, torch.tensor([expect]))
    gt_far = torch.full_like(gt, 500.0)  # beyond max_disp: no pixel counts
    assert cfnet_loss_per_sample(out, gt_far, valid)["valid_px"].item() == 0


def _frozen_bn_gradient(model, left, right, gt, valid) -> torch.Tensor:
    """The flat parameter gradient of the batch-mean CFNet loss, in training mode with frozen BatchNorm."""
    model.zero_grad(set_to_none=True)
    out = model(left, right)
    loss_per_sample(out, {"disp": gt, "valid": valid}, None, model="cfnet")["total"].mean().backward()
    return torch.cat([(p.grad if p.grad is not None else torch.zeros_like(p)).reshape(-1)
                      for p in model.parameters()])


def test_a_samples_gradient_does_not_depend_on_its_batch_mates():
    """Batch of 2 == mean of the two batch-of-1 gradients: nothing in the forward pass (the search ranges, the
    sampled volumes) or in the loss (a masked mean per sample, not over the batch's pooled pixels: the two
    samples here have 100 % and ~30 % valid pixels) mixes samples. In float64: measured 1.5e-15 relative. In
    float32 the two differ by ~5e-4 relative at initialisation, which is rounding, not coupling: the CPU 3D
    convolutions round differently at batch sizes 1 and 2 (~1e-6 relative), and CFNet's untrained cost logits
    (|logit| up to ~6e3 with frozen BatchNorm) turn that into ~1e-2 absolute logit errors, which the saturated
    softmaxes of the regressions pass on to the gradient (tests/train/test_ddp.py)."""
    model = nets.tiny("cfnet").double().train()
    for m in model.modules():
        if isinstance(m, torch.nn.modules.batchnorm._BatchNorm):
            m.eval()
    left, right = (t.double() for t in nets.pair(2, 64, 96))
    g = torch.Generator().manual_seed(0)
    gt = (torch.rand(2, 1, 64, 96, generator=g) * 20 + 1).double()
    valid = torch.ones_like(gt)
    valid[1] = (torch.rand(1, 64, 96, generator=g) < 0.3).double()
    batched = _frozen_bn_gradient(model, left, right, gt, valid)
    alone = [_frozen_bn_gradient(model, left[i:i + 1], right[i:i + 1], gt[i:i + 1], valid[i:i + 1]) for i in (0, 1)]
    mean = (alone[0] + alone[1]) / 2
    assert float(batched.norm()) > 0
    assert float((batched - mean).norm() / batched.norm()) < 1e-10  # float64 rounding: 1e-15 measured


def test_checkpoint_round_trip(tmp_path):
    nets.check_checkpoint_round_trip("cfnet", tmp_path)


@pytest.mark.slow  # a procedural store, three steps, a checkpoint
def test_booster_train_loop_trains_it(tmp_path):
    nets.check_train_loop("cfnet", tmp_path)


@pytest.mark.slow
def test_onnx_export_matches_torch(tmp_path):
    # static: the 1/32 pyramid pooling's windows follow the input size (booster.models.spp.PyramidPoolingSum)
    nets.check_onnx_parity("cfnet", tmp_path, static=True, other_size=None)


def test_dynamic_onnx_export_is_refused_with_the_reason(tmp_path):
    # a "dynamic" graph would bake the example's pooling windows in and fail at any other size (measured)
    from booster.errors import UserError
    from booster.export.onnx_export import export_onnx

    with pytest.raises(UserError, match="one size only.*pyramid pooling.*--static"):
        export_onnx(nets.tiny("cfnet"), tmp_path / "model.onnx", height=64, width=96)
    assert not (tmp_path / "model.onnx").exists()


@pytest.mark.slow
@pytest.mark.timeout(900)
def test_tiny_cfnet_learns_to_match():
    from tests.models.test_learning import train_and_score
    from tests.parallel import map_in_processes

    (epe, best_constant), = map_in_processes(train_and_score, [("cfnet", LEARNING_STEPS)])
    assert epe < 0.85 * best_constant, (epe, best_constant)  # StereoBase's bound (tests/models/test_learning.py)


LEARNING_STEPS = 100  # measured: 0.61 px against the best constant's 1.75 (0.35x) after 100 steps
