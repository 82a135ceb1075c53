"""The real stage adapters: pure pieces (LiDAR-like thinning, pseudo-labels) and config validation that
names the bad field at workflow load time; one small in-process run of the data stages."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from booster.errors import ConfigError
from booster.workflow.spec import load_workflow
from tests.workflow.helpers import write_doc


def test_lidar_mask_density_and_rows():
    from booster.data.sparsify import lidar_mask

    m = lidar_mask((128, 256), 0.05, 4, seed=3)
    assert abs(m.mean() - 0.05) < 0.01
    rows = np.flatnonzero(m.any(axis=1))
    assert len(rows) <= 128 // 4 + 1 and np.all(np.diff(rows) >= 2)  # scan lines, not scattered points
    assert np.array_equal(m, lidar_mask((128, 256), 0.05, 4, seed=3))
    assert not np.array_equal(m, lidar_mask((128, 256), 0.05, 4, seed=4))


def test_sparse_real_sample_thins_disparity_and_keeps_given_mono():
    from booster.data.procedural import ProceduralConfig, render_scene
    from booster.workflow.stages.data import SparseRealConfig, sparse_real_sample

    s = render_scene(5, ProceduralConfig(height=64, width=128, max_disp=12.0))
    cfg = SparseRealConfig(sparsify={"density": 0.05}, source_name="sparse_real")
    out = sparse_real_sample(s, cfg, s.mono)
    kept = out.disp > 0
    assert 0.02 < kept.mean() < 0.08
    assert np.array_equal(out.valid, kept)
    assert np.array_equal(out.disp[kept], s.disp[kept])  # kept values exact, the rest invalid (0)
    assert out.source == "sparse_real" and out.mono is s.mono and out.nonocc is None
    assert out.provenance["pseudo_label"]["from_source"] == s.source
    out.validate()


def _doc(tmp_path, stages):
    return {"name": "adapters", "output_dir": str(tmp_path / "out"), "stages": stages}


@pytest.mark.parametrize(
    "stages, expect",
    [
        ({"t": {"kind": "train", "inputs": {"data": []}, "config": {"train": {"lr": -1}}}}, "lr"),
        ({"t": {"kind": "train", "inputs": {"data": []}, "config": {"train": {"output_dir": "/x"}}}},
         "set by the workflow"),
        ({"e": {"kind": "evaluate", "config": {"benchmarks": ["kitti2099"]}}}, "unknown benchmark 'kitti2099'"),
        ({"g": {"kind": "generate_diffmfs", "config": {"procedural": 4}}}, "generate.depth: given"),
        ({"g": {"kind": "generate_diffmfs",
                "config": {"procedural": 4, "images": "/x", "generate": {"depth": "given"}}}}, "exactly one"),
        ({"p": {"kind": "sparse_real", "config": {"sparsify": {"density": 2}}}}, "density"),
    ],
)
def test_stage_configs_fail_at_load_naming_the_field(tmp_path, stages, expect):
    with pytest.raises(ConfigError) as err:
        load_workflow(write_doc(tmp_path, _doc(tmp_path, stages)))
    assert expect in str(err.value)


@pytest.mark.timeout(120)
def test_data_stages_in_process(tmp_path):
    from booster.data.store import StereoStore
    from booster.workflow.runner import run_workflow

    doc = _doc(tmp_path, {
        "raw": {"kind": "ingest_source", "config": {"source": "procedural", "n": 3, "shard_size": 2,
                                                     "procedural": {"height": 64, "width": 128, "max_disp": 12.0}}},
        "real": {"kind": "sparse_real", "inputs": {"data": "raw"},
                 "config": {"sparsify": {"density": 0.05}, "source_name": "sparse_real"}},
    })
    s = run_workflow(load_workflow(write_doc(tmp_path, doc)), local=True, track=False, echo=lambda m: None)
    assert s.ok, [f.error for f in s.failures()]
    raw = StereoStore(tmp_path / "out" / "stages" / "ingest_source" / s.stages["raw"].key / "store")
    real = StereoStore(tmp_path / "out" / "stages" / "sparse_real" / s.stages["real"].key / "store")
    assert len(raw) == len(real) == 3 and sorted(raw.ids) == sorted(real.ids)
    by_id = {x.id: x for x in raw}
    for b in real:
        a = by_id[b.id]
        kept = b.disp > 0
        assert b.source == "sparse_real" and kept.mean() < 0.1
        assert np.array_equal(b.disp[kept], a.disp[kept]) and np.array_equal(b.mono, a.mono)
    assert s.stages["real"].result["rows"] == 3


@pytest.mark.slow
@pytest.mark.ray
@pytest.mark.timeout(300)
def test_sparse_real_with_depth_anything_leaves_the_input_store_alone(tmp_path, ray_session):
    """mono: depth_anything runs booster.generate's pseudo-labeller (tiny random Depth Anything saved with
    save_pretrained, loaded by path) on the stage's own copy; the consumed store is unchanged."""
    from booster.data.store import StereoStore
    from booster.workflow.runner import run_workflow
    from tests.generate.tiny_models import save_tiny_depth_anything

    da = save_tiny_depth_anything(tmp_path / "tiny-da")
    doc = _doc(tmp_path, {
        "raw": {"kind": "ingest_source",
                "config": {"source": "procedural", "n": 2, "procedural": {"height": 64, "width": 128}}},
        "ds": {"kind": "sparse_real", "inputs": {"data": "raw"},
               "config": {"mono": "depth_anything",
                          "depth": {"model": str(da), "short_side": 28, "cpus_per_worker": 0.25},
                          "sparsify": {"density": 0.1}}},
    })
    s = run_workflow(load_workflow(write_doc(tmp_path, doc)), track=False, echo=lambda m: None)
    assert s.ok, [f.error for f in s.failures()]
    raw = {x.id: x for x in StereoStore(Path(s.stages["raw"].out_dir) / "store")}
    out = list(StereoStore(Path(s.stages["ds"].out_dir) / "store"))
    assert sorted(x.id for x in out) == sorted(raw)
    for x in out:
        assert x.provenance["mono_model"] == str(da)
        assert x.mono.shape == x.disp.shape and 0.0 <= x.mono.min() <= x.mono.max() <= 1.0
        assert not np.allclose(x.mono, raw[x.id].mono)  # the model's, not the given depth
        assert (x.disp > 0).mean() < 0.2
    assert all(r.mono is not None and r.provenance.get("mono_model") is None for r in raw.values())
