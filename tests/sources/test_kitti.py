"""KITTI 2012 / 2015 on fake trees in the release layout."""

from __future__ import annotations

import shutil

import numpy as np
import pytest

from booster.data.sources import get_source
from booster.errors import ConfigError, DataError

from .trees import H, W, kitti_tree

FOLDERS = {2012: ("colored_0", "colored_1", "disp_occ"), 2015: ("image_2", "image_3", "disp_occ_0")}


@pytest.mark.parametrize("year", [2012, 2015])
def test_kitti_values_masks_counts(tmp_path, year):
    truth = kitti_tree(tmp_path, year, [0, 3, 12])
    src = get_source(f"kitti{year}")
    recs = src.list(tmp_path)
    assert [r.id for r in recs] == [f"kitti{year}/000000_10", f"kitti{year}/000003_10", f"kitti{year}/000012_10"]
    for r in recs:
        t = truth[r.id.split("/")[1]]
        s = src.load(r)
        assert s.source == f"kitti{year}" and s.shape == (H, W)
        np.testing.assert_array_equal(s.left, t["left"])
        np.testing.assert_array_equal(s.right, t["right"])
        np.testing.assert_array_equal(s.disp, t["occ"])  # raw / 256 exactly
        np.testing.assert_array_equal(s.valid, t["occ"] > 0)
        np.testing.assert_array_equal(s.nonocc, t["noc"] > 0)
        assert not (s.nonocc & ~s.valid).any()  # noc ⊂ occ
        assert s.nonocc.sum() < s.valid.sum()
        assert s.provenance["files"]["left"] == r.left


@pytest.mark.parametrize("year", [2012, 2015])
def test_kitti_noc_gt_and_testing_split(tmp_path, year):
    truth = kitti_tree(tmp_path, year, [1, 2])
    src = get_source(f"kitti{year}")
    s = src.load(src.list(tmp_path, gt="noc")[0])
    np.testing.assert_array_equal(s.disp, truth["000001_10"]["noc"])
    test = src.list(tmp_path, split="testing")
    assert [r.id for r in test] == [f"kitti{year}/testing/000001_10", f"kitti{year}/testing/000002_10"]
    st = src.load(test[0])
    assert st.disp is None and st.nonocc is None
    # pointing at training/ itself works too
    assert len(src.list(tmp_path / "training")) == 2


@pytest.mark.parametrize("year", [2012, 2015])
def test_kitti_layout_errors_name_expected_path(tmp_path, year):
    src = get_source(f"kitti{year}")
    with pytest.raises(DataError, match="does not exist") as exc:
        src.list(tmp_path / "nowhere")
    assert str(tmp_path / "nowhere") in str(exc.value)
    kitti_tree(tmp_path, year, [0])
    li, ri, occ = FOLDERS[year]
    shutil.rmtree(tmp_path / "training" / ri)
    with pytest.raises(DataError) as exc:
        src.list(tmp_path)
    assert str(tmp_path / "training" / ri) in str(exc.value)
    # the other year's layout is rejected with the folder it expected
    other = get_source("kitti2015" if year == 2012 else "kitti2012")
    with pytest.raises(DataError) as exc:
        other.list(tmp_path)
    assert FOLDERS[2015 if year == 2012 else 2012][0] in str(exc.value)


def test_kitti_missing_gt_file_fails_on_load(tmp_path):
    kitti_tree(tmp_path, 2015, [0, 1])
    (tmp_path / "training" / "disp_occ_0" / "000001_10.png").unlink()
    src = get_source("kitti2015")
    recs = src.list(tmp_path)
    src.load(recs[0])
    with pytest.raises(DataError, match="not found") as exc:
        src.load(recs[1])
    assert "000001_10.png" in str(exc.value)


def test_bad_option_is_config_error(tmp_path):
    with pytest.raises(ConfigError, match="splitt"):
        get_source("kitti2015").list(tmp_path, splitt="training")
    with pytest.raises(ConfigError, match="split"):
        get_source("kitti2015").list(tmp_path, split="validation")


def test_relative_root_gives_absolute_paths(tmp_path, monkeypatch):
    kitti_tree(tmp_path / "k", 2015, [0])
    monkeypatch.chdir(tmp_path)
    rec = get_source("kitti2015").list("k")[0]
    assert rec.left.startswith(str(tmp_path)) and rec.id == "kitti2015/000000_10"
