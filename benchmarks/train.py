"""Training speed on this CPU: seconds per full training step (forward, losses, backward, clip, AdamW)
of the "fast" step (today's kernels, 3 GRU iterations) against the "reference" step (before issue 16), both built from
config (:data:`STEPS`) and measured in the same run, interleaved and repeated, for ``stereobase`` and
``booster`` at a 128x256 crop, batch 2, 2 torch threads; and the data loader alone (store read +
decode + augmentation + collation, in loader worker processes).

The printed speed-up is reference/<step> for every other step (best of the repeats, and per repeat). The loader must
be at least 3x faster than the fast step, so it never starves the model.

    OMP_WAIT_POLICY=PASSIVE PYTHONPATH=$PWD .venv/bin/python benchmarks/train.py
    PYTHONPATH=$PWD .venv/bin/python benchmarks/train.py --size tiny --steps 2 --repeat 1

Models: the ``small`` presets by default (the ``full`` ones are GPU-sized; stated in the output).

``--spin`` measures libgomp's wait policy instead (:data:`SPIN_ARMS`): each arm runs the step in fresh
processes, since libgomp reads ``OMP_WAIT_POLICY`` and ``GOMP_SPINCOUNT`` once, when it loads. ``passive``
is what ``booster`` sets for every process (idle threads sleep at once); ``passive+spin`` adds a spin count
(what the demo's train stage sets, because it owns both cores); the ``2x`` arms run two such trainings at
once on the same cores, to show what spinning costs when a process does not own its cores.

    PYTHONPATH=$PWD .venv/bin/python benchmarks/train.py --spin --models booster --crop 96 192

``--ddp`` measures gradient synchronisation instead: the wall seconds per step of 2 gloo workers
(torch.multiprocessing spawn, 1 torch thread each, the machine's 2 cores) with ``grad_sync: ddp``
(DistributedDataParallel) against ``grad_sync: manual`` (the pre-DDP coalesced all-reduce after backward,
kept selectable as this baseline), interleaved in the same run; ratio = ddp / manual (goal <= 1.0).

    OMP_WAIT_POLICY=PASSIVE PYTHONPATH=$PWD .venv/bin/python benchmarks/train.py --ddp --models stereobase
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
from pathlib import Path


def build_store(root: Path, n: int, h: int, w: int) -> Path:
    from booster.data.procedural import ProceduralConfig, render_scene
    from booster.data.store import StoreWriter

    cfg = ProceduralConfig(height=h, width=w, max_disp=64.0)
    with StoreWriter(root, config_hash=f"bench-{n}-{h}x{w}", shard_size=16) as wr:
        for i in range(n):
            wr.add(render_scene(i, cfg))
    return root


#: The two training steps the benchmark compares, as config overrides (model config, TrainConfig fields).
#: "reference" is the step as it was before issue 16 (gather lookup, 6 GRU iterations = the small
#: preset's train_iters and the demo's setting); "fast" = today's default kernels with 3 training iterations
#: (a recipe chooses ``iters``; 3 is the proposal of docs/notes/training-speed.md, accuracy still to show).
STEPS: dict[str, dict] = {
    "reference": {"model": {"refinement": {"kernels": "reference"}}, "train": {"iters": 6}},
    "fast": {"model": {"refinement": {"kernels": "fast"}}, "train": {"iters": 3}},
    "fast-6": {"model": {"refinement": {"kernels": "fast"}}, "train": {"iters": 6}},
    # the demo's step before the thread fix: its train stage is a Ray task with a fractional CPU request, which
    # Ray caps at OMP_NUM_THREADS=1, and local training did not raise it (now: TrainConfig.cpu_threads)
    "reference-1thread": {"model": {"refinement": {"kernels": "reference"}}, "train": {"iters": 6}, "threads": 1},
}


#: ``--spin`` arms: (environment for libgomp, trainings run at once). Ratios are against ``passive``.
SPIN_ARMS: dict[str, tuple[dict[str, str], int]] = {
    "passive": ({"OMP_WAIT_POLICY": "PASSIVE"}, 1),
    "passive+spin": ({"OMP_WAIT_POLICY": "PASSIVE", "GOMP_SPINCOUNT": "300000"}, 1),
    "2x passive": ({"OMP_WAIT_POLICY": "PASSIVE"}, 2),
    "2x passive+spin": ({"OMP_WAIT_POLICY": "PASSIVE", "GOMP_SPINCOUNT": "300000"}, 2),
}


def make_config(store: Path, model: str, step: str, *, crop, batch: int, steps: int, out: Path,
                size: str = "small", loader_workers: int = 0, threads: int = 2):
    """The TrainConfig of one benchmarked step (``step``: a key of :data:`STEPS`)."""
    from booster.train.config import TrainConfig

    over = STEPS[step]
    return TrainConfig.model_validate(dict(
        # timing needs no pretrained weights: a full preset trains from random ones on purpose
        model={"name": model, "config": {"size": size, **({"allow_random_init": True} if size == "full" else {}),
                                         **over["model"]}},
        stores=[{"path": str(store), "ratio": 1}],
        augment={"crop_size": tuple(crop)},
        batch_size=batch, steps=steps, checkpoint_every=10_000,
        num_workers=loader_workers, output_dir=str(out), mlflow={"enabled": False, "log_every": 1000},
        progress=False, **over["train"],
    ))


def bench_loader(cfg, batches: int) -> float:
    """Samples/s of the batch stream alone (after one warm-up batch)."""
    from booster.train.data import BatchStream

    stream = BatchStream(cfg, 0, 1)
    stream.next()
    t = time.perf_counter()
    for _ in range(batches):
        stream.next()
    dt = time.perf_counter() - t
    return batches * cfg.micro_batch / dt


def bench_train(cfg, ckpt_root: Path) -> tuple[float, float, int]:
    """Wall and process-CPU seconds per training step over steps 3..N (steps 1-2 are warm-up); returns
    (wall s/step, CPU s/step, parameter count). CPU seconds (all threads) depend less on how many other
    processes share the cores than wall seconds do (run with OMP_WAIT_POLICY=PASSIVE so idle OpenMP
    threads do not spin)."""
    from booster.train.loop import WorkerContext, train_worker

    times: list[float] = []
    cpu: list[float] = []
    nparams = {}

    def model_fn(c):
        from booster.models import build_model

        m = build_model(c.model.name, c.model.config)
        nparams["n"] = sum(p.numel() for p in m.parameters())
        return m

    train_worker(cfg, WorkerContext(checkpoint_root=str(ckpt_root), model_fn=model_fn,
                                    on_step=lambda s, m: (times.append(time.perf_counter()),
                                                          cpu.append(time.process_time()))))
    dts = [b - a for a, b in zip(times[1:-1], times[2:])]
    cts = [b - a for a, b in zip(cpu[1:-1], cpu[2:])]
    return sum(dts) / len(dts), sum(cts) / len(cts), nparams["n"]


DDP_ARMS = ("manual", "ddp")


def _ddp_worker(rank: int, port: int, cfg_json: str, ckpt_root: str, ret) -> None:
    """One of 2 gloo workers: ``cfg.steps`` loop steps; rank 0 puts its wall and process-CPU seconds per step
    (steps 3..N). CPU seconds move less with other processes' load on the cores than wall seconds do."""
    import torch
    import torch.distributed as dist

    from booster.train.config import TrainConfig
    from booster.train.loop import WorkerContext, train_worker

    os.environ.update(MASTER_ADDR="127.0.0.1", MASTER_PORT=str(port))
    torch.set_num_threads(1)
    dist.init_process_group("gloo", rank=rank, world_size=2)
    times: list[float] = []
    cpu: list[float] = []
    try:
        cfg = TrainConfig.model_validate_json(cfg_json)
        train_worker(cfg, WorkerContext(rank=rank, world_size=2, checkpoint_root=ckpt_root,
                                        on_step=lambda s, m: (times.append(time.perf_counter()),
                                                             cpu.append(time.process_time()))))
    finally:
        dist.destroy_process_group()
    if rank == 0:
        n = len(times) - 2
        ret.put(((times[-1] - times[1]) / n, (cpu[-1] - cpu[1]) / n))


