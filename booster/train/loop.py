"""The per-worker training loop: a plain function (no Ray inside), run by every data-parallel worker.

``train_worker(cfg, ctx)`` builds the model, optimizer (AdamW), schedule (OneCycle, linear), the mixed
batch stream of this worker's shard, and runs ``cfg.steps`` optimizer steps:

    for each step:  grad_accum micro-batches (forward [bf16 autocast on GPU], loss, backward)
                    -> average gradients over workers (DDP's bucketed all-reduce during the last
                       micro-batch's backward; or one coalesced all-reduce after it, ``grad_sync: manual``)
                    -> clip the global norm at cfg.grad_clip -> AdamW step -> schedule step
                    -> every log_every: metrics to ctx.log_metrics (rank 0: MLflow)
                    -> every checkpoint_every and at the end: checkpoint -> ctx.report

Distribution is whatever ``torch.distributed`` process group exists (Ray Train sets up gloo/NCCL). With
``grad_sync: ddp`` (default) the model is wrapped in ``torch.nn.parallel.DistributedDataParallel``: it
broadcasts rank 0's parameters and buffers at construction, all-reduces gradient buckets as backward
produces them (overlapping communication with the rest of backward), and ``no_sync()`` skips the all-reduce
on all but the last accumulated micro-batch. Frozen parameters (``requires_grad=False``: the frozen DINOv2)
are not registered with DDP at all; learnable parameters that no forward pass uses in the loss
(:data:`DDP_UNUSED_PARAMETER_MODELS`) need ``find_unused_parameters``. ``grad_sync: manual`` is the
pre-DDP path (rank 0 broadcast, one coalesced all-reduce after backward, missing gradients as zeros), kept
as the measured baseline of ``benchmarks/train.py --ddp``. Checkpoints hold the unwrapped module's state.

Resume: ``ctx.restore_dir`` (a checkpoint directory) restores weights, optimizer, schedule, sampler
position and RNG states, and the loop continues at ``step + 1`` exactly as an uninterrupted run would
(the augmentation of every draw is seeded by the sampler, not by process state).
"""

from __future__ import annotations

import contextlib
import logging
import math
import os
import tempfile
import time
from dataclasses import dataclass, field
from typing import Any, Callable

import torch
import torch.distributed as dist
from torch.profiler import record_function

from booster import storage
from booster.losses import total_loss
from booster.train.checkpoint import (
    checkpoint_name,
    load_training_checkpoint,
    prune_checkpoints,
    save_training_checkpoint,
)
from booster.train.config import TrainConfig

log = logging.getLogger(__name__)

ReportFn = Callable[[dict[str, Any], "str | None"], None]


@dataclass
class WorkerContext:
    """What the loop needs from its environment (Ray, a test, a script)."""

    rank: int = 0
    world_size: int = 1
    device: torch.device = field(default_factory=lambda: torch.device("cpu"))
    restore_dir: str | None = None  # checkpoint to resume from
    #: called at every checkpoint and at the end with (metrics, checkpoint dir or None); every rank calls it
    report: ReportFn | None = None
    #: rank-0 metric sink, e.g. MLflow (metrics, step)
    log_metrics: Callable[[dict[str, float], int], None] | None = None
    checkpoint_root: str | None = None  # where checkpoint dirs are written: a folder or a URI (default: a temp dir)
    model_fn: Callable[[TrainConfig], torch.nn.Module] | None = None  # default: booster.models.build_model
    stores: list[Any] | None = None  # already-open stores (tests); default: open cfg.stores
    on_step: Callable[[int, dict[str, float]], None] | None = None  # every step (tests, progress)
    #: MLflow run id of this training; written into every checkpoint (state.pt extra.mlflow_run_id) so that
    #: evaluations of the checkpoint link back to the run that trained it
    train_run_id: str | None = None


@dataclass
class TrainState:
    step: int = 0
    resumed_from: int = 0  # the checkpoint step this worker started from (0: fresh)
    history: list[dict[str, float]] = field(default_factory=list)


#: Devices whose AdamW has a fused kernel (one pass over all parameters instead of one op per tensor per
#: update term): on the demo's CPU, 4.7 ms per step against 23 ms for the per-tensor loop (300 tensors, 2.6 M
#: parameters; docs/notes/training-speed.md, "Sixth pass"). Same update rule, rounding aside.
FUSED_ADAMW_DEVICES = ("cpu", "cuda")


