"""GenerateConfig's nested form: shorthand == mapping, old flat keys refused by name, execution-only fields
(worker counts, batch sizes) out of the content hash at every level, and --set landing inside shorthand."""

from __future__ import annotations

import pytest

from booster.config import apply_overrides, parse_config
from booster.errors import ConfigError
from booster.generate import backends
from booster.generate.config import MOVED_KEYS, GenerateConfig, expand_shorthand
from booster.generate.inpaint import CV2Inpainter, NoInpainter


def test_shorthand_and_nested_form_are_one_config():
    short = GenerateConfig(depth="given", inpaint="telea")
    nested = parse_config(GenerateConfig, {"depth": {"backend": "given"}, "inpaint": {"method": "telea"}})
    assert short == nested and short.content_hash() == nested.content_hash()
    assert short.depth.backend == "given" and short.inpaint.method == "telea"
    # the shorthand keeps every other sub-setting at its default
    assert short.depth.model == GenerateConfig().depth.model and short.inpaint.sd == GenerateConfig().inpaint.sd


@pytest.mark.parametrize("old,new,path,value", [
    ("depth_model", "depth: {model: ...}", ("depth", "model"), "m/x"),
    ("depth_short_side", "depth: {short_side: ...}", ("depth", "short_side"), 266),
    ("depth_batch_size", "depth: {batch_size: ...}", ("depth", "batch_size"), 2),
    ("depth_workers", "depth: {workers: ...}", ("depth", "workers"), 2),
    ("inpaint_radius", "inpaint: {radius: ...}", ("inpaint", "radius"), 5),
    ("inpaint_workers", "inpaint: {workers: ...}", ("inpaint", "workers"), 2),
    ("sd_model", "inpaint: {sd: {model: ...}}", ("inpaint", "sd", "model"), "m/y"),
    ("sd_steps", "inpaint: {sd: {steps: ...}}", ("inpaint", "sd", "steps"), 10),
    ("sd_guidance", "inpaint: {sd: {guidance: ...}}", ("inpaint", "sd", "guidance"), 3.0),
    ("sd_prompt", "inpaint: {sd: {prompt: ...}}", ("inpaint", "sd", "prompt"), "a street"),
    ("sd_batch_size", "inpaint: {sd: {batch_size: ...}}", ("inpaint", "sd", "batch_size"), 2),
])
def test_each_old_flat_key_is_refused_naming_its_new_place(old, new, path, value):
    with pytest.raises(ConfigError) as err:
        parse_config(GenerateConfig, {"depth": "given", old: value}, "gen.yaml")
    assert str(err.value) == f"gen.yaml: field '{old}': generate.{old} moved: write {new} (got {value!r})"
    # the new place is a real setting: the value written there is what the config holds
    data: dict = {}
    node = data
    for p in path[:-1]:
        node = node.setdefault(p, {})
    node[path[-1]] = value
    obj = parse_config(GenerateConfig, data)
    for p in path:
        obj = getattr(obj, p)
    assert obj == value


def test_several_old_keys_give_one_line_each():
    with pytest.raises(ConfigError) as err:
        parse_config(GenerateConfig, {"sd_model": "a", "depth_workers": 2}, "gen.yaml")
    assert str(err.value).splitlines() == [
        "gen.yaml: field 'depth_workers': generate.depth_workers moved: write depth: {workers: ...} (got 2)",
        "gen.yaml: field 'sd_model': generate.sd_model moved: write inpaint: {sd: {model: ...}} (got 'a')"]
    # nested in a workflow stage config, the error is located under the stage's generate: section
    from booster.workflow.stages.generate import GenerateStageConfig

    with pytest.raises(ConfigError, match=r"^wf: field 'generate.sd_steps': generate.sd_steps moved: write "
                                          r"inpaint: \{sd: \{steps: \.\.\.\}\} \(got 5\)$"):
        parse_config(GenerateStageConfig, {"procedural": 2, "generate": {"depth": "given", "sd_steps": 5}}, "wf")
    assert set(MOVED_KEYS) == {"depth_model", "depth_short_side", "depth_batch_size", "depth_workers",
                               "inpaint_radius", "inpaint_workers", "sd_model", "sd_steps", "sd_guidance",
                               "sd_prompt", "sd_batch_size"}


def test_execution_fields_leave_the_content_hash_alone_at_every_level():
    base = GenerateConfig()
    for change in ({"depth": {"workers": 7}}, {"depth": {"batch_size": 1}}, {"inpaint": {"workers": 3}},
                   {"inpaint": {"sd": {"batch_size": 1}}}, {"batch_size": 9}, {"cpus_per_worker": 2.0}):
        assert parse_config(GenerateConfig, change).content_hash() == base.content_hash(), change
    for change in ({"depth": {"short_side": 266}}, {"depth": {"model": "other"}}, {"inpaint": {"radius": 5}},
                   {"inpaint": {"sd": {"steps": 10}}}, {"inpaint": {"sd": {"prompt": "a street"}}}, {"tau": 2.0}):
        assert parse_config(GenerateConfig, change).content_hash() != base.content_hash(), change
    assert set(base.execution_paths()) >= {"depth.workers", "depth.batch_size", "inpaint.workers",
                                           "inpaint.sd.batch_size"}


def test_a_dotted_override_lands_inside_a_shorthand():
    data = apply_overrides(expand_shorthand({"depth": "given", "inpaint": "telea", "tau": 2.0}),
                           ["depth.workers=3", "inpaint.radius=5"])
    cfg = parse_config(GenerateConfig, data)
    assert (cfg.depth.backend, cfg.depth.workers, cfg.inpaint.method, cfg.inpaint.radius) == ("given", 3, "telea", 5)
    assert expand_shorthand({"tau": 1.0}) == {"tau": 1.0}


def test_backends_are_built_from_the_sub_configs():
    assert backends.depth_backend(GenerateConfig(depth="given")) is None
    inp = backends.inpainter(GenerateConfig(inpaint={"method": "ns", "radius": 5}))
    assert isinstance(inp, CV2Inpainter) and inp.radius == 5
    assert isinstance(backends.inpainter(GenerateConfig(inpaint="none")), NoInpainter)
    assert backends.depth_name(GenerateConfig(depth="given")) == "given"
    assert backends.depth_name(GenerateConfig(depth={"model": "m/x"})) == "m/x"
