"""The type stubs (python/sandpile/__init__.pyi) name what the module has: every public name,
each class's members, and the keyword parameters of the functions written in Python, with
nothing the module does not have."""

import ast
import inspect
import os

import sandpile

# The special methods a stub declares where the module has them (the rest are object's own).
SPECIAL = {"__init__", "__len__", "__iter__", "__next__", "__getitem__", "__contains__",
           "__array__"}


def stub_tree():
    path = os.path.join(os.path.dirname(sandpile.__file__), "__init__.pyi")
    with open(path) as f:
        return ast.parse(f.read(), path)


def top_level(tree):
    names = {}
    for node in tree.body:
        if isinstance(node, (ast.ClassDef, ast.FunctionDef)):
            names[node.name] = node
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            names[node.target.id] = node
    return names


def test_the_stubs_name_every_public_name_and_no_other():
    stub = {n for n in top_level(stub_tree()) if not n.startswith("_") or n == "__version__"}
    assert set(sandpile.__all__) <= stub | {"__all__"}
    assert stub - {"__all__"} <= set(sandpile.__all__), stub - set(sandpile.__all__)
    assert os.path.exists(os.path.join(os.path.dirname(sandpile.__file__), "py.typed"))


def test_each_class_has_the_members_its_stub_declares():
    for name, node in top_level(stub_tree()).items():
        if not isinstance(node, ast.ClassDef):
            continue
        cls = getattr(sandpile, name)
        declared = {n.name for n in node.body if isinstance(n, ast.FunctionDef)}
        declared.discard("__init__")  # the exceptions and the classes made by the module only
        public = {a for c in cls.__mro__ if c.__module__.startswith("sandpile")
                  for a in vars(c) if not a.startswith("_") or a in SPECIAL}
        public.discard("__init__")
        if issubclass(cls, Exception):
            assert declared == set(), name
            continue
        assert declared == public, f"{name}: stub only {declared - public}, " \
                                   f"module only {public - declared}"


def test_the_functions_take_the_parameters_of_their_stubs():
    nodes = top_level(stub_tree())
    for name in ("read_series", "write_series", "spectrum", "switching", "avalanches",
                 "analyze"):
        node = nodes[name]
        stub = [a.arg for a in node.args.args + node.args.kwonlyargs]
        if node.args.kwarg:
            stub.append("**" + node.args.kwarg.arg)
        real = [("**" if p.kind == p.VAR_KEYWORD else "") + p.name
                for p in inspect.signature(getattr(sandpile, name)).parameters.values()]
        assert stub == real, name
    # the DumpReader's constructor (a class of __init__.py)
    init = next(n for n in nodes["DumpReader"].body if getattr(n, "name", "") == "__init__")
    assert [a.arg for a in init.args.args] == \
        list(inspect.signature(sandpile.DumpReader.__init__).parameters)
