"""Pair layouts are detected; partnerless and ambiguous files are named in warnings, never dropped silently."""

import pytest

from booster.errors import UserError
from booster.io.pairs import detect_layout, find_pairs


def _touch(d, *names):
    for n in names:
        p = d / n
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_bytes(b"")


def _as_tuples(scan):
    return [(p.name, p.left.relative_to(p.left.parent.parent), p.right.relative_to(p.right.parent.parent))
            for p in scan.pairs]


def test_two_folders_by_name_with_unpaired_files_warned(tmp_path):
    _touch(tmp_path, "L/a.png", "L/b.png", "L/only_left.png", "R/a.png", "R/b.png", "R/only_right.jpg", "L/notes.txt")
    scan = find_pairs(tmp_path / "L", tmp_path / "R")
    assert scan.layout == "two-folders"
    assert _as_tuples(scan) == [("a", "L/a.png", "R/a.png"), ("b", "L/b.png", "R/b.png")]
    text = "\n".join(scan.warnings)
    assert "only_left.png" in text and "only_right.jpg" in text and len(scan.warnings) == 2


def test_same_stem_twice_is_ambiguous(tmp_path):
    _touch(tmp_path, "L/a.png", "L/a.jpg", "L/b.png", "R/a.png", "R/b.png")
    scan = find_pairs(tmp_path / "L", tmp_path / "R")
    assert [p.name for p in scan.pairs] == ["b"]
    assert any("ambiguous" in w and "a.png" in w and "a.jpg" in w for w in scan.warnings)
    assert any("no partner" in w and "R/a.png" in w for w in scan.warnings)


@pytest.mark.parametrize("left,right", [("x_left.png", "x_right.png"), ("x_L.png", "x_R.png"), ("x-l.jpg", "x-r.jpg")])
def test_suffix_layout(tmp_path, left, right):
    _touch(tmp_path, left, right, "y_left.png", "z_right.png", "readme.png")
    assert detect_layout(tmp_path) == "suffix"
    scan = find_pairs(tmp_path)
    assert [(p.name, p.left.name, p.right.name) for p in scan.pairs] == [("x", left, right)]
    text = "\n".join(scan.warnings)
    assert "y_left.png" in text and "z_right.png" in text and "readme.png" in text


def test_suffix_layout_ambiguous(tmp_path):
    _touch(tmp_path, "x_left.png", "x_L.png", "x_right.png", "w_left.png", "w_right.png")
    scan = find_pairs(tmp_path)
    assert [p.name for p in scan.pairs] == ["w"]
    assert any("ambiguous" in w and "x_L.png" in w and "x_left.png" in w for w in scan.warnings)


def test_middlebury_eth3d_scene_folders(tmp_path):
    _touch(tmp_path, "Motorcycle/im0.png", "Motorcycle/im1.png", "Motorcycle/calib.txt", "Motorcycle/disp0.pfm",
           "delivery_area_1l/im0.png", "delivery_area_1l/im1.png", "broken/im0.png")
    assert detect_layout(tmp_path) == "scenes"
    scan = find_pairs(tmp_path)
    assert [(p.name, p.left.name, p.right.name) for p in scan.pairs] == [
        ("Motorcycle", "im0.png", "im1.png"), ("delivery_area_1l", "im0.png", "im1.png")]
    assert len(scan.warnings) == 1 and "broken/im0.png" in scan.warnings[0] and "im1" in scan.warnings[0]
    one = find_pairs(tmp_path / "Motorcycle")  # a single scene folder
    assert [p.name for p in one.pairs] == ["Motorcycle"]


def test_kitti_image_2_image_3(tmp_path):
    _touch(tmp_path, "image_2/000000_10.png", "image_2/000000_11.png", "image_3/000000_10.png",
           "disp_occ_0/000000_10.png")
    assert detect_layout(tmp_path) == "kitti"
    scan = find_pairs(tmp_path)
    assert _as_tuples(scan) == [("000000_10", "image_2/000000_10.png", "image_3/000000_10.png")]
    assert len(scan.warnings) == 1 and "000000_11.png" in scan.warnings[0]


def test_nothing_to_pair_is_an_error_naming_the_folder(tmp_path):
    _touch(tmp_path, "a.png", "b.png")
    with pytest.raises(UserError, match=str(tmp_path)):
        find_pairs(tmp_path)
    _touch(tmp_path, "L/a.png", "R/b.png")
    with pytest.raises(UserError, match="no stereo pairs"):
        find_pairs(tmp_path / "L", tmp_path / "R")
