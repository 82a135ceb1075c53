"""Dataset roots on object storage: the same small trees (KITTI 2015, SceneFlow with PFM, ETH3D, Middlebury,
DrivingStereo) in a local folder and in a moto bucket list to the same records, load to the same arrays, and
ingest (``booster ingest --root s3://...``) to the same store; a missing remote root or folder gives the local
message with the URI in it, refused credentials one StorageError line, and nothing is written."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

import numpy as np
import pytest

from booster import storage
from booster.cli import main
from booster.data.sources import get_source
from booster.data.store import StereoStore
from booster.errors import DataError
from booster.storage.filesystems import clear_cache
from booster.workflow.staging import upload_tree
from tests.sources.trees import drivingstereo_train_tree, eth3d_tree, kitti_tree, middlebury_tree, sceneflow_tree
from tests.storage_fixtures import bucket_keys

#: source -> (builder of its tree under a folder, list options)
TREES = {
    "kitti2015": (lambda root: kitti_tree(root, 2015, [0, 3, 12]), {}),
    "sceneflow": (lambda root: sceneflow_tree(root, "cleanpass"), {"frames": "cleanpass", "split": "all"}),
    "eth3d": (lambda root: eth3d_tree(root, ["delivery_area", "playground"]), {}),
    "middlebury": (lambda root: middlebury_tree(root, "Q", ["Adirondack", "Jadeplant"]), {"resolution": "Q"}),
    "drivingstereo": (lambda root: drivingstereo_train_tree(root, {"2018-07-09-16-11-56": 2, "2018-07-10": 1}), {}),
}
FIELDS = ("left", "right", "disp", "valid", "nonocc", "mono")


def _bucket(uri: str) -> str:
    return uri.removeprefix("s3://").split("/", 1)[0]


def _trees(name: str, tmp_path: Path, s3_bucket: str) -> tuple[str, str]:
    """The source's tree in ``tmp_path/local/<name>`` and, file for file, at ``<bucket>/datasets/<name>``."""
    clear_cache()
    local = tmp_path / "local" / name
    TREES[name][0](local)
    uri = f"{s3_bucket}/datasets/{name}"
    assert upload_tree(local, uri) == sum(len(files) for _, _, files in os.walk(local))
    return str(local), uri


def _relative(files: dict[str, str], root: str) -> dict[str, str]:
    """A record's files as paths relative to its root (``/``-separated)."""
    out = {}
    for k, v in files.items():
        assert v.startswith(root + ("/" if storage.is_remote(root) else os.sep)), (v, root)
        out[k] = storage.TreePath(v).relative_to(root)
    return out


def _same_sample(a, b) -> None:
    assert (a.id, a.source) == (b.id, b.source)
    for f in FIELDS:
        x, y = getattr(a, f), getattr(b, f)
        assert (x is None) == (y is None), f
        if x is not None:
            assert x.dtype == y.dtype and np.array_equal(x, y, equal_nan=x.dtype.kind == "f"), f
    assert {k: v for k, v in a.provenance.items() if k != "files"} == \
        {k: v for k, v in b.provenance.items() if k != "files"}


@pytest.mark.timeout(120)
@pytest.mark.parametrize("name", list(TREES))
def test_a_root_in_a_bucket_lists_and_loads_as_the_local_root(name, tmp_path, s3_bucket):
    local, uri = _trees(name, tmp_path, s3_bucket)
    src, options = get_source(name), TREES[name][1]
    here, there = src.list(local, **options), src.list(uri, **options)
    assert [r.id for r in there] == [r.id for r in here] and len(here) >= 2
    for a, b in zip(here, there):
        assert all(isinstance(v, str) and v.startswith(f"{uri}/") for v in b.files().values())  # plain URIs
        assert _relative(b.files(), uri) == _relative(a.files(), local) and b.meta == a.meta
        sa, sb = src.load(a), src.load(b)
        _same_sample(sa, sb)
        assert sb.provenance["files"] == b.files()
    # the URI as given (a trailing slash) and an "s3://" TreePath give the same records
    assert src.list(uri + "/", **options) == src.list(storage.TreePath(uri), **options) == there


