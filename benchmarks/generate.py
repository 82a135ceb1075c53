"""End-to-end DiffMFS generation speed: the plain per-image loop against the Ray pipeline, in one run.

Inputs: N procedural single-view images per size, written as PNG with their relative depth as
``.depth.npy`` (``depth: given``: no model weights), ``inpaint: telea``, EA on. For each size it measures,
on the same images:

* the plain single-process loop of the pure per-image path: read (decode PNG + depth), scale + M_e +
  warp + EA, telea fill, assemble, encode (2 PNG + float bytes), write (one object per shard attempt, the
  same writer the Ray workers use, whole-or-absent through booster.storage), commit (the manifest merges,
  timed as the driver does them), with the cost of each stage in ms/image;
* the Ray Data pipeline (``ray.init(num_cpus=2)``) with 1 and with 2 workers: start-up (to the first
  written shard) reported apart from the steady rate (images/s after it), and the writers' time per image;
  each with the fill actors writing their own shards (``writer: fill_worker``, the default after a classical
  fill) and with writer tasks after them (``writer: tasks``, the design before);
* the plain loop again at the end (the shared machine's load drift).

Ratios are against the first plain loop of the same run. ``--encode`` also measures the store's encode
choices: PNG level and filter for the images, and the float32 maps raw or compressed.

``--uri s3://BUCKET/PREFIX`` measures instead the first size written to the local disk against the same on S3
(a moto server it starts, benchmarks/moto_s3.py), alternating: the plain loop's write throughput, the Ray
pipeline's steady rate with each writer (goal: S3 at most 10 % slower), and the resume start-up at --resume-n
tiny samples. ``--server-core`` puts the moto server on the last core and the benchmark (its Ray cluster
included) on the others, local and S3 runs alike: on a cluster the S3 service runs on no worker's core, and
without this the server's request handling is taken out of the generation's own CPU.

Usage: OMP_NUM_THREADS=1 .venv/bin/python benchmarks/generate.py [--n 256] [--sizes 240x320,480x640]
       [--repeats 1] [--cpus-per-worker 0.25] [--encode] [--models] [--uri s3://bench/gen [--server-core]]
"""

from __future__ import annotations

import argparse
import os
import shutil
import tempfile
import time
from pathlib import Path

import numpy as np

os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")
STORE_HASH = "benchbenchbench0"
WRITERS = ("fill_worker", "tasks")  # GenerateConfig.writer: the fill actors write (default), or tasks after them


def make_inputs(root: Path, n: int, h: int, w: int) -> None:
    import cv2

    from booster.data.procedural import ProceduralConfig, single_view_image

    pc = ProceduralConfig(height=h, width=w)
    root.mkdir(parents=True)
    seed = 1000
    for i in range(n):
        while True:  # a seed that fails to render is skipped
            try:
                img, mono = single_view_image(seed, pc)
                break
            except ValueError:
                seed += 1
        seed += 1
        cv2.imwrite(str(root / f"img{i:04d}.png"), img[..., ::-1])
        np.save(root / f"img{i:04d}.depth.npy", mono)


def store_bytes(location: str) -> int:
    from booster import storage

    return sum(e.size for e in storage.list_dir(location) if e.name.startswith("shard-"))


STAGES = ("read", "scale+EA warp", "fill (telea)", "assemble", "encode", "write", "commit (manifest)")


