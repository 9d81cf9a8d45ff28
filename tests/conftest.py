"""Test-suite plumbing: how ``make test`` spreads the tests over pytest-xdist workers.

``make test`` runs ``pytest -n auto --dist loadscope``. A module- or session-scoped fixture (an
executed notebook, the built wheel, a headless Chromium) is computed once per worker that uses
it, so the tests of a file that defines one must stay on one worker. Plain ``loadscope`` keeps
every file on one worker; this scheduler keeps only such files together and hands out every
other test on its own, so the files of many independent slow tests (the book builder's, on
tiny projects) are shared by all workers. The session fixtures defined here (``shared_runs``:
chapter notebooks that several test files check with the same parameters) join their users in
every file into one scope, so they too are computed once.

Each worker gives BLAS its share of the CPUs (``cpu_count // workers``, as the book builder
gives its kernels, ``tools/build_book.kernel_threads``) before numpy loads, in its own process
and in the kernels it starts: OpenBLAS starts one thread per CPU in every process and its
threads spin while they wait: the time-response notebook's small matrix products took 24.7 s
of CPU with two threads and 15.7 s with one, on this machine shared with other work.

Without xdist (``-n 0``) the scheduler and the BLAS share do not apply; the fixtures do.

(``--dist loadgroup`` with ``xdist_group`` marks would express the same, but pytest-xdist
3.8 tags the node id through ``item._nodeid``, which pytest 9 no longer reads.)
"""

from __future__ import annotations

import ast
import os
from functools import cache
from pathlib import Path

import pytest
from notebook_runner import SharedRuns

from tools.build_book import kernel_threads

TESTS = Path(__file__).resolve().parent
ROOT = TESTS.parent

WORKERS = int(os.environ.get("PYTEST_XDIST_WORKER_COUNT", "0"))  # 0: not under xdist
if WORKERS:
    kernel_threads(WORKERS)  # this worker's share of the CPUs for BLAS, as the builder's


@pytest.fixture(scope="session")
def shared_runs(tmp_path_factory) -> SharedRuns:
    """Chapter notebooks run with the same parameters by several test files, executed once."""
    return SharedRuns(tmp_path_factory.mktemp("shared_runs"))


def _fixture_scope(decorator: ast.expr) -> str | None:
    """The scope of a ``@pytest.fixture(...)`` decorator ("function" if none), else None."""
    call = decorator if isinstance(decorator, ast.Call) else None
    target = call.func if call else decorator
    if not (isinstance(target, ast.Attribute) and target.attr == "fixture"):
        return None
    for keyword in call.keywords if call else []:
        if keyword.arg == "scope" and isinstance(keyword.value, ast.Constant):
            return str(keyword.value.value)
    return "function"


def _arguments(node: ast.FunctionDef) -> set[str]:
    return {a.arg for a in node.args.args + node.args.kwonlyargs}


@cache
def _session_fixtures() -> frozenset[str]:
    """The session-scoped fixtures defined in this file (tests of any file may use them)."""
    tree = ast.parse(Path(__file__).read_text())
    return frozenset(
        f.name
        for f in tree.body
        if isinstance(f, ast.FunctionDef)
        and any(_fixture_scope(d) == "session" for d in f.decorator_list)
    )


@cache
def _groups(path: str) -> dict[str, str]:
    """Test function name -> its group in the test file at ``path`` (relative to the root).

    Tests that use (directly or through another fixture) one of the file's module- or
    session-scoped fixtures share a group with every test using any fixture connected to it;
    a test taking ``request`` (``request.getfixturevalue``) joins every such fixture of the
    file. A group using a session fixture of conftest.py is named after it, so its users in
    every file are one group. Tests without one are absent (each is its own scope). An
    unreadable file: one group.
    """
    file = ROOT / path
    if file.suffix != ".py" or TESTS not in file.parents:
        return {}
    try:
        tree = ast.parse(file.read_text())
    except (OSError, SyntaxError):
        return {"*": path}
    functions = [n for n in tree.body if isinstance(n, ast.FunctionDef)]
    scopes = {
        f.name: scope
        for f in functions
        for scope in map(_fixture_scope, f.decorator_list)
        if scope is not None
    }
    shared = {name for name, scope in scopes.items() if scope in ("module", "session")}
    across = _session_fixtures() - set(scopes)  # a fixture of the file hides conftest's
    parent = {name: name for name in shared | across}

    def find(x: str) -> str:
        while parent[x] != x:
            x = parent[x]
        return x

    def uses(node: ast.FunctionDef) -> set[str]:
        found, todo = set(), list(_arguments(node))
        by_name = {f.name: f for f in functions if f.name in scopes}
        while todo:
            name = todo.pop()
            if name == "request":
                found |= shared
            elif name in across:
                found.add(name)
            elif name in by_name and name not in found:
                found.add(name)
                todo.extend(_arguments(by_name[name]))
        return found & (shared | across)

    groups = {}
    for node in functions:
        used = sorted(uses(node) | ({node.name} & shared))
        for other in used[1:]:
            parent[find(other)] = find(used[0])
        if used and node.name.startswith("test"):
            groups[node.name] = used[0]
    names = {root: f"{path}::{root}" for root in map(find, parent)}
    for fixture in sorted(across, reverse=True):  # the first of them names a group using several
        names[find(fixture)] = f"tests/conftest.py::{fixture}"
    return {name: names[find(first)] for name, first in groups.items()}


def _scope(nodeid: str) -> str:
    """The work unit of ``nodeid``: its fixture group in its file, else the test alone."""
    path, _, rest = nodeid.partition("::")
    groups = _groups(path)
    if "*" in groups:
        return groups["*"]
    return groups.get(rest.split("[", 1)[0].split("::", 1)[0], nodeid)


@pytest.hookimpl(optionalhook=True)  # an xdist hook: unknown when xdist is not loaded
def pytest_xdist_make_scheduler(config, log):
    if config.getvalue("dist") != "loadscope":
        return None
    from xdist.scheduler import LoadScopeScheduling

    class SharedFixtureScheduling(LoadScopeScheduling):
        """``loadscope`` where a scope is the tests sharing a fixture, else a single test."""

        def _split_scope(self, nodeid: str) -> str:
            return _scope(nodeid)

    return SharedFixtureScheduling(config, log)
