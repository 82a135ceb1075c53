"""Workflow files: a YAML document naming stages, their kind, config and inputs.

```yaml
name: ablations                 # also the index file name and the default MLflow experiment
experiment: booster-ablations   # MLflow experiment (optional)
output_dir: runs/workflows      # where content-addressed outputs live (a path relative to the CWD, or s3://...)
imports: []                     # extra modules that register stage kinds
vars: {scale: paper}            # --set scale=tiny picks the profile named by `scale`
defaults:                       # config defaults per stage kind, merged under every stage of that kind
  train: {steps: 100000}
profiles:
  tiny:                         # a partial workflow document deep-merged when vars.scale == "tiny"
    defaults: {train: {steps: 5}}
stages:
  sf:    {kind: ingest_procedural, config: {count: 8}}
  train: {kind: train, inputs: {data: [sf]}, tags: {arm: SF}}
```

``--set`` overrides: ``name=value`` for a var (``scale=tiny``), ``a.b.c=value`` for any path of the
document (``stages.train.config.steps=3``, ``defaults.train.lr=1e-4``, ``output_dir=/tmp/x``). Vars are
set first, then the profile is merged, then the dotted overrides, so an explicit ``--set`` always wins.
Merging is key by key; an empty mapping (``custom: {}``) in a profile clears the value it merges into.
Precedence of a stage's config: ``defaults.<kind>`` < ``stages.<id>.config`` (profile values merged into
each first).
A string ``"${v}"`` is replaced by the var ``v`` (typed); ``"x-${v}"`` by string substitution.
"""

from __future__ import annotations

import json
import os
import re
from dataclasses import dataclass, field
from typing import Any

from pydantic import Field, field_validator

from booster import storage
from booster.config import Config, apply_overrides, parse_config, read_yaml
from booster.errors import ConfigError
from booster.runtime.dicts import deep_merge
from booster.runtime.digest import digest_json
from booster.workflow.packaged import resolve_workflow_file
from booster.workflow.registry import Resources, StageDef, get_stage, import_stage_modules


class ResourceSpec(Config):
    cpu: float | None = None
    gpu: float | None = None
    custom: dict[str, float] | None = None
    env: dict[str, str] | None = Field(
        None, description="environment variables of the stage's Ray worker, set before it imports anything "
        "(e.g. GOMP_SPINCOUNT for a stage that owns its cores)")


class StageSpec(Config):
    kind: str = Field(pattern=r"^[A-Za-z0-9_-]+$")
    config: dict[str, Any] = Field(default_factory=dict)
    inputs: dict[str, str | list[str]] = Field(default_factory=dict)
    resources: ResourceSpec | None = None
    tags: dict[str, str] = Field(default_factory=dict)


class WorkflowSpec(Config):
    name: str = Field(pattern=r"^[A-Za-z0-9_.-]+$")
    experiment: str | None = None
    description: str = ""
    output_dir: str = "runs/workflows"
    imports: list[str] = Field(default_factory=list)
    vars: dict[str, Any] = Field(default_factory=dict)
    defaults: dict[str, dict[str, Any]] = Field(default_factory=dict)
    profiles: dict[str, dict[str, Any]] = Field(default_factory=dict)
    stages: dict[str, StageSpec]

    @field_validator("stages")
    @classmethod
    def _stage_ids(cls, v: dict[str, StageSpec]) -> dict[str, StageSpec]:
        for sid in v:
            if not re.fullmatch(r"[A-Za-z0-9_-]+", sid):
                raise ValueError(f"stage id '{sid}' may contain only letters, digits, '_' and '-'")
        return v


@dataclass
class ResolvedStage:
    id: str
    kind: str
    defn: StageDef
    config: Config
    inputs: dict[str, str | list[str]]  # input name -> stage id(s)
    resources: Resources
    tags: dict[str, str]
    key: str = ""
    key_parts: dict[str, Any] = field(default_factory=dict)
    effective: Config | None = None  # the config the work runs with (see StageDef.effective_config)

    @property
    def deps(self) -> list[str]:
        out: list[str] = []
        for v in self.inputs.values():
            out.extend([v] if isinstance(v, str) else v)
        return out

    @property
    def input_ids(self) -> dict[str, list[str]]:
        """Input name -> the ids of the stages feeding it (always a list)."""
        return {name: [ref] if isinstance(ref, str) else list(ref) for name, ref in self.inputs.items()}


