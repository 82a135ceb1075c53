"""Metrics against hand-computed values (numpy and torch), both aggregations, the empty image."""

import math

import numpy as np
import pytest

from booster.evaluate import metrics as M

# Image A: 6 pixels; gt 0 is invalid, 250 is cut by max_disp=192 -> 4 scored pixels with
# errors 0.5, 3, 4, 4 at gt 10, 20, 100, 40.
GT_A = np.array([[10, 20, 0], [100, 40, 250]], np.float32)
PRED_A = np.array([[10.5, 23, 7], [104, 44, 0]], np.float32)
# Image B: 2 scored pixels, error 2 each.  Image C: no valid pixel.
GT_B = np.array([[10, 10]], np.float32)
PRED_B = np.array([[12, 12]], np.float32)
GT_C = np.zeros((2, 2), np.float32)
PRED_C = np.ones((2, 2), np.float32)


def mask(gt):
    return M.eval_mask(gt, max_disp=192)


def test_single_image_hand_values():
    m = mask(GT_A)
    assert m.tolist() == [[True, True, False], [True, True, False]]
    assert M.epe(PRED_A, GT_A, m) == pytest.approx(11.5 / 4)
    assert M.bad_n(PRED_A, GT_A, m, 0.5) == pytest.approx(75.0)  # 0.5 is not > 0.5
    assert M.bad_n(PRED_A, GT_A, m, 1) == pytest.approx(75.0)
    assert M.bad_n(PRED_A, GT_A, m, 2) == pytest.approx(75.0)
    assert M.bad_n(PRED_A, GT_A, m, 3) == pytest.approx(50.0)  # 3 is not > 3
    # D1 needs > 3 px AND > 5 % of gt: err 4 at gt 100 (5 px) is no outlier; err 4 at gt 40 (2 px) is.
    assert M.d1(PRED_A, GT_A, m) == pytest.approx(25.0)


def test_torch_matches_numpy():
    import torch
    m = mask(GT_A)
    tp, tg, tm = torch.from_numpy(PRED_A), torch.from_numpy(GT_A), torch.from_numpy(m)
    assert M.epe(tp, tg, tm) == pytest.approx(M.epe(PRED_A, GT_A, m))
    assert M.d1(tp, tg, tm) == pytest.approx(25.0)
    assert M.bad_n(tp, tg, tm, 3) == pytest.approx(50.0)
    assert M.eval_mask(tg, max_disp=192).tolist() == m.tolist()


def test_empty_mask_is_nan():
    m = mask(GT_C)
    assert not m.any()
    assert math.isnan(M.epe(PRED_C, GT_C, m)) and math.isnan(M.d1(PRED_C, GT_C, m))
    s = M.image_stats(PRED_C, GT_C, m)
    assert s.n_valid == 0 and all(math.isnan(v) for v in s.metrics().values())


def test_masks_combine():
    gt = np.array([[5, 5, 5, np.inf]], np.float32)
    valid = np.array([[True, False, True, True]])
    nonocc = np.array([[True, True, False, True]])
    assert M.eval_mask(gt, valid=valid, nonocc=nonocc).tolist() == [[True, False, False, False]]
    assert M.eval_mask(gt, max_disp=5).tolist() == [[False] * 4]  # strict gt < max_disp


def test_aggregations_per_image_vs_pooled():
    rows = [M.image_stats(p, g, mask(g)).to_row() for p, g in ((PRED_A, GT_A), (PRED_B, GT_B), (PRED_C, GT_C))]
    per = M.aggregate_per_image(rows)  # C excluded
    pooled = M.aggregate_pooled(rows)  # C adds 0 pixels
    assert per["epe"] == pytest.approx((11.5 / 4 + 2.0) / 2)
    assert pooled["epe"] == pytest.approx((11.5 + 4.0) / 6)
    assert per["bad_1"] == pytest.approx((75 + 100) / 2)
    assert pooled["bad_1"] == pytest.approx(100 * 5 / 6)
    assert per["bad_2"] == pytest.approx(75 / 2) and pooled["bad_2"] == pytest.approx(100 * 3 / 6)
    assert per["d1"] == pytest.approx(12.5) and pooled["d1"] == pytest.approx(100 / 6)
    all_empty = [rows[2], rows[2]]
    assert math.isnan(M.aggregate_per_image(all_empty)["epe"]) and math.isnan(M.aggregate_pooled(all_empty)["epe"])


def test_error_histogram_counts():
    m = mask(GT_A)
    h = M.error_histogram(PRED_A, GT_A, m, max_err=4.0, bins=4)  # bins [0,1) [1,2) [2,3) [3,4) + overflow
    assert h.tolist() == [1, 0, 0, 1, 2]