def plain_loop(items, cfg, out: str) -> tuple[float, dict]:
    """The pure per-image path in one process; returns (wall s, {stage: s}). ``out`` is a local folder or an
    ``s3://`` URI; the writer is the Ray workers' (booster.data.shard_sink.write_named_shard: whole-or-absent,
    durable on return), the commit the manifest merges (as the Ray driver's assembler does them: at most every
    0.25 s, and the final one)."""
    from booster.data.manifest import ShardInfo
    from booster.data.schema import encode_sample
    from booster.data.shard_sink import ManifestAssembler, write_named_shard
    from booster.generate import backends
    from booster.generate.inputs import load_item
    from booster.generate.single_view import assemble, inpaint_seed, scale_and_warp

    asm = ManifestAssembler(out, STORE_HASH)  # merges as the Ray driver's does: at most every 0.25 s
    inp = backends.inpainter(cfg)
    st = dict.fromkeys(STAGES, 0.0)

    def write_and_commit(rows: list[dict]) -> None:
        t = time.perf_counter()
        info: ShardInfo = write_named_shard(asm.out_dir, rows, STORE_HASH)
        st["write"] += time.perf_counter() - t
        t = time.perf_counter()
        asm.add_shard(info, [r["id"] for r in rows], [r["source"] for r in rows])
        asm.merge()
        st["commit (manifest)"] += time.perf_counter() - t

    rows: list[dict] = []
    t_all = time.perf_counter()
    for it in items:
        t0 = time.perf_counter()
        img, depth, prov = load_item(it, cfg)
        t1 = time.perf_counter()
        wp = scale_and_warp(img, depth, cfg, it["id"])
        t2 = time.perf_counter()
        right = inp([wp.right], [wp.holes], [inpaint_seed(cfg, it["id"])])[0]
        t3 = time.perf_counter()
        sample = assemble(it["id"], img, wp, right, cfg, "given", prov)
        t4 = time.perf_counter()
        rows.append(encode_sample(sample, store_mono=cfg.store_mono))
        t5 = time.perf_counter()
        for k, a, b in zip(STAGES, (t0, t1, t2, t3, t4), (t1, t2, t3, t4, t5)):
            st[k] += b - a
        if len(rows) == cfg.shard_size:
            write_and_commit(rows)
            rows = []
    if rows:
        write_and_commit(rows)
    t = time.perf_counter()
    asm.close()
    st["commit (manifest)"] += time.perf_counter() - t
    return time.perf_counter() - t_all, st


def steady_rate(progress: list[tuple[float, int]], n: int) -> float:
    """images/s from the first result with at least a quarter of the inputs done to the last result:
    start-up, and the burst when the first shards arrive, are left out."""
    a = next((p for p in progress if p[1] >= n / 4), progress[0])
    b = progress[-1]
    return (b[1] - a[1]) / max(b[0] - a[0], 1e-9) if b[1] > a[1] else float("nan")


def ray_run(items, cfg, out: str, workers: int, writer: str, warm: bool = True) -> dict:
    """One Ray job after a small warm-up job (so that task workers are started and have imported
    booster; the actors still start in the measured job, and that start-up is reported apart)."""
    from booster.generate.fanout import run_generate

    c = cfg.model_copy(update={"inpaint": cfg.inpaint.model_copy(update={"workers": workers}),
                               "depth": cfg.depth.model_copy(update={"workers": workers}), "writer": writer})
    if warm:
        run_generate(items[:8], f"{out}-warm", c, {"bench": "warm"}, progress=False)
    stats: dict = {}
    t = time.perf_counter()
    man = run_generate(items, out, c, {"bench": str(out)}, progress=False, stats=stats)
    stats["total_s"] = time.perf_counter() - t
    stats["steady"] = steady_rate(stats["progress"], len(items))
    assert man.rows == len(items), (man.rows, len(items))
    return stats


