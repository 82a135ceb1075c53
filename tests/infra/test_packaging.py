"""Packaging: dependencies declared where the code needs them, the tested set inside the bounds, the
workflows shipped as package data (a wheel built from the tree runs `booster demo` from any directory)."""

from __future__ import annotations

import ast
import os
import subprocess
import sys
import tomllib
import zipfile
from importlib.metadata import PackageNotFoundError, packages_distributions, version
from pathlib import Path

import pytest
from packaging.requirements import Requirement
from packaging.utils import canonicalize_name

from tests.demo.checks import assert_demo_ran_and_reported, assert_rerun_was_cached

ROOT = Path(__file__).resolve().parents[2]
PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]


def _reqs(lines: list[str]) -> dict[str, Requirement]:
    return {Requirement(r).name.lower(): Requirement(r) for r in lines}


CORE = _reqs(PYPROJECT["dependencies"])
EXTRAS = {k: _reqs(v) for k, v in PYPROJECT["optional-dependencies"].items()}


def _module_level_imports(path: Path) -> set[str]:
    """Top-level package names imported at module level (not inside functions) by one source file."""
    tree = ast.parse(path.read_text())
    names: set[str] = set()
    for node in tree.body:
        stmts = [node]
        if isinstance(node, ast.If | ast.Try):
            stmts = list(ast.walk(node))
        for st in stmts:
            if isinstance(st, ast.Import):
                names |= {a.name.split(".")[0] for a in st.names}
            elif isinstance(st, ast.ImportFrom) and st.level == 0 and st.module:
                names.add(st.module.split(".")[0])
    return names


def test_module_level_imports_are_core_dependencies():
    """What `import booster.<anything>` pulls in must install with plain `pip install booster`; optional
    packages (numba, diffusers, the server's clients) are imported inside the functions that use them."""
    dists = packages_distributions()
    stdlib = set(sys.stdlib_module_names)
    missing = {}
    for f in (ROOT / "booster").rglob("*.py"):
        for mod in _module_level_imports(f) - stdlib - {"booster", "__future__"}:
            owners = {canonicalize_name(d) for d in dists.get(mod, [mod])}
            # ray[...] pulls its own deps (e.g. packaging); accept a module of a dependency's dependency only if named
            if not owners & {canonicalize_name(n) for n in CORE}:
                missing.setdefault(mod, []).append(str(f.relative_to(ROOT)))
    assert not missing, f"imported at module level but not a core dependency: {missing}"


def test_optional_packages_live_in_extras_and_the_fallback_covers_numba():
    assert "numba" not in CORE and "numba" in EXTRAS["fast"]
    assert "diffusers" not in CORE and "diffusers" in EXTRAS["sd"]
    assert "scipy" in CORE and "scipy" not in EXTRAS["test"]  # the MfS sharpening needs it, not only the tests
    assert {"mlflow", "psycopg2-binary", "boto3"} <= set(EXTRAS["server"])
    assert "auth" in EXTRAS["server"]["mlflow"].extras
    code = ("import sys; sys.modules['numba'] = None\n"
            "import numpy as np\n"
            "from booster.generate import warp_kernel\n"
            "from booster.generate.warp import forward_warp\n"
            "img = np.arange(2 * 8 * 3, dtype=np.uint8).reshape(2, 8, 3)\n"
            "res = forward_warp(img, np.zeros((2, 8), np.float32))\n"
            "assert not warp_kernel.available()\n"
            "assert (res.right == img).all() and not res.holes.any(), 'zero disparity is the identity'\n")
    run = subprocess.run([sys.executable, "-c", code], env={**os.environ, "PYTHONPATH": str(ROOT)},
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr[-2000:]


def test_tested_versions_are_installed_and_inside_the_bounds():
    pins = [Requirement(line) for line in (ROOT / "constraints" / "tested.txt").read_text().splitlines()
            if line.strip() and not line.startswith("#")]
    bounds = {**{n: r for e in EXTRAS.values() for n, r in e.items()}, **CORE}
    for pin in pins:
        (spec,) = pin.specifier
        assert spec.operator == "==", pin
        try:
            installed = version(pin.name).split("+")[0]
        except PackageNotFoundError:
            pytest.fail(f"{pin.name} is pinned in constraints/tested.txt but not installed in the test env")
        assert installed == spec.version, f"{pin.name}: tested.txt says {spec.version}, installed {installed}"
        if pin.name.lower() in bounds:
            assert bounds[pin.name.lower()].specifier.contains(spec.version), (pin, bounds[pin.name.lower()])
    assert set(CORE) <= {p.name.lower() for p in pins}, "every core dependency has a tested version"


def _build_wheel(out: Path) -> Path:
    run = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-w", str(out),
                          str(ROOT)], capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stdout[-2000:] + run.stderr[-2000:]
    (wheel,) = out.glob("booster-*.whl")
    return wheel


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> Path:
    return _build_wheel(tmp_path_factory.mktemp("wheel"))


