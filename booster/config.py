"""Typed configuration: the base class every stage config derives from, YAML loading, stable hashing.

Each stage keeps its own config model next to its code (``booster/<stage>/config.py``) and derives
from :class:`Config`. Every config

* forbids unknown fields (``extra="forbid"``),
* loads from YAML with :func:`load_config`, where a validation error names the file, the field path
  and what was expected,
* has a content hash (:meth:`Config.config_hash`) that is the same across processes and machines and
  does not depend on key order or on whether a default was spelled out or omitted,
* names the fields that only say how the work runs (worker counts, batch sizes of a pool, logging) in
  ``EXECUTION_FIELDS``; :meth:`Config.result_dump` and :meth:`Config.result_hash` leave them out, at every
  level of nesting, so a cache key built from them survives a cluster resize.
"""

from __future__ import annotations

import json
import os
from typing import Any, ClassVar, Mapping, TypeVar

import yaml
from pydantic import BaseModel, ConfigDict, ValidationError

from booster import storage, strict_yaml
from booster.errors import ConfigError
from booster.runtime.digest import canonical_json, digest_json

C = TypeVar("C", bound="Config")


class Config(BaseModel):
    """Base for all BooSTer configs."""

    model_config = ConfigDict(extra="forbid", validate_assignment=True)

    #: fields of this class that say how the work runs, not what it computes (excluded from result_dump)
    EXECUTION_FIELDS: ClassVar[tuple[str, ...]] = ()

    def canonical_json(self) -> str:
        """All fields (defaults included), keys sorted, no whitespace: the thing that is hashed."""
        return canonical_json(self.model_dump(mode="json"))

    def config_hash(self, length: int = 16) -> str:
        """sha256 over the class name and :meth:`canonical_json`; ``length`` hex digits."""
        return digest_json(self.model_dump(mode="json"), length, salt=type(self).__name__)

    def result_dump(self) -> dict[str, Any]:
        """:meth:`model_dump` (JSON mode) without the ``EXECUTION_FIELDS`` of this config and of every
        config nested in it (directly, or in a list or dict): the settings that decide the results."""
        out = self.model_dump(mode="json")
        for name in type(self).model_fields:
            if name in type(self).EXECUTION_FIELDS:
                out.pop(name, None)
            else:
                out[name] = _result_value(getattr(self, name), out[name])
        return out

    def result_hash(self, length: int = 16) -> str:
        """sha256 over the class name and :meth:`result_dump`: equal for configs that differ only in how
        the work runs."""
        return digest_json(self.result_dump(), length, salt=f"{type(self).__name__}-result")

    def execution_paths(self, prefix: str = "") -> list[str]:
        """Dotted paths of every execution-only field, nested configs included (what a plan reports as
        left out of the cache key)."""
        paths: list[str] = []
        for name in type(self).model_fields:
            path = f"{prefix}{name}"
            if name in type(self).EXECUTION_FIELDS:
                paths.append(path)
            elif isinstance(getattr(self, name), Config):
                paths.extend(getattr(self, name).execution_paths(f"{path}."))
        return paths

    def to_yaml(self, path: str | os.PathLike) -> None:
        """Write the config as YAML to ``path`` (a local path or a URI), whole or not at all."""
        storage.write_text(os.fspath(path), yaml.safe_dump(self.model_dump(mode="json"), sort_keys=True))


def _result_value(value: Any, dumped: Any) -> Any:
    """The result-relevant dump of one field value (nested configs lose their execution fields)."""
    if isinstance(value, Config):
        return value.result_dump()
    if isinstance(value, (list, tuple)) and any(isinstance(v, Config) for v in value):
        return [_result_value(v, d) for v, d in zip(value, dumped)]
    if isinstance(value, dict) and any(isinstance(v, Config) for v in value.values()):
        return {k: _result_value(v, dumped[k]) for k, v in value.items()}
    return dumped


def format_validation_error(err: ValidationError, source: str) -> str:
    """One line per problem: ``<source>: field 'a.b.0': <what was expected> (got <input>)``."""
    lines = []
    for e in err.errors():
        loc = ".".join(str(p) for p in e["loc"]) or "<root>"
        got = e.get("input")
        got_s = repr(got)
        if len(got_s) > 60:
            got_s = got_s[:57] + "..."
        if e["type"] == "extra_forbidden":
            lines.append(f"{source}: unknown field '{loc}' (not a setting of this config; check the spelling)")
        elif e["type"] == "missing":
            lines.append(f"{source}: field '{loc}' is required but missing")
        else:
            lines.append(f"{source}: field '{loc}': {e['msg']} (got {got_s})")
    return "\n".join(lines)


def parse_config(cls: type[C], data: dict[str, Any] | None, source: str = "<config>") -> C:
    """Validate a dict into ``cls``; a failure raises :class:`ConfigError` naming ``source`` and fields."""
    try:
        return cls.model_validate(data or {})
    except ValidationError as err:
        raise ConfigError(format_validation_error(err, source)) from None