@pytest.mark.timeout(180)
@pytest.mark.parametrize("name", ["kitti2015", "sceneflow", "eth3d", "middlebury"])
def test_booster_ingest_from_a_bucket_root_makes_the_local_roots_store(name, tmp_path, s3_bucket, capsys):
    local, uri = _trees(name, tmp_path, s3_bucket)
    options = [f"--option={k}={v}" for k, v in TREES[name][1].items()]
    stores = {}
    for where, root in (("local", local), ("s3", uri)):
        out = tmp_path / f"store-{where}"
        assert main(["ingest", name, "--root", root, "--out", str(out), "--workers", "0", "--shard-size", "2",
                     "--quiet", *options]) == 0, capsys.readouterr().err
        stores[where] = StereoStore(out)
    a, b = stores["local"], stores["s3"]
    assert a.manifest.rejected == b.manifest.rejected == []
    assert b.ids == a.ids and len(a) == len(get_source(name).list(local, **TREES[name][1]))
    for sa, sb in zip(a, b):
        _same_sample(sa, sb)
        assert _relative(sb.provenance["files"], uri) == _relative(sa.provenance["files"], local)


@pytest.mark.timeout(60)
def test_a_missing_remote_root_or_folder_is_the_local_message_with_the_uri(tmp_path, s3_bucket, s3_env, capsys,
                                                                        monkeypatch):
    monkeypatch.chdir(tmp_path)
    before = bucket_keys(s3_env, _bucket(s3_bucket))
    for root in (f"{s3_bucket}/datasets/nowhere", "s3://no-such-bucket-for-booster/KITTI"):
        assert main(["ingest", "kitti2015", "--root", root, "--out", str(tmp_path / "st"), "--quiet"]) == 2
        err = capsys.readouterr().err.strip()
        assert err == f"booster ingest: error: expected kitti2015 dataset root at {root}, but it does not exist", err
        with pytest.raises(DataError, match=f"at {root}, but it does not exist"):
            get_source("kitti2015").list(root)
    assert list(tmp_path.iterdir()) == [] and bucket_keys(s3_env, _bucket(s3_bucket)) == before  # nothing written

    # a KITTI 2012 tree read as KITTI 2015: the same message as for the local folder, the URI in place of the path
    local = tmp_path / "k12"
    kitti_tree(local, 2012, [0])
    uri = f"{s3_bucket}/datasets/k12"
    upload_tree(local, uri)
    errors = {}
    for where, root in (("local", str(local)), ("s3", uri)):
        with pytest.raises(DataError) as exc:
            get_source("kitti2015").list(root)
        errors[where] = str(exc.value)
    assert errors["s3"] == errors["local"].replace(str(local), uri)
    assert errors["s3"].startswith(f"expected KITTI left images (image_2/) at {uri}/training/image_2, but it does "
                                   "not exist")