def test_the_wheel_ships_every_workflow(wheel):
    names = set(zipfile.ZipFile(wheel).namelist())
    shipped = {n.rsplit("/", 1)[1] for n in names if n.startswith("booster/workflows/") and n.endswith(".yaml")}
    in_tree = {p.name for p in (ROOT / "workflows").glob("*.yaml")}
    assert shipped == in_tree and "demo.yaml" in shipped
    assert not (ROOT / "booster" / "workflows").exists()  # one copy: the top-level folder is what ships
    assert "booster/workflow/published/booster_ijcai25.csv" in names  # the paper's figures for booster compare


@pytest.mark.slow
@pytest.mark.timeout(900)
def test_pip_install_then_demo_quick_from_another_directory(wheel, tmp_path):
    """The README's first command as a user runs it: a fresh venv holding only the wheel (its dependencies are
    reached through a path entry to this environment's site-packages, so nothing is downloaded), then
    `booster demo --quick` in an empty directory with no PYTHONPATH, on its own local Ray and a SQLite MLflow
    store under that directory. The packaged workflow is found, every stage runs, the printed table is the
    evaluations' own output (tests/demo/checks.py), and a rerun is served from the cache."""
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True, timeout=120)
    vpy = venv / "bin" / "python"
    site = subprocess.run([str(vpy), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                          capture_output=True, text=True, check=True).stdout.strip()
    env = {k: v for k, v in os.environ.items()
           if k not in ("PYTHONPATH", "MLFLOW_TRACKING_URI") and not k.startswith("RAY_")}
    inst = subprocess.run([sys.executable, "-m", "pip", "--python", str(vpy), "install", "--no-deps", str(wheel)],
                          capture_output=True, text=True, timeout=300, env=env)
    assert inst.returncode == 0, inst.stdout[-2000:] + inst.stderr[-2000:]
    # then (not before: pip would see this env's editable booster) a plain path line to the dependencies;
    # the shared env's own .pth files (its editable booster) are not processed, and the venv comes first
    deps = [p for p in sys.path if p.endswith("site-packages")]  # this env's, and its base's when it inherits
    Path(site, "zz_shared_deps.pth").write_text("".join(p + "\n" for p in deps))
    work = tmp_path / "elsewhere"
    work.mkdir()
    env.update(MLFLOW_DISABLE_TELEMETRY="true", RAY_USAGE_STATS_ENABLED="0", HOME=str(tmp_path / "home"),
               PYTHONUNBUFFERED="1")
    where = subprocess.run([str(vpy), "-c", "import booster; print(booster.__file__)"], cwd=work, env=env,
                           capture_output=True, text=True, timeout=60)
    assert where.stdout.startswith(site), where.stdout + where.stderr  # the installed copy, not a checkout
    demo = [str(venv / "bin" / "booster"), "demo", "--quick"]
    first = subprocess.run(demo, cwd=work, env=env, capture_output=True, text=True, timeout=600)
    out = first.stdout + first.stderr
    assert first.returncode == 0, first.stdout[-4000:] + first.stderr[-3000:]
    assert "booster/workflows/demo.yaml" in first.stdout
    assert_demo_ran_and_reported(out, work)
    again = subprocess.run(demo, cwd=work, env=env, capture_output=True, text=True, timeout=240)
    assert again.returncode == 0, (again.stdout + again.stderr)[-4000:]
    assert_rerun_was_cached(again.stdout)
