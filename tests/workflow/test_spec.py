"""Workflow files: profiles, --set overrides, validation messages, topological order, output keys."""

from __future__ import annotations

import pytest

from booster.errors import ConfigError
from booster.workflow.spec import load_workflow, topological_order
from tests.workflow.helpers import toy_doc, write_doc


def test_profile_and_sets(tmp_path):
    p = write_doc(tmp_path, toy_doc(tmp_path))
    wf = load_workflow(p)
    assert wf.stages["a"].config.count == 5
    tiny = load_workflow(p, ["scale=tiny"])
    assert tiny.stages["a"].config.count == 3 and tiny.stages["b"].config.start == 100
    # an explicit dotted --set wins over the profile
    both = load_workflow(p, ["scale=tiny", "stages.b.config.count=7"])
    assert both.stages["a"].config.count == 3 and both.stages["b"].config.count == 7
    out = load_workflow(p, ["output_dir=/x/y"])
    assert str(out.output_root) == "/x/y"


def test_order_puts_inputs_first(tmp_path):
    wf = load_workflow(write_doc(tmp_path, toy_doc(tmp_path)))
    order = list(wf.stages)
    assert order.index("total") > order.index("a") and order.index("total") > order.index("b")
    assert wf.dependents("a") == ["total", "only_a"]


def test_var_interpolation(tmp_path):
    doc = toy_doc(tmp_path)
    doc["vars"]["n"] = 9
    doc["stages"]["a"]["config"]["count"] = "${n}"
    p = write_doc(tmp_path, doc)
    assert load_workflow(p).stages["a"].config.count == 9
    assert load_workflow(p, ["n=2"]).stages["a"].config.count == 2


def test_keys_change_exactly_downstream(tmp_path):
    p = write_doc(tmp_path, toy_doc(tmp_path))
    base = load_workflow(p)
    again = load_workflow(p)
    assert {s: x.key for s, x in base.stages.items()} == {s: x.key for s, x in again.stages.items()}
    changed = load_workflow(p, ["stages.b.config.start=101"])
    diff = {s for s in base.stages if base.stages[s].key != changed.stages[s].key}
    assert diff == {"b", "total"}
    # spelling out a default does not change anything
    same = load_workflow(p, ["stages.total.config.sleep_s=0.0"])
    assert same.stages["total"].key == base.stages["total"].key


def test_code_version_is_part_of_the_key(tmp_path, monkeypatch):
    from booster.workflow import registry

    p = write_doc(tmp_path, toy_doc(tmp_path))
    before = load_workflow(p)
    d = registry.get_stage("toy_sum")
    monkeypatch.setitem(registry._REGISTRY, "toy_sum", registry.StageDef(**{**d.__dict__, "version": "2"}))
    after = load_workflow(p)
    assert after.stages["a"].key == before.stages["a"].key
    assert after.stages["total"].key != before.stages["total"].key


@pytest.mark.parametrize(
    "mutate, expect",
    [
        (lambda d: d["stages"]["a"].update(kind="nope"), "stages.a: unknown stage kind 'nope'"),
        (lambda d: d["stages"]["a"]["config"].update(cuont=3), "stages.a.config: unknown field 'cuont'"),
        (lambda d: d["stages"]["a"]["config"].update(count="many"), "stages.a.config: field 'count'"),
        (lambda d: d["stages"]["total"]["inputs"].update(values=["a", "zz"]), "inputs.values: no stage 'zz'"),
        (lambda d: d["stages"]["total"]["inputs"].update(other="a"), "'other' is not an input of stage kind 'toy_sum'"),
        (lambda d: d["stages"]["total"].update(inputs={}), "needs input(s) values"),
        (lambda d: d["stages"].update(a={"kind": "toy_sum", "inputs": {"values": "only_a"}}), "form a cycle"),
        (lambda d: d.update(bogus=1), "unknown field 'bogus'"),
    ],
)
def test_bad_workflows_name_the_problem(tmp_path, mutate, expect):
    doc = toy_doc(tmp_path)
    mutate(doc)
    p = write_doc(tmp_path, doc)
    with pytest.raises(ConfigError) as err:
        load_workflow(p)
    assert expect in str(err.value)
    assert str(p) in str(err.value)


def test_unknown_profile_rejected(tmp_path):
    p = write_doc(tmp_path, toy_doc(tmp_path))
    with pytest.raises(ConfigError, match="no such profile"):
        load_workflow(p, ["scale=huge"])


def test_topological_order_ties_keep_declaration_order():
    assert topological_order({"x": [], "y": [], "z": ["x"], "w": []}) == ["x", "y", "w", "z"]


def test_stage_env_reaches_the_ray_task_options(tmp_path):
    doc = toy_doc(tmp_path)
    doc["vars"]["spin"] = "300000"
    doc["stages"]["b"]["resources"] = {"cpu": 2, "env": {"GOMP_SPINCOUNT": "${spin}"}}
    spec = load_workflow(write_doc(tmp_path, doc))
    opts = spec.stages["b"].resources.ray_options()
    assert opts["num_cpus"] == 2 and opts["runtime_env"] == {"env_vars": {"GOMP_SPINCOUNT": "300000"}}
    assert "runtime_env" not in spec.stages["a"].resources.ray_options()  # no env: Ray's shared workers
    doc["stages"]["b"]["resources"] = {"env": {"GOMP_SPINCOUNT": 3}}  # a value that is not a string
    with pytest.raises(ConfigError, match="env"):
        load_workflow(write_doc(tmp_path, doc))
