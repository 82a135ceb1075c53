"""`pseudo-label`: mono added to every row, nothing else changed, the input's order kept; crash-safe in-place
rewrite; `--out` to a new store (local or S3) that resumes by the manifest; `--workers 0` in this process, Ray
actors writing their own shards otherwise; CLI."""

import numpy as np
import pytest

from booster.generate.config import PseudoLabelConfig

N = 5  # samples in a test store; shards of 2 -> 3 shards, so a crash after 3 inputs stops between shards


def _make_store(path, n=N):
    from booster.data.procedural import ProceduralConfig, render_scene
    from booster.data.store import StoreWriter

    pc = ProceduralConfig(height=48, width=80)
    with StoreWriter(path, "orig-hash", shard_size=2) as w:
        for i in range(n):
            s = render_scene(i, pc)
            s.mono = None
            w.add(s)
        w.reject("broken.png", "cannot decode image")
    return path


@pytest.fixture(scope="module")
def tiny_da(tmp_path_factory):
    from tests.generate.tiny_models import save_tiny_depth_anything

    return save_tiny_depth_anything(tmp_path_factory.mktemp("da") / "tiny-da")


@pytest.fixture(scope="module")
def backend(tiny_da):
    from booster.generate.depth import build_depth_backend

    return build_depth_backend("depth_anything", model=str(tiny_da), short_side=56)


def _snapshot(location) -> dict:
    """name -> bytes of every object in a store (its manifest included): 'untouched' means equal snapshots."""
    from booster import storage

    return {e.name: storage.read_bytes(storage.join(location, e.name))
            for e in storage.list_dir(location) if not e.is_dir}


def _check(store_path, before):
    from booster.data.store import StereoStore

    st = StereoStore(store_path)
    assert st.ids == list(before)  # every id once, in the input's order
    after = {s.id: s for s in st}
    for k, s in after.items():
        b = before[k]
        assert s.mono is not None and s.mono.shape == s.disp.shape and 0 <= s.mono.min() and s.mono.max() <= 1
        assert np.array_equal(s.left, b.left) and np.array_equal(s.right, b.right) and np.array_equal(s.disp, b.disp)
        assert s.provenance["mono_model"]
    assert [r.id for r in st.manifest.rejected] == ["broken.png"]
    assert st.manifest.complete and st.verify() == []
    return after


def test_work_units_are_runs_of_consecutive_rows_at_most_size_long():
    from booster.generate.pseudo_label import work_units

    assert work_units([0, 1, 2, 3, 4], 2) == [(0, 2), (2, 4), (4, 5)]
    assert work_units([0, 1, 4, 5, 6, 9], 8) == [(0, 2), (4, 7), (9, 10)]  # never across a row that is done
    assert work_units([], 4) == []


def test_rename_folder_renames_a_local_folder_and_refuses_a_remote_one_or_a_taken_name(tmp_path):
    from booster import storage

    (tmp_path / "a").mkdir()
    (tmp_path / "a" / "f").write_text("x")
    (tmp_path / "taken").mkdir()
    storage.rename_folder(str(tmp_path / "a"), str(tmp_path / "b"))
    assert (tmp_path / "b" / "f").read_text() == "x" and not (tmp_path / "a").exists()
    with pytest.raises(storage.StorageError, match="exists already"):
        storage.rename_folder(str(tmp_path / "b"), str(tmp_path / "taken"))
    with pytest.raises(storage.StorageError, match="cannot rename"):
        storage.rename_folder("s3://bucket/a", "s3://bucket/b")
    assert (tmp_path / "b" / "f").exists()


def test_pseudo_label_in_process_crash_keeps_original_then_resumes(tmp_path, tiny_da, backend):
    from booster.data.store import StereoStore
    from booster.generate.pseudo_label import PARTIAL, pseudo_label_store

    store = _make_store(tmp_path / "ds")
    before = {s.id: s for s in StereoStore(store)}
    cfg = PseudoLabelConfig(model=str(tiny_da), short_side=56)
    with pytest.raises(RuntimeError, match="simulated"):
        pseudo_label_store(store, cfg, progress=False, backend=backend, fail_after=3)
    # original untouched, partial result beside it
    assert all(s.mono is None for s in StereoStore(store))
    assert (tmp_path / ("ds" + PARTIAL)).is_dir()
    m = pseudo_label_store(store, cfg, progress=False, backend=backend)
    assert m.rows == N and not (tmp_path / ("ds" + PARTIAL)).exists()
    after = _check(store, before)
    # the same numbers as running the backend directly
    np.testing.assert_allclose(after["procedural-2"].mono, backend([before["procedural-2"].left])[0], atol=1e-6)


def test_cli_out_with_workers_0_writes_a_new_store_and_leaves_the_input_alone(tmp_path, tiny_da, monkeypatch):
    from booster.cli import main
    from booster.data.store import StereoStore

    monkeypatch.setattr("booster.runtime.ray_session.ensure_ray",
                        lambda *a, **k: pytest.fail("--workers 0 must not start or join Ray"))
    store = _make_store(tmp_path / "ds")
    before, files = {s.id: s for s in StereoStore(store)}, _snapshot(store)
    argv = ["pseudo-label", str(store), "--out", f"file://{tmp_path / 'labelled'}", "--workers", "0",
            "--model", str(tiny_da), "--set", "short_side=56", "--no-progress"]
    assert main(argv) == 0
    _check(tmp_path / "labelled", before)
    assert _snapshot(store) == files and sorted(p.name for p in tmp_path.iterdir()) == ["ds", "labelled"]
    again = _snapshot(tmp_path / "labelled")
    assert main(argv) == 0  # a rerun finds everything done: the same store, no shard written again
    assert sorted(_snapshot(tmp_path / "labelled")) == sorted(again)


