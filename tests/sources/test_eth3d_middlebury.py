"""ETH3D two-view and Middlebury MiddEval3 on fake trees in the release layouts."""

from __future__ import annotations

import shutil

import numpy as np
import pytest

from booster.data.sources import get_source
from booster.errors import DataError

from .trees import eth3d_tree, middlebury_tree


@pytest.mark.parametrize("gt_in_scene_dir", [False, True])
def test_eth3d_values_masks_counts(tmp_path, gt_in_scene_dir):
    scenes = ["delivery_area_1l", "electro_1s", "playground_2l"]
    truth = eth3d_tree(tmp_path, scenes, gt_in_scene_dir=gt_in_scene_dir)
    src = get_source("eth3d")
    recs = src.list(tmp_path)
    assert [r.id for r in recs] == [f"eth3d/{s}" for s in scenes]
    for r in recs:
        t = truth[r.id.split("/")[1]]
        s = src.load(r)
        for c in range(3):  # gray images become RGB
            np.testing.assert_array_equal(s.left[:, :, c], t["left"])
            np.testing.assert_array_equal(s.right[:, :, c], t["right"])
        np.testing.assert_array_equal(s.disp, t["disp"])  # inf -> 0
        assert np.isfinite(s.disp).all()
        np.testing.assert_array_equal(s.valid, t["disp"] > 0)
        np.testing.assert_array_equal(s.nonocc, t["mask"] == 255)
        assert not s.nonocc[:, :3].any()


def test_eth3d_test_split_and_errors(tmp_path):
    eth3d_tree(tmp_path, ["a", "b"])
    src = get_source("eth3d")
    test = src.list(tmp_path, split="test")
    assert [r.id for r in test] == ["eth3d/test/test_a", "eth3d/test/test_b"]
    assert src.load(test[0]).disp is None
    shutil.rmtree(tmp_path / "two_view_training_gt" / "b")
    with pytest.raises(DataError) as exc:
        src.list(tmp_path)
    assert str(tmp_path / "two_view_training_gt" / "b" / "disp0GT.pfm") in str(exc.value)
    with pytest.raises(DataError) as exc:
        src.list(tmp_path / "two_view_training")
    assert str(tmp_path / "two_view_training" / "two_view_training") in str(exc.value)


def test_eth3d_corrupt_mask_is_dataerror(tmp_path):
    eth3d_tree(tmp_path, ["a"])
    (tmp_path / "two_view_training_gt" / "a" / "mask0nocc.png").write_text("oops")
    src = get_source("eth3d")
    with pytest.raises(DataError, match="mask0nocc.png"):
        src.load(src.list(tmp_path)[0])


@pytest.mark.parametrize("res", ["F", "H", "Q"])
def test_middlebury_values_masks_counts(tmp_path, res):
    scenes = ["Adirondack", "ArtL", "Motorcycle"]
    truth = middlebury_tree(tmp_path, res, scenes)
    src = get_source("middlebury")
    for root in (tmp_path / "MiddEval3", tmp_path):  # the MiddEval3 folder or its parent
        recs = src.list(root, resolution=res)
        assert [r.id for r in recs] == [f"middlebury/{res}/{s}" for s in scenes]
    for r in recs:
        t = truth[r.id.split("/")[2]]
        s = src.load(r)
        np.testing.assert_array_equal(s.left, t["left"])
        np.testing.assert_array_equal(s.disp, t["disp"])  # inf = invalid -> 0
        np.testing.assert_array_equal(s.valid, t["disp"] > 0)
        np.testing.assert_array_equal(s.nonocc, t["mask"] == 255)  # 128 (occluded) and 0 are False
        assert not s.nonocc[:2].any() and s.nonocc[2:].sum() == (t["disp"][2:] > 0).sum()


def test_middlebury_errors(tmp_path):
    middlebury_tree(tmp_path, "Q", ["A"])
    src = get_source("middlebury")
    with pytest.raises(DataError) as exc:
        src.list(tmp_path / "MiddEval3")  # default H not present
    assert str(tmp_path / "MiddEval3" / "trainingH") in str(exc.value)
    (tmp_path / "MiddEval3" / "trainingQ" / "A" / "disp0GT.pfm").unlink()
    with pytest.raises(DataError, match="GT0-Q"):
        src.list(tmp_path, resolution="Q")
