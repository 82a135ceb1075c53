"""Actor pool sizes of the depth, SD-inpainting and pseudo-label stages: ``workers`` alone is a fixed pool,
``min_workers`` / ``max_workers`` an autoscaling one; min > max is refused; the sizes are execution fields
(a resized pool reuses cached outputs); and a Ray Data stage with an autoscaling 1..2 pool completes."""

from __future__ import annotations

import pytest

from booster.config import parse_config
from booster.errors import ConfigError
from booster.generate.config import GenerateConfig, PseudoLabelConfig, actor_pool_strategy
from booster.generate.fanout import fill_actor_calls


def _gen(**over) -> GenerateConfig:
    return parse_config(GenerateConfig, over, source="test generate config")


def test_workers_alone_is_a_fixed_pool():
    cfg = _gen(depth={"workers": 8}, inpaint={"method": "sd", "workers": 3})
    assert cfg.depth.pool_size == (8, 8) and cfg.inpaint.pool_size == (3, 3)
    s = actor_pool_strategy(cfg.depth)
    assert (s.min_size, s.max_size) == (8, 8)


def test_min_and_max_make_an_autoscaling_pool():
    cfg = _gen(depth={"min_workers": 1, "max_workers": 8}, inpaint={"method": "sd", "workers": 2, "max_workers": 6})
    assert cfg.depth.pool_size == (1, 8)
    assert cfg.inpaint.pool_size == (2, 6)  # workers is the floor when min_workers is not given
    s = actor_pool_strategy(cfg.inpaint)
    assert (s.min_size, s.max_size) == (2, 6)
    pl = PseudoLabelConfig(min_workers=2, max_workers=4)
    s = actor_pool_strategy(pl)
    assert (s.min_size, s.max_size) == (2, 4)
    assert PseudoLabelConfig(min_workers=3).pool_size == (3, 3)  # max defaults up to the floor


@pytest.mark.parametrize("section", ["depth", "inpaint"])
def test_min_above_max_is_refused(section):
    with pytest.raises(ConfigError, match="min_workers 5 is more than max_workers 2"):
        _gen(**{section: {"min_workers": 5, "max_workers": 2}})
    with pytest.raises(ValueError, match="min_workers"):
        PseudoLabelConfig(workers=4, max_workers=2)


def test_pool_sizes_do_not_change_the_cache_key():
    a = _gen(depth={"workers": 1}, inpaint={"method": "sd"})
    b = _gen(depth={"min_workers": 1, "max_workers": 8}, inpaint={"method": "sd", "max_workers": 4})
    assert a.result_hash() == b.result_hash()
    assert a.result_hash() != _gen(depth={"workers": 1, "short_side": 266}, inpaint={"method": "sd"}).result_hash()


class _Double:
    def __call__(self, batch):
        batch["id"] = batch["id"] * 2
        return batch


@pytest.mark.slow  # Ray Data start-up and actor creation: 10-60 s on the shared 2 cores
@pytest.mark.timeout(120)
def test_autoscaling_pool_of_one_to_two_actors_completes(ray_session):
    import ray.data

    pool = PseudoLabelConfig(min_workers=1, max_workers=2)
    ds = ray.data.range(16, override_num_blocks=8).map_batches(
        _Double, batch_size=2, compute=actor_pool_strategy(pool), num_cpus=0.5)
    assert sorted(r["id"] for r in ds.take_all()) == [2 * i for i in range(16)]


def test_a_writing_fill_actor_runs_several_calls_at_once_and_an_sd_one_a_single_call():
    """Ray runs ``calls_per_actor`` calls of one actor in threads at once (the upload of a shard overlaps the
    next batch's compute); one call at a time stays the default, and what an SD fill gets."""
    cfg = _gen(inpaint={"method": "telea", "workers": 2})
    one = actor_pool_strategy(cfg.inpaint)
    assert not one.enable_true_multi_threading and one.max_concurrent_calls_per_actor in (None, 1)
    assert cfg.writer_calls == 4  # the default: a shard's upload to S3 hidden behind three others' compute
    two = actor_pool_strategy(cfg.inpaint, calls_per_actor=cfg.writer_calls)
    assert two.enable_true_multi_threading and two.max_concurrent_calls_per_actor == 4
    assert (two.min_size, two.max_size) == (2, 2)
    assert fill_actor_calls(cfg) == 4
    assert fill_actor_calls(_gen(inpaint={"method": "telea"}, writer_calls=2)) == 2
    assert fill_actor_calls(_gen(inpaint={"method": "telea"}, writer="tasks")) == 1  # nothing to upload
    assert fill_actor_calls(_gen(inpaint={"method": "sd"}, writer="fill_worker")) == 1  # SD: one call at a time
