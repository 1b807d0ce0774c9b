"""The type stubs (__init__.pyi, with py.typed: PEP 561) say what the
package does: every public name of the package is in them, and every
function's and method's parameters there are the runtime's, by name, kind
and whether they have a default."""

import ast
import inspect
import os

import jamscope

STUB = os.path.join(os.path.dirname(jamscope.__file__), "__init__.pyi")


def stub_functions():
    tree = ast.parse(open(STUB).read())
    out = {}
    for node in tree.body:
        if isinstance(node, ast.FunctionDef):
            out[node.name] = node
        if isinstance(node, ast.ClassDef):
            for sub in node.body:
                if isinstance(sub, ast.FunctionDef):
                    out[f"{node.name}.{sub.name}"] = sub
    return out


def shape(fn):
    """(name, kind, has a default) of each parameter, self left out."""
    a = fn.args
    pos = a.posonlyargs + a.args
    pos_defaults = [False] * (len(pos) - len(a.defaults)) + [True] * len(a.defaults)
    out = [(p.arg, "positional", d) for p, d in zip(pos, pos_defaults) if p.arg != "self"]
    out += [(p.arg, "keyword", d is not None) for p, d in zip(a.kwonlyargs, a.kw_defaults)]
    if a.kwarg:
        out.append((a.kwarg.arg, "kwargs", False))
    return out


def runtime_shape(f):
    out = []
    for p in inspect.signature(f).parameters.values():
        if p.name == "self":
            continue
        kind = {p.KEYWORD_ONLY: "keyword", p.VAR_KEYWORD: "kwargs"}.get(p.kind, "positional")
        out.append((p.name, kind, p.default is not p.empty and kind != "kwargs"))
    return out


def test_stubs_ship_with_the_package():
    assert os.path.exists(STUB)
    assert os.path.exists(os.path.join(os.path.dirname(STUB), "py.typed"))


def test_every_public_name_is_stubbed():
    names = {n.split(".")[0] for n in stub_functions()}
    text = open(STUB).read()
    for name in jamscope.__all__:
        assert name in names or f"{name}:" in text, name


def test_signatures_are_the_runtimes():
    for name, fn in stub_functions().items():
        if name in ("Sim.state", "Sim.speeds") or name.endswith(("__reduce__", "_repr_png_")):
            continue
        owner, _, attr = name.rpartition(".")
        target = getattr(getattr(jamscope, owner), attr) if owner else getattr(jamscope, attr)
        if name == "Sim.__init__":
            target = jamscope.Sim
        assert shape(fn) == runtime_shape(target), name
