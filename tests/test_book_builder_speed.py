"""What makes the book build fast without weakening its guarantees (issue 14, target 6).

tools/build_book.py skips Sphinx when no input of the book changed, hard-links the unchanged
files of the published HTML, starts the long runs of a wave first and gives every kernel one
BLAS thread when two run at once. These tests need no kernel and no Sphinx: they check the
decisions on tiny folders, including the cases where the fast path must NOT be taken.
"""

from __future__ import annotations

import importlib.util
import os

import pytest
from test_build_book import bb

# --------------------------------------------------------------------------- Sphinx skipped


@pytest.fixture
def checkout(tmp_path):
    """A checkout with a page, an executed notebook and the builder's bookkeeping."""
    (tmp_path / "book").mkdir()
    (tmp_path / "book" / "page.md").write_text("# A page\n")
    (tmp_path / "build" / "notebooks").mkdir(parents=True)
    (tmp_path / "build" / "notebooks" / "nb.ipynb").write_text('{"cells": []}')
    (tmp_path / "_config.yml").write_text("title: t\n")
    return tmp_path


def test_book_inputs_hash_follows_every_source_and_output_it_reads(checkout):
    h0 = bb.book_inputs_hash(checkout)
    assert bb.book_inputs_hash(checkout) == h0  # deterministic
    for rel, text in [
        ("book/page.md", "# A page, edited\n"),
        ("build/notebooks/nb.ipynb", '{"cells": [1]}'),  # a re-executed notebook
        ("_config.yml", "title: u\n"),
        ("book/new.md", "# New\n"),  # a new file
    ]:
        before = bb.book_inputs_hash(checkout)
        (checkout / rel).write_text(text)
        assert bb.book_inputs_hash(checkout) != before, rel
    with_new = bb.book_inputs_hash(checkout)
    (checkout / "book" / "new.md").unlink()  # a removed file changes it too
    assert bb.book_inputs_hash(checkout) not in (with_new, h0)
    assert bb.book_inputs_hash(checkout) == before


def test_book_inputs_hash_ignores_outputs_caches_and_bookkeeping(checkout):
    h0 = bb.book_inputs_hash(checkout)
    for rel in [
        "_build/html/index.html",
        "build/.build_state.json",
        "build/.lock",
        "build/.partial/notebooks/x/x.ipynb",
        "build/failed/notebooks/x.ipynb",
        "build/notebooks/_glued/nb__fig.png",  # written by tools/glued_figure.py in Sphinx
        "floorlib/__pycache__/kernels.nbi",
        ".venv/lib/x.py",
        ".git/HEAD",
    ]:
        (checkout / rel).parent.mkdir(parents=True, exist_ok=True)
        (checkout / rel).write_text("changes every build")
    assert bb.book_inputs_hash(checkout) == h0


def test_sphinx_is_skipped_only_after_a_success_on_the_same_inputs(checkout):
    inputs = bb.book_inputs_hash(checkout)
    html = checkout / "_build" / "html" / "index.html"
    html.parent.mkdir(parents=True)
    html.write_text("<html></html>")

    def state(**kw):
        bb.save_state(checkout / "build", {"runs": {}, **kw})

    state(sphinx_ok=True, book_inputs=inputs)
    assert bb.book_is_current(checkout, inputs)
    state(sphinx_ok=False, book_inputs=inputs)  # the last build failed: run Sphinx again
    assert not bb.book_is_current(checkout, inputs)
    state(sphinx_ok=True)  # built by a builder that recorded no inputs
    assert not bb.book_is_current(checkout, inputs)
    state(sphinx_ok=True, book_inputs=inputs)
    assert not bb.book_is_current(checkout, "another hash")
    html.unlink()  # the published book was removed
    assert not bb.book_is_current(checkout, inputs)


# --------------------------------------------------------------------------- HTML swap