def build_optimizer(model: torch.nn.Module, cfg: TrainConfig):
    params = [p for p in model.parameters() if p.requires_grad]
    fused = all(p.device.type in FUSED_ADAMW_DEVICES and p.is_floating_point() for p in params)
    opt = torch.optim.AdamW(params, lr=cfg.lr, weight_decay=cfg.weight_decay, eps=1e-8, fused=fused or None)
    total = cfg.steps + 100  # as IGEV/RAFT-Stereo: the schedule ends a little after the last step
    pct = min(max(cfg.pct_start, 2.0 / total), 0.5)  # >= 2 warm-up steps (OneCycle divides by it)
    sched = torch.optim.lr_scheduler.OneCycleLR(
        opt, max_lr=cfg.lr, total_steps=total, pct_start=pct, cycle_momentum=False, anneal_strategy="linear"
    )
    return opt, sched


def _autocast(cfg: TrainConfig, device: torch.device):
    """bf16 autocast: on CUDA for ``auto`` and ``bf16``; on CPU only for ``bf16`` (fast where the CPU has
    AMX / AVX512-BF16 — oneDNN runs the convolutions in bf16 — slow emulation elsewhere)."""
    if device.type == "cuda" and cfg.amp in ("auto", "bf16"):
        return torch.autocast(device_type="cuda", dtype=torch.bfloat16)
    if device.type == "cpu" and cfg.amp == "bf16":
        return torch.autocast(device_type="cpu", dtype=torch.bfloat16)
    return contextlib.nullcontext()


def _set_train_mode(model: torch.nn.Module, freeze_bn: bool) -> None:
    model.train()
    if freeze_bn:
        for m in model.modules():
            if isinstance(m, torch.nn.modules.batchnorm._BatchNorm):
                m.eval()


#: Models with learnable parameters that never reach the loss's autograd graph: CFNet's four search-range
#: scalars (gamma/beta of each cascade stage) enter ``next_search_range`` only through a detached path.
#: DDP must search the graph for them after every forward (``find_unused_parameters=True``), otherwise the
#: second step fails waiting for their gradients. Checked by forward+backward of every registry model
#: (tests/train/test_ddp.py); the search costs one graph traversal per step, so only these models pay it.
DDP_UNUSED_PARAMETER_MODELS = ("cfnet",)


def _unwrap(model: torch.nn.Module) -> torch.nn.Module:
    """The trained module itself (inside a DistributedDataParallel wrapper, or ``model``)."""
    return model.module if isinstance(model, torch.nn.parallel.DistributedDataParallel) else model


def _wrap_ddp(model: torch.nn.Module, cfg: TrainConfig, device: torch.device) -> torch.nn.Module:
    """``model`` (already on ``device``) in DistributedDataParallel. Buffers are broadcast once at
    construction, not at every forward (``forward_sync_buffers=False``): synchronised BatchNorm keeps the
    running statistics equal on every rank, frozen BatchNorm does not change them, and the manual path
    never re-broadcast them either."""
    return torch.nn.parallel.DistributedDataParallel(
        model, device_ids=[device] if device.type == "cuda" else None, forward_sync_buffers=False,
        find_unused_parameters=cfg.model.name in DDP_UNUSED_PARAMETER_MODELS, gradient_as_bucket_view=True)


def _distributed(world_size: int) -> bool:
    return world_size > 1 and dist.is_available() and dist.is_initialized()


def _broadcast_model(model: torch.nn.Module) -> None:
    with torch.no_grad():
        for t in list(model.parameters()) + list(model.buffers()):
            dist.broadcast(t.data, src=0)


def _average_gradients(params: list[torch.nn.Parameter], world_size: int) -> None:
    """One coalesced all-reduce of all gradients (missing grads count as zeros), then / world_size."""
    for p in params:
        if p.grad is None:
            p.grad = torch.zeros_like(p)
    flat = torch.cat([p.grad.reshape(-1) for p in params])
    dist.all_reduce(flat)
    flat /= world_size
    offset = 0
    for p in params:
        n = p.numel()
        p.grad.copy_(flat[offset : offset + n].view_as(p.grad))
        offset += n


def _to_device(batch: dict[str, Any], device: torch.device) -> dict[str, Any]:
    return {k: (v.to(device, non_blocking=True) if torch.is_tensor(v) else v) for k, v in batch.items()}


