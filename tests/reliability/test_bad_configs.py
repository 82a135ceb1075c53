"""Bad configs are rejected with a message naming the field: in Python (ConfigError) and through the CLI
(one line on stderr, exit status 2, no traceback)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from booster.cli import main
from booster.errors import ConfigError, DataError

REPO = Path(__file__).resolve().parents[2]


def _cli_error(capsys, argv) -> str:
    """Run the CLI in-process; it must return 2 with exactly one line on stderr and no traceback."""
    capsys.readouterr()
    assert main(argv) == 2, argv
    err = capsys.readouterr().err.strip()
    assert "Traceback" not in err
    lines = err.splitlines()
    assert len(lines) == 1, err
    assert lines[0].startswith(f"booster {argv[0]}: error: "), err
    return lines[0]


# --------------------------------------------------------------------------- library level
def test_config_errors_name_file_and_field(tmp_path):
    from booster.config import load_config
    from booster.data.ingest import IngestConfig

    p = tmp_path / "ingest.yaml"
    p.write_text(yaml.safe_dump({"source": "procedural", "n": 3, "shard_sise": 4}))
    with pytest.raises(ConfigError, match=r"ingest\.yaml: unknown field 'shard_sise'"):
        load_config(IngestConfig, p)
    p.write_text(yaml.safe_dump({"source": "procedural", "n": "three"}))
    with pytest.raises(ConfigError, match=r"ingest\.yaml: field 'n': .*integer.*'three'"):
        load_config(IngestConfig, p)
    p.write_text(yaml.safe_dump({"source": "procedural", "procedural": {"height": 4}}))
    with pytest.raises(ConfigError, match=r"field 'procedural\.height'.*greater than or equal to 16"):
        load_config(IngestConfig, p)
    with pytest.raises(ConfigError, match=r"field 'max_pixels'"):
        load_config(IngestConfig, p, ["procedural.height=32", "max_pixels=0"])


@pytest.mark.parametrize("ratios, field", [
    ([0, 0], "ratios"), ({"sceneflow": 0.0, "diffmfs": 0.0}, "ratios"), ([1, -1], "ratios.1"),
    ({"a": float("nan")}, "ratios.a"), ([], "ratios"), (["x"], "ratios.0"),
])
def test_mixing_ratios_rejected_naming_the_field(ratios, field):
    import booster.data.mixing as mixing
    with pytest.raises(ConfigError, match=f"field '{field}'"):
        mixing.MixedSampler([4] * max(1, len(ratios)), ratios)


def test_train_config_zero_ratio_sum_names_stores():
    import booster.train.config as tc
    from booster.config import parse_config

    with pytest.raises(ConfigError, match="train.yaml.*field 'stores'.*sum to 0"):
        parse_config(tc.TrainConfig, {"stores": [{"path": "a", "ratio": 0}, {"path": "b", "ratio": 0.0}]},
                     source="train.yaml")


def test_source_options_and_roots(tmp_path):
    from booster.data.sources import get_source

    kitti = get_source("kitti2015")
    with pytest.raises(ConfigError, match="unknown field 'splitt'"):
        kitti.list(tmp_path, splitt="training")
    with pytest.raises(ConfigError, match="field 'gt'"):
        kitti.list(tmp_path, gt="sometimes")
    with pytest.raises(DataError, match=str(tmp_path / "nope")):
        kitti.list(tmp_path / "nope")
    with pytest.raises(DataError, match=r"training.*image_2|image_2"):
        kitti.list(tmp_path)  # exists, but not the KITTI layout: the expected folder is named
    with pytest.raises(DataError, match="root is required"):
        kitti.list(None)


# --------------------------------------------------------------------------- through the CLI
def test_cli_ingest_bad_input(tmp_path, capsys):
    line = _cli_error(capsys, ["ingest", "kitti2015", "--root", str(tmp_path / "missing"),
                               "--out", str(tmp_path / "o")])
    assert str(tmp_path / "missing") in line
    line = _cli_error(capsys, ["ingest", "kitti2015", "--root", str(tmp_path), "--out", str(tmp_path / "o")])
    assert "image_2" in line
    line = _cli_error(capsys, ["ingest", "kitti2015", "--root", str(tmp_path), "--option", "colour=yes",
                               "--out", str(tmp_path / "o")])
    assert "unknown field 'colour'" in line
    line = _cli_error(capsys, ["ingest", "middlebury", "--root", str(tmp_path), "--option", "resolution=X",
                               "--out", str(tmp_path / "o")])
    assert "'resolution'" in line
    assert not (tmp_path / "o").exists()  # nothing was created for a rejected config


def test_cli_generate_bad_config(tmp_path, capsys):
    cfg = tmp_path / "gen.yaml"
    cfg.write_text("inpaintt: telea\n")
    line = _cli_error(capsys, ["generate", "--procedural", "2", "--out", str(tmp_path / "o"), "--config", str(cfg)])
    assert "gen.yaml" in line and "unknown field 'inpaintt'" in line
    cfg.write_text("shard_size: many\n")
    line = _cli_error(capsys, ["generate", "--procedural", "2", "--out", str(tmp_path / "o"), "--config", str(cfg)])
    assert "field 'shard_size'" in line and "'many'" in line
    line = _cli_error(capsys, ["generate", "--procedural", "2", "--out", str(tmp_path / "o"), "--set", "inpaint=magic"])
    assert "field 'inpaint.method'" in line
    cfg.write_text("sd_model: some/model\n")  # a flat key of the old config names its new place
    line = _cli_error(capsys, ["generate", "--procedural", "2", "--out", str(tmp_path / "o"), "--config", str(cfg)])
    assert "generate.sd_model moved: write inpaint: {sd: {model: ...}}" in line
    line = _cli_error(capsys, ["generate", "--images", str(tmp_path / "no_such_dir"), "--out", str(tmp_path / "o"),
                               "--set", "depth=given"])
    assert str(tmp_path / "no_such_dir") in line
    assert not (tmp_path / "o").exists()


def test_cli_train_bad_config(tmp_path, capsys):
    cfg = tmp_path / "train.yaml"
    cfg.write_text(yaml.safe_dump({"stores": [{"path": "a", "ratio": 0}, {"path": "b", "ratio": 0}]}))
    line = _cli_error(capsys, ["train", "--local", "--config", str(cfg)])
    assert "field 'stores'" in line and "sum to 0" in line
    cfg.write_text(yaml.safe_dump({"stores": [{"path": "a"}], "stepz": 10}))
    line = _cli_error(capsys, ["train", "--local", "--config", str(cfg)])
    assert "train.yaml" in line and "unknown field 'stepz'" in line
    cfg.write_text(yaml.safe_dump({"stores": [{"path": "a"}], "steps": "lots"}))
    line = _cli_error(capsys, ["train", "--local", "--config", str(cfg)])
    assert "field 'steps'" in line
    cfg.write_text(yaml.safe_dump({"stores": [{"path": "a", "ratio": "half"}]}))
    line = _cli_error(capsys, ["train", "--local", "--config", str(cfg)])
    assert "field 'stores.0.ratio'" in line


@pytest.mark.timeout(60)
def test_real_process_exit_status_2_without_traceback(tmp_path):
    """The same through a real `python -m booster.cli` process: exit status 2, one stderr line."""
    env = dict(os.environ, PYTHONPATH=str(REPO), OMP_NUM_THREADS="1")
    env.pop("BOOSTER_DEBUG", None)
    for argv, needle in [
        (["ingest", "sceneflow", "--root", str(tmp_path / "absent"), "--out", str(tmp_path / "o")],
         str(tmp_path / "absent")),
        (["ingest", "procedural", "--n", "2", "--height", "3", "--out", str(tmp_path / "o")], "height"),
    ]:
        r = subprocess.run([sys.executable, "-m", "booster.cli", *argv], env=env, capture_output=True, text=True,
                           timeout=50)
        assert r.returncode == 2, r.stderr
        err = r.stderr.strip().splitlines()
        assert "Traceback" not in r.stderr and len(err) == 1 and needle in err[0], r.stderr
    assert not (tmp_path / "o").exists()


@pytest.mark.slow
@pytest.mark.timeout(300)
def test_cli_train_missing_store_names_it(tmp_path, capsys, mlflow_uri):
    """A store path that does not exist: exit 2, the path named, no traceback. (Before the error, the
    training sets up MLflow, whose INFO lines also reach stderr: reported to the train owner.)"""
    cfg = tmp_path / "train.yaml"
    cfg.write_text(yaml.safe_dump({"stores": [{"path": str(tmp_path / "no_store")}],
                                   "output_dir": str(tmp_path / "runs"),
                                   "model": {"name": "stereobase", "config": {"size": "tiny"}}, "steps": 1}))
    capsys.readouterr()
    assert main(["train", "--local", "--config", str(cfg)]) == 2
    err = capsys.readouterr().err.strip()
    assert "Traceback" not in err
    ours = [ln for ln in err.splitlines() if ln.startswith("booster train: error: ")]
    assert len(ours) == 1 and str(tmp_path / "no_store") in ours[0], err
