"""Hostile inputs to the readers, to `booster ingest` (a KITTI 2015 tree) and to the generator's input stage.

Every hostile file becomes a reject whose reason says what is wrong, the job goes on, every valid
input comes through bit-exact, and nothing already written is lost.
"""

from __future__ import annotations

import os
import time

import numpy as np
import pytest

from booster.errors import DataError
from tests.reliability.bounded import run_bounded
from tests.reliability.hostile_files import (
    HUGE,
    bomb_png_bytes,
    crafted_huge_png,
    jpeg_bytes,
    make_single_view_folder,
    rgb,
    symlink_loop,
    truncate,
    write_png,
)

BOMB_BUDGET_MB = 300  # a refusal from the header needs a few MB; the bomb decoded needs 2.7 GB


def test_the_memory_bound_stops_a_real_allocation():
    """The bound itself: 1 GiB asked for under a 300 MiB budget ends in MemoryError, 10 MiB does not."""
    over = run_bounded(["import numpy as np"], "np.ones(2**30, np.uint8)", budget_mb=BOMB_BUDGET_MB)
    assert over.is_error("MemoryError"), over
    under = run_bounded(["import numpy as np"], "np.ones(10 * 2**20, np.uint8)", budget_mb=BOMB_BUDGET_MB)
    assert under.rc == 0 and under.error is None, under


# --------------------------------------------------------------------------- the readers themselves
@pytest.mark.parametrize("kind", ["crafted_header", "real_bomb"])
@pytest.mark.parametrize("reader", ["read_image", "read_image_raw", "read_disparity_png"])
def test_huge_image_refused_from_header_without_decoding(tmp_path, kind, reader):
    p = tmp_path / f"{kind}.png"
    p.write_bytes(crafted_huge_png() if kind == "crafted_header" else bomb_png_bytes())
    assert p.stat().st_size < 200_000  # small on disk, 2.7 GB as RGB pixels
    # refused from the header, in a child whose address space may grow by BOMB_BUDGET_MB: no gigabytes allocated
    t0 = time.perf_counter()
    out = run_bounded(["import booster.io as bio"], f"bio.{reader}({str(p)!r})", budget_mb=BOMB_BUDGET_MB)
    assert out.is_error("DataError"), out
    assert str(p) in out.message and "header" in out.message
    assert time.perf_counter() - t0 < 30.0  # child start-up included; decoding 2.7 GB would not fit the budget


def test_booster_limit_stops_what_openimageio_would_try_to_decode(tmp_path):
    """An 11000x11000 header in ~80 bytes passes OpenImageIO's own plausibility check (measured); the
    booster limit (100 MP default) is what refuses it, before 363 MB of RGB are allocated."""
    from booster.io import read_image

    p = tmp_path / "eleven.png"
    p.write_bytes(crafted_huge_png(11000, 11000))
    with pytest.raises(DataError, match=r"header claims 11000x11000 = 121.0 MP, over the limit of 100 MP"):
        read_image(p)


def test_pixel_limit_is_checked_on_the_header_before_pixels(tmp_path, monkeypatch):
    """A truncated 64x64 PNG: under a 4095-pixel limit the reason is the limit (the header was read,
    the missing pixels never were); with the default limit it is the truncation."""
    from booster.io import DEFAULT_MAX_PIXELS, max_pixels, pixel_limit, read_image

    full = write_png(tmp_path / "full.png", rgb(64, 64, 1)).read_bytes()
    p = tmp_path / "t.png"
    p.write_bytes(truncate(full, 0.5))
    assert max_pixels() == DEFAULT_MAX_PIXELS == 100_000_000
    with pixel_limit(64 * 64 - 1):
        with pytest.raises(DataError, match=r"64x64 = 0\.0 MP, over the limit"):
            read_image(p)
        with pytest.raises(DataError, match="over the limit"):
            read_image(tmp_path / "full.png")
    with pytest.raises(DataError) as e:
        read_image(p)
    assert "over the limit" not in str(e.value)
    with pixel_limit(64 * 64):  # exactly at the limit is allowed
        assert read_image(tmp_path / "full.png").shape == (64, 64, 3)
    monkeypatch.setenv("BOOSTER_MAX_IMAGE_PIXELS", "1000")
    with pytest.raises(DataError, match="over the limit of 0.001 MP"):
        read_image(tmp_path / "full.png")
    monkeypatch.setenv("BOOSTER_MAX_IMAGE_PIXELS", "lots")
    from booster.errors import ConfigError

    with pytest.raises(ConfigError, match="BOOSTER_MAX_IMAGE_PIXELS"):
        read_image(tmp_path / "full.png")