def _source_sums(terms: dict[str, Any], batch: dict[str, Any], n_sources: int) -> torch.Tensor:
    """(2, S): per store, sum of per-sample losses and sample count of this micro-batch."""
    out = torch.zeros(2, n_sources, dtype=torch.float64)
    st = batch["store"].cpu().long()
    out[0].index_add_(0, st, terms["per_sample"].cpu().double())
    out[1].index_add_(0, st, torch.ones_like(st, dtype=torch.float64))
    return out


@torch.no_grad()
def validate(model: torch.nn.Module, items: list[dict[str, Any]], cfg: TrainConfig,
             device: torch.device) -> dict[str, float]:
    """EPE and >3px rate over the valid pixels of ``items`` (single-sample items)."""
    from booster.losses import gt_mask

    was_training = model.training
    model.eval()
    err_sum, n_px, bad = 0.0, 0, 0
    for it in items:
        left = it["left"][None].to(device)
        right = it["right"][None].to(device)
        gt = it["disp"][None].to(device)
        with _autocast(cfg, device):
            out = model(left, right, iters=cfg.valid_iters)
        m = gt_mask(gt, it["valid"][None].to(device), cfg.loss.max_disp)
        e = (out["disp"].float() - gt).abs()[m]
        err_sum += float(e.sum())
        n_px += int(m.sum())
        bad += int((e > 3.0).sum())
    if was_training:
        _set_train_mode(model, cfg.freeze_bn)
    return {"val/epe": err_sum / max(n_px, 1), "val/bad3": 100.0 * bad / max(n_px, 1)}


def _maybe_inject_fault(cfg: TrainConfig, step: int, rank: int) -> None:
    """Fault injection for tests: rank ``fail_rank`` dies once at ``fail_at_step`` (marker file)."""
    if cfg.fail_at_step is None or step != cfg.fail_at_step or rank != cfg.fail_rank:
        return
    marker = storage.join(storage.normalize(cfg.output_dir), f".fault-injected-{cfg.run_name()}-step{step}")
    if storage.exists(marker):  # on the run's storage (s3:// too): a restarted worker elsewhere sees it
        return
    storage.write_text(marker, str(os.getpid()))
    log.warning("fault injection: rank %d dies at step %d (%s)", rank, step, cfg.fail_mode)
    if cfg.fail_mode == "exit":
        os._exit(17)
    raise RuntimeError(f"injected failure at step {step} on rank {rank}")


@dataclass
class _Run:
    """Everything one worker trains with (built by :func:`_build_run`)."""

    model: torch.nn.Module  # what the step calls: DistributedDataParallel(module) with grad_sync ddp
    optimizer: Any
    scheduler: Any
    params: list[torch.nn.Parameter]
    stream: Any  # booster.train.data.BatchStream
    device: torch.device
    distributed: bool
    ckpt_root: str  # a local folder or a URI (s3://...): checkpoints are written through booster.storage
    config_json: str
    extra: dict[str, Any] = field(default_factory=dict)  # written into every checkpoint

    @property
    def module(self) -> torch.nn.Module:
        """The model without its DDP wrapper: checkpoints, validation."""
        return _unwrap(self.model)

    @property
    def ddp(self) -> bool:
        return isinstance(self.model, torch.nn.parallel.DistributedDataParallel)


def _build_run(cfg: TrainConfig, ctx: WorkerContext) -> _Run:
    """Model (synchronised BatchNorm across GPU workers, rank 0's weights everywhere), AdamW + OneCycle and
    this worker's share of the mixed batch stream."""
    from booster.train.data import BatchStream

    distributed = _distributed(ctx.world_size)
    torch.manual_seed(cfg.seed)
    if ctx.model_fn is not None:
        model = ctx.model_fn(cfg)
    else:
        from booster.models import build_model

        model = build_model(cfg.model.name, cfg.model.config)
    if cfg.use_bn_sync and distributed:
        model = torch.nn.SyncBatchNorm.convert_sync_batchnorm(model)  # global batch statistics across GPUs
    model.to(ctx.device)
    optimizer, scheduler = build_optimizer(model, cfg)
    params = [p for p in model.parameters() if p.requires_grad]
    if distributed and cfg.grad_sync == "ddp":
        model = _wrap_ddp(model, cfg, ctx.device)  # broadcasts rank 0's parameters and buffers
    elif distributed:
        _broadcast_model(model)
    return _Run(model=model, optimizer=optimizer, scheduler=scheduler,
                params=params,
                stream=BatchStream(cfg, ctx.rank, ctx.world_size, stores=ctx.stores), device=ctx.device,
                distributed=distributed,
                ckpt_root=storage.normalize(ctx.checkpoint_root or tempfile.mkdtemp(prefix="booster-ckpt-")),
                config_json=cfg.model_dump_json(indent=2),
                extra={"mlflow_run_id": ctx.train_run_id} if ctx.train_run_id else {})


