"""The type stubs (.pyi) describe everything bound: a name added to the extension
without regenerating them (python/generate_stubs.py) fails here."""

import ast
import pathlib

import cavoid
import cavoid._cavoid as ext

STUBS = pathlib.Path(cavoid.__file__).resolve().parent


def stub_names(path):
    tree = ast.parse(path.read_text())
    names = set()
    for node in tree.body:
        if isinstance(node, (ast.ClassDef, ast.FunctionDef)):
            names.add(node.name)
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            names.add(node.target.id)
        elif isinstance(node, ast.ImportFrom):
            names.update(a.asname or a.name for a in node.names)
    return names


def public(module):
    return {n for n in dir(module) if not n.startswith("_")}


def test_stubs_cover_the_extension():
    names = stub_names(STUBS / "_cavoid.pyi")
    missing = public(ext) - names
    assert not missing, f"not in _cavoid.pyi: {sorted(missing)}"
    for sub in ("constants", "wang_schaub"):
        missing = public(getattr(ext, sub)) - stub_names(STUBS / f"{sub}.pyi")
        assert not missing, f"not in {sub}.pyi: {sorted(missing)}"


def test_stub_members_of_classes():
    tree = ast.parse((STUBS / "_cavoid.pyi").read_text())
    classes = {n.name: n for n in tree.body if isinstance(n, ast.ClassDef)}
    for name, node in classes.items():
        members = {m.name for m in node.body if isinstance(m, (ast.FunctionDef, ast.ClassDef))}
        members |= {m.target.id for m in node.body if isinstance(m, ast.AnnAssign) and isinstance(m.target, ast.Name)}
        bound = {m for m in vars(getattr(ext, name)) if not m.startswith("_")}
        assert bound <= members, f"{name}: {sorted(bound - members)} not in the stub"


def test_package_ships_py_typed():
    assert (STUBS / "py.typed").exists()
