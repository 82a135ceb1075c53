"""Cluster hours of a workflow's stages at paper scale, on paper (``booster workflow plan --estimate``).

Each stage kind becomes one or more cost lines: items x seconds per item on one device (one GPU or one
core) = device-hours; divided by the devices of the node group that runs it (``infra/ray/cluster.yaml``:
per-node devices x the group's ``max_workers``) = wall hours; x the nodes = node-hours. The constants
below carry their source; where no published figure exists the comment says how it was estimated.
The derivation and the bottleneck discussion are in docs/notes/scale.md. Pure: no Ray, no I/O.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class NodeGroup:
    """A node type of the cluster file and how many of it the autoscaler may start."""

    name: str
    instance: str
    devices: int  # GPUs (gpu groups) or vCPUs (cpu groups) per node
    max_nodes: int


#: infra/ray/cluster.yaml (max_workers per node type)
NODE_GROUPS = {
    "gpu": NodeGroup("gpu", "g5.2xlarge (1x A10G, 8 vCPU)", 1, 20),
    "gpu_cpus": NodeGroup("gpu_cpus", "g5.2xlarge vCPUs", 8, 20),
    "train": NodeGroup("train", "p4d.24xlarge (8x A100)", 4, 1),  # the paper's 4 GPUs of the 8 (batch 8 = 2/GPU)
    "cpu": NodeGroup("cpu", "c6i.8xlarge (32 vCPU)", 32, 16),
    "one_process": NodeGroup("one_process", "one core (today's ingest: a single process)", 1, 1),
}

#: paper-scale item counts
PAPER_ITEMS = {
    "diffmfs": 597_727,  # DiffMFS images (the paper, "Datasets")
    "sceneflow": 39_049,  # SceneFlow finalpass train+test frames: FlyingThings3D 26,760 + Monkaa 8,664 + Driving 4,400
    "drivingstereo": 174_437,  # DrivingStereo training frames (its paper)
    "train_steps": 600_000,  # the paper, "Implementation Details"
    "eval_pairs": 436,  # KITTI 2012 train 194 + KITTI 2015 train 200 + Middlebury-H 15 + ETH3D 27
}

#: seconds per item on one device
SECONDS_PER_ITEM = {
    # measured here at the datasets' own sizes, one process on a quiet core (benchmarks/ingest.py, 22 Dec): KITTI 2015
    # 1242x375 9.8-10.7, SceneFlow 960x540 PFM 10.3, DrivingStereo 881x400 14.9 samples/s -> 0.10 s, the slowest
    "ingest": 0.10,
    # Depth Anything V2 Small: "30+ FPS with the small model on consumer GPUs" (tokrepo.com, Depth Anything V2
    # overview) -> 0.033 s on a 4090-class card; the A10G has about half a 4090's FP16 tensor throughput (125
    # against ~330 TFLOPS, vendor sheets) -> 0.067 s per 518-px image on an A10G (estimated)
    "depth_a10g": 0.067,
    # SD 2 inpainting: 512x512, 50 steps in 8.7 s on an RTX 3060 (published benchmark summary, restack/cloudfront
    # "AI Benchmarking Stable Diffusion Performance"); our default 25 steps -> 4.35 s; A10G ~1.7x a 3060 in FP16
    # (estimated from vendor TFLOPS) -> 2.6 s per image
    "sd_a10g": 2.6,
    # measured here: the CPU part of the fill path at 640x480 (read 6.75 + scale/EA warp 5.89 + assemble 0.89
    # + encode 31.55 + write 4.31 + commit 2.33 ms; docs/notes/generate.md, without telea's 26.59 ms)
    "generate_cpu": 0.0517,
    # a training step at batch 8 on 4 GPUs (2 samples per GPU, 320x736, 22 GRU iterations, DINOv2-L frozen):
    # no published figure for BooSTer; IGEV-class models take about 0.4-0.5 s per such step on 4 RTX 3090s
    # (their 200k-step SceneFlow schedule in about 1 day); a 4090 / A100 is ~1.3x a 3090 and BooSTer adds the
    # DINOv2 forward -> 0.45 s (estimated)
    "train_step": 0.45,
    # zero-shot evaluation: full-resolution pair, 32 iterations, on an A10G (estimated: 2x a training sample's
    # forward at ~2x the pixels) -> 0.5 s per pair
    "eval_pair_a10g": 0.5,
}


@dataclass(frozen=True)
class CostLine:
    stage: str
    work: str  # what is counted
    items: float
    seconds_per_item: float
    group: NodeGroup

    @property
    def device_hours(self) -> float:
        return self.items * self.seconds_per_item / 3600.0

    @property
    def wall_hours(self) -> float:
        return self.device_hours / (self.group.devices * self.group.max_nodes)

    @property
    def node_hours(self) -> float:
        return self.wall_hours * self.group.max_nodes


def stage_costs(stage_id: str, kind: str, config: dict[str, Any], *, items: dict[str, float] | None = None,
                seconds: dict[str, float] | None = None,
                groups: dict[str, NodeGroup] | None = None) -> list[CostLine]:
    """The cost lines of one workflow stage (empty for kinds with no paper-scale work)."""
    n, s = {**PAPER_ITEMS, **(items or {})}, {**SECONDS_PER_ITEM, **(seconds or {})}
    g = {**NODE_GROUPS, **(groups or {})}
    if kind == "ingest_source":
        source = str(config.get("source", ""))
        if source not in n:
            return []
        workers = int(config.get("workers") or 0)  # booster ingest --workers: Ray workers of one core each
        group = g["one_process"] if workers <= 0 else NodeGroup(
            "ingest_workers", f"{workers} Ray workers (one core each, {config.get('cpu_resource') or 'any node'})",
            workers, 1)
        return [CostLine(stage_id, f"ingest {source}", n[source], s["ingest"], group)]
    if kind == "sparse_real":
        return [CostLine(stage_id, "pseudo-label (Depth Anything V2)", n["drivingstereo"], s["depth_a10g"], g["gpu"])]
    if kind == "generate_diffmfs":
        return [CostLine(stage_id, "depth (Depth Anything V2)", n["diffmfs"], s["depth_a10g"], g["gpu"]),
                CostLine(stage_id, "SD 2 inpainting", n["diffmfs"], s["sd_a10g"], g["gpu"]),
                CostLine(stage_id, "warp + encode + write (CPU)", n["diffmfs"], s["generate_cpu"], g["gpu_cpus"])]
    if kind == "train":
        steps = float(config.get("steps", n["train_steps"]))
        return [CostLine(stage_id, "training steps (4 GPUs, DDP)", steps, s["train_step"] * 4, g["train"])]
    if kind == "evaluate":
        return [CostLine(stage_id, "zero-shot pairs", n["eval_pairs"], s["eval_pair_a10g"], g["gpu"])]
    return []


def format_estimate(lines: list[CostLine]) -> str:
    """The per-stage table and the bottleneck (the line with the most wall hours)."""
    out = [f"{'stage':22s} {'work':32s} {'items':>9s} {'s/item':>7s} {'node group':34s} {'dev-h':>8s} "
           f"{'wall h':>7s} {'node-h':>7s}"]
    for c in lines:
        out.append(f"{c.stage:22s} {c.work:32s} {c.items:9.0f} {c.seconds_per_item:7.3f} "
                   f"{c.group.max_nodes:>2d} x {c.group.instance:29s} {c.device_hours:8.1f} {c.wall_hours:7.2f} "
                   f"{c.node_hours:7.1f}")
    if lines:
        worst = max(lines, key=lambda c: c.wall_hours)
        out.append(f"bottleneck: {worst.stage} ({worst.work}), {worst.wall_hours:.1f} h wall")
    return "\n".join(out)
