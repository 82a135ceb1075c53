"""Predictors: padding/cropping, SGBM on pairs with known shift, invalid fill, checkpoint round trip."""

import numpy as np
import pytest

from booster.data.sample import StereoSample
from booster.evaluate.config import EvalConfig, SGBMConfig
from booster.evaluate.datasets import InMemoryLoader
from booster.evaluate.padding import crop_back, pad_image, pads_for
from booster.evaluate.predictors import SGBMPredictor, fill_invalid_nearest_left
from booster.evaluate.runner import eval_key, evaluate_model
from tests.evaluate.helpers import MEMORY_PROTOCOL


def test_pad_crop_round_trip():
    assert pads_for(48, 64, 32) == (8, 8, 0, 0)
    assert pads_for(50, 70, 32) == (7, 7, 13, 13) and pads_for(33, 31, 32) == (15, 16, 0, 1)
    img = np.arange(50 * 70, dtype=np.float32).reshape(50, 70)
    pads = pads_for(50, 70, 32)
    padded = pad_image(img, pads)
    assert padded.shape == (64, 96)
    assert np.array_equal(crop_back(padded, pads), img)


def test_fill_invalid_nearest_left():
    d = np.array([[0, 5, 0, 0, 7], [0, 0, 0, 0, 0]], np.float32)
    inv = d == 0
    assert fill_invalid_nearest_left(d, inv).tolist() == [[5, 5, 5, 5, 7], [0, 0, 0, 0, 0]]


def shifted_pair(shift: int, h: int = 64, w: int = 160, seed: int = 0) -> StereoSample:
    """Right view = left view shifted by ``shift`` px (x_right = x_left - shift), textured noise."""
    import cv2

    rng = np.random.default_rng(seed)
    big = cv2.GaussianBlur(rng.integers(0, 256, (h, w + shift, 3), dtype=np.uint8), (3, 3), 0)
    left, right = big[:, :w], big[:, shift:]  # left[x] = right[x - shift]
    disp = np.full((h, w), float(shift), np.float32)
    disp[:, :shift] = 0.0  # no match exists left of the shift
    return StereoSample(id=f"shift-{shift}", source="memory", left=np.ascontiguousarray(left),
                        right=np.ascontiguousarray(right), disp=disp)


def test_sgbm_recovers_a_constant_shift():
    sample = shifted_pair(9)
    pred = SGBMPredictor(SGBMConfig(num_disparities=32)).predict(sample.left, sample.right)
    inner = pred[8:-8, 40:-8]
    assert np.mean(np.abs(inner - 9.0) <= 1.0) > 0.95
    assert (pred[:, :32] == 0).all()  # left border SGBM cannot match -> invalid -> 0 (counted as error)


def test_sgbm_search_range_comes_from_protocol():
    p = SGBMPredictor().bind(MEMORY_PROTOCOL)  # search_range 16
    assert p.num_disparities() == 16
    assert SGBMPredictor(SGBMConfig(num_disparities=40)).bind(MEMORY_PROTOCOL).num_disparities() == 48


@pytest.mark.timeout(120)
def test_checkpoint_predictor_through_runner(tiny_checkpoint, tmp_path):
    import torch

    from booster.evaluate.predictors import CheckpointPredictor
    from booster.models import save_checkpoint

    ck, model = tiny_checkpoint
    pred = CheckpointPredictor(ck, iters=1)
    samples = [shifted_pair(4, h=64, w=128, seed=s) for s in (1, 2)]
    samples[1].id = "shift-4b"
    r = evaluate_model(pred, MEMORY_PROTOCOL, EvalConfig(local=True, mlflow=False, figures=False),
                       loader=InMemoryLoader(samples))
    assert len(r.per_image) == 2 and np.isfinite(r.per_image["epe"]).all()
    assert r.identity["weights_sha256"] == pred.weights_sha256
    # the prediction is the model's own forward on the pair
    with torch.no_grad():
        left_t = torch.from_numpy(samples[0].left).permute(2, 0, 1)[None].float()
        right_t = torch.from_numpy(samples[0].right).permute(2, 0, 1)[None].float()
        direct = model.eval()(left_t, right_t, iters=1)["disp"][0, 0].numpy()
    assert np.allclose(pred.predict(samples[0].left, samples[0].right), direct, atol=1e-4)
    # other weights or other iterations -> other reuse key
    ids = [s.id for s in samples]
    with torch.no_grad():
        p0 = next(model.parameters())
        p0.add_(1e-3)
        save_checkpoint(model, tmp_path / "ck2")
        p0.sub_(1e-3)  # the session fixture's model stays as saved
    assert eval_key(CheckpointPredictor(tmp_path / "ck2", iters=1), MEMORY_PROTOCOL, ids) != eval_key(
        pred, MEMORY_PROTOCOL, ids)
    assert eval_key(CheckpointPredictor(ck, iters=2), MEMORY_PROTOCOL, ids) != eval_key(pred, MEMORY_PROTOCOL, ids)
    assert eval_key(CheckpointPredictor(ck, iters=1), MEMORY_PROTOCOL, ids) == eval_key(pred, MEMORY_PROTOCOL, ids)
