"""booster.storage.TreePath: the same answers on a local folder and on the same files in a bucket (moto's S3, the
GCS emulator); local answers are pathlib's; a listed remote child knows its kind without a request; walk, info and
local_file."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from booster import storage
from booster.storage.filesystems import clear_cache
from booster.workflow.staging import upload_tree
from tests.storage.test_storage import BUCKET_FIXTURES
from tests.storage_fixtures import gcs_admin, s3_client

FILES = ["a/000001_10.png", "a/000001_11.png", "a/000002_10.png", "a/.hidden_10.png", "b/c/z.pfm",
         "b/c/d/e/deep.txt", "b-x/y.png", "f.tar.gz", "noext", "a/sub_10.png/inner.txt"]


def _local_tree(tmp_path: Path) -> Path:
    root = tmp_path / "tree"
    for i, rel in enumerate(FILES):
        p = root / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_bytes(b"x" * (i + 1))
    return root


@pytest.fixture(params=["s3", "gs"])
def trees(request, tmp_path):
    """(local TreePath, remote TreePath) holding the same files, on each object store."""
    clear_cache()
    local = _local_tree(tmp_path)
    uri = f"{request.getfixturevalue(BUCKET_FIXTURES[request.param])}/data/tree"
    assert upload_tree(local, uri) == len(FILES)
    return storage.TreePath(local), storage.TreePath(uri)


def _answers(root: storage.TreePath) -> dict:
    """Everything the readers ask of a tree, with locations relative to ``root``."""
    def rel(p):
        return p.relative_to(root)

    out = {}
    for sub in ("", "a", "b", "b/c", "b-x", "f.tar.gz", "noext", "missing", "a/missing_10.png",
                "a/sub_10.png"):
        p = root / sub if sub else root
        out[sub] = (p.name, p.stem, p.suffix, p.is_dir(), p.is_file(), p.exists())
    out["iterdir"] = sorted((rel(c), c.is_dir(), c.is_file()) for c in root.iterdir())
    out["iterdir a"] = [(rel(c), c.name, c.stem, c.suffix, c.is_dir(), c.is_file())
                        for c in sorted((root / "a").iterdir())]
    out["glob"] = [rel(c) for c in sorted((root / "a").glob("*_10.png"))]
    out["glob files"] = [rel(c) for c in sorted((root / "a").glob("*_10.png")) if c.is_file()]
    out["glob dirs"] = [rel(c) for c in sorted(root.glob("b*")) if c.is_dir()]
    out["glob none"] = list((root / "a").glob("*.jpg"))
    out["walk"] = []
    for folder, dirs, files in root.walk():
        dirs.sort()  # steers the order of the walk, as with os.walk
        out["walk"].append((rel(folder), list(dirs), sorted(files)))
    pruned = []
    for folder, dirs, _ in root.walk():
        dirs[:] = [d for d in dirs if d != "b"]  # pruned: not entered
        pruned.append(rel(folder))
    out["pruned"] = sorted(pruned)
    out["with_suffix"] = rel((root / "b" / "c" / "z.pfm").with_suffix(".png"))
    out["parent"] = rel((root / "b" / "c").parent)
    out["sorted"] = [rel(p) for p in sorted([root / "b-x", root / "b" / "c", root / "a", root / "b"])]
    return out


@pytest.mark.timeout(60)
def test_the_same_answers_on_a_local_folder_and_in_a_bucket(trees):
    local, remote = trees
    want = _answers(local)
    assert _answers(remote) == want
    # spot checks against pathlib semantics
    assert want["f.tar.gz"][:3] == ("f.tar.gz", "f.tar", ".gz")
    assert want["glob"] == ["a/.hidden_10.png", "a/000001_10.png", "a/000002_10.png", "a/sub_10.png"]
    assert want["glob files"] == want["glob"][:3]
    assert want["glob dirs"] == ["b", "b-x"]
    assert want["sorted"] == ["a", "b", "b/c", "b-x"]  # by parts, as pathlib: b/c before b-x
    assert want["walk"][0] == (".", ["a", "b", "b-x"], ["f.tar.gz", "noext"])
    assert want["walk"][1:3] == [("a", ["sub_10.png"], [".hidden_10.png", "000001_10.png", "000001_11.png",
                                                        "000002_10.png"]), ("a/sub_10.png", [], ["inner.txt"])]
    assert ("b/c/d/e", [], ["deep.txt"]) in want["walk"] and len(want["walk"]) == 8
    assert want["pruned"] == [".", "a", "a/sub_10.png", "b-x"]
    assert want["missing"] == ("missing", "missing", "", False, False, False)


def test_local_answers_are_pathlibs_and_strings_are_absolute_paths(tmp_path, monkeypatch):
    root = _local_tree(tmp_path)
    (root / "empty").mkdir()
    os.symlink(root / "nowhere", root / "a" / "broken_10.png")  # pathlib's glob sees a dangling link too
    monkeypatch.chdir(tmp_path)
    t = storage.TreePath("tree")
    assert str(t) == os.fspath(t) == str(root)
    assert t == storage.TreePath(root) and hash(t) == hash(storage.TreePath(root)) and t != root
    assert sorted(str(p) for p in (t / "a").glob("*_10.png")) == sorted(str(p) for p in (root / "a").glob("*_10.png"))
    assert sorted(str(p) for p in t.iterdir()) == sorted(str(p) for p in root.iterdir())
    for p in [*root.iterdir(), *(root / "a").iterdir()]:
        tp = storage.TreePath(p)
        assert (tp.name, tp.stem, tp.suffix, tp.is_dir(), tp.is_file(), tp.exists()) == \
            (p.name, p.stem, p.suffix, p.is_dir(), p.is_file(), p.exists()), p
        assert str(tp.with_suffix(".pfm")) == str(p.with_suffix(".pfm"))
    assert [(str(d), ds, fs) for d, ds, fs in t.walk()] == list(os.walk(root))
    assert str(t / "a/b") == str(root / "a" / "b") and str(t.parent) == str(tmp_path)
    with pytest.raises(ValueError):
        list(t.glob("**/*.png"))
    with pytest.raises(ValueError):
        (t / "a").relative_to(tmp_path / "elsewhere")


@pytest.mark.timeout(60)
def test_a_listed_remote_child_knows_its_kind_without_a_request(trees, monkeypatch):
    _, remote = trees
    assert str(remote).startswith(("s3://", "gs://")) and repr(remote) == f"TreePath({str(remote)!r})"
    with pytest.raises(ValueError, match="absolute"):
        remote / "/etc"
    children = list((remote / "a").iterdir()) + list(remote.glob("*"))
    walked = [folder for folder, _, _ in remote.walk()]

    def no_request(location):
        raise AssertionError(f"a lookup of {location}")

    monkeypatch.setattr("booster.storage.tree.info", no_request)
    kinds = {c.relative_to(remote): (c.is_dir(), c.is_file(), c.exists()) for c in children}
    assert kinds["a/000001_10.png"] == (False, True, True) and kinds["a/sub_10.png"] == (True, False, True)
    assert kinds["b"] == (True, False, True) and kinds["noext"] == (False, True, True)
    assert all(folder.is_dir() for folder in walked)
    with pytest.raises(AssertionError, match="a lookup"):
        (remote / "a" / "000001_10.png").is_file()  # not from a listing: asks


@pytest.mark.timeout(60)
def test_info_and_local_file_on_both_filesystems(trees):
    local, remote = trees
    sch, _, rest = str(remote).partition("://")
    bucket, _, key = rest.partition("/")
    name = f"{key}/f.tar.gz"
    if sch == "s3":
        stored = s3_client(os.environ["AWS_ENDPOINT_URL"]).get_object(Bucket=bucket, Key=name)["Body"].read()
    else:
        stored = gcs_admin(os.environ["STORAGE_EMULATOR_HOST"]).bucket(bucket).blob(name).download_as_bytes()
    assert stored == b"x" * 8  # as given: pyarrow would gzip a ".gz" name on the way in (and unzip it on the way out)
    for root in (local, remote):
        assert storage.info(root / "f.tar.gz") == storage.Info("file", 8)
        assert storage.info(root / "b") == storage.Info("dir", 0)
        assert storage.info(root / "nope") == storage.Info("missing", 0)
        with storage.local_file(root / "b" / "c" / "z.pfm") as name:
            assert Path(name).read_bytes() == b"x" * 5 and name.endswith(".pfm")
            held = name
        assert (held == str(local / "b" / "c" / "z.pfm")) == (root is local)
        assert Path(held).exists() == (root is local)  # a remote object's copy is gone after the block
    assert list((remote / "missing").iterdir()) == [] and list((remote / "missing").walk()) == []


@pytest.mark.timeout(60)
def test_a_refused_key_is_one_storage_error_line(s3_bucket, request):
    clear_cache()
    storage.write_bytes(f"{s3_bucket}/t/a.png", b"x")
    request.getfixturevalue("s3_refuses_credentials")
    t = storage.TreePath(f"{s3_bucket}/t")
    for call in (t.is_dir, lambda: list(t.iterdir()), lambda: list(t.walk())):
        with pytest.raises(storage.StorageError) as err:
            call()
        msg = str(err.value)
        assert "\n" not in msg and s3_bucket in msg and "access denied" in msg, msg
