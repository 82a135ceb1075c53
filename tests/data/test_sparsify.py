"""LiDAR-like thinning (booster.data.sparsify): the field of view and the range limit."""

import numpy as np

from booster.data.sparsify import SparsifyConfig, lidar_mask, sparsify


def test_no_lines_above_the_field_of_view_and_the_density_is_kept():
    m = lidar_mask((200, 400), 0.05, 4, seed=11, top_gap=0.3)
    assert not m[:60].any()  # the top 30 % of the rows: above the beams
    assert m[60:].any(axis=1).sum() >= 140 // 4 - 2  # the lines below are all there
    assert abs(m.mean() - 0.05) < 0.01  # the image's labelled fraction is still `density`


def test_the_lines_below_the_gap_do_not_depend_on_it():
    full = lidar_mask((128, 256), 0.05, 4, seed=3)
    gapped = lidar_mask((128, 256), 0.05 * 0.75, 4, seed=3, top_gap=0.25)  # same per-line probability
    assert np.array_equal(gapped[32:], full[32:])
    assert not gapped[:32].any()


def test_beyond_the_range_limit_nothing_is_kept():
    h, w = 64, 128
    disp = np.tile(np.linspace(1.0, 20.0, w, dtype=np.float32), (h, 1))  # far on the left, near on the right
    valid = np.ones((h, w), bool)
    out, keep = sparsify(disp, valid, SparsifyConfig(density=0.2, min_disp=5.0), seed=0, sample_id="a")
    assert keep.any()
    assert (disp[keep] >= 5.0).all() and not keep[disp < 5.0].any()
    assert np.array_equal(out[keep], disp[keep]) and (out[~keep] == 0).all()
