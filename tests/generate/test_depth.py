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


class _RecordingNet:
    """Stands in for the network: records what it is fed, returns a known depth map."""

    def __init__(self, depth_fn):
        self.depth_fn, self.inputs = depth_fn, []

    def __call__(self, pixel_values):
        import torch

        self.inputs.append(pixel_values.clone())
        b, _, h, w = pixel_values.shape

        class Out:
            predicted_depth = self.depth_fn(b, h, w).to(torch.float32)
        return Out()


@pytest.mark.timeout(120)
def test_depth_anything_preprocessing_matches_the_documented_constants(tiny_da_dir):
    """A constant colour reaches the network as (c/255 - ImageNet mean) / ImageNet std per channel, at the
    documented size, with the image the right way up; a known depth ramp comes back as [0, 1] increasing the
    same way, at the input size."""
    import torch

    from booster.generate.depth import build_depth_backend

    be = build_depth_backend("depth_anything", model=str(tiny_da_dir), short_side=56, batch_size=2)
    be.net = _RecordingNet(lambda b, h, w: torch.arange(w, dtype=torch.float32).expand(b, h, w) * 3.0 + 7.0)
    img = np.empty((33, 47, 3), np.uint8)
    img[...] = (255, 0, 128)
    img[:, :10] = 0  # a dark band on the left
    out = be([img])[0]
    x = be.net.inputs[0][0].numpy()
    assert x.shape == (3, 56, 84)  # model_input_size(33, 47, 56): short side 56, 47*56/33 = 79.8 -> 84 (mult. of 14)
    expected = [(1.0 - 0.485) / 0.229, (0.0 - 0.456) / 0.224, (128 / 255 - 0.406) / 0.225]
    for c in range(3):
        np.testing.assert_allclose(x[c, :, -20:], expected[c], atol=1e-5)  # far from the band's edge
    assert x[0, :, :5].max() < (0.05 - 0.485) / 0.229  # the dark band stays on the left
    assert out.shape == (33, 47) and out.min() == 0.0 and abs(out.max() - 1.0) < 1e-5
    row = out[16]
    assert (np.diff(row) >= -1e-6).all() and row[0] == 0.0  # the ramp increases left to right


def test_depth_anything_missing_model_is_a_user_error(tmp_path):
    from booster.errors import ConfigError
    from booster.generate.depth import build_depth_backend

    with pytest.raises(ConfigError, match="depth: given"):
        build_depth_backend("depth_anything", model=str(tmp_path / "missing"))
