"""Training data: the mixed, augmented, sharded batch stream of one training worker.

``BatchStream`` wraps a :class:`~booster.data.mixing.MixedSampler` over the configured stores, a
``torch.utils.data.DataLoader`` (augmentation runs in its worker processes) and the bookkeeping that
makes a run resumable: it counts the draws the training loop actually consumed (the loader prefetches
ahead), rolls over epochs, and reports ``state_dict()`` = ``(seed, epoch, position)``.

Each draw's augmentation uses ``np.random.default_rng(draw.seed)`` — the seed comes from the sampler —
so a batch is the same whatever loader process built it and whether the run was resumed.

Items follow ``StereoTorchDataset``'s item layout (``left``, ``right``, ``disp``, ``valid``, ``mono``,
``has_mono``, ``source``, ``id``) plus ``store``: the index of the store in ``TrainConfig.stores``, and
``dssi``: the store's DSSI flag (``StoreSpec.dssi``), which alone decides whether the sample gets the DSSI
term. A flagged store's sample without a mono label is a DataError naming the store and the sample.
"""

from __future__ import annotations

from typing import Any, Iterator

import numpy as np
import torch

from booster.data.augment import StereoAugment, center_crop
from booster.data.mixing import MixedDataset, MixedSampler
from booster.errors import DataError


def check_stores(cfg) -> None:
    """Open every training (and validation) store once, so a missing or damaged one is a DataError naming
    its path before any worker, MLflow run or output directory is created; a store flagged ``dssi: true``
    must carry mono labels (its first sample is read to check). The stores are opened as they lie, without
    the id order of :func:`open_store`: that costs a read of every shard's ids, which only the training needs."""
    from booster.data.store import StereoStore

    for i, s in enumerate(cfg.stores):
        store = StereoStore(s.path)
        if s.dssi and len(store) and store[0].mono is None:
            raise DataError(_no_mono(cfg.store_name(i), s.path, store[0].id))
    if getattr(cfg, "validation_store", None):
        StereoStore(cfg.validation_store)


def _no_mono(name: str, path: str, sample_id: str) -> str:
    return (f"store '{name}' ({path}) is flagged dssi: true but sample '{sample_id}' has no mono label; "
            "pseudo-label the store (stage sparse_real, or `booster pseudo-label STORE`) or set dssi: false for it")


def open_store(path: str):
    """A training or validation store, indexed in id order: the draws read the same samples whatever
    layout (shard grouping, row order) the job that wrote the store gave it."""
    from booster.data.store import IdOrderedStore, StereoStore

    return IdOrderedStore(StereoStore(path))


class _DrawItem:
    """Picklable ``item_fn`` for :class:`MixedDataset`: read, augment with the draw's seed, to tensors."""

    def __init__(self, augment: StereoAugment | None, dssi: list[bool], names: list[str] | None = None) -> None:
        self.augment = augment
        self.dssi = dssi
        self.names = names or [str(i) for i in range(len(dssi))]

    def __call__(self, store: Any, index: int, seed: int, store_id: int) -> dict[str, Any]:
        from booster.data.torch_dataset import sample_to_item

        sample = store[index]
        if self.dssi[store_id] and sample.mono is None:
            raise DataError(_no_mono(self.names[store_id], str(getattr(store, "path", "?")), sample.id))
        if self.augment is not None:
            sample = self.augment(sample, np.random.default_rng(seed))
        item = sample_to_item(sample)
        item["store"] = torch.tensor(store_id, dtype=torch.int64)
        item["dssi"] = torch.tensor(bool(self.dssi[store_id]))  # the source's flag, not "has a mono map"
        return item


class _StoreDataset(MixedDataset):
    def __getitem__(self, draw) -> dict[str, Any]:
        s, i, seed = (int(v) for v in draw)
        return self.item_fn(self.stores[s], i, seed, s)


class BatchStream:
    """Endless stream of this worker's micro-batches, resumable by ``state_dict`` / ``load_state_dict``."""

    def __init__(self, cfg, rank: int, world_size: int, stores: list[Any] | None = None) -> None:
        self.cfg = cfg
        self.stores = stores if stores is not None else [open_store(s.path) for s in cfg.stores]
        ratios = {cfg.store_name(i): s.ratio for i, s in enumerate(cfg.stores)}
        self.sampler = MixedSampler(
            [len(s) for s in self.stores], ratios, seed=cfg.seed, epoch_length=cfg.epoch_length,
            rank=rank, world_size=world_size, field="stores",
        )
        self.batch = cfg.micro_batch
        if len(self.sampler) < self.batch:
            raise ValueError(f"an epoch gives each worker {len(self.sampler)} samples, "
                             f"fewer than its batch {self.batch}")
        self.dataset = _StoreDataset(self.stores, item_fn=_DrawItem(
            StereoAugment(cfg.augment), [s.dssi for s in cfg.stores],
            [cfg.store_name(i) for i in range(len(cfg.stores))]))
        self.loader = torch.utils.data.DataLoader(
            self.dataset, batch_size=self.batch, sampler=self.sampler, drop_last=True,
            num_workers=cfg.num_workers, persistent_workers=cfg.num_workers > 0,
            prefetch_factor=2 if cfg.num_workers > 0 else None,
        )
        self.consumed = 0  # draws consumed in the current epoch
        self._it: Iterator | None = None

    def state_dict(self) -> dict[str, int]:
        return self.sampler.state_dict(position=self.consumed)

    def load_state_dict(self, state: dict[str, int]) -> None:
        self.sampler.load_state_dict(state)
        self.consumed = int(state["position"])
        self._it = None

    def next(self) -> dict[str, Any]:
        while True:
            if self._it is None:
                self.sampler.position = self.consumed  # the iterator starts at what was consumed
                self._it = iter(self.loader)
            try:
                batch = next(self._it)
                self.consumed += self.batch
                return batch
            except StopIteration:
                self._it = None
                self.sampler.set_epoch(self.sampler.epoch + 1)
                self.consumed = 0


def validation_items(path: str, n: int, crop: tuple[int, int] | None) -> list[dict[str, Any]]:
    """The first ``n`` samples of a validation store, in id order, as single-sample items (centre-cropped if
    asked)."""
    from booster.data.torch_dataset import sample_to_item

    store = open_store(path)
    out = []
    for i in range(min(n, len(store))):
        s = store[i]
        if crop is not None:
            s = center_crop(s, crop)
        out.append(sample_to_item(s))
    return out
