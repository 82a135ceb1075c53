"""Known disparities through the whole runner (loader -> predictor -> padding -> metrics -> tables -> files)."""

import math

import numpy as np
import pytest

from booster.evaluate.config import EvalConfig
from booster.evaluate.datasets import InMemoryLoader
from booster.evaluate.predictors import OraclePredictor
from booster.evaluate.runner import evaluate_model
from tests.evaluate.helpers import MEMORY_PROTOCOL, three_samples

N0, N1 = 48 * 64, 32 * 64  # valid pixels of pair-00 and pair-01
LOCAL = EvalConfig(local=True, mlflow=False, figures=False)


def run(pred, cfg=LOCAL, out=None):
    return evaluate_model(pred, MEMORY_PROTOCOL, cfg, loader=InMemoryLoader(three_samples()), out_dir=out)


def test_ground_truth_is_perfect():
    r = run(OraclePredictor())
    for agg in ("per_image", "pooled"):
        assert all(v == 0.0 for v in r.summary[agg].values()), r.summary[agg]
    t = r.per_image.set_index("id")
    assert t.loc["pair-00", "n_valid"] == N0 and t.loc["pair-01", "n_valid"] == N1
    assert t.loc["pair-02", "n_valid"] == 0 and math.isnan(t.loc["pair-02", "epe"])


def test_plus_one_pixel():
    r = run(OraclePredictor(offset=1.0))
    for agg in ("per_image", "pooled"):
        s = r.summary[agg]
        assert s["epe"] == 1.0
        assert s["bad_0.5"] == 100.0
        assert s["bad_1"] == 0.0 and s["bad_2"] == 0.0 and s["bad_3"] == 0.0  # > is strict
        assert s["d1"] == 0.0


def test_planted_outlier_region_per_image_and_pooled():
    # +10 px in rows 0..7, cols 0..15 = 128 px: valid in pair-00 only (pair-01's first 16 rows are invalid).
    r = run(OraclePredictor(outlier_box=(0, 8, 0, 16), outlier_add=10.0))
    per, pooled = r.summary["per_image"], r.summary["pooled"]
    # per-image mean over the two images with valid pixels (pair-02 excluded)
    assert per["epe"] == pytest.approx((10 * 128 / N0 + 0) / 2, abs=1e-12)
    assert per["d1"] == pytest.approx((100 * 128 / N0) / 2, abs=1e-12)
    assert per["bad_3"] == pytest.approx((100 * 128 / N0) / 2, abs=1e-12)
    # pooled over all N0 + N1 pixels (pair-02 adds none)
    assert pooled["epe"] == pytest.approx(10 * 128 / (N0 + N1), abs=1e-12)
    assert pooled["d1"] == pytest.approx(100 * 128 / (N0 + N1), abs=1e-12)


def test_runner_pads_for_predictors_that_need_a_multiple():
    # the oracle raises unless its input is a multiple of 32; 48x64 -> padded to 64x64 and cropped back
    r = run(OraclePredictor(offset=1.0, multiple=32))
    assert r.summary["pooled"]["epe"] == 1.0 and r.summary["pooled"]["bad_1"] == 0.0


def test_files_and_figures_written(tmp_path):
    cfg = EvalConfig(local=True, mlflow=False, figures=True)
    r = run(OraclePredictor(outlier_box=(0, 8, 0, 16)), cfg, out=tmp_path)
    d = tmp_path / "memory" / "oracle"
    for name in ("per_image.csv", "per_image.parquet", "summary.json", "protocol.json", "grid.png",
                 "error_hist.png", "pred/pair-00.npy"):
        assert (d / name).is_file(), name
    import pandas as pd

    back = pd.read_parquet(d / "per_image.parquet")
    assert list(back["id"]) == ["pair-00", "pair-01", "pair-02"]
    assert np.load(d / "pred" / "pair-00.npy").shape == (48, 64)
    assert {p.name for p in r.figures} == {"grid.png", "error_hist.png"}


@pytest.mark.ray
@pytest.mark.timeout(120)
def test_ray_mode_equals_local_mode(ray_session):
    pred = OraclePredictor(outlier_box=(0, 8, 0, 16), outlier_add=10.0)
    local = run(pred)
    on_ray = run(pred, EvalConfig(local=False, mlflow=False, figures=False, shard_size=1, num_workers=2))
    assert on_ray.summary == local.summary
    assert list(on_ray.per_image["id"]) == list(local.per_image["id"])


def test_actor_count_never_exceeds_what_the_cluster_can_place():
    from booster.errors import UserError
    from booster.evaluate.runner import actor_count

    assert actor_count(2, 10, 0.5, 0.0, {"CPU": 2.0}) == 2
    assert actor_count(4, 10, 0.5, 1.0, {"CPU": 16.0, "GPU": 1.0}) == 1  # one GPU: one actor
    assert actor_count(4, 3, 0.5, 0.0, {"CPU": 8.0}) == 3  # no more actors than shards
    with pytest.raises(UserError, match="cannot place"):
        actor_count(2, 10, 4.0, 0.0, {"CPU": 2.0})


def test_evaluation_actors_ask_for_a_gpu_when_the_cluster_has_one():
    """The decision follows the cluster, not the process that starts the actors (a CPU-only head node)."""
    from booster.evaluate.runner import gpus_per_worker

    assert gpus_per_worker(True, None, {"CPU": 8.0, "GPU": 4.0}) == 1.0
    assert gpus_per_worker(True, None, {"CPU": 8.0}) == 0.0
    assert gpus_per_worker(False, None, {"CPU": 8.0, "GPU": 4.0}) == 0.0  # SGBM never needs one
    assert gpus_per_worker(True, 0.5, {"CPU": 8.0}) == 0.5  # an explicit setting wins