def test_swap_in_links_unchanged_files_and_copies_changed_ones(tmp_path):
    staging, html = tmp_path / "staging", tmp_path / "html"
    staging.mkdir()
    (staging / "same.html").write_text("same")
    (staging / "changed.html").write_text("old")
    (staging / "gone.html").write_text("gone")
    bb.swap_in(staging, html)
    assert {p.name for p in html.iterdir()} == {"same.html", "changed.html", "gone.html"}
    published = {p.name: os.stat(p).st_ino for p in html.iterdir()}

    (staging / "changed.html").write_text("new")  # Sphinx rewrites a page
    os.utime(staging / "changed.html", ns=(1, 10**18))  # and its time changes
    (staging / "gone.html").unlink()
    (staging / "added.html").write_text("added")
    bb.swap_in(staging, html)
    assert {p.name: p.read_text() for p in html.iterdir()} == {
        "same.html": "same",
        "changed.html": "new",
        "added.html": "added",
    }
    assert os.stat(html / "same.html").st_ino == published["same.html"]  # linked
    assert os.stat(html / "changed.html").st_ino != published["changed.html"]  # copied
    # the staging files are never shared with the book: Sphinx writing them changes nothing
    for p in staging.iterdir():
        assert os.stat(p).st_ino != os.stat(html / p.name).st_ino
    (staging / "same.html").write_text("rewritten in place by the next Sphinx run")
    assert (html / "same.html").read_text() == "same"


# --------------------------------------------------------------------------- order, threads


def test_a_wave_starts_with_its_longest_runs(tmp_path):
    runs = [bb.Run(i, "t.ipynb", f"o{i}.ipynb") for i in range(4)]
    state = {
        "runs": {
            "o0.ipynb": {"hash": "h", "seconds": 9.0, "cpu_seconds": 1.0},  # CPU time first
            "o1.ipynb": {"hash": "h", "seconds": 2.0},  # wall time when no CPU time
            "o3.ipynb": {"hash": "h", "seconds": 3.0, "cpu_seconds": 5.0},
        }
    }
    order = [r.output for r in bb.longest_first(runs, state)]
    assert order == ["o2.ipynb", "o3.ipynb", "o1.ipynb", "o0.ipynb"]  # unknown cost first
    assert bb.longest_first(runs, {"runs": {}}) == runs  # first build: manifest order


def test_each_of_two_kernels_gets_its_share_of_blas_threads(monkeypatch):
    for name in bb.BLAS_THREADS:
        monkeypatch.delenv(name, raising=False)
    monkeypatch.setattr(os, "cpu_count", lambda: 2)
    bb.kernel_threads(2)
    assert {os.environ[n] for n in bb.BLAS_THREADS} == {"1"}
    monkeypatch.setattr(os, "cpu_count", lambda: 8)
    bb.kernel_threads(2)
    assert {os.environ[n] for n in bb.BLAS_THREADS} == {"4"}
    bb.kernel_threads(1)
    assert {os.environ[n] for n in bb.BLAS_THREADS} == {"8"}


# --------------------------------------------------------------------------- overlapped work


def test_the_designer_export_written_ahead_is_the_one_sphinx_keeps(tmp_path):
    """The export made while the last notebooks run is current for Sphinx's handler
    (tools/designer_ext.py calls export_designer.write(..., cache=True)): it is not redone."""
    spec = importlib.util.spec_from_file_location(
        "export_designer", bb.ROOT / "tools" / "export_designer.py"
    )
    export_designer = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(export_designer)

    ahead = bb.DesignerExport(bb.ROOT)
    ahead.outdir = tmp_path / "designer"
    ahead.start()
    ahead.wait()
    files = {p.name: p.stat().st_mtime_ns for p in ahead.outdir.iterdir()}
    assert {export_designer.DATA_FILE, export_designer.STATIC_FIGURE} <= set(files)
    export_designer.write(ahead.outdir, repo=bb.ROOT, cache=True)
    assert {p.name: p.stat().st_mtime_ns for p in ahead.outdir.iterdir()} == files
    (ahead.outdir / "designer-data.sha256").write_text("another input")  # stale: redone
    export_designer.write(ahead.outdir, repo=bb.ROOT, cache=True, figure=False)
    assert (ahead.outdir / export_designer.DATA_FILE).stat().st_mtime_ns != files[
        export_designer.DATA_FILE
    ]
