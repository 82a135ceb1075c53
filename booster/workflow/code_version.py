"""The code version of a stage: a digest of every booster module its function can run, comments aside.

A stage's cached output is only as good as the code that made it, so the output key carries a digest of

    code(stage) = { m : normalised_source(m)  for m in imports*(module of the stage function) }

where ``imports*`` is the transitive closure of the booster modules a module imports, found by reading
the source (nothing is imported to compute it).

Exact rules used here:

1. Every ``import booster.x`` and ``from booster.x import y`` counts, at any depth of the module (imports
   inside functions included, since a stage runs them); relative imports are resolved against the module's
   package. ``from booster.x import y`` adds ``booster.x.y`` too when that is a module. Imports under
   ``if TYPE_CHECKING:`` do not run and do not count.
2. Importing ``booster.a.b`` runs ``booster/__init__.py`` and ``booster/a/__init__.py``: they count.
3. In a package's ``__init__.py`` a string literal that names a booster module (a lazy export table such
   as ``{"evaluate_model": "booster.evaluate.runner"}``) counts as an import of it.
4. A module is hashed as its AST without docstrings and without positions (``ast.dump``), so editing a
   comment, a docstring or the layout changes nothing, while any change to the code does.
5. The version is ``sha256`` over the sorted ``{module name: digest of its normalised source}``.
"""

from __future__ import annotations

import ast
import importlib.util
from pathlib import Path

from booster.runtime.digest import digest_bytes, digest_json

PACKAGE = "booster"

#: (path, mtime_ns, size) -> (normalised digest, imported module names); sources do not change under a run
_CACHE: dict[tuple[str, int, int], tuple[str, frozenset[str]]] = {}


def package_root() -> Path:
    """The directory that holds the ``booster`` package (the one being run)."""
    return Path(__file__).resolve().parents[2]


def module_file(name: str, root: Path) -> Path | None:
    """The source file of module ``name`` under ``root`` (a package's ``__init__.py``), or None."""
    base = root.joinpath(*name.split("."))
    if (base / "__init__.py").is_file():
        return base / "__init__.py"
    if base.with_suffix(".py").is_file():
        return base.with_suffix(".py")
    return None


def _is_ours(name: str) -> bool:
    return name == PACKAGE or name.startswith(PACKAGE + ".")


def _type_checking_blocks(tree: ast.AST) -> set[int]:
    """ids of the nodes inside ``if TYPE_CHECKING:`` bodies (rule 1)."""
    skipped: set[int] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.If):
            test = node.test
            name = test.id if isinstance(test, ast.Name) else test.attr if isinstance(test, ast.Attribute) else ""
            if name == "TYPE_CHECKING":
                for child in node.body:
                    skipped.update(id(n) for n in ast.walk(child))
    return skipped


def imported_names(tree: ast.AST, module: str, is_package: bool) -> set[str]:
    """Candidate booster module names imported by the module ``module`` (rules 1 and 3); names that are
    not modules (``from booster.x import some_function``) are filtered out by the caller."""
    package = module if is_package else module.rpartition(".")[0]
    skipped = _type_checking_blocks(tree)
    names: set[str] = set()
    for node in ast.walk(tree):
        if id(node) in skipped:
            continue
        if isinstance(node, ast.Import):
            names.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                anchor = package.split(".")[: len(package.split(".")) - (node.level - 1)]
                base = ".".join(anchor + ([node.module] if node.module else []))
            else:
                base = node.module or ""
            names.add(base)
            names.update(f"{base}.{a.name}" for a in node.names if a.name != "*")
        elif is_package and isinstance(node, ast.Constant) and isinstance(node.value, str):
            if _is_ours(node.value) and node.value.replace(".", "").replace("_", "").isalnum():
                names.add(node.value)
    return {n for n in names if _is_ours(n)}


def strip_docstrings(tree: ast.AST) -> ast.AST:
    """Remove the docstring of the module and of every class and function (rule 4), in place."""
    for node in ast.walk(tree):
        if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef)):
            body = node.body
            if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant) \
                    and isinstance(body[0].value.value, str):
                node.body = body[1:] or [ast.Pass()]
    return tree


def _read(path: Path, module: str) -> tuple[str, frozenset[str]]:
    st = path.stat()
    ck = (str(path), st.st_mtime_ns, st.st_size)
    if ck not in _CACHE:
        tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
        names = frozenset(imported_names(tree, module, path.name == "__init__.py"))
        normalised = ast.dump(strip_docstrings(tree), annotate_fields=False, include_attributes=False)
        _CACHE[ck] = (digest_bytes(normalised.encode(), 16), names)
    return _CACHE[ck]


def _entry_file(module: str, root: Path) -> Path:
    """The file of a root module: under ``root`` for booster modules, else wherever Python finds it (a
    workflow's own stage module)."""
    path = module_file(module, root) if _is_ours(module) else None
    if path is None:
        spec = importlib.util.find_spec(module)
        if spec is None or not spec.origin or not spec.origin.endswith(".py"):
            raise ValueError(f"cannot find the source of module '{module}' for its code version")
        path = Path(spec.origin)
    return path


def module_closure(modules: list[str] | tuple[str, ...], root: Path | None = None) -> dict[str, Path]:
    """Every module reached from ``modules`` through booster imports (rules 1-3): name -> source file."""
    root = Path(root) if root is not None else package_root()
    found: dict[str, Path] = {}
    todo = [(m, _entry_file(m, root)) for m in modules]
    while todo:
        name, path = todo.pop()
        if name in found:
            continue
        found[name] = path
        _, names = _read(path, name)
        parents = {".".join(name.split(".")[:i]) for i in range(1, name.count(".") + 1)} if _is_ours(name) else set()
        for dep in sorted(names | parents):
            if dep not in found:
                dep_path = module_file(dep, root)
                if dep_path is not None:
                    todo.append((dep, dep_path))
    return found


def code_digest(modules: list[str] | tuple[str, ...], root: Path | None = None, length: int = 12) -> str:
    """The code version of ``modules`` and everything they import from booster (rule 5)."""
    files = module_closure(modules, root)
    return digest_json({name: _read(path, name)[0] for name, path in files.items()}, length)