def test_pfm_claiming_huge_size_is_refused_before_reading(tmp_path):
    from booster.io import pixel_limit, read_pfm, write_pfm

    p = tmp_path / "huge.pfm"
    p.write_bytes(f"Pf\n{HUGE} {HUGE}\n-1.0\n".encode() + b"\0" * 64)
    with pytest.raises(DataError, match="over the limit"):
        read_pfm(p)
    write_pfm(tmp_path / "ok.pfm", np.ones((10, 10), np.float32))
    with pixel_limit(99):
        with pytest.raises(DataError, match="over the limit"):
            read_pfm(tmp_path / "ok.pfm")


def test_symlink_loop_file_named_as_such(tmp_path):
    from booster.io import read_image

    p = symlink_loop(tmp_path / "loop.png")
    with pytest.raises(DataError, match="symlink loop"):
        read_image(p)


# --------------------------------------------------------------------------- single-view folder listing
@pytest.mark.timeout(30)
def test_list_images_survives_loops_and_skips_non_files(tmp_path):
    from booster.data.sources.single_view import list_images

    exp = make_single_view_folder(tmp_path / "in")
    got = [p.relative_to(tmp_path / "in") for p in list_images(tmp_path / "in")]
    # every image file exactly once, in sorted order; the directory named folder.jpg, the self-loop
    # file and the loop back to the root (a/loop -> ..) contribute nothing
    assert got == sorted(exp)
    assert len(got) == len(set(got))


# --------------------------------------------------------------------------- stereo ingest (kitti2015 layout)
H, W = 24, 40


def _kitti_tree(root):
    """KITTI 2015 training tree: GOOD frames are valid, the others each carry one hostile file."""
    from booster.io import write_disparity_png

    base = root / "training"
    dirs = {k: base / k for k in ("image_2", "image_3", "disp_occ_0", "disp_noc_0")}
    for d in dirs.values():
        d.mkdir(parents=True)
    truth = {}
    rng = np.random.default_rng(0)
    for k in range(13):
        name = f"{k:06d}_10.png"
        h, w = (1, 1) if k == 6 else (H, W)
        left, right = rgb(h, w, 2 * k), rgb(h, w, 2 * k + 1)
        disp = np.round(rng.uniform(1, 20, (h, w)) * 256).astype(np.float32) / 256
        disp[rng.random((h, w)) < 0.3] = 0
        write_png(dirs["image_2"] / name, left)
        write_png(dirs["image_3"] / name, right)
        write_disparity_png(dirs["disp_occ_0"] / name, disp)
        write_disparity_png(dirs["disp_noc_0"] / name, disp)
        truth[f"kitti2015/{k:06d}_10"] = (left, right, disp)
    left_png = (dirs["image_2"] / "000000_10.png").read_bytes()
    exp = {}
    (dirs["image_2"] / "000003_10.png").write_bytes(b"")
    exp[3] = "empty"
    (dirs["image_2"] / "000004_10.png").write_bytes(truncate(left_png))
    exp[4] = "000004_10.png"
    (dirs["image_2"] / "000005_10.png").write_bytes(truncate(jpeg_bytes(rgb(H, W, 5)), 0.3))  # JPEG, cut short
    exp[5] = "000005_10.png"
    exp[6] = "too small"  # all three files 1x1
    (dirs["image_2"] / "000007_10.png").write_bytes(crafted_huge_png())
    exp[7] = "header"
    (dirs["image_2"] / "000008_10.png").write_text("not an image at all\n" * 10)
    exp[8] = "000008_10.png"
    (dirs["image_3"] / "000009_10.png").unlink()
    (dirs["image_3"] / "000009_10.png").mkdir()  # a directory where the right image should be
    exp[9] = "directory"
    (dirs["image_3"] / "000010_10.png").unlink()
    symlink_loop(dirs["image_3"] / "000010_10.png")
    exp[10] = "symlink loop"
    (dirs["disp_occ_0"] / "000011_10.png").write_bytes(bomb_png_bytes())  # GT disparity bomb
    exp[11] = "header"
    GOOD_NOW = [0, 1, 2, 12]
    (dirs["image_2"] / "999999_10.png").mkdir()  # a directory named like an image: a listed frame, rejected
    exp[999999] = "directory"
    return truth, {f"kitti2015/{k:06d}_10": v for k, v in exp.items()}, [f"kitti2015/{k:06d}_10" for k in GOOD_NOW]