@dataclass
class Workflow:
    path: str  # the workflow file: a local path, a URI or a packaged workflow's file
    spec: WorkflowSpec
    stages: dict[str, ResolvedStage]  # in topological order
    sets: list[str]

    @property
    def name(self) -> str:
        return self.spec.name

    @property
    def experiment(self) -> str:
        return self.spec.experiment or f"workflow-{self.spec.name}"

    @property
    def output_root(self) -> str:
        """Where the outputs live, as :func:`booster.storage.normalize` gives it: a URI (``s3://bucket/x``)
        unchanged, a local path absolute (stage tasks may run in another working directory). On a
        multi-node cluster: a bucket, or a filesystem every node mounts."""
        return storage.normalize(self.spec.output_dir)

    def dependents(self, stage_id: str) -> list[str]:
        return [s.id for s in self.stages.values() if stage_id in s.deps]


def merge_layer(base: dict[str, Any], over: dict[str, Any]) -> dict[str, Any]:
    """A workflow layer (profile, stage config) over another: an empty mapping clears what it lands on."""
    return deep_merge(base, over, empty_clears=True)


_VAR = re.compile(r"\$\{([A-Za-z_][A-Za-z0-9_]*)\}")


def interpolate(node: Any, vars_: dict[str, Any], where: str = "") -> Any:
    if isinstance(node, dict):
        return {k: interpolate(v, vars_, f"{where}.{k}" if where else str(k)) for k, v in node.items()}
    if isinstance(node, list):
        return [interpolate(v, vars_, f"{where}.{i}") for i, v in enumerate(node)]
    if isinstance(node, str) and "${" in node:
        def lookup(name: str) -> Any:
            if name not in vars_:
                raise ConfigError(f"'{where}' uses ${{{name}}} but no var '{name}' is defined (add it under vars:)")
            return vars_[name]

        whole = _VAR.fullmatch(node)
        if whole:
            return lookup(whole.group(1))
        return _VAR.sub(lambda m: str(lookup(m.group(1))), node)
    return node


def resolve_document(doc: dict[str, Any], sets: list[str], source: str) -> dict[str, Any]:
    """Apply ``--set`` values, the selected profile and var interpolation to a raw workflow document."""
    try:
        doc = json.loads(json.dumps(doc))
    except (TypeError, ValueError) as err:  # a date or other non-JSON value; a YAML alias that contains itself
        raise ConfigError(f"{source}: a workflow holds plain values, lists and mappings only ({err})") from None
    for key in ("vars", "profiles"):
        if not isinstance(doc.get(key) or {}, dict):
            raise ConfigError(f"{source}: '{key}' must be a mapping, got {type(doc[key]).__name__}")
    cli_vars: dict[str, Any] = {}
    dotted: list[str] = []
    for item in sets:
        if "=" not in item:
            raise ConfigError(f"--set '{item}' is not of the form key=value")
        key = item.split("=", 1)[0].strip()
        if "." in key or (key in WorkflowSpec.model_fields and key != "vars"):
            dotted.append(item)
        else:
            cli_vars.update(apply_overrides({}, [item]))
    base_vars = dict(doc.get("vars") or {})
    profiles = doc.get("profiles") or {}
    scale = {**base_vars, **cli_vars}.get("scale")
    if "scale" in cli_vars and scale not in profiles and scale != base_vars.get("scale"):
        raise ConfigError(
            f"{source}: scale={scale!r} but the workflow has no such profile (has: {', '.join(profiles) or 'none'})"
        )
    if scale in profiles:
        prof = profiles[scale] or {}
        if not isinstance(prof, dict):
            raise ConfigError(f"{source}: profiles.{scale} must be a mapping")
        doc = merge_layer(doc, prof)
    doc["vars"] = {**(doc.get("vars") or {}), **cli_vars}
    if dotted:
        doc = apply_overrides(doc, dotted)
    body = {k: v for k, v in doc.items() if k != "profiles"}
    try:
        body = interpolate(body, doc["vars"])
    except ConfigError as err:  # name the file, as every other refusal of the document does
        raise ConfigError(f"{source}: {err}") from None
    body["profiles"] = profiles
    return body


