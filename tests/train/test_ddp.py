"""DistributedDataParallel in the training loop: two gloo processes compute the same gradients as one
process on the concatenated batch.

The sampler shards interleave (rank r gets draws r, r + W, ...), so the two ranks' micro-batches together
are exactly the single process's batch, and with per-sample losses averaged over the batch the mean of the
two ranks' gradients is the whole batch's gradient. That holds only if nothing couples the samples of a
batch: BatchNorm in training mode normalises with the statistics of the batch it sees, so plain BN on
half a batch is not BN on the whole batch (synchronised BN over the 2 workers would be, but PyTorch syncs
BN on GPUs only). The models here therefore run with frozen BatchNorm (``freeze_bn``: eval-mode
statistics), which makes every sample's gradient independent of its batch mates.

The gradients are read after the loop's own step (``_build_run`` + ``_train_step``: DDP wrapping,
``no_sync`` accumulation, clipping) with the clip threshold out of reach, so they are the averaged raw
gradients. Cases: DDP with one micro-batch, DDP with two accumulated micro-batches, the manual all-reduce
path. CFNet (learnable scalars that never reach the loss graph: DDP needs ``find_unused_parameters`` for
it, or its second step fails) is run for two accumulated steps.

CFNet's reference accumulates micro-batches of the workers' size (one sample) instead of taking the whole
batch at once. Its per-sample math is independent of the batch (float64: batch-of-2 gradient == mean of the
batch-of-1 gradients to 1.5e-15 relative, tests/models/test_cfnet.py), but in float32 its gradient depends on
the batch *size* by ~5e-4 relative (6e-4 here, batch 4 against micro-batches of 1; StereoBase: 1e-6). The CPU
3D convolutions round differently at different batch sizes (~1e-6 relative; a sample's outputs do not change
with its batch mates at a fixed batch size, and then the gradients agree to 7e-7), and at initialisation
CFNet's cost logits are large (|logit| up to ~6e3: frozen BatchNorm is the identity, nothing normalises the
3D stacks), so those roundings are ~1e-2 absolute logit errors, which the saturated softmaxes of its
regressions (booster.models.cascade.expectation_and_spread, soft_argmin) carry into the gradient: scaling the
classifier weights by 0.1 / 0.01 brings the 5e-4 down to 5e-5 / 1e-6. No integer search-range sample
changes between the two. At the same micro-batch size the rounding is the same, and the comparison is as
tight as StereoBase's.
"""

from __future__ import annotations

import os

import pytest
import torch
import torch.distributed as dist
import torch.multiprocessing as mp

from .helpers import make_store, tiny_config

#: case -> (model, TrainConfig overrides, steps); batch_size is the global batch (both workers)
#: the cases compared with one process on the whole batch (the rest: both ranks agree)
EQUAL_TO_SINGLE = ("ddp", "manual", "ddp-accum", "cfnet-accum")
#: the cases whose single-process reference runs micro-batches of the workers' size (see the module docstring)
SINGLE_AT_WORKER_MICRO_BATCH = ("cfnet-accum",)
CASES = {
    "ddp": ("stereobase", {"batch_size": 2, "grad_sync": "ddp"}, 1),
    "manual": ("stereobase", {"batch_size": 2, "grad_sync": "manual"}, 1),
    "ddp-accum": ("stereobase", {"batch_size": 4, "grad_accum": 2, "grad_sync": "ddp"}, 1),
    "cfnet-accum": ("cfnet", {"batch_size": 4, "grad_accum": 2, "grad_sync": "ddp"}, 2),
}


def _config(stores, out, model: str, world: int, **over):
    return tiny_config(stores, out, model={"name": model, "config": {"size": "tiny"}}, freeze_bn=True,
                       grad_clip=1e12, workers=world, steps=2, **over)


def _gradients(cfg, rank: int, world: int, steps: int) -> dict[str, torch.Tensor]:
    """The loop's step ``steps`` times on this rank; the named gradients of the first step (a later step
    only shows that DDP gets through it: CFNet's discrete search ranges amplify float rounding)."""
    from booster.train import loop

    ctx = loop.WorkerContext(rank=rank, world_size=world, checkpoint_root=str(cfg.output_dir))
    run = loop._build_run(cfg, ctx)
    assert run.ddp == (world > 1 and cfg.grad_sync == "ddp")
    loop._set_train_mode(run.model, cfg.freeze_bn)
    grads = {}
    for step in range(1, steps + 1):
        loop._train_step(run, cfg, step)
        grads = grads or {n: p.grad.detach().clone() for n, p in run.module.named_parameters()
                          if p.requires_grad and p.grad is not None}
    return grads


def _worker(rank: int, world: int, port: int, stores, out: str) -> None:
    os.environ.update(MASTER_ADDR="127.0.0.1", MASTER_PORT=str(port))
    torch.set_num_threads(1)
    dist.init_process_group("gloo", rank=rank, world_size=world)
    try:
        for name, (model, over, steps) in CASES.items():
            grads = _gradients(_config(stores, out, model, world, **over), rank, world, steps)
            torch.save(grads, f"{out}/{name}-rank{rank}.pt")
    finally:
        dist.destroy_process_group()


@pytest.mark.slow
@pytest.mark.timeout(300)
def test_two_gloo_workers_give_the_gradients_of_one_process_on_the_whole_batch(tmp_path):
    store = make_store(tmp_path / "syn", n=8)
    stores = [{"path": str(store), "ratio": 1}]
    torch.set_num_threads(1)

    ctx = mp.get_context("spawn")
    port = 29500 + (os.getpid() * 7) % 1000
    procs = [ctx.Process(target=_worker, args=(r, 2, port, stores, str(tmp_path))) for r in range(2)]
    for p in procs:
        p.start()
    for p in procs:
        p.join(240)
    assert all(p.exitcode == 0 for p in procs), [p.exitcode for p in procs]

    for name, (model, over, steps) in CASES.items():
        ranks = [torch.load(tmp_path / f"{name}-rank{r}.pt") for r in range(2)]
        assert ranks[0].keys() == ranks[1].keys() and len(ranks[0]) > 10, name
        for k in ranks[0]:
            torch.testing.assert_close(ranks[0][k], ranks[1][k], rtol=0, atol=0, msg=f"{name}: ranks differ at {k}")
        if name not in EQUAL_TO_SINGLE:
            continue
        # the same global batch in one process: at once, or accumulated in micro-batches of the workers' size
        accum = 2 * over.get("grad_accum", 1) if name in SINGLE_AT_WORKER_MICRO_BATCH else 1
        single = _gradients(_config(stores, tmp_path, model, 1, **{**over, "grad_accum": accum}), 0, 1, steps)
        assert ranks[0].keys() == single.keys(), name
        flat = torch.cat([g.reshape(-1) for g in single.values()])
        for r in range(2):  # every rank holds the averaged (not summed, not rank-local) gradient
            other = torch.cat([ranks[r][k].reshape(-1) for k in single])
            # the whole gradient to 1e-5 relative (float32 sums over a different split of the batch round
            # differently: single elements of bias gradients differ by up to ~2e-4 relative)
            assert float((other - flat).norm() / flat.norm()) < 1e-5, (name, r)
            for k, g in single.items():  # and no tensor wrong on its own (a tensor left rank-local is ~50 % off)
                assert float((ranks[r][k] - g).norm()) <= 1e-3 * float(g.norm()) + 1e-7, (name, r, k)
