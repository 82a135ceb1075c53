"""Two gloo processes (no Ray) take the same optimizer step as one process with the whole batch:
the sampler shards interleave (rank r gets draws r, r+2, ...), gradients are averaged by all-reduce."""

from __future__ import annotations

import os

import pytest
import torch
import torch.distributed as dist
import torch.multiprocessing as mp

from .helpers import make_store, tiny_config


def _worker(rank: int, world: int, port: int, stores, out: str, ret) -> None:
    os.environ.update(MASTER_ADDR="127.0.0.1", MASTER_PORT=str(port))
    torch.set_num_threads(1)
    dist.init_process_group("gloo", rank=rank, world_size=world)
    try:
        from booster.train.loop import WorkerContext, train_worker

        cfg = tiny_config(stores, out, steps=1, checkpoint_every=1, freeze_bn=True, batch_size=2, workers=world)
        seen = {}
        train_worker(cfg, WorkerContext(rank=rank, world_size=world, checkpoint_root=f"{out}/w{world}",
                                        on_step=lambda s, m: seen.update(m)))
    finally:
        dist.destroy_process_group()
    ret.put((rank, seen["grad_norm"]))


@pytest.mark.slow
@pytest.mark.timeout(300)
def test_two_process_step_equals_single_process_step(tmp_path):
    from safetensors.torch import load_file

    from booster.train.loop import WorkerContext, train_worker

    store = make_store(tmp_path / "syn", n=4)
    stores = [{"path": str(store), "ratio": 1}]
    single = tiny_config(stores, tmp_path, steps=1, checkpoint_every=1, freeze_bn=True, batch_size=2)
    seen = {}
    train_worker(single, WorkerContext(checkpoint_root=str(tmp_path / "w1"), on_step=lambda s, m: seen.update(m)))

    ctx = mp.get_context("spawn")
    ret = ctx.Queue()
    port = 29500 + os.getpid() % 1000
    procs = [ctx.Process(target=_worker, args=(r, 2, port, stores, str(tmp_path), ret)) for r in range(2)]
    for p in procs:
        p.start()
    for p in procs:
        p.join(240)
    assert all(p.exitcode == 0 for p in procs), [p.exitcode for p in procs]
    norms = dict(ret.get(timeout=5) for _ in range(2))
    # the averaged gradient (pre-clip norm) is the full-batch gradient on both ranks (a sum would be 2x)
    assert norms[0] == pytest.approx(seen["grad_norm"], rel=1e-4)
    assert norms[1] == pytest.approx(seen["grad_norm"], rel=1e-4)
    a = load_file(str(tmp_path / "w1" / "checkpoint_00000001" / "model.safetensors"))
    b = load_file(str(tmp_path / "w2" / "checkpoint_00000001" / "model.safetensors"))
    assert a.keys() == b.keys()
    for k in a:
        torch.testing.assert_close(a[k], b[k], rtol=1e-4, atol=1e-6)
