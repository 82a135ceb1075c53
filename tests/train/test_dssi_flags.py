"""DSSI acts per source: a store flagged off contributes no DSSI term even though its samples carry mono
labels; a store flagged on does. The workflow's train stage resolves each input's flag explicitly, on
only for the pseudo-labelled sparse real source."""

from __future__ import annotations

import pytest
import torch

from booster.errors import DataError
from booster.losses import loss_per_sample
from booster.train.config import StoreSpec
from booster.train.data import BatchStream, check_stores
from booster.workflow.stages.train import TrainStageConfig
from tests.train.helpers import make_store, tiny_config


@pytest.fixture(scope="module")
def stores(tmp_path_factory):
    root = tmp_path_factory.mktemp("dssi-flags")
    dense = make_store(root / "dense", n=6, seed0=0)  # procedural: dense GT and a mono map
    sparse = make_store(root / "sparse", n=6, seed0=50, sparse=0.95, source="sparse_real")
    bare = make_store(root / "bare", n=2, seed0=90, mono=False)
    return dense, sparse, bare


def _terms(cfg) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """One batch of 8 draws: (store index (8,), its DSSI flag (8,), the per-sample DSSI term (8,))."""
    stream = BatchStream(cfg, 0, 1)
    batch = stream.next()
    g = torch.Generator().manual_seed(0)
    pred = batch["disp"] + 3 * torch.rand(batch["disp"].shape, generator=g)  # not affine in mono
    terms = loss_per_sample({"disp": pred, "disp_preds": [pred]}, batch, cfg.loss)
    return batch["store"], batch["dssi"], terms["dssi"]


def test_flagged_off_store_adds_no_dssi_term_flagged_on_does(stores, tmp_path):
    dense, sparse, _ = stores
    cfg = tiny_config([{"path": str(dense), "ratio": 1, "dssi": False}, {"path": str(sparse), "ratio": 1, "dssi": True}],
                      tmp_path, batch_size=8, augment={"crop_size": (64, 128), "spatial_prob": 0.0})
    store, flag, dssi = _terms(cfg)
    assert set(store.tolist()) == {0, 1}  # both sources in the batch
    assert flag.tolist() == (store == 1).tolist()
    assert (dssi[store == 0] == 0).all()  # has a mono map, flagged off: nothing
    assert (dssi[store == 1] > 1e-3).all()  # flagged on: a real term


def test_flags_swap_with_the_config(stores, tmp_path):
    """Same data, flags the other way round: the term follows the flag, not which store has mono."""
    dense, sparse, _ = stores
    cfg = tiny_config([{"path": str(dense), "ratio": 1, "dssi": True}, {"path": str(sparse), "ratio": 1, "dssi": False}],
                      tmp_path, batch_size=8, augment={"crop_size": (64, 128), "spatial_prob": 0.0})
    store, _, dssi = _terms(cfg)
    assert (dssi[store == 0] > 1e-3).all() and (dssi[store == 1] == 0).all()


def test_dssi_defaults_off_and_flagged_store_needs_mono(stores, tmp_path):
    dense, _, bare = stores
    assert StoreSpec(path="x").dssi is False
    cfg = tiny_config([{"path": str(dense)}, {"path": str(bare), "dssi": True, "name": "bare"}], tmp_path)
    with pytest.raises(DataError, match="store 'bare'.*no mono label"):
        check_stores(cfg)


def test_train_stage_resolves_each_source_flag_explicitly():
    stage = TrainStageConfig(ratios={"sceneflow": 5, "diffmfs": 6, "ds": 1})
    names = ["sceneflow", "diffmfs", "ds"]
    kinds = ["ingest_source", "generate_diffmfs", "pseudo_label"]
    assert stage.sources(names, kinds) == [
        {"name": "sceneflow", "ratio": 5, "dssi": False},
        {"name": "diffmfs", "ratio": 6, "dssi": False},
        {"name": "ds", "ratio": 1, "dssi": True},
    ]
    tcfg = stage.build(["/a/store", "/b/store", "/c/store"], names, kinds)
    assert [s.dssi for s in tcfg.stores] == [False, False, True]
    assert all("dssi" in s for s in tcfg.model_dump()["stores"])  # explicit in the resolved config
    over = TrainStageConfig(dssi={"ds": False, "sceneflow": True})
    assert [s["dssi"] for s in over.sources(names, kinds)] == [True, False, False]
