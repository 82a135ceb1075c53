"""Left-right check and background fill: exact occlusions of a constructed scene, the mirrored pair's direction,
and the settings' plumbing into evaluation identities."""

import numpy as np
import pytest
import torch

from booster.errors import UserError
from booster.evaluate.config import EvalConfig
from booster.evaluate.predictors import ModulePredictor
from booster.models.inference import check_left_right, predict_batch
from booster.models.left_right import background_fill, inconsistent, left_right_fill

W, BG, FG, X0, X1 = 48, 4.0, 12.0, 20, 30  # background 4 px, a foreground block of 12 px over columns 20..29


def scene(rows=3):
    """Ground-truth disparities of a fronto-parallel block over a background, (rows, W) each.

    Left view: 4 px, 12 px on columns 20..29. The block lands on right columns 8..17 and hides the background's
    columns 12..19 of the left view (their matches, 8..15, show the block). Right view: 12 px on 8..17, 4 px
    elsewhere (columns 18..25 are seen only by the right camera; 4 px there, the background's)."""
    left = np.full((rows, W), BG, np.float32)
    left[:, X0:X1] = FG
    right = np.full((rows, W), BG, np.float32)
    right[:, X0 - int(FG):X1 - int(FG)] = FG
    return left, right


def smeared(left):
    """A typical prediction: the block's disparity bleeds over the occluded background to its left."""
    pred = left.copy()
    pred[:, 12:X0] = FG
    return pred


def test_inconsistent_pixels_are_the_occluded_band_and_the_left_border():
    gt_left, gt_right = scene()
    expected = np.zeros(W, bool)
    expected[:4] = True  # x - 4 < 0: the match falls off the right image
    expected[12:X0] = True  # occluded in the right view
    for pred in (gt_left, smeared(gt_left)):
        bad = inconsistent(pred, gt_right, 2.0)
        assert (bad == expected).all()


def test_threshold_is_strict():
    d = np.full((1, 8), 2.0, np.float32)
    assert not inconsistent(d, d + 1.5, 1.5)[0, 2:].any()
    assert inconsistent(d, d + 1.5, 1.4)[0, 2:].all()


def test_fill_gives_the_background_to_occlusions_and_recovers_the_truth():
    gt_left, gt_right = scene()
    out = left_right_fill(smeared(gt_left), gt_right, 2.0)
    assert out.dtype == np.float32
    np.testing.assert_array_equal(out, gt_left)


def test_background_fill_edges():
    d = np.array([[9, 3, 7, 7, 5, 8], [1, 2, 3, 4, 5, 6]], np.float32)
    bad = np.array([[1, 0, 1, 1, 0, 1], [1, 1, 1, 1, 1, 1]], bool)
    out = background_fill(d, bad)
    np.testing.assert_array_equal(out[0], [3, 3, 3, 3, 5, 5])  # ends: the one side there is; inside: the smaller
    np.testing.assert_array_equal(out[1], d[1])  # no good pixel in the row: unchanged


class RedChannelDisparity(torch.nn.Module):
    """A stand-in model whose disparity is written in its left input: red / 10 px."""

    def forward(self, left, right, iters=None):
        return {"disp": left[:, :1] / 10.0}


def test_predict_batch_runs_the_mirrored_pair_for_the_right_view():
    """The right view's disparity is the model's answer on (fliplr right, fliplr left), mirrored back: encode the
    right view's truth, mirrored, into the right image, and the check must see it the right way round."""
    gt_left, gt_right = scene(rows=4)
    lefts = np.zeros((2, 4, W, 3), np.uint8)
    rights = np.zeros((2, 4, W, 3), np.uint8)
    lefts[..., 0] = (smeared(gt_left) * 10).astype(np.uint8)
    rights[..., 0] = (gt_right * 10).astype(np.uint8)
    model = RedChannelDisparity()
    plain = predict_batch(model, lefts, rights)
    np.testing.assert_allclose(plain, np.broadcast_to(smeared(gt_left), plain.shape), atol=1e-5)
    checked = predict_batch(model, lefts, rights, left_right_check=2.0)
    np.testing.assert_allclose(checked, np.broadcast_to(gt_left, checked.shape), atol=1e-5)
    # a right view mirrored the wrong way round would show the block on columns 30..39 and flag others
    wrong = predict_batch(model, lefts, np.ascontiguousarray(rights[:, :, ::-1]), left_right_check=2.0)
    assert not np.allclose(wrong, gt_left, atol=1e-5)


def test_threshold_checks_and_the_evaluation_identity():
    assert check_left_right(None) is None and check_left_right(2) == 2.0
    for bad in (0, -1.0):
        with pytest.raises(UserError, match="left-right check"):
            check_left_right(bad)
    with pytest.raises(ValueError):
        EvalConfig(left_right_check=0)
    model = RedChannelDisparity()
    plain, checked = ModulePredictor(model), ModulePredictor(model, left_right_check=2.0)
    assert "left_right_check" not in plain.identity()  # evaluations made before the option still match
    assert checked.identity()["left_right_check"] == 2.0
