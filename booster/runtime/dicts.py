"""Nested-dict helpers with one meaning each, for configs and tracking parameters."""

from __future__ import annotations

import copy
from typing import Any


def deep_merge(base: dict[str, Any], over: dict[str, Any], *, empty_clears: bool = False) -> dict[str, Any]:
    """``over`` merged into a deep copy of ``base``, key by key: where both hold a mapping the two are merged,
    otherwise ``over``'s value wins. An empty mapping in ``over`` merges as nothing, or with
    ``empty_clears=True`` replaces what it lands on (a workflow profile's ``custom: {}`` clears resources).
    Neither input is modified."""
    out = copy.deepcopy(base)
    for k, v in over.items():
        if isinstance(v, dict) and isinstance(out.get(k), dict) and (v or not empty_clears):
            out[k] = deep_merge(out[k], v, empty_clears=empty_clears)
        else:
            out[k] = copy.deepcopy(v)
    return out


def flatten(d: dict[str, Any], prefix: str = "") -> dict[str, Any]:
    """``{"a": {"b": 1, "c": {}}}`` -> ``{"a.b": 1, "a.c": {}}``: dotted keys for every leaf (an empty
    mapping is a leaf), values unchanged; ``prefix`` is put in front of every key (``"protocol."``)."""
    out: dict[str, Any] = {}
    for k, v in d.items():
        key = f"{prefix}{k}"
        if isinstance(v, dict) and v:
            out.update(flatten(v, key + "."))
        else:
            out[key] = v
    return out
