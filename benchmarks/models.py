"""Model size, CPU forward time and peak memory: `booster` (VGG19 + DINOv2-S-sized random ViT) against
the `stereobase` baseline (MobileNetV2), full-size configs, random weights.

Each (model, resolution) runs in its own subprocess so the peak RSS (resource.ru_maxrss) belongs to it
alone. Forward passes are in eval mode under torch.inference_mode with --iters GRU iterations (default
4, not the paper's 32, to keep the run short: the GRU part scales linearly with iterations; the
per-iteration cost is printed separately from two iteration counts). Also times the DINOv2 encoder
alone in both 1/32 modes (resize by 14/32 vs run at /14 and interpolate).

    .venv/bin/python benchmarks/models.py                 # the recorded figures
    .venv/bin/python benchmarks/models.py --sizes 320x736 --iters 2
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import time

MODELS = {
    "stereobase": ("stereobase", {"size": "full"}),
    # random encoders: the architecture's cost, not its accuracy, is measured here
    "booster": ("booster", {"size": "full", "allow_random_init": True}),  # dino.resize_mode = resize (default)
    "booster-interp": ("booster", {"size": "full", "allow_random_init": True,
                                   "hybrid": {"dino": {"resize_mode": "interpolate"}}}),
}


def _rss_mib() -> float:
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20


def child(key: str, h: int, w: int, iters: int, repeats: int, threads: int) -> dict:
    import logging

    import torch

    logging.disable(logging.WARNING)
    torch.set_num_threads(threads)
    from booster.models import build_model

    name, cfg = MODELS[key]
    torch.manual_seed(0)
    model = build_model(name, cfg).eval()
    params = sum(p.numel() for p in model.parameters())
    trainable = sum(p.numel() for p in model.parameters() if p.requires_grad)
    enc = sum(p.numel() for p in model.encoder.parameters())
    left, right = torch.rand(1, 3, h, w) * 255, torch.rand(1, 3, h, w) * 255
    rss_built = _rss_mib()
    res: dict = {"model": key, "h": h, "w": w, "iters": iters, "params": params, "trainable": trainable,
                 "encoder_params": enc, "refinement_params": params - enc}
    with torch.inference_mode():
        times = {}
        model(left, right, iters=1)  # warm-up
        cpu = {}
        for n_it in (1, iters):
            ts, cs = [], []
            for _ in range(repeats):
                t0, c0 = time.perf_counter(), time.process_time()
                model(left, right, iters=n_it)
                ts.append(time.perf_counter() - t0)
                cs.append(time.process_time() - c0)
            times[n_it], cpu[n_it] = min(ts), min(cs)
        if key.startswith("booster"):
            x = torch.rand(1, 3, h + (-h) % 32, w + (-w) % 32)
            model.encoder.dino(x)
            c0 = time.process_time()
            model.encoder.dino(x)
            res["dino_cpu_s"] = time.process_time() - c0
    res["forward_s"] = times[iters]
    res["per_iter_s"] = (times[iters] - times[1]) / max(1, iters - 1)
    res["cpu_s"] = cpu[iters]
    res["per_iter_cpu_s"] = (cpu[iters] - cpu[1]) / max(1, iters - 1)
    res["rss_after_build_mib"] = rss_built
    res["peak_rss_mib"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    return res


def train_child(key: str, h: int, w: int, steps: int, threads: int) -> dict:
    """Training throughput of the ``small`` preset (the CPU demo): AdamW steps on batch 2, L1 on all outputs."""
    import logging

    import torch

    logging.disable(logging.WARNING)
    torch.set_num_threads(threads)
    from booster.models import build_model

    name = MODELS[key][0]
    torch.manual_seed(0)
    model = build_model(name, {"size": "small"}).train()
    opt = torch.optim.AdamW([p for p in model.parameters() if p.requires_grad], lr=1e-4)
    left, right = torch.rand(2, 3, h, w) * 255, torch.rand(2, 3, h, w) * 255
    gt = torch.rand(2, 1, h, w) * 32
    ts, cs = [], []
    for _ in range(steps + 1):
        t0, c0 = time.perf_counter(), time.process_time()
        out = model(left, right)
        loss = (out["init_disp"] - gt).abs().mean() + sum((p - gt).abs().mean() for p in out["disp_preds"])
        opt.zero_grad()
        loss.backward()
        opt.step()
        ts.append(time.perf_counter() - t0)
        cs.append(time.process_time() - c0)
    step = sorted(ts[1:])[len(ts[1:]) // 2]  # median, first step dropped
    cpu = sorted(cs[1:])[len(cs[1:]) // 2]
    return {"model": key, "h": h, "w": w, "params": sum(p.numel() for p in model.parameters()),
            "iters": model.config.refinement.train_iters, "step_s": step, "samples_per_s": 2 / step,
            "step_cpu_s": cpu, "samples_per_s_cpu_bound": 2 / (cpu / threads),
            "peak_rss_mib": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sizes", default="320x736,384x1248")
    ap.add_argument("--models", default=",".join(MODELS))
    ap.add_argument("--iters", type=int, default=4)
    ap.add_argument("--repeats", type=int, default=1)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--train-steps", type=int, default=5, help="small-preset training steps at 128x256 (0 = skip)")
    ap.add_argument("--child", nargs=3, metavar=("MODEL", "H", "W"), help=argparse.SUPPRESS)
    ap.add_argument("--train-child", nargs=3, metavar=("MODEL", "H", "W"), help=argparse.SUPPRESS)
    a = ap.parse_args()
    if a.child:
        print(json.dumps(child(a.child[0], int(a.child[1]), int(a.child[2]), a.iters, a.repeats, a.threads)))
        return
    if a.train_child:
        print(json.dumps(train_child(a.train_child[0], int(a.train_child[1]), int(a.train_child[2]),
                                     a.train_steps, a.threads)))
        return
    # PASSIVE: idle OpenMP threads sleep instead of spinning; on a shared, oversubscribed machine the
    # default spinning made a 2-thread training step over 60x slower (measured here).
    env = dict(os.environ, OMP_NUM_THREADS=str(a.threads), MKL_NUM_THREADS=str(a.threads), HF_HUB_OFFLINE="1")
    env.setdefault("OMP_WAIT_POLICY", "PASSIVE")
    if a.train_steps:
        print(f"small preset, training at 128x256, batch 2, {a.threads} threads:")
        for key in ("stereobase", "booster"):
            cmd = [sys.executable, __file__, "--train-child", key, "128", "256", "--train-steps", str(a.train_steps),
                   "--threads", str(a.threads)]
            out = subprocess.run(cmd, capture_output=True, text=True, env=env)
            if out.returncode:
                print(out.stderr[-2000:], file=sys.stderr)
                raise SystemExit(f"training {key} failed")
            r = json.loads(out.stdout.strip().splitlines()[-1])
            print(f"  {key:12s} params {r['params'] / 1e6:.2f}M, train_iters {r['iters']}: "
                  f"{r['step_s']:.2f} s/step wall (median) = {r['samples_per_s']:.2f} samples/s; "
                  f"{r['step_cpu_s']:.2f} CPU-s/step = "
                  f"{r['samples_per_s_cpu_bound']:.2f} samples/s if the {a.threads} threads had their cores; "
                  f"peak RSS {r['peak_rss_mib']:.0f} MiB", flush=True)
    print(f"OMP_WAIT_POLICY={env['OMP_WAIT_POLICY']}, {a.threads} threads")
    print(f"load average at start: {os.getloadavg()} on {os.cpu_count()} CPUs (wall times inflate under load; "
          "CPU-s are the process's own CPU time)")
    rows = []
    for size in a.sizes.split(","):
        h, w = (int(v) for v in size.lower().split("x"))
        for key in a.models.split(","):
            cmd = [sys.executable, __file__, "--child", key, str(h), str(w), "--iters", str(a.iters),
                   "--repeats", str(a.repeats), "--threads", str(a.threads)]
            t0 = time.time()
            out = subprocess.run(cmd, capture_output=True, text=True, env=env)
            if out.returncode:
                print(out.stderr[-2000:], file=sys.stderr)
                raise SystemExit(f"{key} at {size} failed")
            r = json.loads(out.stdout.strip().splitlines()[-1])
            rows.append(r)
            print(f"{key:15s} {h}x{w}: forward {r['forward_s']:.2f} s wall, {r['cpu_s']:.2f} CPU-s "
                  f"(iters={a.iters}; {r['per_iter_cpu_s']:.2f} CPU-s/iter), "
                  f"peak RSS {r['peak_rss_mib']:.0f} MiB (after build {r['rss_after_build_mib']:.0f}), "
                  f"params {r['params'] / 1e6:.2f}M"
                  + (f", DINOv2 alone {r['dino_cpu_s']:.2f} CPU-s" if "dino_cpu_s" in r else "")
                  + f"  [{time.time() - t0:.0f} s wall]", flush=True)
    print("\n| model | size | params (M) | trainable (M) | encoder (M) | refinement (M) | forward wall s "
          "| forward CPU-s | CPU-s/iter | peak RSS MiB | DINOv2 CPU-s |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['model']} | {r['h']}x{r['w']} | {r['params'] / 1e6:.2f} | {r['trainable'] / 1e6:.2f} | "
              f"{r['encoder_params'] / 1e6:.2f} | {r['refinement_params'] / 1e6:.2f} | {r['forward_s']:.2f} | "
              f"{r['cpu_s']:.2f} | {r['per_iter_cpu_s']:.2f} | {r['peak_rss_mib']:.0f} | "
              f"{r.get('dino_cpu_s', float('nan')):.2f} |")
    print("\nratios against stereobase measured in this run (same resolution):")
    base = {(r["h"], r["w"]): r for r in rows if r["model"] == "stereobase"}
    for r in rows:
        b = base.get((r["h"], r["w"]))
        if b is None or r is b:
            continue
        print(f"  {r['model']:15s} {r['h']}x{r['w']}: params x{r['params'] / b['params']:.2f}, "
              f"forward wall x{r['forward_s'] / b['forward_s']:.2f}, CPU x{r['cpu_s'] / b['cpu_s']:.2f}, "
              f"peak RSS x{r['peak_rss_mib'] / b['peak_rss_mib']:.2f}")
    print(f"load average at end: {os.getloadavg()}")
    if base:
        b = next(iter(base.values()))
        print(f"  stereobase params {b['params'] / 1e6:.2f}M vs OpenStereo's reported ~15.6M: "
              f"x{b['params'] / 15.6e6:.3f}")


if __name__ == "__main__":
    main()
