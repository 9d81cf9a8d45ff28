"""The book builder (tools/build_book.py) on a tiny temporary project.

Each run of the tiny project executes a one-cell notebook (plus its parameters
cell) with papermill, so these tests start real kernels; they take a few seconds.
"""

from __future__ import annotations

import importlib.util
import json
import os
import shutil
import sys
from pathlib import Path

import nbformat
import pytest
import yaml

REPO = Path(__file__).resolve().parents[1]
_spec = importlib.util.spec_from_file_location("build_book", REPO / "tools" / "build_book.py")
bb = importlib.util.module_from_spec(_spec)
sys.modules["build_book"] = bb
_spec.loader.exec_module(bb)

MANIFEST = {
    "runs": [
        {
            "template": "notebooks/scale.ipynb",
            "output": "notebooks/scale_a.ipynb",
            "parameters": {"src": "data/a.txt"},
            "depends": ["data/a.txt"],
        },
        {
            "template": "notebooks/scale.ipynb",
            "output": "notebooks/scale_b.ipynb",
            "parameters": {"src": "data/b.txt", "factor": 3},
            "depends": ["data/b.txt"],
        },
    ]
}


def write_notebook(path: Path, *cells: str, parameters: str | None = None) -> None:
    nb = nbformat.v4.new_notebook()
    if parameters is not None:
        p = nbformat.v4.new_code_cell(parameters)
        p.metadata["tags"] = ["parameters"]
        nb.cells.append(p)
    nb.cells += [nbformat.v4.new_code_cell(c) for c in cells]
    nb.metadata["kernelspec"] = {
        "name": "python3",
        "display_name": "Python 3",
        "language": "python",
    }
    path.parent.mkdir(parents=True, exist_ok=True)
    nbformat.write(nb, path)


@pytest.fixture
def project(tmp_path: Path) -> Path:
    """A project with one template run twice, two data files, a 'floorlib' and an environment."""
    (tmp_path / "data").mkdir()
    (tmp_path / "data" / "a.txt").write_text("2\n")
    (tmp_path / "data" / "b.txt").write_text("5\n")
    (tmp_path / "floorlib").mkdir()
    (tmp_path / "floorlib" / "__init__.py").write_text("SCALE = 1\n")
    (tmp_path / "environment.txt").write_text("numpy==2.4.6\n")
    write_notebook(
        tmp_path / "notebooks" / "scale.ipynb",
        "from pathlib import Path\n"
        "v = float(Path(src).read_text()) * factor\n"
        'assert v >= 0, f"v = {v} must be >= 0"\n'
        "print(v)",
        parameters='src = "data/a.txt"\nfactor = 1.0',
    )
    write_manifest(tmp_path, MANIFEST)
    return tmp_path


def write_manifest(root: Path, manifest: dict) -> None:
    (root / "book").mkdir(exist_ok=True)
    (root / "book" / "manifest.yml").write_text(yaml.safe_dump(manifest, sort_keys=False))


def build(root: Path, *args: str) -> int:
    """Build ``root``'s notebooks. Fresh kernels: the tiny project's notebooks import nothing a
    zygote would have imported (its forked kernels are tested in test_kernel_zygote.py)."""
    return bb.main(["--root", str(root), "--no-book", "--fresh-kernels", *args])


def outputs(root: Path) -> dict[str, int]:
    """mtime_ns of each executed notebook."""
    return {
        p.name: p.stat().st_mtime_ns for p in sorted((root / "build" / "notebooks").glob("*.ipynb"))
    }


def tree_bytes(folder: Path) -> dict[str, bytes]:
    """Every file under ``folder`` with its content."""
    return {
        p.relative_to(folder).as_posix(): p.read_bytes() for p in folder.rglob("*") if p.is_file()
    }


def printed_value(path: Path) -> str:
    nb = nbformat.read(path, as_version=4)
    return "".join(o.get("text", "") for c in nb.cells for o in c.get("outputs", [])).strip()


def test_second_run_executes_nothing_and_keeps_mtimes(project, capsys):
    assert build(project) == 0
    out = capsys.readouterr().out
    assert "notebooks: 2 executed, 0 up to date" in out
    assert printed_value(project / "build/notebooks/scale_a.ipynb") == "2.0"
    assert printed_value(project / "build/notebooks/scale_b.ipynb") == "15.0"
    assert (project / "notebooks/scale.ipynb").read_text().count(
        '"outputs": []'
    ) == 2  # source untouched
    before = outputs(project)

    assert build(project) == 0
    out = capsys.readouterr().out
    assert "notebooks: 0 executed, 2 up to date" in out
    assert outputs(project) == before