def _restore(run: _Run, ctx: WorkerContext, state: TrainState) -> None:
    """Weights, optimizer, schedule, RNG and this worker's sampler position from ``ctx.restore_dir``."""
    ck = load_training_checkpoint(ctx.restore_dir, run.module, run.optimizer, run.scheduler, restore_rng=True)
    state.step = state.resumed_from = int(ck["step"])
    samplers = (ck.get("extra") or {}).get("samplers") or [ck["sampler"]]
    if len(samplers) != ctx.world_size:
        from booster.errors import ConfigError

        raise ConfigError(f"checkpoint {ctx.restore_dir} was written by {len(samplers)} workers; "
                          f"resume it with workers={len(samplers)} (this run has {ctx.world_size})")
    run.stream.load_state_dict(samplers[ctx.rank])
    run.extra = {**(ck.get("extra") or {}), **run.extra}
    if ctx.rank == 0:
        log.info("resumed from %s at step %d", ctx.restore_dir, state.step)
        if ctx.log_metrics is not None:
            ctx.log_metrics({"resumed_from": float(state.step)}, state.step)


def _train_step(run: _Run, cfg: TrainConfig, step: int) -> tuple[dict[str, float], torch.Tensor]:
    """One optimizer step: ``grad_accum`` micro-batches, gradient all-reduce, clip, AdamW, schedule.
    Returns the step's metrics and the (2, n_sources) per-source loss sums and counts."""
    run.optimizer.zero_grad(set_to_none=True)
    sums: dict[str, float] = {}
    src = torch.zeros(2, len(cfg.stores), dtype=torch.float64)
    for micro in range(cfg.grad_accum):
        # DDP: all-reduce only in the last micro-batch's backward (the gradients accumulated so far ride along)
        sync = run.model.no_sync() if run.ddp and micro < cfg.grad_accum - 1 else contextlib.nullcontext()
        with record_function("data"):
            batch = _to_device(run.stream.next(), run.device)
        with sync:
            with _autocast(cfg, run.device), record_function("model"):
                outputs = run.model(batch["left"], batch["right"], iters=cfg.iters)
            with record_function("loss"):
                outputs = {k: ([t.float() for t in v] if isinstance(v, (list, tuple)) else
                               v.float() if torch.is_tensor(v) else v) for k, v in outputs.items()}
                loss, terms = total_loss(outputs, batch, cfg.loss, model=cfg.model.name)
            (loss / cfg.grad_accum).backward()
        for k in ("total", "sequence", "init", "dssi", "epe"):
            sums[k] = sums.get(k, 0.0) + float(terms[k]) / cfg.grad_accum
        src += _source_sums(terms, batch, len(cfg.stores))
    if run.distributed and not run.ddp:
        _average_gradients(run.params, dist.get_world_size())
    with record_function("optimizer"):  # DDP's all-reduce completed in backward: this clips averaged gradients
        grad_norm = float(torch.nn.utils.clip_grad_norm_(run.params, cfg.grad_clip))
        if not math.isfinite(sums["total"]) or not math.isfinite(grad_norm):
            raise FloatingPointError(f"non-finite loss {sums['total']} / grad norm {grad_norm} at step {step}")
        run.optimizer.step()
        run.scheduler.step()
    metrics = {f"loss/{k}": v for k, v in sums.items()}
    metrics["grad_norm"] = grad_norm
    metrics["lr"] = float(run.optimizer.param_groups[0]["lr"])
    return metrics, src


