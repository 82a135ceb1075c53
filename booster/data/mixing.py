"""Mixed-source sampling: draw training samples from several stores with fixed ratios (paper: 5:6:1).

Paper, "Mixed training datasets": "In each training epoch, we randomly sample images from the three
datasets with a sampling frequency of 5:6:1" (SceneFlow : DiffMFS : DrivingStereo).

How an epoch is built (all deterministic in ``(seed, epoch)``, nothing depends on process state):

1. Counts. An epoch has ``epoch_length`` draws (default: the total number of samples of all stores).
   Source ``s`` gets ``n_s`` of them, the largest-remainder rounding of ``epoch_length * r_s / sum(r)``,
   so the ratios hold exactly up to one sample per source, at every epoch length.
2. Order. The list ``[0]*n_0 + [1]*n_1 + ...`` is shuffled: a random interleaving of the sources.
3. Indices. The k-th draw of source ``s`` takes entry ``k`` of a concatenation of fresh random
   permutations of that store (a new permutation per pass): a store is walked without repetition,
   and only repeats once an epoch asks it for more samples than it holds.
4. Shards. The global list is cut to a multiple of ``world_size`` and rank ``r`` takes positions
   ``r, r + W, r + 2W, ...``: every rank gets the same number of draws (so data-parallel workers stay in
   step) and no position is seen by two ranks; with stores at least as large as their counts, no
   sample is seen by two ranks either.
5. Resume. ``state_dict(position)`` records ``(seed, epoch, position)`` where ``position`` is the number
   of draws of this rank already consumed; ``load_state_dict`` continues exactly there.

Each draw is a :class:`MixedIndex` ``(source, index, seed)``: the store number, the row in that store and
a 63-bit seed for that draw's augmentation, so a data-loader worker can augment reproducibly whatever
process it runs in. :class:`MixedDataset` maps a draw to an item.
"""

from __future__ import annotations

from typing import Any, Callable, Iterator, Mapping, NamedTuple, Sequence

import numpy as np

from booster.errors import ConfigError

#: The paper's mix (SceneFlow : DiffMFS : DrivingStereo).
DEFAULT_RATIOS: dict[str, float] = {"sceneflow": 5.0, "diffmfs": 6.0, "drivingstereo": 1.0}


class MixedIndex(NamedTuple):
    source: int  # index into the list of stores
    index: int  # row in that store
    seed: int  # per-draw augmentation seed


def validate_ratios(ratios: Mapping[str, float] | Sequence[float], field: str = "ratios") -> list[float]:
    """Check ratios (finite, >= 0, sum > 0) and return them as a list; ConfigError names ``field``."""
    items = list(ratios.items()) if isinstance(ratios, Mapping) else [(str(i), r) for i, r in enumerate(ratios)]
    if not items:
        raise ConfigError(f"field '{field}': no sources given (give at least one store with a ratio > 0)")
    out = []
    for name, r in items:
        try:
            r = float(r)
        except (TypeError, ValueError):
            raise ConfigError(f"field '{field}.{name}': ratio must be a number, got {r!r}") from None
        if not np.isfinite(r) or r < 0:
            raise ConfigError(f"field '{field}.{name}': ratio must be a finite number >= 0, got {r}")
        out.append(r)
    if sum(out) <= 0:
        raise ConfigError(f"field '{field}': ratios sum to {sum(out)}; at least one must be > 0")
    return out


def allocate_counts(total: int, ratios: Sequence[float]) -> list[int]:
    """Largest-remainder split of ``total`` draws in proportion to ``ratios`` (sum == total)."""
    r = np.asarray(ratios, dtype=np.float64)
    exact = total * r / r.sum()
    base = np.floor(exact).astype(np.int64)
    rest = total - int(base.sum())
    order = np.argsort(-(exact - base), kind="stable")  # ties: lower source index first
    base[order[:rest]] += 1
    return [int(x) for x in base]


def _rng(seed: int, epoch: int, stream: int) -> np.random.Generator:
    return np.random.default_rng(np.random.SeedSequence([int(seed) & 0xFFFFFFFF, int(epoch), int(stream)]))