def test_changing_a_data_file_reruns_only_its_dependants(project, capsys):
    assert build(project) == 0
    before = outputs(project)
    (project / "data" / "b.txt").write_text("7\n")
    assert build(project) == 0
    out = capsys.readouterr().out
    assert "notebooks: 1 executed, 1 up to date" in out
    after = outputs(project)
    assert after["scale_a.ipynb"] == before["scale_a.ipynb"]
    assert after["scale_b.ipynb"] != before["scale_b.ipynb"]
    assert printed_value(project / "build/notebooks/scale_b.ipynb") == "21.0"


def test_parameters_floorlib_environment_and_force_trigger_reexecution(project, capsys):
    assert build(project) == 0
    m = json.loads(json.dumps(MANIFEST))
    m["runs"][0]["parameters"]["factor"] = 10
    write_manifest(project, m)
    assert build(project) == 0
    assert "notebooks: 1 executed, 1 up to date" in capsys.readouterr().out
    assert printed_value(project / "build/notebooks/scale_a.ipynb") == "20.0"

    (project / "floorlib" / "__init__.py").write_text("SCALE = 2\n")
    assert build(project) == 0
    assert "notebooks: 2 executed, 0 up to date" in capsys.readouterr().out

    (project / "environment.txt").write_text("numpy==2.4.7\n")
    assert build(project, "--only", "scale_b") == 0
    assert "notebooks: 1 executed, 0 up to date" in capsys.readouterr().out

    assert build(project, "--force", "--jobs", "1") == 0
    assert "notebooks: 2 executed, 0 up to date" in capsys.readouterr().out


def test_failing_notebook_stops_with_cell_and_error(project, capsys):
    assert build(project) == 0
    good = (project / "build/notebooks/scale_a.ipynb").read_bytes()
    capsys.readouterr()
    (project / "data" / "a.txt").write_text("-4\n")
    assert build(project, "--jobs", "1") == 1
    err = capsys.readouterr().err
    assert "FAILED: notebooks/scale.ipynb -> build/notebooks/scale_a.ipynb" in err
    assert "in cell 2" in err  # 0: parameters, 1: injected parameters, 2: the failing cell
    assert "| assert v >= 0" in err
    assert "AssertionError: v = -4.0 must be >= 0" in err
    assert "stopped" in err
    # the last good output is kept; the failed one is put aside; the next run retries
    assert (project / "build/notebooks/scale_a.ipynb").read_bytes() == good
    assert (project / "build/failed/notebooks/scale_a.ipynb").is_file()
    assert build(project, "--jobs", "1") == 1


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"colour": "red"}, "unknown key(s) ['colour']"),
        ({"template": "notebooks/nope.ipynb"}, "template = 'notebooks/nope.ipynb'; no such file"),
        ({"parameters": [1, 2]}, "parameters = [1, 2]; expected a mapping"),
        ({"parameters": {"fator": 2}}, "unknown parameter(s) ['fator']"),
        ({"output": "../x.ipynb"}, "expected a relative path inside build/"),
        ({"output": "notebooks/scale_b.ipynb"}, "is also the output of runs[0]"),
        ({"depends": ["data/missing.csv"]}, "depends entry 'data/missing.csv' matches no file"),
    ],
)
def test_bad_manifest_is_a_clear_error(project, capsys, change, message):
    m = json.loads(json.dumps(MANIFEST))
    m["runs"][0].update(change)
    write_manifest(project, m)
    assert build(project) == 2
    err = capsys.readouterr().err
    assert "manifest error" in err and "runs[0]" in err
    assert message in err
    assert not (project / "build" / "notebooks").exists()  # nothing executed


def test_missing_template_key_and_bad_top_level(project, capsys):
    write_manifest(project, {"runs": [{"output": "x.ipynb"}]})
    assert build(project) == 2
    assert "missing required key 'template'" in capsys.readouterr().err
    write_manifest(project, {"run": []})
    assert build(project) == 2
    assert "unknown top-level key(s) ['run']" in capsys.readouterr().err


# --------------------------------------------------------------------------- with Jupyter Book

BOOK_CONFIG = """\
title: tiny
author: tests
copyright: "2026"
only_build_toc_files: true
exclude_patterns: ["_build", "build/failed", "build/.partial"]
execute:
  execute_notebooks: "off"
sphinx:
  extra_extensions: [sphinx-mathjax-offline]
  local_extensions:
    book_ext: tools
  config:
    keep_warnings: true
"""


