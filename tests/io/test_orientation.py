"""EXIF orientation: all eight tags give what Pillow's exif_transpose shows; stereo reads stay as stored."""

from __future__ import annotations

import numpy as np
import pytest

from booster.io import read_image
from booster.io.orientation import ORIENTATIONS, apply_orientation


def _photo(h=24, w=40):
    """An asymmetric, JPEG-friendly picture: smooth ramps plus one bright block near the top-left."""
    y, x = np.mgrid[0:h, 0:w]
    img = np.stack([x * 255 // (w - 1), y * 255 // (h - 1), np.full_like(x, 60)], -1).astype(np.uint8)
    img[2:8, 3:12] = (255, 255, 255)
    return img


def _jpeg_with_orientation(path, img, tag):
    from PIL import Image

    im = Image.fromarray(img)
    exif = im.getexif()
    exif[0x0112] = tag  # Orientation
    im.save(path, exif=exif, quality=98)


@pytest.mark.parametrize("tag", sorted(ORIENTATIONS))
def test_each_tag_matches_pillow_exif_transpose(tmp_path, tag):
    from PIL import Image, ImageOps

    img = _photo()
    p = tmp_path / f"o{tag}.jpg"
    _jpeg_with_orientation(p, img, tag)
    want = np.asarray(ImageOps.exif_transpose(Image.open(p)).convert("RGB")).astype(int)
    got = read_image(p, orient=True).astype(int)
    assert got.shape == want.shape
    assert np.abs(got - want).mean() < 3  # JPEG decoders may differ by a level or two, never by a turn
    if tag != 1:  # the same pixels without turning are far from the upright image (or of another shape)
        raw = read_image(p).astype(int)
        assert raw.shape != want.shape or np.abs(raw - want).mean() > 20
        assert raw.shape == img.shape  # stored pixels unless asked: stereo views are never turned


def test_apply_orientation_inverts_and_leaves_unknown_tags():
    a = np.arange(2 * 3 * 1).reshape(2, 3, 1)
    assert apply_orientation(a, 6).shape == (3, 2, 1) and apply_orientation(a, 8).shape == (3, 2, 1)
    # rotating clockwise then counter-clockwise is the identity; 3 twice is the identity
    assert (apply_orientation(apply_orientation(a, 6), 8) == a).all()
    assert (apply_orientation(apply_orientation(a, 3), 3) == a).all()
    for tag in (0, 1, 9, -4):
        assert (apply_orientation(a, tag) == a).all()


def test_generator_inputs_are_upright(tmp_path):
    from booster.generate.config import GenerateConfig
    from booster.generate.inputs import file_items, load_item

    img = _photo()
    _jpeg_with_orientation(tmp_path / "portrait.jpg", img, 6)  # stored landscape, shown rotated clockwise
    (item,) = file_items(tmp_path)
    got, _, _ = load_item(item, GenerateConfig(depth="depth_anything", min_side=8))
    assert got.shape == (40, 24, 3)
    # the bright block, top-left when stored, is top-right once turned clockwise
    assert got[3:12, -8:-2].mean() > 240 and got[3:12, 2:8].mean() < 200