def read_yaml(path: str | os.PathLike) -> dict[str, Any]:
    """The mapping in the YAML file at ``path`` (a local path or a URI, :mod:`booster.storage`); {} for an empty
    file. ConfigError naming the file when it is missing, not UTF-8, not YAML or not a mapping."""
    p = os.fspath(path)
    if not p or not storage.exists(p) or storage.is_dir(p):
        raise ConfigError(f"config file not found: {p} (pass the path of a YAML file)")
    try:
        data = strict_yaml.load(storage.read_bytes(p).decode("utf-8"))
    except UnicodeDecodeError as err:
        raise ConfigError(f"{p}: not a UTF-8 text file (byte {err.start}: {err.reason})") from None
    # ValueError: a scalar PyYAML cannot construct (an integer of thousands of digits, a date like 2001-13-45)
    except (yaml.YAMLError, ValueError) as err:
        raise ConfigError(f"{p}: not valid YAML: {' '.join(str(err).split())}") from None
    if data is None:
        return {}
    if not isinstance(data, dict):
        raise ConfigError(f"{p}: expected a mapping of settings at the top level, got {type(data).__name__}")
    return data


def load_config(cls: type[C], path: str | os.PathLike | None, overrides: list[str] | None = None) -> C:
    """Load ``cls`` from a YAML file (or defaults if ``path`` is None), apply ``key.sub=value`` overrides."""
    data = read_yaml(path) if path is not None else {}
    if overrides:
        data = apply_overrides(data, overrides)
    return parse_config(cls, data, str(path) if path is not None else "<defaults>")


def apply_overrides(data: dict[str, Any], overrides: list[str],
                    shorthands: Mapping[str, str] | None = None) -> dict[str, Any]:
    """Apply ``a.b.c=value`` strings to a nested dict (values parsed as YAML scalars/lists); a new dict.

    Every sequence means what it reads, in any order, or is refused:

    1. ``a.b=v`` descends through mappings, creating missing ones (and ones that are null).
    2. Descending into a value that is not a mapping (``a=x`` then ``a.b=v``, or ``a: x`` in the file) would
       drop that value: refused with a ConfigError naming both — unless ``a`` has a shorthand, a field that a
       bare string stands for (``shorthands={"inpaint": "method"}``: ``inpaint: telea`` is
       ``inpaint: {method: telea}``); then the string is spelled out and ``b`` lands beside it.
    3. A string for a key with a shorthand whose value is a mapping sets the shorthand's field and keeps the
       rest (``inpaint=telea`` over ``inpaint: {method: sd, radius: 5}`` gives ``{method: telea, radius: 5}``).
    4. Setting ``a=x`` (a value or a mapping) where an earlier override of this sequence set something inside
       ``a`` would discard it: refused.
    5. Otherwise a later override of the same key wins (``a=1 a=2`` gives 2).

    ``shorthands`` maps a key's last name to the field a bare string stands for.
    """
    shorthands = dict(shorthands or {})
    out = json.loads(json.dumps(data))  # deep copy of plain data
    set_by: dict[tuple[str, ...], str] = {}  # path -> the override that set it
    for item in overrides:
        if "=" not in item:
            raise ConfigError(f"override '{item}' is not of the form key.path=value")
        key, raw = item.split("=", 1)
        value = yaml.safe_load(raw) if raw != "" else ""
        parts = tuple(p.strip() for p in key.strip().split("."))
        if any(not p for p in parts):
            raise ConfigError(f"override '{item}': empty key name in '{key}'")
        node = out
        for depth, part in enumerate(parts[:-1]):
            nxt = node.get(part)
            if nxt is None:
                nxt = {}
            elif not isinstance(nxt, dict):
                if isinstance(nxt, str) and part in shorthands:
                    nxt = {shorthands[part]: nxt}
                else:
                    origin = set_by.get(parts[:depth + 1])
                    where = f"--set {origin}" if origin else "the config"
                    raise ConfigError(f"override '{item}': {'.'.join(parts[:depth + 1])} is {nxt!r} (from {where}), "
                                      f"not a mapping, so '{key}' cannot be set inside it")
            node[part] = nxt
            node = nxt
        last = parts[-1]
        if isinstance(value, str) and last in shorthands and isinstance(node.get(last), dict):
            node[last][shorthands[last]] = value  # the shorthand's field; the mapping's other fields stay
            set_by[parts + (shorthands[last],)] = item
            continue
        inner = [o for p, o in set_by.items() if len(p) > len(parts) and p[:len(parts)] == parts]
        if inner:
            raise ConfigError(f"override '{item}' would discard the earlier --set {inner[0]}: "
                              f"set the fields of '{key}' one by one instead (e.g. {key}.NAME=value)")
        node[last] = value
        for p in [p for p in set_by if len(p) > len(parts) and p[:len(parts)] == parts]:
            del set_by[p]
        set_by[parts] = item
    return out