def bench_ddp_arm(cfg, ckpt_root: Path, port: int) -> tuple[float, float]:
    """(wall s/step, rank 0's CPU s/step) of 2 spawned gloo workers training ``cfg``."""
    import torch.multiprocessing as mp

    ctx = mp.get_context("spawn")
    ret = ctx.Queue()
    procs = [ctx.Process(target=_ddp_worker, args=(r, port, cfg.model_dump_json(), str(ckpt_root), ret))
             for r in range(2)]
    for p in procs:
        p.start()
    for p in procs:
        p.join()
    if any(p.exitcode != 0 for p in procs):
        raise RuntimeError(f"a DDP benchmark worker failed: exit codes {[p.exitcode for p in procs]}")
    return ret.get(timeout=10)


def bench_ddp(args, config) -> None:
    """``--ddp``: manual all-reduce against DDP, interleaved, per model (see the module docstring)."""
    port = 29600 + os.getpid() % 300
    for model in args.models.split(","):
        secs: dict[str, list[float]] = {a: [] for a in DDP_ARMS}
        cpus: dict[str, list[float]] = {a: [] for a in DDP_ARMS}
        for r in range(args.repeat):
            for arm in DDP_ARMS:
                cfg = config(model, "fast").model_copy(update={"workers": 2, "grad_sync": arm, "freeze_bn": True})
                port += 1
                wall, c = bench_ddp_arm(cfg, Path(cfg.output_dir) / f"ddp-{model}-{arm}-{r}", port)
                secs[arm].append(wall)
                cpus[arm].append(c)
                print(f"  {model:10s} {arm:6s} run {r + 1}: {wall:7.3f} s/step wall, {c:7.3f} CPU-s/step (rank 0; "
                      f"2 gloo workers, load avg {os.getloadavg()[0]:.1f})", flush=True)
        manual, ddp = min(secs["manual"]), min(secs["ddp"])
        manual_cpu, ddp_cpu = min(cpus["manual"]), min(cpus["ddp"])
        verdict = "OK (<= 1.0)" if ddp <= manual else "SLOWER (> 1.0)"
        print(f"grad sync {model:10s} '{args.size}': manual {manual:.3f} s/step, ddp {ddp:.3f} s/step, best of "
              f"{args.repeat} -> ddp/manual {ddp / manual:.2f}x {verdict} wall, {ddp_cpu / manual_cpu:.2f}x CPU-s "
              f"({manual_cpu:.3f} / {ddp_cpu:.3f}); per-repeat wall "
              + ", ".join(f"{b / a:.2f}x" for a, b in zip(secs["manual"], secs["ddp"])), flush=True)


