"""Small samples with known content for the store tests."""

from __future__ import annotations

import numpy as np

from booster.data.procedural import ProceduralConfig, render_scene
from booster.data.sample import StereoSample

SMALL = ProceduralConfig(height=48, width=96, max_disp=12.0, min_objects=2, max_objects=5)


def procedural(i: int, cfg: ProceduralConfig = SMALL) -> StereoSample:
    s = render_scene(i, cfg)
    s.id = f"p{i:04d}"
    return s


def odd_sample(id_: str = "odd") -> StereoSample:
    """Every optional field set to awkward values: NaN / -0.0 in disp, odd size, nested provenance."""
    rng = np.random.default_rng(7)
    h, w = 13, 21  # H*W not a multiple of 8: packed bits need padding
    disp = rng.uniform(0, 30, (h, w)).astype(np.float32)
    disp[0, 0] = np.float32("nan")
    disp[0, 1] = np.float32(-0.0)
    disp[1, 0] = np.float32(1e-42)  # subnormal
    return StereoSample(
        id=id_, source="unit", left=rng.integers(0, 256, (h, w, 3), dtype=np.uint8),
        right=rng.integers(0, 256, (h, w, 3), dtype=np.uint8), disp=disp,
        valid=rng.random((h, w)) > 0.3, nonocc=rng.random((h, w)) > 0.5,
        mono=rng.random((h, w)).astype(np.float32),
        provenance={"alpha": 0.37, "seed": 5, "models": ["a", "b"], "nested": {"x": [1, 2.5, None]}, "ü": "ok"},
    )


def assert_same(a: StereoSample, b: StereoSample) -> None:
    assert (a.id, a.source) == (b.id, b.source)
    for name in ("left", "right", "disp", "valid", "nonocc", "mono"):
        x, y = getattr(a, name), getattr(b, name)
        if x is None or y is None:
            assert x is None and y is None, name
            continue
        assert x.dtype == y.dtype and x.shape == y.shape, name
        # bit-exact, NaN payloads and signed zeros included
        assert x.tobytes() == y.tobytes(), name
    assert a.provenance == b.provenance


def assert_reads_back_like_the_local_store(uri: str, local: str, n: int, ordered: bool = True) -> None:
    """The store at ``uri`` (a bucket) reads back through the torch Dataset exactly as the store at ``local``
    (the same command's output on the local disk): ``n`` samples, the same ids in the same order (``ordered``;
    else the same ids, paired by id: shards written by several Ray workers are listed in the order they
    finished), every tensor equal; its checksums verify."""
    import torch

    from booster.data.store import StereoStore
    from booster.data.torch_dataset import StereoTorchDataset

    remote, here = StereoTorchDataset(uri), StereoTorchDataset(str(local))
    assert len(remote) == len(here) == n
    mine = [here[i] for i in range(n)]
    assert [s["id"] for s in mine] == [f"procedural/s0-{i:06d}" for i in range(n)]
    by_id = {s["id"]: s for s in mine}
    seen = []
    for i in range(n):
        a = remote[i]
        b = mine[i] if ordered else by_id[a["id"]]
        assert a["id"] == b["id"], i
        seen.append(a["id"])
        for k in ("left", "right", "disp", "valid", "mono", "has_mono"):
            assert torch.equal(a[k], b[k]), (i, k)
    assert sorted(seen) == sorted(by_id)  # every local sample once in the remote store
    assert StereoStore(uri, check_sha256=True).verify() == []
