"""The workflow files shipped with the package, found through importlib.resources so they work from a wheel,
an image or any working directory. In the checkout they are the top-level ``workflows/*.yaml`` (one copy); the
build maps that folder to the data package ``booster.workflows`` (setup.py), which is where a wheel has them.

A workflow argument is either a path to a YAML file or the name of a packaged workflow: ``demo``,
``demo.yaml`` or ``workflows/demo.yaml`` (the checkout-relative form older commands used) all name
the packaged ``demo.yaml`` when no such file exists where the argument points.
"""

from __future__ import annotations

import os
from importlib import resources

from booster import storage
from booster.errors import ConfigError

PACKAGE = "booster.workflows"
FOLDER = "workflows"  # the checkout-relative folder an argument may name


def packaged_workflows() -> dict[str, str]:
    """name (file stem) -> path of every workflow shipped with the package."""
    root = resources.files(PACKAGE)
    return {p.name.removesuffix(".yaml"): str(p) for p in root.iterdir() if p.name.endswith(".yaml")}


def resolve_workflow_file(arg: str | os.PathLike) -> str:
    """The file ``arg`` names: an existing file (a local path or a URI, :mod:`booster.storage`), else a packaged
    workflow by name (see module doc).

    Raises ConfigError naming the argument and the packaged names when neither exists."""
    loc = os.fspath(arg)
    if loc and storage.exists(loc) and not storage.is_dir(loc):
        return loc
    shipped = packaged_workflows()
    parts = [p for p in loc.split("/") if p not in ("", ".")]
    bare = not storage.is_remote(loc) and not loc.startswith("/") and (
        len(parts) == 1 or (len(parts) == 2 and parts[0] == FOLDER))
    name = parts[-1].removesuffix(".yaml") if parts else ""
    if bare and name in shipped:
        return shipped[name]
    raise ConfigError(f"workflow file not found: {arg} (pass a YAML path or a packaged workflow: "
                      f"{', '.join(sorted(shipped))})")
