"""`booster generate` from the command line. A real SIGKILL mid-run, then the same command, whose samples must
equal an uninterrupted run's: tests/reliability/test_kill_resume.py::test_generate_sigkill_mid_shard_then_rerun."""

import pytest


def _samples(path):
    from booster.data.store import StereoStore

    return {s.id: s for s in StereoStore(path)}


@pytest.mark.ray
@pytest.mark.timeout(180)
def test_cli_generate_procedural(ray_session, tmp_path, capsys):
    from booster.cli import main

    cfg = tmp_path / "gen.yaml"
    cfg.write_text("inpaint: ns\nshard_size: 2\nbatch_size: 2\ncpus_per_worker: 0.25\nseed: 1\n")
    out = tmp_path / "store"
    rc = main(["generate", "--procedural", "3", "--procedural-size", "48x80", "--out", str(out), "--config", str(cfg),
               "--no-progress"])
    assert rc == 0
    s = _samples(out)
    assert sorted(s) == [f"procedural-sv-{i:06d}" for i in range(3)]
    assert all(v.left.shape == (48, 80, 3) and v.provenance["inpaint"] == "ns" for v in s.values())
    assert "3 samples" in capsys.readouterr().out
    # bad input -> one-line user error, exit 2
    rc = main(["generate", "--images", str(tmp_path / "nope"), "--out", str(tmp_path / "o2"), "--config", str(cfg)])
    assert rc == 2

