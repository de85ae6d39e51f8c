"""Docstrings on every public name, and type stubs that cover them."""

import ast
import inspect
import os

import pytest

import steady
from steady import control, otg

PACKAGE = os.path.dirname(steady.__file__)


def public_members(module):
    for name in module.__all__:
        obj = getattr(module, name)
        yield f"{module.__name__}.{name}", obj
        if inspect.isclass(obj) and not hasattr(obj, "__members__"):
            for attr, value in vars(obj).items():
                if not attr.startswith("_"):
                    yield f"{module.__name__}.{name}.{attr}", value


def has_doc(obj):
    if isinstance(obj, property):
        return bool((obj.__doc__ or "").strip())
    doc = (getattr(obj, "__doc__", "") or "").strip()
    if inspect.isclass(obj):
        return bool(doc)
    # pybind11's first line is the signature; a docstring follows it.
    return len(doc.splitlines()) >= 2


@pytest.mark.parametrize("module", [otg, control], ids=lambda m: m.__name__)
def test_every_public_name_has_a_docstring(module):
    assert module.__doc__ and len(module.__doc__) > 100
    missing = [name for name, obj in public_members(module)
               if (callable(obj) or isinstance(obj, property)) and not isinstance(obj, type)
               and not has_doc(obj) and not name.endswith((".name", ".value"))]
    assert missing == []


@pytest.mark.parametrize("module", ["otg", "control", "sim"])
def test_the_stubs_define_every_public_name(module):
    path = os.path.join(PACKAGE, module + ".pyi")
    assert os.path.exists(path), path
    tree = ast.parse(open(path).read())
    defined = {n.name for n in tree.body if isinstance(n, (ast.ClassDef, ast.FunctionDef))}
    defined |= {t.id for n in tree.body if isinstance(n, ast.AnnAssign)
                for t in [n.target] if isinstance(t, ast.Name)}
    defined |= {a.asname or a.name for n in tree.body if isinstance(n, ast.ImportFrom)
                for a in n.names}
    if module == "sim" and not steady.HAS_SIM:
        pytest.skip("built without the MuJoCo layer")
    mod = getattr(steady, module)
    assert set(mod.__all__) - defined == set()
    assert os.path.exists(os.path.join(PACKAGE, "py.typed"))
