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
    except Exception:  # noqa: BLE001 - polling a store being written: unreadable means not written yet
        return 0


def _run_and_kill(script: Path, out: Path, at_rows: int) -> None:
    env = dict(os.environ, PYTHONPATH=str(REPO), OMP_NUM_THREADS="1")
    proc = subprocess.Popen([sys.executable, str(script), str(out)], env=env, start_new_session=True,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    deadline = time.time() + 90
    while _listed_rows(out) < at_rows:
        if proc.poll() is not None:
            pytest.fail(f"the ingest ended before the kill (rc {proc.returncode}): "
                        f"{proc.stderr.read().decode()[-500:]}")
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


@pytest.mark.timeout(180)
def test_sigkill_mid_shard_twice_then_resume(tmp_path):
    from booster.cli import main
    from booster.data.ingest import procedural_seed
    from booster.data.procedural import ProceduralConfig, render_scene
    from booster.data.store import StereoStore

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
    m = _manifest_matches_files(out, [f"procedural/s0-{i:06d}" for i in range(N)])  # none lost, none duplicated
    assert kept2.items() <= {s.name: s.sha256 for s in m.shards}.items()
    assert sorted(p.name for p in out.iterdir()) == sorted(["manifest.json"] + [s.name for s in m.shards])
    assert m.source_counts == {"procedural": N} and m.rejected == []
    st = StereoStore(out, check_sha256=True)
    cfg = ProceduralConfig(**SIZE)
    for s in st:
        t = render_scene(procedural_seed(0, int(s.id.rsplit("-", 1)[1])), cfg)
        assert np.array_equal(s.left, t.left) and np.array_equal(s.right, t.right) and np.array_equal(s.disp, t.disp)


def _manifest_matches_files(out: Path, want_ids: list[str], orphans_ok: bool = False):
    """The manifest's shards exist and hold exactly ``want_ids``. ``orphans_ok``: shard objects the manifest does
    not list may remain (written by a killed job's workers after its last merge: never read, reported by
    ``StereoStore.orphans``); otherwise every shard file is listed."""
    import pyarrow.parquet as pq

    from booster.data.manifest import sha256_file
    from booster.data.store import StereoStore, read_manifest

    m = read_manifest(out)
    assert m.complete
    files, listed = sorted(p.name for p in out.glob("shard-*")), sorted(s.name for s in m.shards)
    if orphans_ok:
        assert set(listed) <= set(files) and StereoStore(out).orphans() == sorted(set(files) - set(listed))
    else:
        assert files == listed  # no temp files, no orphans
    ids = collections.Counter()
    for s in m.shards:
        path = out / s.name
        assert pq.ParquetFile(path).metadata.num_rows == s.rows
        assert path.stat().st_size == s.size_bytes and sha256_file(path) == s.sha256
        ids.update(_shard_ids(path))
    assert sorted(ids) == sorted(want_ids) and set(ids.values()) == {1}
    assert m.rows == len(want_ids)
    return m


@pytest.mark.slow
@pytest.mark.timeout(400)
def test_generate_sigkill_mid_shard_then_rerun(tmp_path):
    """`booster generate --procedural` killed (whole process group, SIGKILL) once 2 shards are listed,
    rerun: the shards listed before the kill are kept unchanged, the manifest equals the files, and the samples,
    those kept from before the kill and those made by the rerun, equal an uninterrupted run's bit for bit.

    The driver merges the manifest at most every 0.25 s (group commit), so the job must outlast a few merge
    intervals: with 24 inputs a fast machine listed all of them, complete, before the poll saw 4."""
    from booster.data.store import StereoStore, read_manifest

    n = 240
    cfg = tmp_path / "gen.yaml"
    cfg.write_text("inpaint: telea\nshard_size: 2\nbatch_size: 1\ncpus_per_worker: 0.25\nseed: 4\n"
                   "dmin: 2\ndmax: 6\nunit: px\n")
    out = tmp_path / "store"
    (tmp_path / "home").mkdir()
    env = dict(os.environ, PYTHONPATH=str(REPO), OMP_NUM_THREADS="1", HOME=str(tmp_path / "home"))
    env.pop("RAY_ADDRESS", None)
    def generate(count: int, into: Path) -> list[str]:
        return [sys.executable, "-m", "booster.cli", "generate", "--procedural", str(count), "--procedural-size",
                "64x96", "--config", str(cfg), "--out", str(into), "--no-progress"]

    argv = generate(n, out)
    proc = subprocess.Popen(argv, env=env, start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    deadline = time.time() + 240
    while _listed_rows(out) < 4:
        if proc.poll() is not None:
            pytest.fail(f"generate ended before the kill (rc {proc.returncode}): {proc.stderr.read().decode()[-800:]}")
        if time.time() > deadline:
            os.killpg(proc.pid, signal.SIGKILL)
            pytest.fail("generate made no progress")
        time.sleep(0.02)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait(timeout=30)
    before = read_manifest(out)
    assert not before.complete and 4 <= before.rows < n
    kept = {s.name: s.sha256 for s in before.shards}
    r = subprocess.run(argv, env=env, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-800:]
    m = _manifest_matches_files(out, [f"procedural-sv-{i:06d}" for i in range(n)], orphans_ok=True)
    assert kept.items() <= {s.name: s.sha256 for s in m.shards}.items()
    assert StereoStore(out, check_sha256=True).verify() == []

    # Each sample is a function of the config and its id alone (seeds from (seed, id); telea uses no donor), so an
    # uninterrupted `--procedural k` of the same config makes the first k ids exactly. k reaches 6 ids past the
    # last one listed before the kill: the check covers samples kept from the killed run and samples of the rerun.
    kept_ids = {sid for s in before.shards for sid in _shard_ids(out / s.name)}
    k = min(n, max(int(sid.rsplit("-", 1)[1]) for sid in kept_ids) + 1 + 6)
    ref = tmp_path / "uninterrupted"
    r = subprocess.run(generate(k, ref), env=env, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-800:]
    want = {s.id: s for s in StereoStore(ref)}
    got = {s.id: s for s in StereoStore(out) if s.id in want}
    assert len(want) == k and sorted(got) == sorted(want)
    assert kept_ids & set(want) and set(want) - kept_ids  # both kinds of sample are compared
    for sid, w in want.items():
        for field in ("left", "right", "disp", "nonocc", "mono"):
            assert np.array_equal(getattr(got[sid], field), getattr(w, field)), (sid, field)


def _shard_ids(path: Path) -> list[str]:
    import pyarrow.parquet as pq

    return pq.read_table(path, columns=["id"]).column("id").to_pylist()
