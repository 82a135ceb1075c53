"""MixedSampler: ratios, determinism, disjoint shards, resume, config errors."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from booster.data.mixing import DEFAULT_RATIOS, MixedDataset, MixedIndex, MixedSampler, allocate_counts
from booster.errors import ConfigError

LENGTHS = [5000, 6000, 1000]


def test_default_ratios_hold_over_an_epoch():
    s = MixedSampler(LENGTHS, DEFAULT_RATIOS, seed=3, epoch_length=1200)
    src = np.array([d.source for d in s])
    counts = np.bincount(src, minlength=3)
    assert counts.tolist() == [500, 600, 100]
    # ratios also hold locally: every window of 120 draws is within a few samples of 50:60:10
    win = np.stack([np.bincount(src[i : i + 120], minlength=3) for i in range(0, 1200, 120)])
    assert np.abs(win - np.array([50, 60, 10])).max() <= 20


def test_empirical_ratios_many_draws_uneven_stores():
    # small stores cycled with fresh permutations, several epochs
    s = MixedSampler([7, 30, 3], {"a": 5, "b": 6, "c": 1}, seed=1, epoch_length=997)
    draws = []
    for e in range(5):
        s.set_epoch(e)
        draws += list(s)
    src = np.array([d.source for d in draws])
    frac = np.bincount(src, minlength=3) / len(src)
    np.testing.assert_allclose(frac, np.array([5, 6, 1]) / 12, atol=0.005)
    idx = np.array([d.index for d in draws])
    for k, n in enumerate([7, 30, 3]):
        assert idx[src == k].max() < n and idx[src == k].min() >= 0


def test_allocate_counts_sums_exactly():
    for total in [1, 2, 11, 12, 13, 1001]:
        c = allocate_counts(total, [5, 6, 1])
        assert sum(c) == total
        assert all(abs(ci - total * r / 12) < 1 for ci, r in zip(c, [5, 6, 1]))


def test_deterministic_by_seed_and_epoch():
    a = list(MixedSampler(LENGTHS, DEFAULT_RATIOS, seed=7, epoch=2, epoch_length=300))
    b = list(MixedSampler(LENGTHS, DEFAULT_RATIOS, seed=7, epoch=2, epoch_length=300))
    c = list(MixedSampler(LENGTHS, DEFAULT_RATIOS, seed=7, epoch=3, epoch_length=300))
    d = list(MixedSampler(LENGTHS, DEFAULT_RATIOS, seed=8, epoch=2, epoch_length=300))
    assert a == b
    assert a != c and a != d


def test_two_workers_disjoint_and_cover_the_epoch():
    kw = dict(lengths=LENGTHS, ratios=DEFAULT_RATIOS, seed=0, epoch_length=1201)
    r0 = list(MixedSampler(rank=0, world_size=2, **kw))
    r1 = list(MixedSampler(rank=1, world_size=2, **kw))
    assert len(r0) == len(r1) == 600  # cut to a multiple of the world size
    k0 = {(d.source, d.index) for d in r0}
    k1 = {(d.source, d.index) for d in r1}
    assert len(k0) == 600 and len(k1) == 600  # no repeats inside a rank
    assert not k0 & k1  # disjoint samples
    full = [(d.source, d.index) for d in MixedSampler(**kw)][:1200]
    assert sorted(k0 | k1) == sorted(full)  # together they are the single-worker epoch


def test_resume_mid_epoch_gives_same_continuation():
    kw = dict(lengths=LENGTHS, ratios=DEFAULT_RATIOS, seed=5, epoch=1, epoch_length=400, rank=1, world_size=2)
    ref = list(MixedSampler(**kw))
    s = MixedSampler(**kw)
    head = list(itertools.islice(iter(s), 37))
    state = s.state_dict()
    assert state["position"] == 37
    t = MixedSampler(**{**kw, "epoch": 0})
    t.load_state_dict(state)
    tail = list(t)
    assert head + tail == ref
    # explicit position (a DataLoader prefetches ahead of what the loop consumed)
    u = MixedSampler(**{**kw, "epoch": 0})
    u.load_state_dict(s.state_dict(position=10))
    assert list(u) == ref[10:]


def test_resume_with_other_world_size_is_refused():
    s = MixedSampler(LENGTHS, DEFAULT_RATIOS, world_size=2)
    t = MixedSampler(LENGTHS, DEFAULT_RATIOS, world_size=1)
    with pytest.raises(ConfigError, match="workers"):
        t.load_state_dict(s.state_dict())


@pytest.mark.parametrize(
    "ratios,match",
    [
        ({"a": 0, "b": 0, "c": 0}, "field 'ratios'"),
        ({"a": 1, "b": -2, "c": 1}, "field 'ratios.b'"),
        ({"a": 1, "b": float("nan"), "c": 1}, "field 'ratios.b'"),
        ({"a": 1, "b": "x", "c": 1}, "field 'ratios.b'"),
    ],
)
def test_bad_ratios_rejected_naming_field(ratios, match):
    with pytest.raises(ConfigError, match=match):
        MixedSampler(LENGTHS, ratios)


def test_zero_ratio_source_never_drawn_and_empty_store_rejected():
    s = MixedSampler([10, 10, 0], {"a": 1, "b": 1, "c": 0}, epoch_length=100)
    assert {d.source for d in s} == {0, 1}
    with pytest.raises(ConfigError, match="ratios.c"):
        MixedSampler([10, 10, 0], {"a": 1, "b": 1, "c": 1})


def test_mixed_dataset_routes_draws_and_seeds():
    stores = [list("abc"), list("xyz")]
    ds = MixedDataset(stores)
    assert ds[MixedIndex(1, 2, 0)] == "z"
    ds2 = MixedDataset(stores, item_fn=lambda st, i, seed: (st[i], seed))
    assert ds2[(0, 1, 99)] == ("b", 99)
    # seeds are per draw: distinct across an epoch
    seeds = [d.seed for d in MixedSampler([3, 3], [1, 1], epoch_length=50)]
    assert len(set(seeds)) == 50