class MixedSampler:
    """Sampler over several stores with ratios, sharded by (rank, world_size), resumable.

    Args:
        lengths: number of samples of each store.
        ratios: one ratio per store (mapping name -> ratio, or a sequence); validated.
        seed, epoch: the draw order is a pure function of ``(seed, epoch)``.
        epoch_length: draws per epoch over all ranks (default ``sum(lengths)``).
        rank, world_size: this worker's shard.

    Iterating yields this rank's :class:`MixedIndex` draws of the current epoch from the current
    position; use with ``torch.utils.data.DataLoader(dataset, sampler=..., batch_size=...)``.
    """

    def __init__(
        self,
        lengths: Sequence[int],
        ratios: Mapping[str, float] | Sequence[float],
        seed: int = 0,
        epoch: int = 0,
        epoch_length: int | None = None,
        rank: int = 0,
        world_size: int = 1,
        field: str = "ratios",
    ) -> None:
        self.ratios = validate_ratios(ratios, field)
        if len(self.ratios) != len(lengths):
            raise ConfigError(f"field '{field}': {len(self.ratios)} ratios for {len(lengths)} stores")
        names = list(ratios.keys()) if isinstance(ratios, Mapping) else [str(i) for i in range(len(lengths))]
        for name, n, r in zip(names, lengths, self.ratios):
            if r > 0 and int(n) <= 0:
                raise ConfigError(f"field '{field}.{name}': ratio {r} > 0 but that store is empty")
        if world_size < 1 or not 0 <= rank < world_size:
            raise ValueError(f"rank {rank} / world_size {world_size} out of range")
        self.lengths = [int(n) for n in lengths]
        self.names = names
        self.seed = int(seed)
        self.epoch = int(epoch)
        self.epoch_length = int(epoch_length) if epoch_length is not None else sum(self.lengths)
        if self.epoch_length < world_size:
            raise ConfigError(f"epoch_length {self.epoch_length} is smaller than world_size {world_size}")
        self.rank = int(rank)
        self.world_size = int(world_size)
        self.position = 0  # draws of this rank already handed out in this epoch
        self._cache: tuple[int, np.ndarray] | None = None

    # ------------------------------------------------------------------------------ the epoch plan
    def global_plan(self, epoch: int | None = None) -> np.ndarray:
        """(L, 3) int64 array of (source, index, seed) for all ranks, L = epoch_length cut to W."""
        epoch = self.epoch if epoch is None else int(epoch)
        if self._cache is not None and self._cache[0] == epoch:
            return self._cache[1]
        counts = allocate_counts(self.epoch_length, self.ratios)
        order_rng = _rng(self.seed, epoch, 0)
        sources = np.repeat(np.arange(len(counts), dtype=np.int64), counts)
        order_rng.shuffle(sources)
        indices = np.empty_like(sources)
        for s, n in enumerate(counts):
            if n == 0:
                continue
            rng = _rng(self.seed, epoch, 1 + s)
            passes = -(-n // self.lengths[s])
            perm = np.concatenate([rng.permutation(self.lengths[s]) for _ in range(passes)])[:n]
            indices[sources == s] = perm
        seeds = _rng(self.seed, epoch, 10_000).integers(0, 2**63 - 1, size=len(sources), dtype=np.int64)
        usable = (len(sources) // self.world_size) * self.world_size
        plan = np.stack([sources, indices, seeds], axis=1)[:usable]
        self._cache = (epoch, plan)
        return plan

    def rank_plan(self, epoch: int | None = None) -> np.ndarray:
        """(L / W, 3): this rank's draws of the epoch."""
        return self.global_plan(epoch)[self.rank :: self.world_size]

    def __len__(self) -> int:
        """Draws per rank per epoch (the full epoch, whatever the current position)."""
        return self.epoch_length // self.world_size

    def __iter__(self) -> Iterator[MixedIndex]:
        plan = self.rank_plan()
        while self.position < len(plan):
            s, i, seed = plan[self.position]
            self.position += 1
            yield MixedIndex(int(s), int(i), int(seed))

    # ----------------------------------------------------------------------------- epoch / resume
    def set_epoch(self, epoch: int) -> None:
        """Start ``epoch`` from its beginning."""
        self.epoch = int(epoch)
        self.position = 0

    def state_dict(self, position: int | None = None) -> dict[str, int]:
        """``{"seed", "epoch", "position"}``; ``position`` overrides the iterator's own count (pass the
        number of draws actually consumed when a DataLoader prefetches ahead)."""
        pos = self.position if position is None else int(position)
        return {"seed": self.seed, "epoch": self.epoch, "position": pos, "world_size": self.world_size}

    def load_state_dict(self, state: Mapping[str, int]) -> None:
        if int(state.get("world_size", self.world_size)) != self.world_size:
            raise ConfigError(
                f"cannot resume: the checkpoint's sampler was sharded over {state['world_size']} workers, "
                f"this run has {self.world_size} (resume with the same number of workers)"
            )
        self.seed = int(state["seed"])
        self.epoch = int(state["epoch"])
        self.position = int(state["position"])
        self._cache = None


class MixedDataset:
    """Map a :class:`MixedIndex` to an item: ``item_fn(store, index, draw_seed)`` for the draw's store.

    ``stores`` is any list of indexable datasets; ``item_fn`` defaults to ``store[index]``.
    """

    def __init__(self, stores: Sequence[Any], item_fn: Callable[[Any, int, int], Any] | None = None) -> None:
        self.stores = list(stores)
        self.item_fn = item_fn

    def __len__(self) -> int:
        return sum(len(s) for s in self.stores)

    def __getitem__(self, draw: MixedIndex | tuple[int, int, int]) -> Any:
        s, i, seed = (int(v) for v in draw)
        store = self.stores[s]
        if self.item_fn is None:
            return store[i]
        return self.item_fn(store, i, seed)