class MetricWindow:
    """Step metrics averaged over the ``log_every`` steps since the last flush, with per-source losses and
    shares (summed over workers) and the window's samples/s."""

    def __init__(self, cfg: TrainConfig):
        self.names = [cfg.store_name(i) for i in range(len(cfg.stores))]
        self.batch_size = cfg.batch_size
        self._reset()

    def _reset(self) -> None:
        self.sums: dict[str, float] = {}
        self.src = torch.zeros(2, len(self.names), dtype=torch.float64)
        self.steps, self.t0 = 0, time.perf_counter()

    def add(self, metrics: dict[str, float], src: torch.Tensor) -> None:
        for k, v in metrics.items():
            self.sums[k] = self.sums.get(k, 0.0) + v
        self.src += src
        self.steps += 1

    def flush(self, distributed: bool) -> dict[str, float]:
        """The window's averages (every rank must call it: the source sums are all-reduced); then empty."""
        src = self.src.clone()
        if distributed:
            dist.all_reduce(src)
        dt = time.perf_counter() - self.t0
        logged = {k: v / self.steps for k, v in self.sums.items()}
        logged["samples_per_s"] = self.steps * self.batch_size / max(dt, 1e-9)
        for i, name in enumerate(self.names):
            if src[1, i] > 0:
                logged[f"loss/source/{name}"] = float(src[0, i] / src[1, i])
                logged[f"share/source/{name}"] = float(src[1, i] / src[1].sum())
        self._reset()
        return logged


def train_worker(cfg: TrainConfig, ctx: WorkerContext | None = None) -> TrainState:
    """Run (or resume) training on this worker. Returns the final step and the logged history."""
    from tqdm.auto import tqdm

    from booster.train.data import validation_items

    ctx = ctx or WorkerContext()
    run, state = _build_run(cfg, ctx), TrainState()
    if ctx.restore_dir:
        _restore(run, ctx, state)
    val_items = None
    if cfg.validation_store and ctx.rank == 0:
        val_items = validation_items(cfg.validation_store, cfg.val_samples, cfg.val_crop)
    window = MetricWindow(cfg)
    _set_train_mode(run.model, cfg.freeze_bn)
    bar = tqdm(total=cfg.steps, initial=state.step, desc="train", unit="step",
               disable=ctx.rank != 0 or not cfg.progress, dynamic_ncols=True, mininterval=2.0)
    while state.step < cfg.steps:
        step = state.step + 1
        _maybe_inject_fault(cfg, step, ctx.rank)
        metrics, src = _train_step(run, cfg, step)
        state.step = step
        window.add(metrics, src)
        if ctx.on_step is not None:
            ctx.on_step(step, metrics)
        bar.update(1)
        bar.set_postfix(loss=f"{metrics['loss/total']:.3f}", epe=f"{metrics['loss/epe']:.2f}", refresh=False)
        last = step == cfg.steps
        if step % cfg.mlflow.log_every == 0 or last:
            logged = window.flush(run.distributed)
            if val_items is not None and (step % cfg.val_every == 0 or last):
                logged.update(validate(run.module, val_items, cfg, run.device))
            if ctx.rank == 0:
                state.history.append({"step": step, **logged})
                if ctx.log_metrics is not None:
                    ctx.log_metrics(logged, step)
        if step % cfg.checkpoint_every == 0 or last:
            _checkpoint(run, ctx, state, metrics, cfg)
    bar.close()
    return state


def _checkpoint(run: _Run, ctx: WorkerContext, state: TrainState, metrics: dict[str, float],
                cfg: TrainConfig) -> None:
    """Rank 0 writes the checkpoint (with every rank's sampler position); every rank reports; rank 0 then
    removes the checkpoints beyond ``cfg.keep_checkpoints`` (booster.train.checkpoint.prune_checkpoints)."""
    samplers = [run.stream.state_dict()]
    if run.distributed:
        gathered: list[Any] = [None] * ctx.world_size
        dist.all_gather_object(gathered, run.stream.state_dict())
        samplers = gathered
    path = None
    if ctx.rank == 0:
        path = storage.join(run.ckpt_root, checkpoint_name(state.step))
        save_training_checkpoint(path, run.module, run.optimizer, run.scheduler, state.step, samplers[0],
                                 run.config_json, extra={**run.extra, "samplers": samplers})
    if ctx.report is not None:
        ctx.report({"step": state.step, "resumed_from": state.resumed_from,
                    **{k: float(v) for k, v in metrics.items()}}, path)
    if path is not None:  # the new checkpoint is durable (and reported): older ones beyond the limit may go
        prune_checkpoints(run.ckpt_root, cfg.keep_checkpoints)
