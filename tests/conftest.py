"""Test-suite plumbing: keep tests that share an expensive fixture on one pytest-xdist worker.

``make test`` runs the suite on two workers (``-n 2 --dist loadgroup``, pyproject's addopts).
A module- or session-scoped fixture of this suite (an executed notebook, a built wheel, a
headless Chromium) is computed once per worker that uses it, so its tests must not be spread
over both workers: each test is put into an ``xdist_group`` named after the connected set of
such fixtures it uses (two tests sharing any one of them share a group). Tests without one are
distributed one by one. Without xdist (``-p no:xdist``, ``-n 0``) the marks do nothing.
"""

from __future__ import annotations

import inspect
from pathlib import Path

import pytest

TESTS = Path(__file__).resolve().parent


def _shared_fixtures(item: pytest.Item) -> list[str]:
    """The module- or session-scoped fixtures defined in tests/ that ``item`` uses."""
    info = getattr(item, "_fixtureinfo", None)
    if info is None:  # doctests
        return []
    names = []
    for name in info.names_closure:
        defs = info.name2fixturedefs.get(name)
        if not defs:
            continue
        fixturedef = defs[-1]
        if fixturedef.scope not in ("module", "session"):
            continue
        code = getattr(inspect.unwrap(fixturedef.func), "__code__", None)
        source = Path(code.co_filename).resolve() if code else None
        if source is not None and source.parent == TESTS:
            names.append(f"{source.stem}::{name}")
    return names


def pytest_configure(config: pytest.Config) -> None:
    # pytest-xdist registers it too; without xdist the marks must not warn
    config.addinivalue_line("markers", "xdist_group(name): run on the worker of this group")


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    parent: dict[str, str] = {}

    def find(x: str) -> str:
        while parent.setdefault(x, x) != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    used = {id(item): _shared_fixtures(item) for item in items}
    for names in used.values():
        for other in names[1:]:
            parent[find(other)] = find(names[0])
    for item in items:
        names = used[id(item)]
        if names and not item.get_closest_marker("xdist_group"):
            item.add_marker(pytest.mark.xdist_group(find(names[0])))