INGEST_IMPORTS = ["from booster.cli import main", "import booster.data.ingest, booster.data.store, pyarrow.parquet",
                  "import booster.io"]


@pytest.mark.timeout(180)
def test_ingest_kitti_tree_with_hostile_files(tmp_path):
    from booster.cli import main
    from booster.data.store import StereoStore, read_manifest

    truth, exp, good = _kitti_tree(tmp_path / "kitti")
    out = tmp_path / "store"
    # the ingest runs in a child whose address space may grow by 500 MiB past its imports: the two bombs
    # (2.7 GB of RGB each, decoded) never are
    args = ["ingest", "kitti2015", "--root", str(tmp_path / "kitti"), "--out", str(out), "--shard-size", "2",
            "--quiet"]
    ran = run_bounded(INGEST_IMPORTS, f"import sys; sys.exit(main({args!r}))", budget_mb=500, timeout=120)
    assert ran.is_error("SystemExit") and ran.message == "0", ran
    m = read_manifest(out)
    rejected = {r.id: r.reason for r in m.rejected}
    assert set(rejected) == set(exp)
    for rid, keyword in exp.items():
        assert keyword in rejected[rid], (rid, rejected[rid])
    # the valid frames all came through, bit-exact, and the manifest agrees with the files
    st = StereoStore(out, check_sha256=True)
    assert m.complete and st.ids == good and m.rows == len(good) == len(st)
    assert st.verify() == []
    for s in st:
        left, right, disp = truth[s.id]
        assert np.array_equal(s.left, left) and np.array_equal(s.right, right) and np.array_equal(s.disp, disp)
    assert f"{len(good)} samples" in ran.stdout and f"{len(exp)} rejected" in ran.stdout
    # rerun with --resume: nothing is redone, nothing already written changes, rejects are kept
    before = [(s.name, s.sha256) for s in m.shards]
    rc = main(["ingest", "kitti2015", "--root", str(tmp_path / "kitti"), "--out", str(out), "--resume", "--quiet"])
    assert rc == 0
    m2 = read_manifest(out)
    assert [(s.name, s.sha256) for s in m2.shards] == before
    assert {r.id: r.reason for r in m2.rejected} == rejected


def test_ingest_max_pixels_and_min_side_are_config_fields(tmp_path):
    """The limits are IngestConfig fields (documented defaults) that the ingest applies."""
    from booster.data.ingest import IngestConfig, ingest
    from booster.data.store import read_manifest

    truth, _, _ = _kitti_tree(tmp_path / "kitti")
    defaults = IngestConfig(source="kitti2015")
    assert defaults.max_pixels is None and defaults.min_side == 8
    assert "100_000_000" in IngestConfig.model_fields["max_pixels"].description
    cfg = IngestConfig(source="kitti2015", root=str(tmp_path / "kitti"), max_pixels=H * W - 1, min_side=1)
    m = ingest(cfg, tmp_path / "st", progress=False)
    reasons = {r.id: r.reason for r in m.rejected}
    # every 24x40 frame is now over the limit; the 1x1 frame passes min_side=1 and the limit
    assert m.rows == 1 and read_manifest(tmp_path / "st").rows == 1
    assert "over the limit" in reasons["kitti2015/000000_10"]
    # the limits do not enter the store hash: a store can be resumed with other limits
    assert cfg.store_hash() == IngestConfig(source="kitti2015", root=str(tmp_path / "kitti")).store_hash()


# --------------------------------------------------------------------------- the generator's inputs
def test_generate_input_stage_rejects_each_hostile_file(tmp_path):
    """booster.generate.inputs (what `booster generate --images DIR` reads): no Ray needed."""
    import booster.generate.inputs as gi
    from booster.generate.config import GenerateConfig

    exp = make_single_view_folder(tmp_path / "in", with_depth=True)
    items = gi.file_items(tmp_path / "in")
    assert [it["id"] for it in items] == sorted(exp)
    cfg = GenerateConfig(depth="given", inpaint="telea", min_side=16)
    for it in items:
        want = exp[it["id"]]
        t0 = time.perf_counter()
        if want == "ok":
            img, depth, _ = gi.load_item(it, cfg)
            assert img.dtype == np.uint8 and img.shape == (48, 64, 3) and depth.shape == (48, 64)
        else:
            with pytest.raises(gi.InputRejected) as e:
                gi.load_item(it, cfg)
            assert want in str(e.value), (it["id"], str(e.value))
        assert time.perf_counter() - t0 < 5.0, it["id"]