def load_workflow(path: str | os.PathLike, sets: list[str] | None = None) -> Workflow:
    """Read, override, validate and order a workflow file (a local path or a URI, or a packaged workflow's name: see
    :mod:`booster.workflow.packaged`); compute every stage's output key."""
    path = resolve_workflow_file(path)
    sets = list(sets or [])
    raw = read_yaml(path)
    doc = resolve_document(raw, sets, str(path))
    spec = parse_config(WorkflowSpec, doc, str(path))
    import_stage_modules(spec.imports)
    if not spec.stages:
        raise ConfigError(f"{path}: the workflow has no stages")

    resolved: dict[str, ResolvedStage] = {}
    for sid, st in spec.stages.items():
        where = f"{path}: stages.{sid}"
        try:
            defn = get_stage(st.kind)
        except ConfigError as err:
            raise ConfigError(f"{where}: {err}") from None
        cfg_data = merge_layer(spec.defaults.get(st.kind, {}), st.config)
        cfg = parse_config(defn.config, cfg_data, f"{where}.config")
        for name, ref in st.inputs.items():
            if name not in defn.all_inputs:
                raise ConfigError(
                    f"{where}.inputs: '{name}' is not an input of stage kind '{st.kind}' "
                    f"(inputs: {', '.join(defn.all_inputs) or 'none'})"
                )
            for r in [ref] if isinstance(ref, str) else ref:
                if r not in spec.stages:
                    raise ConfigError(f"{where}.inputs.{name}: no stage '{r}' in the workflow")
                if r == sid:
                    raise ConfigError(f"{where}.inputs.{name}: a stage cannot consume its own output")
        missing = [n for n in defn.inputs if n not in st.inputs]
        if missing:
            raise ConfigError(f"{where}: stage kind '{st.kind}' needs input(s) {', '.join(missing)}")
        res = defn.resources
        if st.resources is not None:
            res = Resources(
                cpu=st.resources.cpu if st.resources.cpu is not None else res.cpu,
                gpu=st.resources.gpu if st.resources.gpu is not None else res.gpu,
                custom=st.resources.custom if st.resources.custom is not None else res.custom,
                env=st.resources.env if st.resources.env is not None else res.env,
            )
        resolved[sid] = ResolvedStage(sid, st.kind, defn, cfg, dict(st.inputs), res, dict(st.tags))

    order = topological_order({sid: s.deps for sid, s in resolved.items()}, str(path))
    stages = {sid: resolved[sid] for sid in order}
    for s in stages.values():
        try:
            s.effective = s.defn.effective_config(s.config, s.input_ids, {d: stages[d].kind for d in s.deps})
        except ConfigError as err:
            raise ConfigError(f"{path}: stages.{s.id}: {err}") from None
        try:
            s.key_parts = key_parts(s, stages)
            s.key = hash_key(s.key_parts)
        except ValueError as err:  # canonical JSON has no NaN or infinity (e.g. 1e400 in a YAML file)
            raise ConfigError(f"{path}: stages.{s.id}: cannot compute the stage's key ({err}); "
                              "NaN and infinity are not allowed in a config") from None
    return Workflow(path=path, spec=spec, stages=stages, sets=sets)


def topological_order(deps: dict[str, list[str]], source: str = "<workflow>") -> list[str]:
    """Kahn's algorithm, ties broken by declaration order. A cycle raises ConfigError naming it."""
    remaining = {k: list(v) for k, v in deps.items()}
    order: list[str] = []
    done: set[str] = set()
    while remaining:
        ready = [k for k, v in remaining.items() if all(d in done for d in v)]
        if not ready:
            raise ConfigError(f"{source}: the stages {', '.join(sorted(remaining))} form a cycle through their inputs")
        for k in ready:
            order.append(k)
            done.add(k)
            del remaining[k]
    return order


def key_parts(s: ResolvedStage, stages: dict[str, ResolvedStage]) -> dict[str, Any]:
    """What a stage's output depends on: its kind, code version, the result-relevant part of its effective
    config (execution-only fields left out, see ``Config.EXECUTION_FIELDS``) and its inputs' keys."""
    def k(ref: str | list[str]) -> str | list[str]:
        return stages[ref].key if isinstance(ref, str) else [stages[r].key for r in ref]

    eff = s.effective if s.effective is not None else s.config
    return {
        "kind": s.kind,
        "code_version": s.defn.code_version(),
        "config_hash": eff.result_hash(),
        "config": eff.result_dump(),
        "inputs": {name: k(ref) for name, ref in sorted(s.inputs.items())},
    }


def hash_key(parts: dict[str, Any], length: int = 16) -> str:
    """Output key: sha256 over kind, code version, config hash and input keys (not the config dump,
    which the config hash already covers)."""
    return digest_json({k: parts[k] for k in ("kind", "code_version", "config_hash", "inputs")}, length)
