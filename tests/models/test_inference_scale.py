"""Inference at a reduced scale (models.inference, ``scale``): the disparity comes back at the input size and
in the input's pixels."""

import numpy as np
import pytest
import torch

from booster.errors import UserError
from booster.models.inference import predict_pair


class GlobalShift(torch.nn.Module):
    """A stand-in stereo model that knows nothing of scale: it finds the one integer shift s (0..max_shift)
    with right(x - s) closest to left(x) over the whole image and predicts s everywhere, at its input's size."""

    def __init__(self, max_shift: int = 24):
        super().__init__()
        self.max_shift = max_shift
        self.seen: list[tuple[int, int]] = []

    def forward(self, left, right, iters=None):  # (B,3,H,W) -> {"disp": (B,1,H,W)}
        self.seen.append(tuple(left.shape[-2:]))
        m = self.max_shift
        costs = [(left[..., m:] - right[..., m - s: right.shape[-1] - s]).abs().mean() for s in range(m + 1)]
        s = float(torch.stack(costs).argmin())
        return {"disp": torch.full_like(left[:, :1], s)}


def shifted_pair(shift: int, h: int = 96, w: int = 192) -> tuple[np.ndarray, np.ndarray]:
    """A blocky random texture seen by two cameras: right(x - shift) = left(x), true disparity = shift."""
    rng = np.random.default_rng(0)
    base = rng.random((h // 8, (w + shift) // 8 + 1, 3))
    big = np.kron(base, np.ones((8, 8, 1)))[:h, : w + shift]  # blocks of 8 px: survives a 2x downscale
    tex = (255 * big).astype(np.uint8)
    left = np.ascontiguousarray(tex[:, :w])
    right = np.ascontiguousarray(tex[:, shift: shift + w])
    return left, right


def test_full_scale_finds_the_true_shift():
    left, right = shifted_pair(16)
    model = GlobalShift()
    pred = predict_pair(model, left, right)
    assert pred.shape == left.shape[:2]
    assert np.allclose(pred, 16.0)
    assert model.seen == [(96, 192)]


@pytest.mark.parametrize("scale", [0.5, 0.25])
def test_reduced_scale_returns_input_pixels_at_input_size(scale):
    left, right = shifted_pair(16)
    model = GlobalShift()
    pred = predict_pair(model, left, right, scale=scale)
    assert model.seen == [(round(96 * scale), round(192 * scale))]  # the model ran on the smaller pair
    assert pred.shape == left.shape[:2]  # ... and the answer is at the input's size
    assert np.allclose(pred, 16.0)  # in the input's pixels: 16 * scale px found, divided by scale


def test_a_shift_beyond_the_models_range_is_recovered_at_half_scale():
    left, right = shifted_pair(40)
    model = GlobalShift(max_shift=24)
    assert not np.allclose(predict_pair(model, left, right), 40.0)  # out of its range at full resolution
    assert np.allclose(predict_pair(model, left, right, scale=0.5), 40.0)  # 20 px at half scale


@pytest.mark.parametrize("bad", [0.0, -0.5, 1.5])
def test_scale_outside_0_1_is_refused(bad):
    left, right = shifted_pair(8)
    with pytest.raises(UserError, match="inference scale"):
        predict_pair(GlobalShift(), left, right, scale=bad)


def test_an_evaluation_at_another_scale_is_another_evaluation():
    from booster.evaluate.predictors import ModulePredictor

    model = torch.nn.Conv2d(3, 1, 1)
    full, half = ModulePredictor(model), ModulePredictor(model, scale=0.5)
    assert "scale" not in full.identity()  # full-scale identities are as before: earlier evaluations stay reusable
    assert half.identity()["scale"] == 0.5 and half.identity() != full.identity()
    left, right = shifted_pair(16)
    model = GlobalShift()
    assert np.allclose(ModulePredictor(model, scale=0.5).predict(left, right), 16.0)
    assert model.seen == [(48, 96)]
