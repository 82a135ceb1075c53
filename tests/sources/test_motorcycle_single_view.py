"""The scikit-image motorcycle pair, single-view folders, the registry and PairRecord."""

from __future__ import annotations

import os

import numpy as np
import pytest

from booster.data.sources import PairRecord, get_source, list_images
from booster.errors import DataError

from .trees import put_image, rgb


def test_motorcycle_loads_with_invalid_zero():
    src = get_source("motorcycle")
    recs = src.list()
    assert [r.id for r in recs] == ["motorcycle/motorcycle"]
    s = src.load(recs[0])
    assert s.left.shape == (500, 741, 3) and s.right.shape == s.left.shape and s.left.dtype == np.uint8
    assert s.disp.shape == (500, 741) and s.disp.dtype == np.float32
    assert np.isfinite(s.disp).all()
    assert (s.disp[~s.valid] == 0).all() and (s.disp[s.valid] > 0).all()
    assert 0.5 < s.valid.mean() < 1.0  # the pair has real holes
    assert 5 < np.median(s.disp[s.valid]) < 80


def test_single_view_recursive_sorted_filtered(tmp_path):
    for rel in ["b/2.png", "a/x/1.JPG", "a/0.jpeg", "c.webp", "d.tif", "e.TIFF", "top.png"]:
        (tmp_path / rel).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / rel).write_bytes(b"x")  # listing does not decode
    (tmp_path / "notes.txt").write_text("no")
    (tmp_path / "depth.pfm").write_text("no")
    (tmp_path / "dir.png").mkdir()  # a directory with an image name is not an image
    got = [p.relative_to(tmp_path) for p in list_images(tmp_path)]
    assert got == ["a/0.jpeg", "a/x/1.JPG", "b/2.png", "c.webp", "d.tif", "e.TIFF", "top.png"]


@pytest.mark.timeout(20)
def test_single_view_symlink_loop_terminates(tmp_path):
    put_image(tmp_path / "a" / "img.png", rgb(0))
    os.symlink(tmp_path, tmp_path / "a" / "loop")  # a -> root -> a -> ...
    os.symlink(tmp_path / "a", tmp_path / "alias")
    got = list_images(tmp_path)
    assert len(got) == 1 and got[0].name == "img.png"


def test_single_view_errors(tmp_path):
    with pytest.raises(DataError, match="does not exist"):
        list_images(tmp_path / "nope")
    (tmp_path / "f.png").write_bytes(b"x")
    with pytest.raises(DataError, match="is a file"):
        list_images(tmp_path / "f.png")


def test_registry_and_record_round_trip():
    with pytest.raises(DataError, match="kitti2015"):
        get_source("kitti2016")
    assert get_source("KITTI2015").name == "kitti2015"
    r = PairRecord(id="x/1", source="kitti2015", left="/a.png", right="/b.png", disp="/d.png",
                   meta={"disp_scale": 256.0})
    assert PairRecord.from_dict(r.to_dict()) == r
    with pytest.raises(DataError, match="root is required"):
        get_source("kitti2015").list(None)
