"""Single-view generation inputs on object storage: the same folder of images (hostile ones included, some with a
given depth file beside them) in a local folder and in a moto bucket lists to the same ids in the same order,
finds the same depth files, loads to the same image and depth arrays (or the same reject, the URI in place of the
path), and ``booster generate --images s3://...`` makes the local folder's store; a missing remote folder is one
line naming the URI, exit 2, and nothing is written."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

import numpy as np
import pytest

from booster import storage
from booster.cli import main
from booster.data.sources import list_images
from booster.generate.config import GenerateConfig
from booster.generate.inputs import InputRejected, file_items, find_depth, load_item, select_items
from booster.storage.filesystems import clear_cache
from booster.workflow.staging import upload_tree
from tests.generate.hostile import make_hostile_folder
from tests.storage_fixtures import bucket_keys

H, W = 64, 96
#: the cheapest settings: given depth, TELEA fill, tiny shards; min/max side so that tiny.png is rejected and
#: huge.png (64x288) downscaled with its depth
SETTINGS = {"depth": "given", "inpaint": "telea", "min_side": 16, "max_side": 128, "shard_size": 4, "batch_size": 2,
            "seed": 3, "cpus_per_worker": 0.25}
#: the variables the generation workers need to reach the moto server
AWS_VARS = ("AWS_ENDPOINT_URL", "AWS_ACCESS_KEY_ID", "AWS_SECRET_ACCESS_KEY", "AWS_DEFAULT_REGION",
            "AWS_EC2_METADATA_DISABLED")


def _depth(h: int, w: int, seed: int) -> np.ndarray:
    return np.random.default_rng(seed).uniform(0.05, 1.0, (h, w)).astype(np.float32)


def _single_view_folder(root: Path) -> dict[str, str]:
    """The hostile folder of ``tests/generate/hostile.py`` with given depth beside some images, in each format
    ``load_item`` reads (npy, PFM, 16-bit PNG) plus a wrong-sized and a pickled one; {id: expected}."""
    from booster.io import write_disparity_png, write_pfm

    exp = make_hostile_folder(root, H, W)
    np.save(root / "good0.depth.npy", _depth(H, W, 0))
    write_pfm(root / "sub" / "photo.depth.pfm", _depth(H, W, 1))
    write_disparity_png(root / "gray.depth.png", np.round(_depth(H, W, 2) * 256) / 256)
    np.save(root / "huge.depth.npy", _depth(H, 3 * W, 3))
    np.save(root / "cmyk.depth.npy", _depth(H // 2, W, 4))  # the wrong size: rejected
    np.save(root / "alpha.depth.npy", np.array([{"not": "depth"}], dtype=object), allow_pickle=True)  # rejected
    for name in ("good1.png", "good2.png", "sixteen.png"):
        exp[name] = "depth: given, but no"
    exp.update({"cmyk.jpg": "is (32, 96), image is (64, 96)", "alpha.png": "cannot read depth alpha.depth.npy"})
    return exp


def _trees(tmp_path: Path, s3_bucket: str) -> tuple[str, str, dict[str, str]]:
    """The folder at ``tmp_path/local/single_view`` and, file for file, at ``<bucket>/data/single_view``."""
    clear_cache()
    local = tmp_path / "local" / "single_view"
    exp = _single_view_folder(local)
    uri = f"{s3_bucket}/data/single_view"
    assert upload_tree(local, uri) == sum(len(files) for _, _, files in os.walk(local))
    return str(local), uri, exp


def _outcome(item: dict, cfg: GenerateConfig):
    """(image, depth, provenance) of an item, or its reject reason."""
    try:
        return load_item(item, cfg)
    except InputRejected as err:
        return str(err)


@pytest.mark.timeout(120)
def test_a_folder_in_a_bucket_lists_and_loads_as_the_local_folder(tmp_path, s3_bucket, monkeypatch):
    local, uri, exp = _trees(tmp_path, s3_bucket)
    here, there = list_images(local), list_images(uri)
    names = [p.relative_to(local) for p in here]
    assert [p.relative_to(uri) for p in there] == names and len(names) == len(exp) + 1  # and gray.depth.png
    assert all(str(p) == f"{uri}/{n}" for p, n in zip(there, names))  # plain URIs
    assert names == sorted(names) and "sub/photo.jpg" in names and "gray.depth.png" in names
    assert list_images(uri + "/") == there

    items = {where: file_items(root) for where, root in (("local", local), ("s3", uri))}
    ids = [it["id"] for it in items["local"]]
    assert ids == sorted(exp) and [it["id"] for it in items["s3"]] == ids
    assert [it["path"] for it in items["s3"]] == [f"{uri}/{i}" for i in ids]
    assert [it["path"] for it in items["local"]] == [os.path.join(local, *i.split("/")) for i in ids]
    for a, b in zip(items["local"], items["s3"]):
        da, db = find_depth(a["path"]), find_depth(b["path"])
        assert (da is None) == (db is None) and (da is None or da.relative_to(local) == db.relative_to(uri)), a["id"]

    tmp_dir = str(tmp_path / "tmp")  # where the temporary copies of remote images go, for this test alone
    os.makedirs(tmp_dir)
    monkeypatch.setattr(tempfile, "tempdir", tmp_dir)
    cfg = GenerateConfig(**SETTINGS)
    for a, b in zip(items["local"], items["s3"]):
        got, want = _outcome(b, cfg), _outcome(a, cfg)
        if exp[a["id"]] == "ok":
            assert not isinstance(got, str), (a["id"], got)
            assert np.array_equal(got[0], want[0]) and got[0].dtype == want[0].dtype == np.uint8, a["id"]
            assert np.array_equal(got[1], want[1]) and got[1].dtype == want[1].dtype == np.float32, a["id"]
            assert got[2] == want[2], a["id"]
        else:
            assert isinstance(got, str) and exp[a["id"]] in want, (a["id"], want)
            assert got == want.replace(local, uri) and tmp_dir not in got, (a["id"], got)
    assert "resized_from" in _outcome(items["s3"][ids.index("huge.png")], cfg)[2]
    assert os.listdir(tmp_dir) == []  # every temporary copy removed

    # the job description (it enters the store hash) names the URI as given, less a trailing slash
    remote, desc = select_items(uri + "/", None, 0, limit=2)
    assert [it["id"] for it in remote] == ids[:2] and desc == {"images": uri, "limit": 2}


@pytest.mark.timeout(60)
def test_a_missing_or_empty_remote_folder_is_one_line_exit_2_and_nothing_is_written(tmp_path, s3_bucket, s3_env,
                                                                                     capsys, monkeypatch):
    from booster.errors import DataError

    monkeypatch.chdir(tmp_path)
    storage.write_bytes(f"{s3_bucket}/data/notes/readme.txt", b"no images here")
    before = bucket_keys(s3_env, s3_bucket.removeprefix("s3://"))
    sets = [f"--set={k}={v}" for k, v in SETTINGS.items()]
    cases = {
        f"{s3_bucket}/data/nowhere": f"expected a folder of images at {s3_bucket}/data/nowhere, but it does not exist",
        f"{s3_bucket}/data/notes/readme.txt":
            f"expected a folder of images at {s3_bucket}/data/notes/readme.txt, but it is a file, not a directory",
        f"{s3_bucket}/data/notes": f"no images (jpg/jpeg/png/webp/tif/tiff) under {s3_bucket}/data/notes",
    }
    for images, msg in cases.items():
        assert main(["generate", "--images", images, "--out", str(tmp_path / "store"), "--no-progress", *sets]) == 2
        captured = capsys.readouterr()
        assert captured.err.strip() == f"booster generate: error: {msg}", captured.err
    with pytest.raises(DataError, match=f"^expected a folder of images at {s3_bucket}/data/nowhere, but it does not"):
        list_images(f"{s3_bucket}/data/nowhere")
    assert list(tmp_path.iterdir()) == []  # no store, no probe left behind
    assert bucket_keys(s3_env, s3_bucket.removeprefix("s3://")) == before


@pytest.fixture()
def ray_reaching_moto(s3_env):
    """The shared local Ray cluster (conftest ``ray_session``'s settings) whose workers read from the moto server:
    the job's runtime env carries its AWS variables. A cluster that another test started without them is restarted
    once with them (it stays up for the tests after this one)."""
    import ray

    env = {k: os.environ[k] for k in AWS_VARS}
    if ray.is_initialized() and dict(ray.get_runtime_context().runtime_env.get("env_vars") or {}) != env:
        ray.shutdown()
    if not ray.is_initialized():
        ray.init(num_cpus=4, include_dashboard=False, log_to_driver=False, configure_logging=False,
                 object_store_memory=512 * 1024 * 1024, runtime_env={"env_vars": env})
    return ray


@pytest.mark.ray
@pytest.mark.timeout(300)
def test_booster_generate_from_a_bucket_folder_makes_the_local_folders_store(tmp_path, s3_bucket, ray_reaching_moto,
                                                                            capsys):
    from booster.data.store import StereoStore

    local, uri, exp = _trees(tmp_path, s3_bucket)
    sets = [f"--set={k}={v}" for k, v in SETTINGS.items()]
    stores = {}
    for where, images in (("local", local), ("s3", uri)):
        out = tmp_path / f"store-{where}"
        assert main(["generate", "--images", images, "--out", str(out), "--no-progress", *sets]) == 0, \
            capsys.readouterr().err
        stores[where] = StereoStore(out)
    a, b = stores["local"], stores["s3"]
    good = sorted(i for i, want in exp.items() if want == "ok")
    assert sorted(a.ids) == sorted(b.ids) == good
    reasons = {where: {r.id: r.reason for r in st.manifest.rejected} for where, st in stores.items()}
    assert reasons["s3"] == {i: r.replace(local, uri) for i, r in reasons["local"].items()}
    assert sorted(reasons["s3"]) == sorted(set(exp) - set(good))
    samples = {s.id: s for s in b}
    for sa in a:
        sb = samples[sa.id]
        for f in ("left", "right", "disp", "valid", "nonocc", "mono"):
            x, y = getattr(sa, f), getattr(sb, f)
            assert (x is None) == (y is None), (sa.id, f)
            assert x is None or (x.dtype == y.dtype and np.array_equal(x, y)), (sa.id, f)
        assert sa.provenance == sb.provenance, sa.id
    assert samples["huge.png"].left.shape[1] == 128