def test_s3_store_to_s3_out_resumes_after_a_crash_and_leaves_the_input_alone(s3_bucket, s3_env, tiny_da, backend):
    from booster.data.store import StereoStore, read_manifest
    from booster.generate.pseudo_label import pseudo_label_store

    src, out = f"{s3_bucket}/raw", f"{s3_bucket}/labelled"
    _make_store(src)
    before, files = {s.id: s for s in StereoStore(src)}, _snapshot(src)
    cfg = PseudoLabelConfig(model=str(tiny_da), short_side=56, workers=0)
    with pytest.raises(RuntimeError, match="simulated"):
        pseudo_label_store(src, cfg, progress=False, backend=backend, fail_after=3, out=out)
    cut = read_manifest(out)
    assert not cut.complete and cut.rows == 4  # two whole shards listed when the job died
    m = pseudo_label_store(src, cfg, progress=False, backend=backend, out=out)
    assert m.rows == N and {s.name for s in cut.shards} < {s.name for s in m.shards}  # the done ones not redone
    assert len([k for k in _snapshot(out) if k.startswith("shard-")]) == len(m.shards) == 3
    _check(out, before)
    assert _snapshot(src) == files


def test_a_remote_store_without_out_is_refused_in_one_line_and_nothing_is_written(s3_bucket, s3_env, tmp_path,
                                                                                  monkeypatch, capsys):
    from booster.cli import main

    monkeypatch.chdir(tmp_path)
    uri = f"{s3_bucket}/st"
    _make_store(uri, n=2)
    files = _snapshot(uri)
    assert main(["pseudo-label", uri, "--no-progress"]) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and uri in err and "--out" in err, err
    assert main(["pseudo-label", uri, "--out", uri + "/", "--no-progress"]) == 2  # --out naming the input
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and uri in err and "input store" in err, err
    assert _snapshot(uri) == files and list(tmp_path.iterdir()) == []


def test_the_sparse_real_stage_on_object_storage_labels_into_its_own_store(s3_bucket, s3_env, tiny_da):
    """The workflow adapter: an S3 stage output cannot be swapped in place, so the stage labels its unlabelled
    copy into its store with ``out`` and removes the copy."""
    import io
    import types

    from booster import storage
    from booster.data.store import StereoStore
    from booster.workflow.context import StageContext
    from booster.workflow.stages.data import SparseRealConfig, sparse_real

    src = f"{s3_bucket}/raw"
    _make_store(src)
    raw, files = {s.id: s for s in StereoStore(src)}, _snapshot(src)
    cfg = SparseRealConfig(mono="depth_anything", depth={"model": str(tiny_da), "short_side": 56, "workers": 0})
    ctx = StageContext("ds", "sparse_real", "k", f"{s3_bucket}/stage", False, io.StringIO())
    res = sparse_real(cfg, {"data": types.SimpleNamespace(dataset_path=src)}, ctx)
    assert res["rows"] == N
    st = StereoStore(ctx.path("store"))
    assert st.ids == list(raw) and st.manifest.complete and st.verify() == []
    for s in st:
        assert s.source == "pseudo" and s.provenance["mono_model"] == str(tiny_da)
        assert s.mono.shape == s.disp.shape and np.array_equal(s.left, raw[s.id].left)
    assert sorted(e.name for e in storage.list_dir(ctx.out_dir)) == [".mono_done", "store"]
    assert _snapshot(src) == files


@pytest.mark.ray
@pytest.mark.slow
@pytest.mark.timeout(300)  # Ray start-up and an actor importing torch: 180 s at a load of 50 here
def test_pseudo_label_cli_on_ray(ray_session, tmp_path, tiny_da):
    """Ray actors label and write their own shards (named by the shard sink); the driver only merges."""
    from booster.cli import main
    from booster.data.shard_sink import NAMED_SHARD_RE
    from booster.data.store import StereoStore

    store = _make_store(tmp_path / "ds")
    before, files = {s.id: s for s in StereoStore(store)}, _snapshot(store)
    rc = main(["pseudo-label", str(store), "--out", str(tmp_path / "labelled"), "--workers", "1",
               "--model", str(tiny_da), "--set", "short_side=56", "--set", "cpus_per_worker=0.25", "--no-progress"])
    assert rc == 0
    _check(tmp_path / "labelled", before)
    assert all(NAMED_SHARD_RE.match(s.name) for s in StereoStore(tmp_path / "labelled").manifest.shards)
    assert _snapshot(store) == files


def test_pseudo_label_missing_store_is_user_error(tmp_path, capsys):
    from booster.cli import main

    assert main(["pseudo-label", str(tmp_path / "none"), "--no-progress"]) == 2
    assert "no store" in capsys.readouterr().err
