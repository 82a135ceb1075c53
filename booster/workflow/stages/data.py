"""Data stages: procedural scenes and dataset sources into stereo stores, and the sparse "real" source
(``sparse_real``: LiDAR-like thinning and mono pseudo-labels). Each writes its store to ``<out_dir>/store`` and
resumes a cut-off store in place."""

from __future__ import annotations

from typing import ClassVar, Literal

import numpy as np
from pydantic import Field

from booster import storage
from booster.config import Config
from booster.data.ingest import IngestConfig
from booster.data.procedural import ProceduralConfig
from booster.data.sparsify import SparsifyConfig, sparsify
from booster.generate.config import PseudoLabelConfig
from booster.workflow.placement import MARKER, Bundle
from booster.workflow.registry import Resources, stage
from booster.workflow.stages.store_output import STORE, store_result


class ProceduralIngestConfig(Config):
    n: int = Field(64, ge=1, description="number of scenes")
    seed: int = Field(0, description="base seed (scene i uses a seed derived from (seed, i))")
    procedural: ProceduralConfig = Field(default_factory=ProceduralConfig)
    shard_size: int = Field(64, ge=1)
    # how the work runs (IngestConfig's fields of the same names): left out of the stage key
    workers: int = Field(0, ge=0, description="Ray workers that render and write shards; 0 = the stage's process")
    cpus_per_worker: float = Field(1.0, gt=0.0)
    cpu_resource: str | None = Field(None, description="custom Ray resource of the workers' nodes (cpu_warp)")

    EXECUTION_FIELDS: ClassVar[tuple[str, ...]] = IngestConfig.EXECUTION_FIELDS


def ingest_demand(cfg: IngestConfig | ProceduralIngestConfig) -> list[Bundle]:
    """With ``workers`` > 0, the ingest's Ray Data actors (booster.data.ingest.IngestWorker), on
    ``cpu_resource``; nothing beyond the task otherwise (it ingests in its own process)."""
    at = {cfg.cpu_resource: MARKER} if cfg.cpu_resource else {}
    return [Bundle("ingest worker", cpu=cfg.cpus_per_worker, custom=at, count=cfg.workers)] if cfg.workers else []


@stage("ingest_procedural", config=ProceduralIngestConfig, version="1", resumable=True,
       resources=Resources(cpu=0.5), demand=ingest_demand)
def ingest_procedural(cfg: ProceduralIngestConfig, inputs, ctx):
    """Procedural stereo scenes (exact disparity, occlusion, mono) -> store."""
    from booster.data.ingest import ingest

    icfg = IngestConfig(source="procedural", n=cfg.n, seed=cfg.seed, procedural=cfg.procedural,
                        shard_size=cfg.shard_size, workers=cfg.workers, cpus_per_worker=cfg.cpus_per_worker,
                        cpu_resource=cfg.cpu_resource)
    manifest = ingest(icfg, ctx.path(STORE), resume=ctx.resume, progress=True)
    return store_result(manifest, ctx)


@stage("ingest_source", config=IngestConfig, version="1", resumable=True, resources=Resources(cpu=0.5),
       demand=ingest_demand)
def ingest_source(cfg: IngestConfig, inputs, ctx):
    """A dataset reader (sceneflow, drivingstereo, kitti..., motorcycle) -> store. With ``workers`` > 0 this
    stage's task only lists and merges: ``workers`` Ray actors decode and write, on the nodes that provide
    ``cpu_resource`` (the workflows' paper scale: the cpu-warp group, not the head)."""
    from booster.data.ingest import ingest

    manifest = ingest(cfg, ctx.path(STORE), resume=ctx.resume, progress=True)
    return store_result(manifest, ctx)


class SparseRealConfig(Config):
    """A store -> the sparse "real" source of the mixture: LiDAR-like thinned disparity (optional) and a mono
    pseudo-label (the source's own, Depth Anything's through ``booster pseudo-label``'s code, or none)."""

    mono: Literal["given", "depth_anything", "none"] = Field(
        "given",
        description="mono label: keep the source's (given depth), Depth Anything on the left image, or drop it")
    depth: PseudoLabelConfig = Field(
        default_factory=PseudoLabelConfig,
        description="mono: depth_anything -> booster.generate.pseudo_label settings (model, workers, GPUs)")
    sparsify: SparsifyConfig | None = Field(None, description="thin the disparity to a LiDAR-like pattern")
    source_name: str = Field("pseudo", description="source name of the written samples")
    seed: int = 0
    shard_size: int = Field(64, ge=1)


