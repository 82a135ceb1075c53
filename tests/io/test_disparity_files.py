"""16-bit PNG disparity, EXR and the read_disparity dispatcher."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from booster.errors import DataError
from booster.io import (
    read_disparity,
    read_disparity_png,
    read_exr,
    read_image_raw,
    write_disparity_png,
    write_exr,
    write_image,
    write_pfm,
)


@pytest.mark.parametrize("scale", [256.0, 128.0])
def test_png_values_are_raw_over_scale(tmp_path, scale):
    raw = np.array([[0, 1, 256], [512, 1000, 65535]], np.uint16)
    p = write_image(tmp_path / "d.png", raw)  # what KITTI / DrivingStereo files contain
    d = read_disparity_png(p, scale=scale)
    assert d.dtype == np.float32
    np.testing.assert_array_equal(d, raw.astype(np.float32) / scale)
    assert d[0, 0] == 0  # 0 = invalid stays 0


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(
    raw=hnp.arrays(np.uint16, st.tuples(st.integers(1, 8), st.integers(1, 12))),
    scale=st.sampled_from([256.0, 128.0, 64.0]),
)
def test_png_round_trip_exact(tmp_path, raw, scale):
    disp = raw.astype(np.float32) / np.float32(scale)  # representable values
    p = write_disparity_png(tmp_path / "d.png", disp, scale=scale)
    np.testing.assert_array_equal(read_image_raw(p), raw)
    np.testing.assert_array_equal(read_disparity_png(p, scale=scale), disp)


def test_png_writer_invalid_and_tiny(tmp_path):
    disp = np.array([[np.inf, np.nan, -3.0, 0.0, 1e-6, 2.5]], np.float32)
    p = write_disparity_png(tmp_path / "d.png", disp)
    np.testing.assert_array_equal(read_image_raw(p), [[0, 0, 0, 0, 1, 640]])


def test_png_writer_overflow_is_error(tmp_path):
    with pytest.raises(DataError, match="does not fit"):
        write_disparity_png(tmp_path / "d.png", np.full((2, 2), 300.0, np.float32), scale=256.0)


def test_8bit_png_is_not_a_disparity(tmp_path):
    p = write_image(tmp_path / "rgb.png", np.zeros((4, 4, 3), np.uint8))
    with pytest.raises(DataError, match="16-bit") as exc:
        read_disparity_png(p)
    assert str(p) in str(exc.value)


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(arr=hnp.arrays(np.float32, st.tuples(st.integers(1, 8), st.integers(1, 12)),
                      elements=st.floats(width=32, allow_nan=False)))
def test_exr_round_trip_bit_exact(tmp_path, arr):
    p = write_exr(tmp_path / "d.exr", arr)
    back = read_exr(p)
    assert back.dtype == np.float32 and back.shape == arr.shape
    np.testing.assert_array_equal(back.view(np.uint32), arr.view(np.uint32))


def test_exr_multichannel_and_half(tmp_path):
    arr = np.random.default_rng(1).normal(size=(8, 12, 3)).astype(np.float32)
    np.testing.assert_array_equal(read_exr(write_exr(tmp_path / "c.exr", arr)), arr)
    h = np.random.default_rng(2).normal(size=(8, 12)).astype(np.float16)
    np.testing.assert_array_equal(read_exr(write_exr(tmp_path / "h.exr", h)), h.astype(np.float32))


def test_read_disparity_dispatch_and_cleaning(tmp_path):
    d = np.array([[1.5, np.inf, -2.0], [np.nan, 0.0, 7.25]], np.float32)
    clean = np.array([[1.5, 0, 0], [0, 0, 7.25]], np.float32)
    np.testing.assert_array_equal(read_disparity(write_pfm(tmp_path / "d.pfm", d)), clean)
    np.testing.assert_array_equal(read_disparity(write_exr(tmp_path / "d.exr", d)), clean)
    np.testing.assert_array_equal(read_disparity(write_disparity_png(tmp_path / "d.png", d, 128.0), scale=128.0), clean)
    rgb = np.stack([d, d + 1, d + 2], axis=2)
    np.testing.assert_array_equal(read_disparity(write_pfm(tmp_path / "c.pfm", rgb)), clean)
    with pytest.raises(DataError, match="unknown disparity file type"):
        read_disparity(tmp_path / "d.npy")


@pytest.mark.parametrize("name", ["bad.exr", "bad.png"])
def test_text_named_as_disparity(tmp_path, name):
    p = tmp_path / name
    p.write_text("not a disparity file")
    with pytest.raises(DataError) as exc:
        read_disparity(p)
    assert str(p) in str(exc.value) and "cannot read" in str(exc.value)


def test_truncated_exr(tmp_path):
    p = write_exr(tmp_path / "d.exr", np.random.default_rng(3).normal(size=(64, 64)).astype(np.float32))
    data = p.read_bytes()
    t = tmp_path / "t.exr"
    t.write_bytes(data[: len(data) // 2])
    with pytest.raises(DataError) as exc:
        read_exr(t)
    assert str(t) in str(exc.value)
