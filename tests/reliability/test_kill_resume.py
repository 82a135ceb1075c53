"""Ingest killed with SIGKILL in the middle of a shard, twice, then resumed with `booster ingest --resume`:
no sample lost or duplicated, and the manifest agrees with the files (rows, sizes, checksums).

The killed runs use the real ingest and writer in a child process; each loader sleeps a little so the
kill lands mid-shard reliably. (`booster generate` under SIGKILL: tests/generate/test_cli_generate.py.)
"""

from __future__ import annotations

import collections
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[2]
N, SHARD = 24, 3
SIZE = dict(height=32, width=48, max_disp=8.0)

DRIVER = """
import sys, time
from booster.data.ingest import IngestConfig, ingest_items, procedural_items
cfg = IngestConfig(source="procedural", n={n}, shard_size={shard}, procedural={size!r})
def slow(load):
    def f():
        time.sleep(0.04)
        return load()
    return f
items = [(i, slow(f)) for i, f in procedural_items(cfg)]
ingest_items(items, sys.argv[1], cfg.store_hash(), cfg.shard_size, resume=True, progress=False)
"""


def _listed_rows(out: Path) -> int:
    from booster.data.store import read_manifest

    try:
        return read_manifest(out).rows
    except Exception:  # not written yet
        return 0


def _run_and_kill(script: Path, out: Path, at_rows: int) -> None:
    env = dict(os.environ, PYTHONPATH=str(REPO), OMP_NUM_THREADS="1")
    proc = subprocess.Popen([sys.executable, str(script), str(out)], env=env, start_new_session=True,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    deadline = time.time() + 60
    while _listed_rows(out) < at_rows:
        if proc.poll() is not None:
            pytest.fail(f"the ingest ended before the kill (rc {proc.returncode}): {proc.stderr.read().decode()[-500:]}")
        if time.time() > deadline:
            proc.kill()
            pytest.fail("the ingest made no progress")
        time.sleep(0.005)
    time.sleep(0.06)  # one more sample into the next shard's buffer: the kill lands mid-shard
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait(timeout=30)
    assert proc.returncode == -signal.SIGKILL


def _check_listed_shards_intact(out: Path):
    """What the manifest lists after a kill is complete and matches its checksums."""
    from booster.data.manifest import sha256_file
    from booster.data.store import StereoStore, read_manifest

    m = read_manifest(out)
    assert not m.complete
    for s in m.shards:
        assert sha256_file(out / s.name) == s.sha256
    assert StereoStore(out).verify() == []
    return {s.name: s.sha256 for s in m.shards}


@pytest.mark.timeout(120)
def test_sigkill_mid_shard_twice_then_resume(tmp_path):
    import pyarrow.parquet as pq

    from booster.cli import main
    from booster.data.ingest import procedural_seed
    from booster.data.manifest import sha256_file
    from booster.data.procedural import ProceduralConfig, render_scene
    from booster.data.store import StereoStore, read_manifest

    script = tmp_path / "driver.py"
    script.write_text(DRIVER.format(n=N, shard=SHARD, size=SIZE))
    out = tmp_path / "store"
    _run_and_kill(script, out, at_rows=2 * SHARD)
    kept1 = _check_listed_shards_intact(out)
    _run_and_kill(script, out, at_rows=5 * SHARD)  # the resumed run, killed again
    kept2 = _check_listed_shards_intact(out)
    assert kept1.items() <= kept2.items()  # nothing written before the first kill was lost or rewritten
    assert len(kept2) > len(kept1)

    rc = main(["ingest", "procedural", "--n", str(N), "--shard-size", str(SHARD), "--height", str(SIZE["height"]),
               "--width", str(SIZE["width"]), "--max-disp", str(SIZE["max_disp"]), "--out", str(out), "--resume",
               "--quiet"])
    assert rc == 0
    m = read_manifest(out)
    assert m.complete and kept2.items() <= {s.name: s.sha256 for s in m.shards}.items()
    # the manifest equals the directory: no temp files, no unlisted shards, rows / sizes / checksums exact
    assert sorted(p.name for p in out.iterdir()) == sorted(["manifest.json"] + [s.name for s in m.shards])
    ids = collections.Counter()
    for s in m.shards:
        path = out / s.name
        assert pq.ParquetFile(path).metadata.num_rows == s.rows
        assert path.stat().st_size == s.size_bytes and sha256_file(path) == s.sha256
        ids.update(pq.read_table(path, columns=["id"]).column("id").to_pylist())
    want = [f"procedural/s0-{i:06d}" for i in range(N)]
    assert sorted(ids) == want and set(ids.values()) == {1}  # none lost, none duplicated
    assert m.rows == N and m.source_counts == {"procedural": N} and m.rejected == []
    st = StereoStore(out, check_sha256=True)
    cfg = ProceduralConfig(**SIZE)
    for s in st:
        t = render_scene(procedural_seed(0, int(s.id.rsplit("-", 1)[1])), cfg)
        assert np.array_equal(s.left, t.left) and np.array_equal(s.right, t.right) and np.array_equal(s.disp, t.disp)
