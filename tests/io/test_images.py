"""8/16-bit images: bit-exact round trips, conversions to uint8 RGB, errors naming path + reason."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp
from PIL import Image

from booster.errors import DataError
from booster.io import read_image, read_image_raw, write_image

RNG = np.random.default_rng(0)


@pytest.mark.parametrize("ext", [".png", ".tif"])
@pytest.mark.parametrize("dtype", [np.uint8, np.uint16])
@pytest.mark.parametrize("channels", [1, 3, 4])
def test_round_trip_exact(tmp_path, ext, dtype, channels):
    hi = np.iinfo(dtype).max
    shape = (8, 12) if channels == 1 else (8, 12, channels)
    arr = RNG.integers(0, hi + 1, size=shape, dtype=np.uint64).astype(dtype)
    arr.flat[0], arr.flat[1] = 0, hi
    p = write_image(tmp_path / f"im{ext}", arr)
    back = read_image_raw(p)
    assert back.dtype == dtype and back.shape == arr.shape
    np.testing.assert_array_equal(back, arr)


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(arr=hnp.arrays(np.uint16, st.tuples(st.integers(1, 9), st.integers(1, 9), st.sampled_from([1, 3]))))
def test_round_trip_png16_property(tmp_path, arr):
    p = write_image(tmp_path / "h.png", arr)
    np.testing.assert_array_equal(read_image_raw(p), arr[:, :, 0] if arr.shape[2] == 1 else arr)


def test_read_image_gray_to_rgb(tmp_path):
    g = RNG.integers(0, 256, (8, 12), dtype=np.uint8)
    p = write_image(tmp_path / "g.png", g)
    rgb = read_image(p)
    assert rgb.shape == (8, 12, 3) and rgb.dtype == np.uint8
    for c in range(3):
        np.testing.assert_array_equal(rgb[:, :, c], g)


def test_read_image_16bit_rescaled(tmp_path):
    v8 = RNG.integers(0, 256, (8, 12, 3), dtype=np.uint8)
    p = write_image(tmp_path / "h.png", (v8.astype(np.uint16) * 257))  # exact 8->16 bit widening
    np.testing.assert_array_equal(read_image(p), v8)


def test_read_image_alpha_dropped(tmp_path):
    rgba = RNG.integers(0, 256, (8, 12, 4), dtype=np.uint8)
    p = write_image(tmp_path / "a.png", rgba)
    np.testing.assert_array_equal(read_image(p), rgba[:, :, :3])
    ga = np.stack([rgba[:, :, 0], rgba[:, :, 3]], axis=2)
    Image.fromarray(ga, mode="LA").save(tmp_path / "la.png")
    np.testing.assert_array_equal(read_image(tmp_path / "la.png"), np.repeat(ga[:, :, :1], 3, axis=2))


def test_read_image_palette(tmp_path):
    g = RNG.integers(0, 256, (8, 12), dtype=np.uint8)
    Image.fromarray(g).convert("P").save(tmp_path / "p.png")
    expected = np.array(Image.open(tmp_path / "p.png").convert("RGB"))
    np.testing.assert_array_equal(read_image(tmp_path / "p.png"), expected)


def test_read_image_cmyk_tiff(tmp_path):
    rgb = RNG.integers(0, 256, (8, 12, 3), dtype=np.uint8)
    Image.fromarray(rgb).convert("CMYK").save(tmp_path / "c.tif")
    expected = np.array(Image.open(tmp_path / "c.tif").convert("RGB"))
    out = read_image(tmp_path / "c.tif")
    assert out.shape == (8, 12, 3) and out.dtype == np.uint8
    assert np.abs(out.astype(int) - expected.astype(int)).max() <= 1


def test_read_image_jpeg(tmp_path):
    rgb = np.full((8, 16, 3), (200, 30, 90), np.uint8)
    Image.fromarray(rgb).save(tmp_path / "j.jpg", quality=95)
    out = read_image(tmp_path / "j.jpg")
    assert out.shape == (8, 16, 3)
    assert np.abs(out.astype(int) - rgb.astype(int)).max() <= 6  # lossy, but the colour is right


def test_write_image_rejects_float_and_16bit_jpeg(tmp_path):
    with pytest.raises(DataError, match="uint8 or uint16"):
        write_image(tmp_path / "f.png", np.zeros((4, 4), np.float32))
    with pytest.raises(DataError, match="16-bit"):
        write_image(tmp_path / "x.jpg", np.zeros((4, 4), np.uint16))
    with pytest.raises(DataError, match="does not exist"):
        write_image(tmp_path / "nodir" / "x.png", np.zeros((4, 4), np.uint8))


def _truncated_png(tmp_path):
    p = write_image(tmp_path / "full.png", RNG.integers(0, 256, (32, 32, 3), dtype=np.uint8))
    data = p.read_bytes()
    t = tmp_path / "trunc.png"
    t.write_bytes(data[: len(data) // 2])
    return t


@pytest.mark.parametrize("kind", ["text", "empty", "truncated", "missing", "directory"])
def test_bad_image_files(tmp_path, kind):
    if kind == "text":
        p = tmp_path / "text.png"
        p.write_text("this is not an image\n")
        reason = "cannot read image"
    elif kind == "empty":
        p = tmp_path / "zero.png"
        p.write_bytes(b"")
        reason = "empty"
    elif kind == "truncated":
        p = _truncated_png(tmp_path)
        reason = "cannot read image"
    elif kind == "missing":
        p = tmp_path / "missing.png"
        reason = "not found"
    else:
        p = tmp_path / "adir.png"
        p.mkdir()
        reason = "directory"
    for fn in (read_image, read_image_raw):
        with pytest.raises(DataError) as exc:
            fn(p)
        assert str(p) in str(exc.value) and reason in str(exc.value)
