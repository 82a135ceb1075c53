"""The DSSI ablation's direction (benchmarks/dssi.py, recorded in docs/notes/train.md): on procedural scenes with
5 % LiDAR-like labels that miss the top 30 % of the rows (above a KITTI-like LiDAR's field of view) and a dense
given mono map, a model trained with sparse L1 + beta * DSSI is closer to the dense ground truth of held-out
scenes on those top rows, the rows no LiDAR label reaches, than the same model trained with the sparse L1 alone,
for each of two seeds.

Over all pixels the two arms' order is not stable across CPUs: on one machine DSSI was ahead for both seeds, on
another it is behind for seed 0 and ahead for seed 1 (docs/notes/train.md, "20 Dec"). The top rows are where
DSSI is the only signal, and there it is ahead on both machines, by a wide margin."""

import importlib.util
import sys
from pathlib import Path

import pytest

from tests.parallel import map_in_processes

BENCH = Path(__file__).resolve().parents[2] / "benchmarks" / "dssi.py"


def load_bench():
    spec = importlib.util.spec_from_file_location("dssi_bench", BENCH)
    mod = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = mod  # its dataclasses look their module up there
    spec.loader.exec_module(mod)
    return mod


def top_rows_epe_per_arm(seed: int) -> dict[float, float]:
    """{beta: held-out EPE on the rows above the LiDAR's field of view} of the sparse-only arm (beta 0) and the
    sparse + DSSI arm at the default beta, both trained from ``seed`` for the ablation's step budget."""
    from booster.train.config import LossConfig

    bench = load_bench()
    beta = LossConfig().beta  # the default the ablation chose
    arms = [bench.Arm("disparity", 0.0), bench.Arm(LossConfig().dssi_units, beta)]
    rows = bench.run_ablation(arms, seeds=[seed], steps=bench.ABLATION_STEPS, size="tiny", log=lambda *_: None)
    return {r["beta"]: r["epe_gap"] for r in rows}


@pytest.mark.slow
def test_sparse_plus_dssi_beats_sparse_only_where_lidar_has_no_labels_for_both_seeds():
    from booster.train.config import LossConfig

    beta = LossConfig().beta
    seeds = (0, 1)  # one process each, one torch thread each: the runs are independent and seeded
    for seed, epe in zip(seeds, map_in_processes(top_rows_epe_per_arm, [(s,) for s in seeds]), strict=True):
        assert epe[beta] < epe[0.0], (seed, epe)
