"""Small procedural stores and tiny train configs for the training tests."""

from __future__ import annotations

from pathlib import Path

from booster.train.config import TrainConfig


def make_store(root: Path, n: int = 16, h: int = 64, w: int = 128, seed0: int = 0, mono: bool = True,
               sparse: float = 0.0, source: str = "procedural") -> Path:
    """A store of ``n`` procedural scenes (exact disparity); optionally drop mono or sparsify the GT."""
    import numpy as np

    from booster.data.procedural import ProceduralConfig, render_scene
    from booster.data.store import StoreWriter

    cfg = ProceduralConfig(height=h, width=w, max_disp=16.0, min_objects=2, max_objects=5)
    rng = np.random.default_rng(seed0)
    with StoreWriter(root, config_hash=f"test-{seed0}-{n}-{h}x{w}", shard_size=8) as wr:
        for i in range(n):
            s = render_scene(seed0 + i, cfg)
            s.source = source
            s.id = f"{source}/{seed0 + i:05d}"
            if not mono:
                s.mono = None
            if sparse:
                keep = rng.random(s.disp.shape) > sparse
                s.disp = np.where(keep, s.disp, 0).astype(np.float32)
                s.valid = keep & (s.valid if s.valid is not None else True)
            wr.add(s)
    return root


def tiny_config(stores: list[dict], out: Path, **over) -> TrainConfig:
    base = dict(
        model={"name": "booster", "config": {"size": "tiny"}},
        stores=stores,
        augment={"crop_size": (64, 128), "min_log2_scale": 0.0, "max_log2_scale": 0.2},
        batch_size=2, steps=6, lr=1e-3, iters=2, valid_iters=2, checkpoint_every=3, num_workers=0,
        workers=1, output_dir=str(out), seed=0, mlflow={"enabled": False, "log_every": 1}, progress=False,
    )
    base.update(over)
    from booster.config import parse_config

    return parse_config(TrainConfig, base, source="tiny train config")  # the user path: ConfigError on bad input
