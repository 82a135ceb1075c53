"""The DSSI ablation's direction (benchmarks/dssi.py): on procedural scenes with 5 % LiDAR-like labels and
their dense given mono, the ``small`` booster model trained with sparse + DSSI (the default units and beta)
beats sparse-only training on held-out dense EPE (all pixels), for both seeds.

Deterministic (one torch thread, fixed scenes, fixed init and batch order per seed): the two arms of a seed
differ only in the loss. The assertion is the direction, which the recorded ablation in docs/notes/train.md
shows with a margin; a bug that drops the DSSI term (flags, units, beta) makes the arms equal and fails it."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest
import torch

from booster.losses import DEFAULT_DSSI_BETA, DEFAULT_DSSI_UNITS

ROOT = Path(__file__).resolve().parents[2]


def _bench():
    spec = importlib.util.spec_from_file_location("booster_bench_dssi", ROOT / "benchmarks" / "dssi.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.mark.slow
@pytest.mark.timeout(3600)
def test_sparse_plus_dssi_beats_sparse_only_on_held_out_dense_epe():
    bench = _bench()
    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    try:
        arms = [bench.Arm(DEFAULT_DSSI_UNITS, 0.0), bench.Arm(DEFAULT_DSSI_UNITS, DEFAULT_DSSI_BETA)]
        rows = bench.run_ablation(arms, seeds=[0, 1], steps=bench.ABLATION_STEPS, log=lambda *_: None)
    finally:
        torch.set_num_threads(threads)
    for seed in (0, 1):
        sparse, dssi = (r for r in rows if r["seed"] == seed)
        assert sparse["beta"] == 0 and dssi["beta"] == DEFAULT_DSSI_BETA
        assert dssi["epe"] < sparse["epe"], (seed, sparse["epe"], dssi["epe"])