@pytest.mark.ray
@pytest.mark.timeout(240)
def test_booster_generate_images_on_hostile_folder(ray_session, tmp_path, capsys):
    """`booster generate --images DIR`: rejects recorded in the manifest, valid images generated."""
    from booster.cli import main
    from booster.data.store import StereoStore, read_manifest

    exp = make_single_view_folder(tmp_path / "in", with_depth=True)
    cfg = tmp_path / "gen.yaml"
    cfg.write_text("depth: given\ninpaint: telea\nshard_size: 2\nbatch_size: 2\ncpus_per_worker: 0.25\n"
                   "min_side: 16\ndmin: 2\ndmax: 6\nunit: px\n")
    out = tmp_path / "store"
    rc = main(["generate", "--images", str(tmp_path / "in"), "--out", str(out), "--config", str(cfg), "--no-progress"])
    assert rc == 0
    m = read_manifest(out)
    rejected = {r.id: r.reason for r in m.rejected}
    st = StereoStore(out, check_sha256=True)
    ok = sorted(k for k, v in exp.items() if v == "ok")
    assert sorted(st.ids) == ok and m.rows == len(ok) and m.complete
    assert set(rejected) == {k for k, v in exp.items() if v != "ok"}
    for rid, reason in rejected.items():
        assert exp[rid] in reason, (rid, reason)
    assert st.verify() == []
    for s in st:
        assert s.left.shape == (48, 64, 3) and s.right.shape == (48, 64, 3) and np.isfinite(s.disp).all()
    assert f"{len(ok)} samples" in capsys.readouterr().out


@pytest.mark.timeout(60)
def test_ingest_sceneflow_tree_with_hostile_pfms_and_a_loop(tmp_path):
    """SceneFlow layout (recursive listing): a directory symlink loop inside the frames folder, and PFM
    disparities that are a size bomb, empty, truncated, or a PNG in disguise."""
    from booster.data.ingest import IngestConfig, ingest
    from booster.data.store import StereoStore
    from tests.sources.trees import sceneflow_tree

    root = tmp_path / "sf"
    truth = sceneflow_tree(root)
    os.symlink("..", root / "Monkaa" / "frames_finalpass" / "eating_x2" / "loop")  # -> frames_finalpass
    disp = lambda mid, f: root / "FlyingThings3D" / "disparity" / mid / "left" / f"{f}.pfm"  # noqa: E731
    disp("TRAIN/A/0000", "0006").write_bytes(f"Pf\n{HUGE} {HUGE}\n-1.0\n".encode() + b"\0" * 100)
    disp("TRAIN/A/0000", "0007").write_bytes(b"")
    p = disp("TRAIN/B/0001", "0006")
    p.write_bytes(truncate(p.read_bytes(), 0.7))
    md = root / "Monkaa" / "disparity" / "a_rain_of_stones_x2" / "left" / "0000.pfm"
    md.write_bytes(write_png(tmp_path / "x.png", rgb(8, 12, 0)).read_bytes())
    m = ingest(IngestConfig(source="sceneflow", root=str(root), options={"split": "all"}), tmp_path / "st",
               progress=False)
    reasons = {r.id.split("/", 3)[-1]: r.reason for r in m.rejected}
    assert reasons.keys() == {"TRAIN/A/0000/0006", "TRAIN/A/0000/0007", "TRAIN/B/0001/0006", "a_rain_of_stones_x2/0000"}
    assert "over the limit" in reasons["TRAIN/A/0000/0006"]
    assert "empty" in reasons["TRAIN/A/0000/0007"]
    assert "truncated" in reasons["TRAIN/B/0001/0006"]
    assert "PFM" in reasons["a_rain_of_stones_x2/0000"]
    st = StereoStore(tmp_path / "st")
    assert len(st) == m.rows == 3 and len(set(st.ids)) == 3  # the loop added no duplicates
    for s in st:
        key = s.id.split("/", 1)[1]
        assert np.array_equal(s.disp, truth[key]), s.id