def test_book_rebuild_tracks_glue_and_fails_on_missing_glue(project, capsys):
    """Jupyter Book step: a prose page shows the re-executed value; a missing key fails -W."""
    shutil.copytree(REPO / "tools", project / "tools", ignore=shutil.ignore_patterns("__pycache__"))
    (project / "_config.yml").write_text(BOOK_CONFIG)
    (project / "_toc.yml").write_text(
        "format: jb-book\nroot: index\nchapters:\n  - file: build/notebooks/glued\n"
    )
    (project / "index.md").write_text(
        "# Tiny\n\nThe value is {glue:text}`build/notebooks/glued.ipynb::v:.1f`.\n\n"
        "A NumPy scalar: {glue:text}`build/notebooks/glued.ipynb::w:.2f`.\n"
    )
    write_notebook(
        project / "notebooks" / "glue.ipynb",
        "# The glued notebook\n"
        "from pathlib import Path\n"
        "from myst_nb import glue\n"
        "glue('v', float(Path('data/a.txt').read_text()), display=False)\n"
        "import numpy as np\n"
        "glue('w', np.float64(1.5), display=False)",
    )
    nb = nbformat.read(project / "notebooks/glue.ipynb", as_version=4)
    nb.cells.insert(0, nbformat.v4.new_markdown_cell("# Glued"))
    nbformat.write(nb, project / "notebooks/glue.ipynb")
    write_manifest(
        project,
        {
            "runs": [
                {
                    "template": "notebooks/glue.ipynb",
                    "output": "notebooks/glued.ipynb",
                    "depends": ["data/a.txt"],
                }
            ]
        },
    )
    html = project / "_build" / "html" / "index.html"

    assert bb.main(["--root", str(project)]) == 0, capsys.readouterr()
    assert 'The value is <span class="pasted-text">2.0</span>' in html.read_text()
    assert 'A NumPy scalar: <span class="pasted-text">1.50</span>' in html.read_text()
    capsys.readouterr()

    assert bb.main(["--root", str(project)]) == 0
    out = capsys.readouterr().out
    assert "notebooks: 0 executed, 1 up to date" in out

    (project / "data" / "a.txt").write_text("3.5\n")
    assert bb.main(["--root", str(project)]) == 0
    assert 'The value is <span class="pasted-text">3.5</span>' in html.read_text()

    (project / "index.md").write_text(
        "# Tiny\n\nGone: {glue:text}`build/notebooks/glued.ipynb::nokey:.1f`.\n"
    )
    capsys.readouterr()
    good = tree_bytes(project / "_build" / "html")
    assert bb.main(["--root", str(project)]) == 1
    err = capsys.readouterr().err
    assert "BOOK BUILD FAILED" in err
    assert "Glue reference 'nokey' not found" in err
    # the failed build is not published: the previous book stays byte for byte; the failed
    # pages (with the visible marker) are kept in the staging folder
    assert "the previous book in _build/html is unchanged" in err
    assert tree_bytes(project / "_build" / "html") == good
    staged = project / "_build" / ".staging" / "_build" / "html" / "index.html"
    assert '<span class="glue-missing">' in staged.read_text()
    # the failed build is remembered: the next build re-reads every page, so it fails again
    assert bb.main(["--root", str(project)]) == 1
    assert "Glue reference 'nokey' not found" in capsys.readouterr().err


def test_run_title_replaces_the_first_heading_only_in_the_output(project, capsys):
    nb = nbformat.read(project / "notebooks/scale.ipynb", as_version=4)
    nb.cells.insert(0, nbformat.v4.new_markdown_cell("# Generic title\n\nSome prose."))
    nbformat.write(nb, project / "notebooks/scale.ipynb")
    manifest = json.loads(json.dumps(MANIFEST))
    manifest["runs"][1]["title"] = "Scaled by three"
    write_manifest(project, manifest)
    assert build(project) == 0
    first = nbformat.read(project / "build/notebooks/scale_a.ipynb", as_version=4).cells[0]
    second = nbformat.read(project / "build/notebooks/scale_b.ipynb", as_version=4).cells[0]
    assert first.source.splitlines()[0] == "# Generic title"
    assert second.source.splitlines() == ["# Scaled by three", "", "Some prose."]
    assert "# Generic title" in (project / "notebooks/scale.ipynb").read_text()
    # a changed title re-executes that run only
    manifest["runs"][1]["title"] = "Scaled by 3"
    write_manifest(project, manifest)
    capsys.readouterr()
    assert build(project) == 0
    assert "notebooks: 1 executed, 1 up to date" in capsys.readouterr().out


def test_empty_title_is_a_clear_error(project, capsys):
    manifest = json.loads(json.dumps(MANIFEST))
    manifest["runs"][0]["title"] = "  "
    write_manifest(project, manifest)
    assert build(project) == 2
    assert "title = '  '; expected a non-empty string" in capsys.readouterr().err


def test_kernels_use_uniquely_named_ipc_sockets():
    """No TCP port race between kernels started at once: IPC sockets, a fresh name each."""
    manager = bb.ipc_kernel_manager()
    a, b = manager(kernel_name="python3"), manager(kernel_name="python3")
    assert a.transport == b.transport == "ipc"
    assert a.ip != b.ip and os.path.isabs(a.ip)
    assert bb.ipc_kernel_manager() is manager  # one class: papermill's kernels share it