def spin_child(args) -> None:
    """One measurement in this (fresh) process: prints ``RESULT <wall s/step> <CPU s/step>``."""
    import torch

    torch.set_num_threads(args.threads)
    store, out = Path(args.child_store), Path(tempfile.mkdtemp(prefix="bench-train-child-"))
    cfg = make_config(store, args.models, args.child_step, crop=args.crop, batch=args.batch,
                      steps=args.steps + 2, out=out / "out", size=args.size, threads=args.threads)
    wall, cpu, _ = bench_train(cfg, out / "ck")
    print(f"RESULT {wall:.6f} {cpu:.6f}", flush=True)


def bench_spin(args, store: Path) -> None:
    """Every (model, step) under every :data:`SPIN_ARMS` arm, arms interleaved per repeat; the ``2x`` arms
    report the mean of their two processes."""
    import subprocess
    import sys

    steps = args.spin_steps.split(",")
    for model in args.models.split(","):
        for step in steps:
            walls: dict[str, list[float]] = {a: [] for a in SPIN_ARMS}
            for r in range(args.repeat):
                for arm, (env_over, procs) in SPIN_ARMS.items():
                    env = {k: v for k, v in os.environ.items() if k not in ("OMP_WAIT_POLICY", "GOMP_SPINCOUNT")}
                    env.update(env_over)
                    cmd = [sys.executable, __file__, "--child-store", str(store), "--child-step", step,
                           "--models", model, "--size", args.size, "--crop", *map(str, args.crop),
                           "--batch", str(args.batch), "--steps", str(args.steps), "--threads", str(args.threads)]
                    runs = [subprocess.Popen(cmd, env=env, stdout=subprocess.PIPE, text=True) for _ in range(procs)]
                    outs = [p.communicate()[0] for p in runs]
                    if any(p.returncode for p in runs):
                        raise SystemExit(f"spin arm {arm} failed: {outs}")
                    vals = [float(ln.split()[1]) for o in outs for ln in o.splitlines() if ln.startswith("RESULT")]
                    walls[arm].append(sum(vals) / len(vals))
                    print(f"  {model:10s} {step:9s} {arm:16s} run {r + 1}: {walls[arm][-1]:7.3f} s/step wall "
                          f"(each of {procs} at once)", flush=True)
            base = min(walls["passive"])
            print(f"spin {model} {step}: " + "; ".join(
                f"{arm} {min(v):.3f} s/step (passive/{arm} = {base / min(v):.2f}x)" for arm, v in walls.items()),
                flush=True)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--size", default="small", choices=["tiny", "small", "full"], help="model preset")
    p.add_argument("--crop", type=int, nargs=2, default=[128, 256], help="training crop H W")
    p.add_argument("--image", type=int, nargs=2, default=[160, 320], help="stored image size H W")
    p.add_argument("--batch", type=int, default=2, help="batch size")
    p.add_argument("--steps", type=int, default=3, help="timed training steps per measurement (after 2 warm-up)")
    p.add_argument("--repeat", type=int, default=2, help="reference/fast measurements, interleaved")
    p.add_argument("--loader-workers", type=int, default=2, help="data-loader processes")
    p.add_argument("--loader-batches", type=int, default=12, help="timed loader batches")
    p.add_argument("--threads", type=int, default=2, help="torch threads for the training step")
    p.add_argument("--models", default="stereobase,booster")
    p.add_argument("--spin", action="store_true", help="measure libgomp's wait policy (SPIN_ARMS) instead")
    p.add_argument("--ddp", action="store_true", help="2 gloo workers: DDP against the manual all-reduce")
    p.add_argument("--spin-steps", default="fast", help="steps (keys of STEPS) the --spin arms train")
    p.add_argument("--child-store", help=argparse.SUPPRESS)
    p.add_argument("--child-step", help=argparse.SUPPRESS)
    args = p.parse_args()
    if args.child_store:
        return spin_child(args)
    os.environ.setdefault("MLFLOW_DISABLE_TELEMETRY", "true")
    import torch

    torch.set_num_threads(args.threads)
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        t = time.perf_counter()
        store = build_store(tmp / "store", 24, *args.image)
        print(f"store: 24 procedural scenes {args.image[0]}x{args.image[1]} ({time.perf_counter() - t:.1f} s), "
              f"load average {os.getloadavg()[0]:.1f}", flush=True)
        print(f"crop {args.crop[0]}x{args.crop[1]}, batch {args.batch}, '{args.size}' presets, {args.threads} torch "
              f"threads, {os.cpu_count()} CPUs; steps: " + "; ".join(f"{k} = {v}" for k, v in STEPS.items()),
              flush=True)

        if args.spin:
            return bench_spin(args, store)

        def config(model: str, step: str, workers: int = 0):
            return make_config(store, model, step, crop=args.crop, batch=args.batch, steps=args.steps + 2,
                               out=tmp / "out", size=args.size, loader_workers=workers, threads=args.threads)

        if args.ddp:
            return bench_ddp(args, config)
        loader_sps = bench_loader(config("stereobase", "fast", args.loader_workers), args.loader_batches)
        print(f"data loader ({args.loader_workers} workers, full augmentation): {loader_sps:8.2f} samples/s",
              flush=True)
        for model in args.models.split(","):
            secs: dict[str, list[float]] = {k: [] for k in STEPS}
            cpus: dict[str, list[float]] = {k: [] for k in STEPS}
            for r in range(args.repeat):
                for step in STEPS:  # interleaved, so a change in machine load hits both alike
                    torch.set_num_threads(STEPS[step].get("threads", args.threads))
                    s, c, n = bench_train(config(model, step), tmp / f"ck-{model}-{step}-{r}")
                    torch.set_num_threads(args.threads)
                    secs[step].append(s)
                    cpus[step].append(c)
                    print(f"  {model:10s} {step:9s} run {r + 1}: {s:7.3f} s/step wall, {c:7.3f} CPU-s/step  "
                          f"(load avg {os.getloadavg()[0]:.1f})", flush=True)
            ref, ref_cpu = min(secs["reference"]), min(cpus["reference"])
            for step in STEPS:
                if step == "reference":
                    continue
                best, best_cpu = min(secs[step]), min(cpus[step])
                ratio = loader_sps * best / args.batch
                verdict = "OK (>= 3x)" if ratio >= 3 else "TOO SLOW (< 3x)"
                print(f"train step {model:10s} ({n / 1e6:.2f} M params): reference {ref:.3f} s/step "
                      f"({ref_cpu:.3f} CPU-s), {step} {best:.3f} s/step ({best_cpu:.3f} CPU-s), "
                      f"best of {args.repeat} -> speed-up "
                      f"{ref / best:.2f}x wall, {ref_cpu / best_cpu:.2f}x CPU; per-repeat wall "
                      + ", ".join(f"{a / b:.2f}x" for a, b in zip(secs["reference"], secs[step]))
                      + f"; loader/step = {ratio:.1f}x {verdict}", flush=True)

if __name__ == "__main__":
    main()