def bench_size(tmp: Path, n: int, h: int, w: int, repeats: int, cpus_per_worker: float,
               shard_size: int = 16) -> dict:
    from booster.generate.config import GenerateConfig
    from booster.generate.inputs import file_items

    root = tmp / f"in{h}x{w}"
    make_inputs(root, n, h, w)
    items = file_items(root)
    # cpus_per_worker equal to the read tasks' 0.25: Ray fuses read -> warp -> fill -> encode into the
    # inpaint actor, so the arrays cross no process boundary before the writer
    cfg = GenerateConfig(depth="given", inpaint="telea", ea=True, shard_size=shard_size, batch_size=4,
                         cpus_per_worker=cpus_per_worker)
    plain_loop(items[:2], cfg, tmp / f"warm{h}")  # compile/load the warp kernel, cv2 and PNG paths once
    print(f"\n== {n} images {w}x{h}, depth given, telea, EA on, shard_size {cfg.shard_size}, "
          f"batch_size {cfg.batch_size}")
    res = {"loops": [], **{f"{m}{k}{wr}": [] for m in ("ray", "write") for k in (1, 2) for wr in WRITERS}}
    for r in range(repeats):
        wall, st = plain_loop(items, cfg, tmp / f"plain{h}-{r}")
        res["loops"].append(n / wall)
        if r == 0:
            total = sum(st.values())
            print("per-stage cost, plain loop (ms/image, share of the loop):")
            for k, v in st.items():
                print(f"  {k:16s} {v / n * 1000:8.2f}  {v / total:6.1%}")
            print(f"  {'total':16s} {total / n * 1000:8.2f}")
            print(f"stored bytes/sample: {store_bytes(str(tmp / f'plain{h}-{r}')) / n / 1e6:.3f} MB")
            res["write_share_loop"] = st["write"] / total
            res["commit_share_loop"] = st["commit (manifest)"] / total
            res["loop_ms"] = total / n * 1000
        loop_rate = n / wall
        print(f"[repeat {r}] plain loop: {wall:6.2f} s  {loop_rate:6.2f} images/s")
        for workers in (1, 2):
            for wr in WRITERS:
                s = ray_run(items, cfg, str(tmp / f"ray{h}-{workers}-{wr}-{r}"), workers, wr)
                res[f"ray{workers}{wr}"].append(s["steady"] / loop_rate)
                res[f"write{workers}{wr}"].append(s["write_s"] / n * 1000 / res["loop_ms"])
                print(f"[repeat {r}] ray, {workers} worker(s), writer {wr:11s}: start-up to first shard "
                      f"{s['first_result_s']:5.1f} s, "
                      f"steady {s['steady']:6.2f} images/s = x{s['steady'] / loop_rate:.2f} of the plain loop; "
                      f"end to end {n / s['total_s']:6.2f} images/s; writing {s['write_s'] / n * 1000:.2f} ms/image "
                      f"wall, {s['write_cpu_s'] / n * 1000:.2f} CPU "
                      f"({s['write_s'] / n * 1000 / res['loop_ms']:.1%} and "
                      f"{s['write_cpu_s'] / n * 1000 / res['loop_ms']:.1%} of the loop's per-image time)")
    wall2, _ = plain_loop(items, cfg, tmp / f"plain{h}-again")
    print(f"plain loop again (load drift): {n / wall2:6.2f} images/s")
    return res