@pytest.mark.timeout(60)
def test_refused_credentials_are_one_storage_error_line(tmp_path, s3_bucket, request, capsys, monkeypatch):
    local, uri = _trees("kitti2015", tmp_path, s3_bucket)
    monkeypatch.chdir(tmp_path)
    request.getfixturevalue("s3_refuses_credentials")  # after the tree is uploaded
    with pytest.raises(storage.StorageError) as exc:
        get_source("kitti2015").list(uri)
    assert "\n" not in str(exc.value) and uri in str(exc.value) and "access denied" in str(exc.value)
    assert main(["ingest", "kitti2015", "--root", uri, "--out", str(tmp_path / "st"), "--quiet"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith(f"booster ingest: error: {uri}") and "access denied: check AWS_ACCESS_KEY_ID" in err, err
    assert "\n" not in err and not (tmp_path / "st").exists()


@pytest.mark.timeout(60)
def test_a_bad_remote_image_names_the_uri_not_the_temporary_copy(s3_bucket, tmp_path, monkeypatch):
    from booster.io import read_disparity, read_image

    clear_cache()
    tmp_dir = str(tmp_path / "tmp")  # where the temporary copies go, for this test alone
    os.makedirs(tmp_dir)
    monkeypatch.setattr(tempfile, "tempdir", tmp_dir)
    from booster.io import _oiio

    opened = []  # (the local file OpenImageIO was given, the location it holds)
    decode = _oiio._decode
    monkeypatch.setattr(_oiio, "_decode",
                        lambda local, name, *a: (opened.append((local, name)), decode(local, name, *a))[1])
    storage.write_bytes(f"{s3_bucket}/bad.png", b"\x89PNG\r\n\x1a\n not really a PNG")
    storage.write_bytes(f"{s3_bucket}/bad.jpg", b"garbage")  # OpenImageIO names the file it opened in this one
    storage.write_bytes(f"{s3_bucket}/empty.png", b"")
    cases = {
        f"{s3_bucket}/bad.png": "cannot read image",
        f"{s3_bucket}/bad.jpg": f'cannot read image: "{s3_bucket}/bad.jpg" is not a JPEG file',
        f"{s3_bucket}/empty.png": "image is empty (0 bytes)",
        f"{s3_bucket}/missing.png": "image not found (check the URI)",
        s3_bucket: "expected a file (image), found a folder",
    }
    for uri, what in cases.items():
        with pytest.raises(DataError) as exc:
            read_image(uri)
        msg = str(exc.value)
        assert msg.startswith(f"{uri}: {what}") and tmp_dir not in msg, msg
    with pytest.raises(DataError, match=f"^{s3_bucket}/bad.png: cannot read disparity PNG"):
        read_disparity(f"{s3_bucket}/bad.png")
    # a 16-bit disparity PNG and an 8-bit image on S3 read as the local files; no temporary copy is left behind
    from booster.io import write_disparity_png, write_image

    disp = np.arange(12, dtype=np.float32).reshape(3, 4) / 4
    img = np.random.default_rng(0).integers(0, 256, (3, 4, 3), dtype=np.uint8)
    write_disparity_png(tmp_path / "d.png", disp)
    write_image(tmp_path / "i.jpg", img)
    for name in ("d.png", "i.jpg"):
        storage.write_bytes(f"{s3_bucket}/{name}", (tmp_path / name).read_bytes())
    assert np.array_equal(read_disparity(f"{s3_bucket}/d.png"), read_disparity(tmp_path / "d.png"))
    assert np.array_equal(read_image(f"{s3_bucket}/i.jpg"), read_image(tmp_path / "i.jpg"))
    remote = [(local, uri) for local, uri in opened if storage.is_remote(uri)]
    assert len(remote) == 5 and all(local.startswith(tmp_dir + os.sep) and
                                    os.path.splitext(local)[1] == os.path.splitext(uri)[1]
                                    for local, uri in remote)  # a temporary copy with the object's suffix ...
    assert os.listdir(tmp_dir) == []  # ... removed after each read


@pytest.mark.timeout(60)
def test_an_evaluation_root_in_a_bucket_finds_the_benchmark_folder_and_its_pairs(tmp_path, s3_bucket):
    """``booster evaluate --root`` / the evaluate stage's ``data_root``: ``<root>/kitti2015`` is found under a
    bucket prefix as under a folder, and the loader gives the same pairs."""
    from booster.evaluate.datasets import benchmark_root, loader_for
    from booster.evaluate.protocols import get_protocol

    local, uri = _trees("kitti2015", tmp_path, s3_bucket)  # .../local/kitti2015 and <bucket>/datasets/kitti2015
    protocol = get_protocol("kitti2015")
    assert str(benchmark_root(protocol, f"{s3_bucket}/datasets")) == uri
    here, there = loader_for(protocol, str(tmp_path / "local")), loader_for(protocol, f"{s3_bucket}/datasets")
    assert there.ids() == here.ids() and len(here.ids()) == 3
    _same_sample(here.load(here.ids()[1]), there.load(there.ids()[1]))


@pytest.mark.timeout(60)
def test_a_remote_file_is_checked_with_one_lookup(s3_bucket, monkeypatch):
    """``check_readable_location``: one ``storage.info`` (a HEAD), not exists + is_dir + size (three)."""
    from booster.io import encode_pfm, read_pfm

    clear_cache()
    arr = np.arange(6, dtype=np.float32).reshape(2, 3)
    storage.write_bytes(f"{s3_bucket}/d.pfm", encode_pfm(arr))
    lookups = []
    info = storage.info
    monkeypatch.setattr(storage, "info", lambda loc: (lookups.append(loc), info(loc))[1])
    for name in ("exists", "is_dir", "size"):
        monkeypatch.setattr(storage, name, lambda loc, name=name: pytest.fail(f"storage.{name}({loc})"))
    np.testing.assert_array_equal(read_pfm(f"{s3_bucket}/d.pfm"), arr)
    assert lookups == [f"{s3_bucket}/d.pfm"]
