"""Read speed: N procedural samples through StereoTorchDataset (Parquet store) vs the same samples
as PNG/PFM files (left.png, right.png, disp.pfm, nonocc.png, mono.pfm per sample).

Both readers produce the same item dicts (booster.data.torch_dataset.sample_to_item). Each item's
time is the minimum over --repeats passes, the two readers alternating item by item so that load from
other processes affects both alike; samples/s = N / sum of those minima, by wall clock and by this
process's CPU time.

    .venv/bin/python benchmarks/store_read.py --n 64 --height 256 --width 512
"""

from __future__ import annotations

import argparse
import os
import shutil
import tempfile
import time
from pathlib import Path

import numpy as np


def write_files(samples, root: Path) -> None:
    try:
        from booster.io import write_image, write_pfm
    except ImportError:  # pragma: no cover - booster.io is part of the package
        write_image = write_pfm = None
    import cv2

    for s in samples:
        d = root / s.id.replace("/", "_")
        d.mkdir(parents=True)
        if write_image is not None:
            write_image(d / "left.png", s.left)
            write_image(d / "right.png", s.right)
            write_image(d / "nonocc.png", s.nonocc.astype(np.uint8) * 255)
            write_pfm(d / "disp.pfm", s.disp)
            write_pfm(d / "mono.pfm", s.mono)
        else:
            cv2.imwrite(str(d / "left.png"), s.left[..., ::-1])
            cv2.imwrite(str(d / "right.png"), s.right[..., ::-1])
            cv2.imwrite(str(d / "nonocc.png"), s.nonocc.astype(np.uint8) * 255)
            for name in ("disp", "mono"):
                arr = getattr(s, name)
                with open(d / f"{name}.pfm", "wb") as f:
                    f.write(f"Pf\n{arr.shape[1]} {arr.shape[0]}\n-1.0\n".encode())
                    f.write(np.ascontiguousarray(arr[::-1], "<f4").tobytes())


class FileDataset:
    """The files baseline: same item dicts as StereoTorchDataset."""

    def __init__(self, root: Path, ids: list[str]):
        self.root, self.ids = root, ids

    def __len__(self):
        return len(self.ids)

    def __getitem__(self, i):
        from booster.data.sample import StereoSample
        from booster.data.torch_dataset import sample_to_item
        from booster.io import read_image, read_pfm

        d = self.root / self.ids[i].replace("/", "_")
        nonocc = read_image(d / "nonocc.png")[..., 0] > 127
        s = StereoSample(id=self.ids[i], source="procedural", left=read_image(d / "left.png"),
                         right=read_image(d / "right.png"), disp=read_pfm(d / "disp.pfm"), nonocc=nonocc,
                         mono=read_pfm(d / "mono.pfm"))
        return sample_to_item(s)


def time_item(ds, i: int) -> tuple[float, float]:
    """(wall seconds, CPU seconds of this process) to read item ``i``."""
    t, c = time.perf_counter(), time.process_time()
    item = ds[i]
    assert item["left"].shape[0] == 3
    return time.perf_counter() - t, time.process_time() - c


def dir_bytes(p: Path) -> int:
    return sum(f.stat().st_size for f in p.rglob("*") if f.is_file())


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=64, help="samples")
    ap.add_argument("--height", type=int, default=256)
    ap.add_argument("--width", type=int, default=512)
    ap.add_argument("--shard-size", type=int, default=64)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--threads", type=int, default=1, help="torch/OpenCV threads (default 1: fair, deterministic)")
    args = ap.parse_args()

    import cv2
    import torch

    torch.set_num_threads(args.threads)
    cv2.setNumThreads(args.threads)
    from booster.data.procedural import ProceduralConfig, render_scene
    from booster.data.store import StereoStore, StoreWriter
    from booster.data.torch_dataset import StereoTorchDataset

    cfg = ProceduralConfig(height=args.height, width=args.width)
    work = Path(tempfile.mkdtemp(prefix="booster-store-bench-"))
    try:
        t = time.perf_counter()
        samples = [render_scene(i, cfg) for i in range(args.n)]
        t_render = time.perf_counter() - t
        t = time.perf_counter()
        with StoreWriter(work / "store", "bench", shard_size=args.shard_size) as w:
            for s in samples:
                w.add(s)
        t_store_write = time.perf_counter() - t
        t = time.perf_counter()
        write_files(samples, work / "files")
        t_file_write = time.perf_counter() - t
        ids = [s.id for s in samples]
        del samples

        file_ds = FileDataset(work / "files", ids)
        rng = np.random.default_rng(0)
        results = {}
        for order_name, order in (("sequential", np.arange(args.n)), ("shuffled", rng.permutation(args.n))):
            # per item: min over repeats of (wall, cpu), the two readers alternating item by item so that
            # load from other processes hits both alike; a fresh store reader (cold cache) every repeat
            best = {k: np.full((args.n, 2), np.inf) for k in ("store", "files")}
            for rep in range(args.repeats):
                store_ds = StereoTorchDataset(StereoStore(work / "store"))
                for j, i in enumerate(order):
                    pair = [("store", store_ds), ("files", file_ds)]
                    for name, ds in (pair if (j + rep) % 2 == 0 else pair[::-1]):
                        best[name][j] = np.minimum(best[name][j], time_item(ds, int(i)))
            results[order_name] = {k: (args.n / v[:, 0].sum(), args.n / v[:, 1].sum()) for k, v in best.items()}

        print(f"store_read: {args.n} procedural samples {args.height}x{args.width}, threads={args.threads}, "
              f"per-item min of {args.repeats} passes")
        print(f"  render {args.n / t_render:7.1f} samples/s | write store {args.n / t_store_write:7.1f} samples/s "
              f"| write PNG/PFM files {args.n / t_file_write:7.1f} samples/s")
        print(f"  bytes on disk: store {dir_bytes(work / 'store') / 1e6:.1f} MB, "
              f"files {dir_bytes(work / 'files') / 1e6:.1f} MB")
        for order_name, r in results.items():
            for j, clock in enumerate(("wall", "cpu")):
                print(f"  {order_name:10s} read ({clock:4s}): store {r['store'][j]:7.1f} samples/s | files "
                      f"{r['files'][j]:7.1f} samples/s | ratio store/files {r['store'][j] / r['files'][j]:.2f}")
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    main()
