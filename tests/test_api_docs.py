"""Every public function and class of floorlib is documented (python-control's habit)."""

import importlib
import inspect
import pkgutil

import floorlib as fl


def test_every_public_name_has_a_docstring():
    missing = []
    for name in fl.__all__:
        obj = getattr(fl, name)
        if inspect.isfunction(obj) or inspect.isclass(obj) or inspect.ismodule(obj):
            if not (obj.__doc__ or "").strip():
                missing.append(name)
    assert not missing, f"undocumented public names: {missing}"


def test_public_modules_document_their_functions():
    missing = []
    # every module of the package (submodules load lazily, so vars(fl) would miss some)
    names = [m.name for m in pkgutil.walk_packages(fl.__path__, "floorlib.")]
    assert {"floorlib.floor", "floorlib.paper.floor", "floorlib.book.checks"} <= set(names)
    for module in map(importlib.import_module, names):
        for name, obj in vars(module).items():
            if (
                name.startswith("_")
                or not inspect.isfunction(obj)
                or obj.__module__ != module.__name__
            ):
                continue
            if not (obj.__doc__ or "").strip():
                missing.append(f"{module.__name__}.{name}")
    assert not missing, f"undocumented functions: {missing}"
