"""Test-suite plumbing: how ``make test`` spreads the tests over pytest-xdist workers.

``make test`` runs ``pytest -n auto --dist loadscope``. A module- or session-scoped fixture (an
executed notebook, the built wheel, a headless Chromium) is computed once per worker that uses
it, so the tests of a file that defines one must stay on one worker. Plain ``loadscope`` keeps
every file on one worker; this scheduler keeps only such files together and hands out every
other test on its own, so the files of many independent slow tests (the book builder's, on
tiny projects) are shared by all workers. Without xdist (``-n 0``) nothing here runs.

(``--dist loadgroup`` with ``xdist_group`` marks would express the same, but pytest-xdist
3.8 tags the node id through ``item._nodeid``, which pytest 9 no longer reads.)
"""

from __future__ import annotations

import re
from functools import cache
from pathlib import Path

import pytest

TESTS = Path(__file__).resolve().parent
ROOT = TESTS.parent
_SHARED_SCOPE = re.compile(r"""scope\s*=\s*["'](module|session)["']""")


@cache
def _shares_a_fixture(path: str) -> bool:
    """Whether the test file at ``path`` (relative to the root) defines a module/session fixture."""
    file = ROOT / path
    return (
        file.suffix == ".py"
        and TESTS in file.parents
        and bool(_SHARED_SCOPE.search(file.read_text()))
    )


@pytest.hookimpl(optionalhook=True)  # an xdist hook: unknown when xdist is not loaded
def pytest_xdist_make_scheduler(config, log):
    if config.getvalue("dist") != "loadscope":
        return None
    from xdist.scheduler import LoadScopeScheduling

    class SharedFixtureScheduling(LoadScopeScheduling):
        """``loadscope`` where a scope is a file with a shared fixture, else a single test."""

        def _split_scope(self, nodeid: str) -> str:
            path = nodeid.split("::", 1)[0]
            return path if _shares_a_fixture(path) else nodeid

    return SharedFixtureScheduling(config, log)