def bench_uri(tmp: Path, uri: str, n: int, h: int, w: int, cpus_per_worker: float, shard_size: int,
              repeats: int, resume_n: int, with_ray: bool = True, server=None, workers: int = 2) -> None:
    """The same generation into a local folder and into ``uri`` (S3 on the moto server), in one run: the plain
    loop (write throughput), the Ray pipeline's steady rate (``workers`` fill actors, each writer of
    :data:`WRITERS`), and the resume start-up (ManifestAssembler open: manifest, then each listed shard's size
    and ids) at ``resume_n`` tiny samples. Local and S3 runs alternate, ``repeats`` times. ``server``: the moto
    process, whose CPU time per image is reported (a real S3's is spent on no worker's core)."""
    from moto_s3 import server_cpu_s
    from store_read import tiny_rows

    from booster import storage
    from booster.data.shard_sink import ManifestAssembler, write_named_shard
    from booster.generate.config import GenerateConfig
    from booster.generate.inputs import file_items

    root = tmp / f"in{h}x{w}"
    make_inputs(root, n, h, w)
    items = file_items(root)
    cfg = GenerateConfig(depth="given", inpaint="telea", ea=True, shard_size=shard_size, batch_size=4,
                         cpus_per_worker=cpus_per_worker)
    plain_loop(items[:2], cfg, str(tmp / "warm"))
    targets = {"local": str(tmp / "gen"), "s3": storage.join(uri, "gen")}
    fig: dict[str, dict[str, list[float]]] = {}

    def put(key: str, name: str, value: float) -> None:
        fig.setdefault(key, {}).setdefault(name, []).append(value)
        print(f"  [{name}] {key}: {value:.3f}", flush=True)

    for r in range(repeats):
        for name, base in targets.items():
            out = f"{base}-plain-{r}"
            wall, st = plain_loop(items, cfg, out)
            put("plain loop (images/s)", name, n / wall)
            put("plain loop: write (MB/s)", name, store_bytes(out) / st["write"] / 1e6)
            put("plain loop: write + commit (ms/image)", name, (st["write"] + st["commit (manifest)"]) / n * 1e3)
        for j, (wr, (name, base)) in enumerate((wr, t) for wr in WRITERS for t in targets.items()):
            if not with_ray:
                break
            cpu0 = server_cpu_s(server) if server is not None else 0.0
            s = ray_run(items, cfg, f"{base}-ray-{wr}-{r}", workers, wr, warm=r == 0 and j == 0)
            ray_key = f"ray, {workers} worker{'s' * (workers > 1)}, writer {wr}"
            if server is not None and name == "s3":
                put(f"{ray_key}: S3 server CPU (ms/image)", name, (server_cpu_s(server) - cpu0) / n * 1e3)
            put(f"{ray_key}: steady (images/s)", name, s["steady"])
            put(f"{ray_key}: start-up to first shard (s)", name, s["first_result_s"])
            put(f"{ray_key}: writing (ms/image, wall)", name, s["write_s"] / n * 1e3)
            put(f"{ray_key}: writing (ms/image, writer CPU)", name, s["write_cpu_s"] / n * 1e3)
    tiny = tiny_rows(resume_n)
    for name, base in targets.items():
        out = f"{base}-tiny"
        asm = ManifestAssembler(out, STORE_HASH, min_interval_s=0)
        t = time.perf_counter()
        for k in range(0, resume_n, 64):
            part = tiny[k: k + 64]
            asm.add_shard(write_named_shard(asm.out_dir, part, STORE_HASH), [x["id"] for x in part],
                          [x["source"] for x in part])
            if (k // 64) % 16 == 15:
                asm.merge(force=True)
        asm.close()
        put(f"write {resume_n} tiny samples, 64/shard (s)", name, time.perf_counter() - t)
        t = time.perf_counter()
        again = ManifestAssembler(out, STORE_HASH)
        put(f"resume start-up at {resume_n} samples (s)", name, time.perf_counter() - t)
        assert len(again.done_ids) == resume_n
    print(f"\n== generation into the local disk against S3 (moto server at {os.environ.get('AWS_ENDPOINT_URL')}), "
          f"same run: {n} images {w}x{h}, depth given, telea, EA on, shard_size {shard_size}; {uri}; "
          f"best of {repeats} (local and S3 alternating)")
    print(f"  {'figure':46s} {'local':>10s} {'s3':>10s} {'s3/local':>9s}")
    for k, v in fig.items():
        pick = min if k.endswith("(s)") or "ms/image" in k else max
        a = pick(v["local"]) if "local" in v else None  # the local disk has no S3 server CPU
        b = pick(v["s3"])
        ratio = f"{b / a:9.2f}" if a else f"{'-':>9s}"
        print(f"  {k:60s} {a if a is not None else float('nan'):10.2f} {b:10.2f} {ratio}")
    keys = [k for k in fig if k.endswith("steady (images/s)")] if with_ray else ["plain loop (images/s)"]
    for key in keys:
        slow = 1 - max(fig[key]["s3"]) / max(fig[key]["local"])
        print(f"  S3 slows the {key.rsplit(':', 1)[0]} rate by {slow:.1%} (goal: at most 10 %)")


def encode_choices(h: int = 480, w: int = 640, n: int = 6) -> None:
    """PNG level/filter for the images; float32 maps raw or compressed (Parquet codecs on the raw bytes)."""
    import cv2
    import pyarrow as pa

    from booster.data.procedural import ProceduralConfig, single_view_image
    from booster.generate.config import GenerateConfig
    from booster.generate.single_view import single_view_to_stereo

    cfg = GenerateConfig(depth="given", inpaint="telea")
    samples = []
    for i in range(n):
        img, mono = single_view_image(2000 + i, ProceduralConfig(height=h, width=w))
        samples.append(single_view_to_stereo(img, mono, cfg, f"e{i}"))
    imgs = [s.left for s in samples] + [s.right for s in samples]

    def interleaved(cands: dict, rounds: int = 3) -> dict:
        """{name: fn} -> {name: (best seconds, result)}; candidates timed round-robin (the shared
        machine's load hits all alike)."""
        best: dict = {}
        for _ in range(rounds):
            for name, fn in cands.items():
                t = time.perf_counter()
                r = fn()
                dt = time.perf_counter() - t
                if name not in best or dt < best[name][0]:
                    best[name] = (dt, r)
        return best

    print(f"\n== encode choices at {w}x{h} ({n} samples; ms per image, best of 3 interleaved rounds)")
    filters = {"adaptive": None}
    if hasattr(cv2, "IMWRITE_PNG_FILTER"):
        filters.update({"NONE": cv2.IMWRITE_PNG_FILTER_NONE, "SUB": cv2.IMWRITE_PNG_FILTER_SUB,
                        "UP": cv2.IMWRITE_PNG_FILTER_UP, "PAETH": cv2.IMWRITE_PNG_FILTER_PAETH})
    bgr = [cv2.cvtColor(im, cv2.COLOR_RGB2BGR) for im in imgs]
    cands = {}
    for level in (1, 2, 3, 6):
        for fname, flt in filters.items():
            params = [cv2.IMWRITE_PNG_COMPRESSION, level] + ([] if flt is None else [cv2.IMWRITE_PNG_FILTER, flt])
            cands[f"level {level} {fname}"] = (lambda p=params: [cv2.imencode(".png", b, p)[1] for b in bgr])
    enc = interleaved(cands)
    dec = interleaved({k: (lambda bufs=v[1]: [cv2.imdecode(b, cv2.IMREAD_COLOR) for b in bufs])
                       for k, v in enc.items()})
    print(f"  {'PNG (zlib level, filter)':26s} {'enc ms':>8s} {'dec ms':>8s} {'kB':>8s}")
    for k, (te, bufs) in enc.items():
        assert all(np.array_equal(a, b) for a, b in zip(dec[k][1], bgr))  # lossless
        kb = sum(b.size for b in bufs) / len(bufs) / 1e3
        print(f"  {k:26s} {te / len(imgs) * 1e3:8.2f} {dec[k][0] / len(imgs) * 1e3:8.2f} {kb:8.1f}")
    print(f"  {'float32 map, codec':26s} {'enc ms':>8s} {'dec ms':>8s} {'kB':>8s}")
    for col in ("disp", "mono"):
        raws = [np.ascontiguousarray(getattr(s, col), "<f4").tobytes() for s in samples]
        planes = [np.frombuffer(r, np.uint8).reshape(-1, 4).T.copy().tobytes() for r in raws]  # byte planes
        codecs = {"lz4": pa.Codec("lz4"), "snappy": pa.Codec("snappy"), "zstd1": pa.Codec("zstd", compression_level=1),
                  "zstd3": pa.Codec("zstd", compression_level=3)}
        cands = {name: (lambda c=c, rs=raws: [c.compress(r, asbytes=True) for r in rs]) for name, c in codecs.items()}
        cands["byte-planes+zstd1"] = lambda z=codecs["zstd1"], pl=planes: [z.compress(p, asbytes=True) for p in pl]
        enc = interleaved(cands)
        print(f"  {col + ' raw (current)':26s} {0:8.2f} {0:8.2f} {sum(map(len, raws)) / n / 1e3:8.1f}")
        for name, (te, comp) in enc.items():
            c = codecs.get(name, codecs["zstd1"])
            src = planes if name.startswith("byte") else raws
            t = time.perf_counter()
            back = [c.decompress(x, len(r), asbytes=True) for x, r in zip(comp, src)]
            td = time.perf_counter() - t
            assert back == src  # lossless
            print(f"  {col + ' ' + name:26s} {te / n * 1e3:8.2f} {td / n * 1e3:8.2f} "
                  f"{sum(map(len, comp)) / n / 1e3:8.1f}")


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
    print(f"Depth Anything V2-S ({sum(p.numel() for p in da.parameters()) / 1e6:.1f} M) at {h}x{w}, "
          f"CPU: {dt:.2f} s/image")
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
    print(f"SD-2 inpainting UNet ({sum(p.numel() for p in unet.parameters()) / 1e6:.0f} M), "
          f"one CFG step at 480x640, CPU: {dt:.1f} s -> 25 steps ~ {25 * dt / 60:.0f} min/image")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=256,
                    help="images per size; with few shards (96 inputs = six 16-row shards) work already under way "
                         "at the first counted result inflates the steady rate")
    ap.add_argument("--sizes", default="240x320,480x640", help="HxW list")
    ap.add_argument("--repeats", type=int, default=1)
    ap.add_argument("--cpus-per-worker", type=float, default=0.25)
    ap.add_argument("--shard-size", type=int, default=16,
                    help="rows per shard (GenerateConfig's default is 64; fixed per-shard costs amortise over it)")
    ap.add_argument("--uri", help="instead: the first size into the local disk against this s3://BUCKET/PREFIX on "
                    "a moto server it starts (write throughput, Ray steady rate, resume start-up)")
    ap.add_argument("--resume-n", type=int, default=10_000, help="samples of the resume start-up figure (--uri)")
    ap.add_argument("--no-ray", action="store_true", help="with --uri: the plain loop and resume figures only")
    ap.add_argument("--server-core", action="store_true",
                    help="with --uri: the S3 server on the last core, the benchmark and its Ray cluster on the rest")
    ap.add_argument("--encode", action="store_true", help="also measure the encode choices")
    ap.add_argument("--models", action="store_true",
                    help="also time Depth Anything V2-S and one SD-2 inpainting UNet step on CPU (slow, ~4 GB)")
    args = ap.parse_args()
    if args.models:
        model_costs()
    import ray

    tmp = Path(tempfile.mkdtemp(prefix="bench-generate-"))
    if args.uri:  # the server first: Ray's workers inherit the AWS variables that point at it
        from moto_s3 import moto_for

        try:
            with moto_for(args.uri) as server:
                cores = sorted(os.sched_getaffinity(0))
                if args.server_core:
                    if len(cores) < 2:
                        raise SystemExit("--server-core needs at least 2 cores")
                    os.sched_setaffinity(server.pid, {cores[-1]})
                    cores = cores[:-1]
                    os.sched_setaffinity(0, set(cores))  # Ray's processes, started below, inherit it
                    print(f"S3 server on core {os.sched_getaffinity(server.pid)}, the benchmark on cores {cores}")
                ray.init(num_cpus=min(2, len(cores)), include_dashboard=False, configure_logging=False,
                         log_to_driver=False)
                h, w = (int(v) for v in args.sizes.split(",")[0].split("x"))
                bench_uri(tmp, args.uri, args.n, h, w, args.cpus_per_worker, args.shard_size, args.repeats,
                          args.resume_n, with_ray=not args.no_ray, server=server, workers=min(2, len(cores)))
                ray.shutdown()
            print(f"load average at the end: {os.getloadavg()}")
        finally:
            shutil.rmtree(tmp, ignore_errors=True)
        return 0
    try:
        ray.init(num_cpus=2, include_dashboard=False, configure_logging=False, log_to_driver=False)
        summary = {}
        for size in args.sizes.split(","):
            h, w = (int(v) for v in size.split("x"))
            summary[size] = bench_size(tmp, args.n, h, w, args.repeats, args.cpus_per_worker, args.shard_size)
        ray.shutdown()
        print("\n== summary (steady-state Ray rate / plain loop rate of the same repeat; goals 0.85 and 1.6; "
              "writing <= 10 %)")
        for size, r in summary.items():
            print(f"  {size}: plain loop writing {r['write_share_loop']:.1%} of its time (the manifest commits "
                  f"{r['commit_share_loop']:.1%})")
            for wr in WRITERS:
                print(f"    writer {wr:11s}: " + ", ".join(
                    f"{k} worker{'s' * (k > 1)} x{min(r[f'ray{k}{wr}']):.2f}-{max(r[f'ray{k}{wr}']):.2f} "
                    f"(writing {min(r[f'write{k}{wr}']):.1%}-{max(r[f'write{k}{wr}']):.1%} wall)" for k in (1, 2)))
        if args.encode:
            encode_choices()
        print(f"load average at the end: {os.getloadavg()}")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
