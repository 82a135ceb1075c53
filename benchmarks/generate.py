"""End-to-end DiffMFS generation speed on this machine: plain per-image loop vs the Ray pipeline.

Inputs: N procedural single-view images (640x480 PNG) written to a temp folder with their relative depth
as ``.depth.npy`` (``depth: given``, so no model weights are needed), ``inpaint: telea``, EA on.
Measures

* per-stage cost in a plain loop (read, scale+mask+warp, telea, encode+write to the store),
* the plain loop end to end (the same per-image functions the Ray stages call),
* the Ray Data pipeline with 1 and 2 workers per actor pool (``ray.init(num_cpus=2)``), wall time
  including actor start-up, and Ray's overhead as a ratio against the plain loop,
* bytes per stored sample,
* the plain loop once more at the end, to show how much the shared machine's load moved meanwhile.

Usage: OMP_NUM_THREADS=1 .venv/bin/python benchmarks/generate.py [--n 32] [--models]
"""

from __future__ import annotations

import argparse
import os
import pickle
import shutil
import tempfile
import time
from pathlib import Path

import numpy as np

os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")


def make_inputs(root: Path, n: int, h: int = 480, w: int = 640) -> None:
    import cv2

    from booster.data.procedural import ProceduralConfig, single_view_image

    pc = ProceduralConfig(height=h, width=w)
    root.mkdir(parents=True)
    seed = 1000
    for i in range(n):
        while True:  # a seed that fails to render is skipped (a photo-crop bug at 480x640, since fixed, did)
            try:
                img, mono = single_view_image(seed, pc)
                break
            except ValueError:
                seed += 1
        seed += 1
        cv2.imwrite(str(root / f"img{i:04d}.png"), img[..., ::-1])
        np.save(root / f"img{i:04d}.depth.npy", mono)


def store_bytes(path: Path) -> int:
    return sum(p.stat().st_size for p in path.glob("shard-*.parquet"))


def plain_loop(items, cfg, out: Path) -> tuple[float, dict]:
    from booster.data.store import StoreWriter
    from booster.generate.stages import DepthStage, InpaintStage, read_batch, warp_batch

    cj = cfg.model_dump_json()
    depth, inpaint = DepthStage(cj), InpaintStage(cj, items, encode=False)  # encode timed below
    stage_t = {"read+decode": 0.0, "depth (given)": 0.0, "scale+mask+warp": 0.0, "inpaint (telea)": 0.0,
               "encode+write": 0.0}
    t_all = time.perf_counter()
    with StoreWriter(out, "bench", shard_size=cfg.shard_size) as wr:
        for it in items:
            b = {"id": np.array([it["id"]], dtype=object), "path": np.array([it["path"]], dtype=object),
                 "proc_seed": np.array([-1])}
            for name, fn in (("read+decode", lambda b: read_batch(b, cj)), ("depth (given)", depth),
                             ("scale+mask+warp", lambda b: warp_batch(b, cj)), ("inpaint (telea)", inpaint)):
                t = time.perf_counter()
                b = fn(b)
                stage_t[name] += time.perf_counter() - t
            assert not b["error"][0], b["error"][0]
            t = time.perf_counter()
            wr.add(pickle.loads(b["payload"][0]))
            stage_t["encode+write"] += time.perf_counter() - t
    return time.perf_counter() - t_all, stage_t


def model_costs() -> None:
    """CPU cost of the two model stages at real architecture size (random weights: same FLOPs)."""
    import torch
    from diffusers import UNet2DConditionModel
    from transformers import DepthAnythingConfig, DepthAnythingForDepthEstimation

    from booster.generate.depth.depth_anything import model_input_size

    h, w = model_input_size(480, 640)
    da = DepthAnythingForDepthEstimation(DepthAnythingConfig()).eval()  # V2-Small architecture
    x = torch.randn(1, 3, h, w)
    with torch.inference_mode():
        da(pixel_values=x)
        t = time.perf_counter()
        da(pixel_values=x)
        dt = time.perf_counter() - t
    print(f"Depth Anything V2-S ({sum(p.numel() for p in da.parameters()) / 1e6:.1f} M) at {h}x{w}, CPU: {dt:.2f} s/image")
    del da
    unet = UNet2DConditionModel(  # the SD-2 inpainting UNet architecture
        sample_size=64, in_channels=9, out_channels=4, layers_per_block=2, block_out_channels=(320, 640, 1280, 1280),
        down_block_types=("CrossAttnDownBlock2D",) * 3 + ("DownBlock2D",),
        up_block_types=("UpBlock2D",) + ("CrossAttnUpBlock2D",) * 3,
        cross_attention_dim=1024, attention_head_dim=(5, 10, 20, 20), use_linear_projection=True).eval()
    lat = torch.randn(2, 9, 60, 80)  # 480x640 image, classifier-free guidance doubles the batch
    with torch.inference_mode():
        t = time.perf_counter()
        unet(lat, torch.tensor([500]), encoder_hidden_states=torch.randn(2, 77, 1024))
        dt = time.perf_counter() - t
    print(f"SD-2 inpainting UNet ({sum(p.numel() for p in unet.parameters()) / 1e6:.0f} M), one CFG step at 480x640, CPU: "
          f"{dt:.1f} s -> 25 steps ~ {25 * dt / 60:.0f} min/image")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=32)
    ap.add_argument("--models", action="store_true",
                    help="also time Depth Anything V2-S and one SD-2 inpainting UNet step on CPU (slow, ~4 GB)")
    args = ap.parse_args()
    if args.models:
        model_costs()
    import ray

    from booster.generate.config import GenerateConfig
    from booster.generate.fanout import run_generate
    from booster.generate.inputs import file_items

    tmp = Path(tempfile.mkdtemp(prefix="bench-generate-"))
    try:
        make_inputs(tmp / "in", args.n)
        items = file_items(tmp / "in")
        cfg = GenerateConfig(depth="given", inpaint="telea", ea=True, shard_size=16, batch_size=2)
        wall, st = plain_loop(items, cfg, tmp / "plain")
        n = len(items)
        print(f"{n} images 640x480, depth given, telea, EA on")
        print("per-stage cost, plain loop (ms/image):")
        for k, v in st.items():
            print(f"  {k:18s} {v / n * 1000:8.1f}")
        loop_rate = n / wall
        print(f"plain loop: {wall:6.2f} s  {loop_rate:6.2f} images/s")
        bps = store_bytes(tmp / "plain") / n
        print(f"stored bytes/sample: {bps / 1e6:.3f} MB")
        ray.init(num_cpus=2, include_dashboard=False, configure_logging=False, log_to_driver=False)
        for workers in (1, 2):
            c = cfg.model_copy(update={"inpaint_workers": workers, "depth_workers": workers})
            t = time.perf_counter()
            stats: dict = {}
            man = run_generate(items, tmp / f"ray{workers}", c, {"bench": workers}, progress=False, stats=stats)
            dt = time.perf_counter() - t
            assert man.rows == n
            print(f"ray, {workers} worker(s) per pool: {dt:6.2f} s  {n / dt:6.2f} images/s  "
                  f"(x{(n / dt) / loop_rate:.2f} of the first plain loop); start-up to first result "
                  f"{stats['first_result_s']:.1f} s, then {stats['steady_rate']:.2f} images/s "
                  f"(x{stats['steady_rate'] / loop_rate:.2f})")
        ray.shutdown()
        wall2, _ = plain_loop(items, cfg, tmp / "plain2")
        print(f"plain loop again (load check): {wall2:6.2f} s  {n / wall2:6.2f} images/s")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
