"""Training reads a store by its contents, not its layout.

A Ray generation job writes rows as its workers finish, so two runs of one job hold the same rows in
different shards and orders. The same rows written in two layouts must give the same batches and the same
trained weights; the raw physical order (the negative control) gives different batches."""

from __future__ import annotations

import pytest
import torch
from safetensors.torch import load_file

from booster.data.procedural import ProceduralConfig, render_scene
from booster.data.store import IdOrderedStore, StereoStore, StoreWriter
from booster.train.data import BatchStream
from booster.train.local import run_local

from .helpers import tiny_config

pytestmark = pytest.mark.timeout(300)


def _write(root, samples, shard_size):
    with StoreWriter(root, config_hash="layout-test", shard_size=shard_size) as wr:
        for s in samples:
            wr.add(s)
    return root


@pytest.fixture(scope="module")
def layouts(tmp_path_factory):
    """The same 10 scenes as two stores: in id order, 8 rows a shard; shuffled, 3 rows a shard."""
    root = tmp_path_factory.mktemp("layouts")
    cfg = ProceduralConfig(height=64, width=128, max_disp=16.0, min_objects=2, max_objects=4)
    samples = []
    for i in range(10):
        s = render_scene(300 + i, cfg)
        s.id = f"procedural/{300 + i:05d}"
        samples.append(s)
    shuffled = [samples[k] for k in (7, 2, 9, 0, 5, 3, 8, 1, 6, 4)]
    return _write(root / "a", samples, 8), _write(root / "b", shuffled, 3)


def test_the_two_layouts_differ_but_the_id_ordered_views_agree(layouts):
    a, b = StereoStore(layouts[0]), StereoStore(layouts[1])
    assert a.ids != b.ids and sorted(a.ids) == sorted(b.ids)  # same rows, different physical order
    assert [s.rows for s in a.manifest.shards] == [8, 2] and [s.rows for s in b.manifest.shards] == [3, 3, 3, 1]
    va, vb = IdOrderedStore(a), IdOrderedStore(b)
    assert [s.id for s in va] == [s.id for s in vb] == sorted(a.ids)
    for i in (0, 4, 9, -1):
        sa, sb = va[i], vb[i]
        assert sa.id == sb.id
        assert (sa.left == sb.left).all() and (sa.disp == sb.disp).all()
    with pytest.raises(IndexError, match="out of range"):
        va[10]


def _batches(cfg, stores=None, n=3):
    stream = BatchStream(cfg, 0, 1, stores=stores)
    return [stream.next() for _ in range(n)]


def test_batches_follow_the_contents_and_the_raw_order_would_not(layouts, tmp_path):
    cfg_a = tiny_config([{"path": str(layouts[0]), "ratio": 1}], tmp_path / "a", batch_size=2)
    cfg_b = tiny_config([{"path": str(layouts[1]), "ratio": 1}], tmp_path / "b", batch_size=2)
    for x, y in zip(_batches(cfg_a), _batches(cfg_b), strict=True):
        assert list(x["id"]) == list(y["id"])
        assert torch.equal(x["left"], y["left"]) and torch.equal(x["disp"], y["disp"])
    # negative control: indexing the stores in their physical order draws other samples
    raw_a = [b["id"] for b in _batches(cfg_a, stores=[StereoStore(layouts[0])])]
    raw_b = [b["id"] for b in _batches(cfg_b, stores=[StereoStore(layouts[1])])]
    assert raw_a != raw_b


def test_same_rows_in_two_layouts_train_the_same_weights(layouts, tmp_path):
    common = dict(steps=3, checkpoint_every=3, name="r", model={"name": "stereobase", "config": {"size": "tiny"}})
    runs = [run_local(tiny_config([{"path": str(p), "ratio": 1}], tmp_path / k, **common))
            for k, p in zip("ab", layouts, strict=True)]
    wa, wb = (load_file(str(r.checkpoint_dir) + "/model.safetensors") for r in runs)
    assert wa.keys() == wb.keys()
    for k in wa:
        torch.testing.assert_close(wa[k], wb[k], rtol=0, atol=0, msg=k)
