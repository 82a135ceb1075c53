"""`pseudo-label`: mono added to every row, nothing else changed, crash-safe rewrite, CLI."""

import numpy as np
import pytest

from booster.generate.config import PseudoLabelConfig


def _make_store(path, n=5):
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


def _check(store_path, before):
    from booster.data.store import StereoStore

    st = StereoStore(store_path)
    after = {s.id: s for s in st}
    assert sorted(after) == sorted(before)
    for k, s in after.items():
        b = before[k]
        assert s.mono is not None and s.mono.shape == s.disp.shape and 0 <= s.mono.min() and s.mono.max() <= 1
        assert np.array_equal(s.left, b.left) and np.array_equal(s.right, b.right) and np.array_equal(s.disp, b.disp)
        assert s.provenance["mono_model"]
    assert [r.id for r in st.manifest.rejected] == ["broken.png"]
    assert st.verify() == []
    return after


def test_pseudo_label_in_process_crash_keeps_original_then_resumes(tmp_path, tiny_da):
    from booster.data.store import StereoStore
    from booster.generate.depth import build_depth_backend
    from booster.generate.pseudo_label import PARTIAL, pseudo_label_store

    store = _make_store(tmp_path / "ds")
    before = {s.id: s for s in StereoStore(store)}
    cfg = PseudoLabelConfig(model=str(tiny_da), short_side=56)
    be = build_depth_backend("depth_anything", model=str(tiny_da), short_side=56)
    with pytest.raises(RuntimeError, match="simulated"):
        pseudo_label_store(store, cfg, progress=False, backend=be, fail_after=3)
    # original untouched, partial result beside it
    assert all(s.mono is None for s in StereoStore(store))
    assert (tmp_path / ("ds" + PARTIAL)).is_dir()
    m = pseudo_label_store(store, cfg, progress=False, backend=be)
    assert m.rows == 5 and not (tmp_path / ("ds" + PARTIAL)).exists()
    after = _check(store, before)
    # the same numbers as running the backend directly
    np.testing.assert_allclose(after["procedural-2"].mono, be([before["procedural-2"].left])[0], atol=1e-6)


@pytest.mark.ray
@pytest.mark.slow
@pytest.mark.timeout(180)
def test_pseudo_label_cli_on_ray(ray_session, tmp_path, tiny_da):
    from booster.cli import main
    from booster.data.store import StereoStore

    store = _make_store(tmp_path / "ds")
    before = {s.id: s for s in StereoStore(store)}
    rc = main(["pseudo-label", str(store), "--model", str(tiny_da), "--set", "short_side=56", "--no-progress"])
    assert rc == 0
    _check(store, before)


def test_pseudo_label_missing_store_is_user_error(tmp_path, capsys):
    from booster.cli import main

    assert main(["pseudo-label", str(tmp_path / "none"), "--no-progress"]) == 2
    assert "no store" in capsys.readouterr().err
