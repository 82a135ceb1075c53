"""A shard damaged on disk is detected by its checksums and regenerated on resume, never silently read."""

from __future__ import annotations

import numpy as np
import pytest

from booster.errors import DataError

N, SHARD = 6, 2
SIZE = dict(height=32, width=48, max_disp=8.0)


def _ingest(out, *extra):
    from booster.cli import main

    return main(["ingest", "procedural", "--n", str(N), "--shard-size", str(SHARD), "--height", str(SIZE["height"]),
                 "--width", str(SIZE["width"]), "--max-disp", str(SIZE["max_disp"]), "--out", str(out), "--quiet",
                 *extra])


def _expected(i):
    from booster.data.ingest import procedural_seed
    from booster.data.procedural import ProceduralConfig, render_scene

    return render_scene(procedural_seed(0, i), ProceduralConfig(**SIZE))


def _flip(path, offset, n=1):
    data = bytearray(path.read_bytes())
    for k in range(n):
        data[offset + k] ^= 0xFF
    path.write_bytes(bytes(data))


def _assert_store_is_truth(out):
    from booster.data.store import StereoStore, read_manifest

    st = StereoStore(out, check_sha256=True)
    m = read_manifest(out)
    assert st.verify() == [] and m.complete
    assert sorted(st.ids) == [f"procedural/s0-{i:06d}" for i in range(N)] and len(st) == m.rows == N
    for s in st:
        want = _expected(int(s.id.rsplit("-", 1)[1]))
        for f in ("left", "right", "disp", "nonocc", "mono"):
            assert np.array_equal(getattr(s, f), getattr(want, f)), (s.id, f)


@pytest.mark.timeout(60)
def test_flipped_bytes_detected_and_regenerated_on_resume(tmp_path, capsys):
    from booster.cli import main
    from booster.data.store import StereoStore, read_manifest

    out = tmp_path / "store"
    assert _ingest(out) == 0
    shard = out / "shard-00001.parquet"
    _flip(shard, shard.stat().st_size // 2, 4)
    st = StereoStore(out)
    assert st.verify() == ["shard-00001.parquet"]
    with pytest.raises(DataError, match="shard-00001.parquet"):
        StereoStore(out, check_sha256=True)[2]
    assert StereoStore(out, check_sha256=True)[0].id == "procedural/s0-000000"  # other shards still read
    capsys.readouterr()
    assert main(["info", str(out), "--verify"]) == 1
    assert "shard-00001.parquet" in capsys.readouterr().out + capsys.readouterr().err
    # a plain rerun refuses to touch the store; --resume drops the damaged shard and regenerates its rows
    assert _ingest(out) == 2
    with pytest.warns(UserWarning, match="shard-00001.parquet"):
        assert _ingest(out, "--resume") == 0
    _assert_store_is_truth(out)
    assert "shard-00001.parquet" not in [s.name for s in read_manifest(out).shards]


@pytest.mark.timeout(60)
def test_flipped_pixel_byte_fails_the_read_even_without_sha_check(tmp_path):
    """The flip lands inside a stored disparity map (uncompressed, so its bytes are found verbatim):
    the Parquet page checksum catches it on an ordinary read; nothing returns altered pixels."""
    from booster.data.store import StereoStore
    from booster.data.torch_dataset import StereoTorchDataset

    out = tmp_path / "store"
    assert _ingest(out) == 0
    disp = _expected(3).disp.astype("<f4").tobytes()
    shard = out / "shard-00001.parquet"  # rows 2, 3
    at = shard.read_bytes().find(disp)
    assert at > 0
    _flip(shard, at + len(disp) // 2)
    st = StereoStore(out)  # no whole-file hash: only the page checksums guard this read
    with pytest.raises(DataError, match="shard-00001.parquet"):
        st[3]
    with pytest.raises(DataError, match="shard-00001.parquet"):
        StereoTorchDataset(out)[3]
    assert np.array_equal(st[5].disp, _expected(5).disp)


@pytest.mark.timeout(60)
def test_truncated_and_missing_shards_are_regenerated(tmp_path):
    from booster.data.store import StereoStore

    out = tmp_path / "store"
    assert _ingest(out) == 0
    shard = out / "shard-00000.parquet"
    shard.write_bytes(shard.read_bytes()[:-100])
    with pytest.raises(DataError, match="shard-00000.parquet"):
        StereoStore(out)[0]
    (out / "shard-00002.parquet").unlink()
    with pytest.raises(DataError, match="shard-00002.parquet"):
        StereoStore(out)
    with pytest.warns(UserWarning):
        assert _ingest(out, "--resume") == 0
    _assert_store_is_truth(out)


def test_corrupt_manifest_is_refused_not_overwritten(tmp_path, capsys):
    from booster.cli import main

    out = tmp_path / "store"
    assert _ingest(out) == 0
    text = (out / "manifest.json").read_text()
    (out / "manifest.json").write_text(text[: len(text) // 2])
    capsys.readouterr()
    assert main(["info", str(out)]) == 2
    assert "manifest.json" in capsys.readouterr().err
    assert _ingest(out, "--resume") == 2  # refuses: it does not guess what the store held
    assert (out / "manifest.json").read_text() == text[: len(text) // 2]


@pytest.mark.ray
@pytest.mark.timeout(240)
def test_generate_regenerates_a_corrupt_shard(ray_session, tmp_path):
    from booster.data.store import StereoStore
    from booster.generate import fanout
    from booster.generate.config import GenerateConfig
    from booster.generate.inputs import procedural_items

    items = procedural_items(5, seed=3)
    cfg = GenerateConfig(depth="given", inpaint="telea", dmin=2, dmax=6, unit="px", shard_size=2, batch_size=2,
                         seed=3, cpus_per_worker=0.25)
    desc = {"procedural": 5, "shape": [48, 64]}
    first = fanout.run_generate(items, tmp_path / "g", cfg, desc, proc_shape=(48, 64), progress=False)
    assert first.rows == 5
    truth = {s.id: s for s in StereoStore(tmp_path / "g")}
    name = first.shards[1].name
    shard = tmp_path / "g" / name
    _flip(shard, shard.stat().st_size // 2, 4)
    assert StereoStore(tmp_path / "g").verify() == [name]
    # a plain rerun trusts the entry (same size) and reads nothing; --verify re-hashes and regenerates
    rerun = fanout.run_generate(items, tmp_path / "g", cfg, desc, proc_shape=(48, 64), progress=False)
    assert rerun.shards == first.shards
    assert StereoStore(tmp_path / "g").verify() == [name]  # still damaged: the rerun did not read it
    with pytest.warns(UserWarning, match=name):
        again = fanout.run_generate(items, tmp_path / "g", cfg, desc, proc_shape=(48, 64), progress=False, verify=True)
    st = StereoStore(tmp_path / "g", check_sha256=True)
    assert again.complete and again.rows == 5 and st.verify() == []
    assert sorted(st.ids) == sorted(truth)
    for s in st:
        for f in ("left", "right", "disp", "nonocc", "mono"):
            assert np.array_equal(getattr(s, f), getattr(truth[s.id], f)), (s.id, f)
