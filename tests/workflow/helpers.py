"""Toy workflow documents written to a temp dir (outputs under it too)."""

from __future__ import annotations

from pathlib import Path

import yaml


def toy_doc(out: Path, **over) -> dict:
    doc = {
        "name": "toy",
        "experiment": "toy-exp",
        "output_dir": str(out / "outputs"),
        "vars": {"scale": "paper"},
        "defaults": {"toy_numbers": {"count": 5}},
        "profiles": {"tiny": {"defaults": {"toy_numbers": {"count": 3}}}},
        "stages": {
            "a": {"kind": "toy_numbers", "config": {"start": 0}},
            "b": {"kind": "toy_numbers", "config": {"start": 100}},
            "total": {"kind": "toy_sum", "inputs": {"values": ["a", "b"]}, "config": {"scale": 2.0}},
            "only_a": {"kind": "toy_sum", "inputs": {"values": "a"}},
        },
    }
    for k, v in over.items():
        doc[k] = v
    return doc


def write_doc(out: Path, doc: dict, name: str = "wf.yaml") -> Path:
    p = out / name
    p.write_text(yaml.safe_dump(doc, sort_keys=False))
    return p
