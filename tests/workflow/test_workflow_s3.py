"""The workflow layer on object storage (a real S3 API: the moto server): every stage output, done marker,
lock and the index live in the bucket, nothing is written under the working directory, a rerun is served
from cache, `plan --json` prints the URIs unchanged; two concurrent runs of one stage (two processes,
locally and on S3) commit exactly once; the remote stage lock is a lease, and a stale one is taken over."""

from __future__ import annotations

import json
import logging
import multiprocessing
import time
from pathlib import Path

import pytest

from booster import storage
from booster.cli import main
from booster.workflow.execute import StagePayload, execute_stage
from booster.workflow.lock import StageLock
from booster.workflow.outputs import read_done, stage_dir
from booster.workflow.runner import run_workflow
from booster.workflow.spec import load_workflow
from tests.storage_fixtures import bucket_keys
from tests.workflow.helpers import toy_doc, write_doc

pytestmark = pytest.mark.timeout(240)


def _files_under(root: Path) -> list[str]:
    return sorted(str(p.relative_to(root)) for p in root.rglob("*") if p.is_file())


def test_a_workflow_on_s3_writes_only_to_the_bucket_and_reruns_from_cache(s3_bucket, s3_env, tmp_path,
                                                                        monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    uri = f"{s3_bucket}/run"
    wf_file = write_doc(tmp_path, toy_doc(tmp_path, output_dir=uri))
    before = _files_under(tmp_path)
    wf = load_workflow(wf_file, ["scale=tiny"])
    assert wf.output_root == uri  # not <cwd>/s3:/...

    s1 = run_workflow(wf, local=True, track=False, echo=lambda m: None)
    assert s1.ok and {r.status for r in s1.stages.values()} == {"ran"}
    assert _files_under(tmp_path) == before  # nothing under the working directory
    bucket = s3_bucket.removeprefix("s3://")
    keys = bucket_keys(s3_env, bucket)
    for s in wf.stages.values():
        d = stage_dir(uri, s.kind, s.key)
        assert d.startswith(uri + "/stages/")
        assert read_done(d)["key"] == s.key
        prefix = d.removeprefix(f"{s3_bucket}/")
        assert {f"{prefix}/DONE.json", f"{prefix}/stage.log"} <= set(keys)
    assert "run/index/toy.json" in keys
    a = wf.stages["a"]
    assert sorted(k.rsplit("/", 1)[1] for k in keys if "/items/" in k and a.key in k) == ["0.json", "1.json",
                                                                                          "2.json"]
    total = json.loads(storage.read_text(storage.join(stage_dir(uri, "toy_sum", wf.stages["total"].key),
                                                      "result.json")))["total"]
    assert total == 2.0 * ((0 + 1 + 2) + (100 + 101 + 102))
    assert "=== stage a" in storage.read_text(storage.join(stage_dir(uri, a.kind, a.key), "stage.log"))

    remote_file = f"{s3_bucket}/workflows/toy.yaml"  # the workflow file may be in the bucket too
    storage.write_bytes(remote_file, Path(wf_file).read_bytes())
    wf2 = load_workflow(remote_file, ["scale=tiny"])
    assert wf2.path == remote_file and {k: s.key for k, s in wf2.stages.items()} == {
        k: s.key for k, s in wf.stages.items()}
    s2 = run_workflow(wf2, local=True, track=False, echo=lambda m: None)
    assert {r.status for r in s2.stages.values()} == {"cached"}

    assert main(["workflow", "plan", str(wf_file), "--json", "--set", "scale=tiny"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["output_dir"] == uri
    assert all(st["out_dir"].startswith(f"{uri}/stages/") and st["status"] in ("done", "cached")
               for st in doc["stages"])
    assert _files_under(tmp_path) == before


def _payload(out_dir: str, run_id: str) -> StagePayload:
    cfg = {"count": 3, "start": 0, "sleep_s": 1.0, "fail": False}
    return StagePayload(stage_id="a", kind="toy_numbers", key="k1", config=cfg, inputs={}, out_dir=out_dir,
                        run_id=run_id)


@pytest.mark.parametrize("where", ["local", "s3"])
def test_two_concurrent_runs_of_one_stage_commit_exactly_once(where, tmp_path, request):
    root = str(tmp_path / "out") if where == "local" else request.getfixturevalue("s3_bucket") + "/out"
    out_dir = storage.join(root, "stages", "toy_numbers", "k1")
    ctx = multiprocessing.get_context("spawn")  # two processes, each past the done check before either commits
    with ctx.Pool(2) as pool:
        outcomes = pool.starmap(execute_stage, [(_payload(out_dir, "run-1"),), (_payload(out_dir, "run-2"),)])
    assert all(o["ok"] for o in outcomes), outcomes
    winners = [o for o in outcomes if not o.get("lost_commit")]
    losers = [o for o in outcomes if o.get("lost_commit")]
    assert len(winners) == 1 and len(losers) == 1
    done = read_done(out_dir)
    assert done["run_id"] == winners[0]["done"]["run_id"] and losers[0]["done"]["run_id"] == done["run_id"]
    assert done["result"]["sum"] == 0 + 1 + 2


def test_the_remote_stage_lock_is_a_lease_and_a_stale_one_is_taken_over(s3_bucket, caplog):
    out_dir = f"{s3_bucket}/run/stages/toy_numbers/k2"
    first = StageLock(out_dir)
    assert first.acquire("wf", "a") is None and first.still_held()
    second = StageLock(out_dir)
    held = second.acquire("wf", "a")
    assert held and "another runner" in held and "wf/a" in held
    first.release()
    assert second.acquire("wf", "a") is None
    second.release()

    dead = StageLock(out_dir, ttl_s=1.0, renew_every_s=3600)  # a runner that died: never renewed nor released
    assert dead.acquire("wf", "a") is None
    dead._stop.set()
    time.sleep(1.5)
    taker = StageLock(out_dir)
    with caplog.at_level(logging.WARNING, logger="booster.storage.lease"):
        assert taker.acquire("wf", "a") is None
    assert "taking over the expired lease" in caplog.text
    assert not dead.still_held() and taker.still_held()
    taker.release()
    assert storage.is_dir(out_dir + ".lock") and not storage.is_dir(out_dir)  # beside the output, not in it
