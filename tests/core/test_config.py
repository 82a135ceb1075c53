import subprocess
import sys

import pytest
from pydantic import Field

from booster.config import Config, apply_overrides, load_config
from booster.errors import ConfigError


class Inner(Config):
    tau: float = 0.5
    names: list[str] = Field(default_factory=lambda: ["a"])


class Outer(Config):
    seed: int = 0
    ratio: float = 1.0
    inner: Inner = Field(default_factory=Inner)


def test_hash_ignores_key_order_and_spelled_defaults(tmp_path):
    a = tmp_path / "a.yaml"
    a.write_text("seed: 3\ninner:\n  tau: 0.5\n")
    b = tmp_path / "b.yaml"
    b.write_text("inner: {names: [a]}\nratio: 1.0\nseed: 3\n")
    assert load_config(Outer, a).config_hash() == load_config(Outer, b).config_hash()
    assert Outer(seed=4).config_hash() != Outer(seed=3).config_hash()


def test_hash_is_stable_across_processes():
    code = (
        "from tests.core.test_config import Outer; print(Outer(seed=7).config_hash())"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == Outer(seed=7).config_hash()


def test_error_names_file_field_and_expectation(tmp_path):
    p = tmp_path / "bad.yaml"
    p.write_text("seed: three\ninner:\n  tua: 1\n")
    with pytest.raises(ConfigError) as e:
        load_config(Outer, p)
    msg = str(e.value)
    assert str(p) in msg
    assert "seed" in msg and "integer" in msg
    assert "inner.tua" in msg and "unknown field" in msg


def test_missing_file_is_a_config_error(tmp_path):
    with pytest.raises(ConfigError, match="not found"):
        load_config(Outer, tmp_path / "nope.yaml")


def test_overrides_nested():
    d = apply_overrides({"inner": {"tau": 1}}, ["inner.tau=2.5", "seed=9", "inner.names=[x, y]"])
    assert d == {"inner": {"tau": 2.5, "names": ["x", "y"]}, "seed": 9}
    assert load_config(Outer, None, ["inner.tau=0.1"]).inner.tau == 0.1
