"""Mono depth backends: normalisation, Depth Anything through from_pretrained on a tiny random model."""

import numpy as np
import pytest

from booster.generate.depth import minmax_normalize, normalize_given
from booster.generate.depth.depth_anything import model_input_size


def test_minmax_normalize_range_and_nonfinite():
    d = np.array([[2.0, 4.0], [np.inf, 6.0]], np.float32)
    n = minmax_normalize(d)
    assert n.dtype == np.float32 and n[0, 0] == 0 and abs(n[1, 1] - 1) < 1e-5 and n[1, 0] == 0
    assert (minmax_normalize(np.full((3, 3), 5.0)) == 0).all()  # constant: epsilon, no NaN


def test_normalize_given_keeps_unit_range():
    a = np.linspace(0.2, 0.7, 12, dtype=np.float32).reshape(3, 4)
    assert (normalize_given(a) == a).all()
    b = normalize_given(a * 10)
    assert b.min() == 0 and abs(b.max() - 1) < 1e-5


def test_model_input_size_multiple_of_14_keeps_aspect():
    assert model_input_size(480, 640) == (518, 686)
    h, w = model_input_size(1000, 300)
    assert w == 518 and h % 14 == 0 and abs(h / w - 1000 / 300) < 0.05


@pytest.fixture(scope="module")
def tiny_da_dir(tmp_path_factory):
    from tests.generate.tiny_models import save_tiny_depth_anything

    return save_tiny_depth_anything(tmp_path_factory.mktemp("da") / "tiny-depth-anything")


@pytest.mark.timeout(120)
def test_depth_anything_tiny_model_shapes_range_and_batching(tiny_da_dir):
    import torch

    from booster.generate.depth import build_depth_backend

    be = build_depth_backend("depth_anything", model=str(tiny_da_dir), short_side=56, batch_size=2)
    rng = np.random.default_rng(0)
    ims = [rng.integers(0, 256, (40, 60, 3), dtype=np.uint8) for _ in range(3)]
    ims.append(rng.integers(0, 256, (33, 47, 3), dtype=np.uint8))
    out = be(ims)
    assert [o.shape for o in out] == [(40, 60)] * 3 + [(33, 47)]
    for o in out:
        assert o.dtype == np.float32 and o.min() == 0.0 and o.max() <= 1.0 and np.isfinite(o).all()
    # batching does not change results
    single = be([ims[1]])[0]
    np.testing.assert_allclose(single, out[1], atol=1e-5)
    # the same numbers as running the loaded network by hand on the documented pre-processing
    import torch.nn.functional as F

    x = torch.from_numpy(ims[3]).permute(2, 0, 1)[None].float() / 255
    x = F.interpolate(x, size=model_input_size(33, 47, 56), mode="bicubic", align_corners=False).clamp(0, 1)
    x = (x - torch.tensor([0.485, 0.456, 0.406]).view(1, 3, 1, 1)) / torch.tensor([0.229, 0.224, 0.225]).view(1, 3, 1, 1)
    with torch.no_grad():
        raw = be.net(pixel_values=x).predicted_depth[:, None]
    raw = F.interpolate(raw, size=(33, 47), mode="bilinear", align_corners=False)[0, 0].numpy()
    np.testing.assert_allclose(out[3], minmax_normalize(raw), atol=1e-5)


def test_depth_anything_missing_model_is_a_user_error(tmp_path):
    from booster.errors import ConfigError
    from booster.generate.depth import build_depth_backend

    with pytest.raises(ConfigError, match="depth: given"):
        build_depth_backend("depth_anything", model=str(tmp_path / "missing"))
