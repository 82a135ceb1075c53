"""Toy stages with known answers: they exercise caching, resume, failure and concurrency anywhere
(tests, a fresh cluster) without models or data. ``workflows/smoke.yaml`` uses them."""

from __future__ import annotations

import json
import time

from booster import storage
from booster.config import Config
from booster.runtime.digest import digest_bytes
from booster.workflow.registry import Resources, stage


class NumbersConfig(Config):
    count: int = 4  # items 0..count-1, value = start + i
    start: int = 0
    sleep_s: float = 0.0  # per item, to make a stage slow enough to cut off
    fail: bool = False  # raise after writing the first item (tests failure reporting)


class SumConfig(Config):
    scale: float = 1.0
    sleep_s: float = 0.0
    fail: bool = False


@stage("toy_numbers", config=NumbersConfig, version="1", resumable=True, resources=Resources(cpu=0.25))
def numbers(cfg: NumbersConfig, inputs, ctx):
    """Write ``count`` items, one file each, appending every write to ``ledger.txt``; resumes where cut off."""
    items = ctx.path("items")
    storage.makedirs(items)
    ledger = ctx.path("ledger.txt")
    have = {name[:-5] for name in _item_files(items)}
    if ctx.resume:
        ctx.log(f"resuming: {len(have)} of {cfg.count} items already written")
    for i in ctx.progress(range(cfg.count), total=cfg.count, desc="items"):
        if str(i) in have:
            continue
        storage.write_text(storage.join(items, f"{i}.json"), json.dumps({"i": i, "value": cfg.start + i}))
        _append(ledger, f"{i}\n")
        if cfg.fail:
            raise RuntimeError(f"toy_numbers asked to fail (fail=true) after item {i}")
        time.sleep(cfg.sleep_s)
    files = _item_files(items)
    blobs = [storage.read_bytes(storage.join(items, name)) for name in files]
    shards = [{"name": name, "rows": 1, "sha256": digest_bytes(b)} for name, b in zip(files, blobs)]
    storage.write_text(ctx.path("manifest.json"),
        json.dumps({"schema_version": 1, "config_hash": cfg.config_hash(), "shards": shards, "rejected": [],
                    "source_counts": {"toy": len(files)}})
    )
    values = [json.loads(b)["value"] for b in blobs]
    return {"dataset": ".", "count": len(values), "sum": sum(values),
            "metrics": {"count": len(values), "sum": sum(values)}}


def _item_files(items: str) -> list[str]:
    return sorted((e.name for e in storage.list_dir(items) if e.name.endswith(".json") and e.name[:-5].isdigit()),
                  key=lambda n: int(n[:-5]))


def _append(loc: str, text: str) -> None:
    """Append to a local file; on object storage (no append) rewrite the whole object."""
    if not storage.is_remote(loc):
        with storage.local_path(loc).open("a") as f:
            f.write(text)
        return
    old = storage.read_text(loc) if storage.exists(loc) else ""
    storage.write_text(loc, old + text)


@stage("toy_sum", config=SumConfig, inputs=("values",), version="1", resources=Resources(cpu=0.25))
def total(cfg: SumConfig, inputs, ctx):
    """``scale`` x the sum of every input's values (read from its files, not its result)."""
    vals = inputs["values"]
    vals = vals if isinstance(vals, list) else [vals]
    s = 0.0
    for o in vals:
        for name in _item_files(o.file("items")):
            s += json.loads(storage.read_text(o.file("items", name)))["value"]
    time.sleep(cfg.sleep_s)
    if cfg.fail:
        raise RuntimeError("toy_sum asked to fail (fail=true)")
    out = cfg.scale * s
    storage.write_text(ctx.path("result.json"), json.dumps({"total": out}))
    ctx.log(f"total = {out}")
    return {"total": out, "metrics": {"total": out}}