def sparse_real_sample(sample, cfg: SparseRealConfig, mono: np.ndarray | None):
    """The sample with sparse disparity (invalid = 0), ``valid`` = kept pixels, and the mono label."""
    import dataclasses

    disp, valid, nonocc = sample.disp, sample.valid, sample.nonocc
    if cfg.sparsify is not None and disp is not None:
        disp, valid = sparsify(disp, sample.valid_mask(), cfg.sparsify, cfg.seed, sample.id)
        nonocc = None
    prov = {**sample.provenance,
            "pseudo_label": {"mono": cfg.mono, "sparsify": cfg.sparsify.model_dump() if cfg.sparsify else None,
                             "from_source": sample.source}}
    return dataclasses.replace(sample, source=cfg.source_name, disp=disp, valid=valid, nonocc=nonocc, mono=mono,
                               provenance=prov)


def sparse_real_demand(cfg: SparseRealConfig) -> list[Bundle]:
    """With ``mono: depth_anything``, the pseudo-labeller's Depth Anything actors
    (booster.generate.pseudo_label), on ``depth.accelerator_resource``; nothing beyond the task otherwise."""
    if cfg.mono != "depth_anything":
        return []
    d = cfg.depth
    acc = {d.accelerator_resource: MARKER} if d.accelerator_resource else {}
    return [Bundle("depth actor", cpu=d.cpus_per_worker, gpu=d.gpus_per_worker or 0.0, custom=acc, count=d.workers)]


@stage("sparse_real", config=SparseRealConfig, inputs=("data",), version="1", resumable=True,
       resources=Resources(cpu=0.5), demand=sparse_real_demand)
def sparse_real(cfg: SparseRealConfig, inputs, ctx):
    """A store -> the same pairs with mono pseudo-labels (given or Depth Anything) and optionally
    LiDAR-sparse disparity: the "real" source of the mixture (DrivingStereo-like)."""
    from booster.data.store import StereoStore, StoreWriter

    src = StereoStore(inputs["data"].dataset_path or inputs["data"].file(STORE))
    out = ctx.path(STORE)
    # an object store cannot swap folders: there pass 1 writes a sibling store that pass 2 labels into `out`
    copy = ctx.path(f"{STORE}.unlabelled") if storage.is_remote(out) and cfg.mono == "depth_anything" else out
    swap_started = any(storage.exists(ctx.path(f"{STORE}{suffix}"))
                       for suffix in (".pseudo-label.partial", ".pseudo-label.old"))
    swap_started |= copy != out and storage.exists(storage.join(out, "manifest.json"))  # pass 2 began
    if not (_labelled(ctx.out_dir) or swap_started):
        # pass 1: copy the pairs (thinned if asked), mono kept (given) or dropped; resumable by sample id
        with StoreWriter(copy, cfg.config_hash(), shard_size=cfg.shard_size, resume=ctx.resume) as w:
            done = w.done_ids
            for i in ctx.progress(range(len(src)), total=len(src), desc="pseudo-label"):
                s = src[i]
                if s.id in done:
                    continue
                w.add(sparse_real_sample(s, cfg, s.mono if cfg.mono == "given" else None))
            w.close()
    if cfg.mono == "depth_anything" and not _labelled(ctx.out_dir):
        # pass 2: Depth Anything on every left image through the generator's Ray Data actor pool; it rewrites
        # *this stage's own* store with a safe swap that resumes if cut off (the input store is never touched);
        # on object storage it writes `out` from the sibling copy, then the copy is removed
        from booster.generate.pseudo_label import pseudo_label_store

        pseudo_label_store(copy, cfg.depth.model_copy(update={"overwrite": True}), progress=True,
                           out=None if copy == out else out)
        storage.write_text(ctx.path(".mono_done"), cfg.depth.config_hash())
    if copy != out and _labelled(ctx.out_dir):
        storage.remove_tree(copy)  # missing_ok: also a leftover of a run cut off right after the marker
    from booster.data.store import read_manifest

    return store_result(read_manifest(out), ctx)


def _labelled(out_dir: str) -> bool:
    return storage.exists(storage.join(out_dir, ".mono_done"))
