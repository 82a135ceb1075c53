"""DrivingStereo (train / test full-size / weather) and SceneFlow on fake trees in the release layouts."""

from __future__ import annotations

import shutil

import numpy as np
import pytest

from booster.data.sources import get_source
from booster.errors import DataError

from .trees import (
    H,
    W,
    drivingstereo_test_full_tree,
    drivingstereo_train_tree,
    drivingstereo_weather_tree,
    rgb,
    sceneflow_tree,
)


def test_drivingstereo_train_half(tmp_path):
    truth = drivingstereo_train_tree(tmp_path, {"2018-07-09-16-11-56": 2, "2018-07-10-09-54-03": 3})
    src = get_source("drivingstereo")
    recs = src.list(tmp_path)
    assert len(recs) == 5
    assert recs[0].id == "drivingstereo/train/half/2018-07-09-16-11-56/2018-07-09-16-11-56_2018-07-09-16-11-56-000"
    for r in recs:
        s = src.load(r)
        key = r.id.split("/", 3)[3]
        np.testing.assert_array_equal(s.disp, truth[key]["disp"])  # value / 256
        np.testing.assert_array_equal(s.valid, truth[key]["disp"] > 0)
        assert s.nonocc is None and s.left.shape == (H, W, 3)
        # jpg is lossy: the decoded image is close to what was written
        assert np.abs(s.left.astype(int) - truth[key]["left"].astype(int)).mean() < 4
        assert np.abs(s.right.astype(int) - truth[key]["right"].astype(int)).mean() < 4
    with pytest.raises(DataError, match="half size only"):
        src.list(tmp_path, resolution="full")


def test_drivingstereo_test_full_uses_scale_128(tmp_path):
    truth = drivingstereo_test_full_tree(tmp_path, "2018-07-11-14-48-52", 3)
    src = get_source("drivingstereo")
    recs = src.list(tmp_path, split="test", resolution="full")
    assert len(recs) == 3 and all(r.meta["disp_scale"] == 128.0 for r in recs)
    for r in recs:
        np.testing.assert_array_equal(src.load(r).disp, truth[r.id.split("/", 3)[3]])
    # an explicit scale overrides the default: values double at /64
    r0 = src.list(tmp_path, split="test", resolution="full", disp_scale=64)[0]
    np.testing.assert_array_equal(src.load(r0).disp, 2 * truth[r0.id.split("/", 3)[3]])
    with pytest.raises(DataError) as exc:
        src.list(tmp_path, split="test", resolution="half")
    assert "left-image-half-size" in str(exc.value)


def test_drivingstereo_weather_and_missing_disparity_folder(tmp_path):
    truth = drivingstereo_weather_tree(tmp_path, "foggy", 2)
    src = get_source("drivingstereo")
    recs = src.list(tmp_path, split="foggy")
    assert [r.id.split("/", 3)[3] for r in recs] == sorted(truth)
    np.testing.assert_array_equal(src.load(recs[1]).disp, truth[sorted(truth)[1]])
    shutil.rmtree(tmp_path / "foggy" / "disparity-map-half-size")
    with pytest.raises(DataError) as exc:
        src.list(tmp_path, split="foggy")
    assert str(tmp_path / "foggy" / "disparity-map-half-size") in str(exc.value)


def test_drivingstereo_size_mismatch_is_dataerror(tmp_path):
    drivingstereo_weather_tree(tmp_path, "sunny", 1)
    src = get_source("drivingstereo")
    rec = src.list(tmp_path, split="sunny")[0]
    from booster.io import write_image

    write_image(rec.right, np.zeros((H + 2, W, 3), np.uint8))
    with pytest.raises(DataError, match="does not match left"):
        src.load(rec)


def test_sceneflow_splits_subsets_values(tmp_path):
    truth = sceneflow_tree(tmp_path)
    src = get_source("sceneflow")
    train = src.list(tmp_path)
    assert len(train) == 6  # 3 FT3D TRAIN + 2 Monkaa + 1 Driving
    ids = [r.id for r in train]
    assert "sceneflow/flyingthings3d/finalpass/TRAIN/A/0000/0006" in ids
    assert "sceneflow/driving/finalpass/15mm_focallength/scene_backwards/fast/0001" in ids
    assert "sceneflow/monkaa/finalpass/eating_x2/0001" in ids
    for r in train:
        s = src.load(r)
        np.testing.assert_array_equal(s.disp, truth[r.id.split("/", 1)[1]])  # left-view PFM
        assert s.valid is None and s.nonocc is None
        assert r.right.replace("/right/", "/left/") == r.left
    test = src.list(tmp_path, split="test")
    assert [r.id for r in test] == ["sceneflow/flyingthings3d/finalpass/TEST/C/0002/0010"]
    assert len(src.list(tmp_path, split="all")) == 7
    assert len(src.list(tmp_path, subsets=["monkaa"])) == 2
    with pytest.raises(DataError, match="TEST split"):
        src.list(tmp_path, subsets=["monkaa"], split="test")
    s0 = src.load(src.list(tmp_path, subsets=["flyingthings3d"])[0])
    np.testing.assert_array_equal(s0.left, rgb(910))


def test_sceneflow_cleanpass_and_errors(tmp_path):
    sceneflow_tree(tmp_path, frames="cleanpass")
    src = get_source("sceneflow")
    assert len(src.list(tmp_path, frames="cleanpass")) == 6
    with pytest.raises(DataError) as exc:
        src.list(tmp_path)  # finalpass not there
    assert "frames_finalpass" in str(exc.value)
    shutil.rmtree(tmp_path / "Driving")
    with pytest.raises(DataError) as exc:
        src.list(tmp_path, frames="cleanpass", subsets=["driving"])
    assert str(tmp_path / "Driving") in str(exc.value)
    empty = tmp_path / "empty"
    empty.mkdir()
    with pytest.raises(DataError, match="FlyingThings3D"):
        src.list(empty)


def test_drivingstereo_flat_test_half_layout(tmp_path):
    from .trees import put_image, put_png_disp, sparse_disp

    d = sparse_disp(1)
    put_image(tmp_path / "test-left-image" / "seq" / "f0.jpg", rgb(1))
    put_image(tmp_path / "test-right-image" / "seq" / "f0.jpg", rgb(2))
    put_png_disp(tmp_path / "test-disparity-map" / "seq" / "f0.png", d)
    src = get_source("drivingstereo")
    recs = src.list(tmp_path, split="test")
    assert [r.id for r in recs] == ["drivingstereo/test/half/seq/f0"]
    np.testing.assert_array_equal(src.load(recs[0]).disp, d)
